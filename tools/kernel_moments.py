#!/usr/bin/python3
"""Gradient lattice moment of kernel (47) on a stretched square lattice.

An SPH gradient of a linear field f = x on a lattice of spacings (a d, d) with
h = eta D, D = sqrt(a) d (eq. (B.1): D = sqrt(m/rho)), is g times the exact
one, with

    g = sum_j V |W'(r_j, h)| x_j^2 / (h r_j),   V = a d^2 (the particle area).

g = 1 means a consistent gradient. A quasi-1D flow stretches the lattice along
x (a > 1 in expansion, a < 1 in compression) while D stays the geometric mean
of the two spacings, so with the paper's h = D the gradient, and with it the
density rate of (14) and the pressure force, is off by g(a) - 1.

    /usr/bin/python3 tools/kernel_moments.py [--smoothing 1 1.5 2] [--aspect ...] [--json F]

With --surfaces it prints instead det M, M = sum_j V grad_i W_ij (x) (x_j - x_i),
of a particle of a square (2D) or cubic (3D) lattice with all its neighbours, at
a plane free surface (half-space), an edge and a corner: the values that the
determinant floors of src/core/gradient.h are set against.
"""

import argparse
import itertools
import json
import math
import sys


def inverse_norm(dim, h):
    """1/N of eq. (47): N = 1.5 h (1D), 0.7 pi h^2 (2D), pi h^3 (3D)."""
    return {1: 1.0 / (1.5 * h), 2: 1.0 / (0.7 * math.pi * h * h), 3: 1.0 / (math.pi * h ** 3)}[dim]


def wendland_inverse_norm(dim, h):
    """The normalisation of the Wendland C2 kernel of support 2h (src/core/kernel.h):
    (1 - q)^n (1 + n q), q = r / (2h), times 5/(8h) (1D), 7/(4 pi h^2) (2D), 21/(16 pi h^3) (3D)."""
    return {1: 5.0 / (8.0 * h), 2: 7.0 / (4.0 * math.pi * h * h),
            3: 21.0 / (16.0 * math.pi * h ** 3)}[dim]


def shape_derivative(phi):
    """N dW/dphi of eq. (47)."""
    if phi < 1.0:
        return (-3.0 + 2.25 * phi) * phi
    if phi < 2.0:
        return -0.75 * (2.0 - phi) ** 2
    return 0.0


def shape_second_derivative(phi):
    """N d^2W/dphi^2 of eq. (47)."""
    if phi < 1.0:
        return -3.0 + 4.5 * phi
    if phi < 2.0:
        return 1.5 * (2.0 - phi)
    return 0.0


def gradient_moment(aspect, smoothing, dim=2):
    """g for the 2D kernel on the lattice (aspect, 1) with h = smoothing sqrt(aspect)."""
    assert dim == 2
    dx, dy = aspect, 1.0
    area = dx * dy
    h = smoothing * math.sqrt(area)
    norm = inverse_norm(2, h)
    reach = int(2.0 * h / min(dx, dy)) + 2
    total = 0.0
    for i in range(-reach, reach + 1):
        for j in range(-reach, reach + 1):
            if i == 0 and j == 0:
                continue
            x, y = i * dx, j * dy
            r = math.hypot(x, y)
            total += -shape_derivative(r / h) * norm / h * area * x * x / r
    return total


def moment_determinant(dim, smoothing, keep):
    """det M of a lattice particle (spacing 1) whose neighbours satisfy keep(offset)."""
    norm = inverse_norm(dim, smoothing)
    reach = int(2.0 * smoothing) + 1
    m = [[0.0] * dim for _ in range(dim)]
    for offset in itertools.product(range(-reach, reach + 1), repeat=dim):
        r = math.sqrt(sum(c * c for c in offset))
        if r == 0.0 or not keep(offset):
            continue
        c = -shape_derivative(r / smoothing) * norm / (smoothing * r)
        for a in range(dim):
            for b in range(dim):
                m[a][b] += c * offset[a] * offset[b]
    if dim == 2:
        return m[0][0] * m[1][1] - m[0][1] * m[1][0]
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def surface_table(smoothings):
    """det M at the free surfaces of a lattice, by dimension and smoothing."""
    places = {"full": lambda o: True,
              "half-space": lambda o: o[0] <= 0,
              "edge": lambda o: o[0] <= 0 and o[1] <= 0,
              "corner": lambda o: all(c <= 0 for c in o)}
    print("dim  smoothing  " + "  ".join(f"{p:>10}" for p in places))
    for dim in (2, 3):
        for s in smoothings:
            row = [moment_determinant(dim, s, keep) for keep in places.values()]
            print(f"{dim:<3}  {s:<9g}  " + "  ".join(f"{v:10.4f}" for v in row))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoothing", type=float, nargs="+", default=[1.0, 1.5, 2.0])
    ap.add_argument("--aspect", type=float, nargs="+",
                    default=[0.5, 0.625, 0.8, 1.0, 1.25, 1.6, 2.0])
    ap.add_argument("--json")
    ap.add_argument("--surfaces", action="store_true",
                    help="det M at the free surfaces of a lattice instead")
    args = ap.parse_args(argv)
    if args.surfaces:
        surface_table(args.smoothing)
        return 0
    table = {s: {a: gradient_moment(a, s) for a in args.aspect} for s in args.smoothing}
    print("smoothing  " + "  ".join(f"a={a:<6g}" for a in args.aspect))
    for s, row in table.items():
        print(f"{s:<9g}  " + "  ".join(f"{g:8.4f}" for g in row.values()))
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({str(s): {str(a): g for a, g in row.items()} for s, row in table.items()}, fh)
    return 0


if __name__ == "__main__":
    sys.exit(main())
