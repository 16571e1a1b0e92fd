#!/usr/bin/python3
"""The summed density of a lattice compressed along one axis (a planar shock's wake).

A planar shock of compression c leaves a lattice of spacing 1/c along x and unchanged
spacings across it. Method muscl sums the number density rho_i = m sum_j W(r_ij, h) with
h = eta D, D = (m/rho)^(1/d) (eq. (B.1)): D shrinks as c^(-1/d), while the rows across stay
where they were. Beyond c ~ 3 in 2D the support 2h no longer reaches the next row and the sum
reads the particle's own row as if it filled the plane: the fixed point of sum and diameter
then lies far above the true density c. This prints that fixed point over the true
density, for the default kernel and smoothing of each dimension (2D: kernel (47) at eta 1.2;
3D: Wendland C2 at eta 1.4; doc/pair_sph_riemann.md), on the square and hexagonal (2D) and
simple cubic and fcc (3D) lattices, compressed by c along x; the eigenvalue ratio of the
kernel-weighted second moment of the neighbours' offsets, sum_j W r_ij (x) r_ij (1: the
support samples every direction alike; 0: one row or plane only); and the smallest factor
on h (in steps of 0.05) that brings the sum within 1 % of the true density.

    /usr/bin/python3 tools/planar_compression.py [--compression 1 2 3 4 6] [--json F]

examples/planar-shock runs the shocks themselves (doc/validation.md section 18).
"""

import argparse
import json
import math
import sys

import numpy as np

import kernel_moments

DEFAULTS = {2: ("cubic", 1.2), 3: ("wendland", 1.4)}    # the pair style's, by dimension
LATTICES = {"sq": 2, "hex": 2, "sc": 3, "fcc": 3}


def kernel_value(shape, dim, r, h):
    """W(r, h) of kernel (47) or Wendland C2 (support 2h, src/core/kernel.h)."""
    if shape == "cubic":
        q = r / h
        w = np.where(q < 1.0, 1.0 - 1.5 * q ** 2 + 0.75 * q ** 3,
                     np.where(q < 2.0, 0.25 * (2.0 - q) ** 3, 0.0))
        return kernel_moments.inverse_norm(dim, h) * w
    q = r / (2.0 * h)
    return kernel_moments.wendland_inverse_norm(dim, h) * np.where(q < 1.0, (1.0 - q) ** 4 * (1.0 + 4.0 * q), 0.0)


def lattice_offsets(kind, compression, span=9):
    """Offsets of a particle's neighbours on the lattice KIND of one particle per unit area
    or volume, compressed by COMPRESSION along x (far enough for the supports used here)."""
    if kind == "sq":
        basis, cell = np.eye(2), [np.zeros(2)]
    elif kind == "hex":
        a = math.sqrt(2.0 / math.sqrt(3.0))
        basis, cell = np.diag([a, math.sqrt(3.0) * a]), [np.zeros(2), np.array([0.5 * a, 0.5 * math.sqrt(3.0) * a])]
    elif kind == "sc":
        basis, cell = np.eye(3), [np.zeros(3)]
    else:
        a = 4.0 ** (1.0 / 3.0)
        basis = a * np.eye(3)
        cell = [a * np.array(v) for v in ((0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5))]
    dim = basis.shape[0]
    reach_x = int(math.ceil(span * compression))
    ranges = [range(-reach_x, reach_x + 1)] + [range(-span, span + 1)] * (dim - 1)
    grid = np.array(np.meshgrid(*ranges, indexing="ij")).reshape(dim, -1).T @ basis
    points = np.concatenate([grid + c for c in cell])
    points[:, 0] /= compression
    r = np.linalg.norm(points, axis=1)
    return points[r > 1.0e-12]


def summed_density(kind, compression, factor=1.0):
    """(fixed point of the summed number density / the true one, eigenvalue ratio of the
    second moment there) with h = factor * eta * D."""
    dim = LATTICES[kind]
    shape, eta = DEFAULTS[dim]
    offsets = lattice_offsets(kind, compression)
    r = np.linalg.norm(offsets, axis=1)
    n = compression
    for _ in range(500):
        h = factor * eta * n ** (-1.0 / dim)
        summed = float(kernel_value(shape, dim, 0.0, h) + kernel_value(shape, dim, r, h).sum())
        if abs(summed - n) <= 1.0e-12 * n:
            break
        n = summed
    w = kernel_value(shape, dim, r, h)
    moment = (w[:, None, None] * offsets[:, :, None] * offsets[:, None, :]).sum(axis=0)
    eig = np.linalg.eigvalsh(moment)
    return n / compression, float(eig[0] / eig[-1]) if eig[-1] > 0.0 else 0.0


def needed_factor(kind, compression, tolerance=0.01, step=0.05, largest=3.0):
    """The smallest factor on h (in steps of STEP) with the sum within TOLERANCE."""
    factor = 1.0
    while factor <= largest + 1.0e-9:
        if abs(summed_density(kind, compression, factor)[0] - 1.0) <= tolerance:
            return factor
        factor += step
    return float("nan")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--compression", type=float, nargs="+", default=[1.0, 1.58, 2.0, 3.0, 4.0, 5.0, 6.0])
    ap.add_argument("--lattice", nargs="+", default=list(LATTICES), choices=list(LATTICES))
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    table = {}
    print("lattice  kernel         compression  summed/true  moment ratio  factor on h for 1 %")
    for kind in args.lattice:
        shape, eta = DEFAULTS[LATTICES[kind]]
        for c in args.compression:
            bias, ratio = summed_density(kind, c)
            factor = needed_factor(kind, c)
            table.setdefault(kind, {})[str(c)] = {"summed_over_true": bias, "moment_ratio": ratio,
                                                  "factor": factor}
            print(f"{kind:7s}  {shape:8s} {eta:<4g}  {c:11g}  {bias:11.4f}  {ratio:12.3f}  {factor:19.2f}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(table, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
