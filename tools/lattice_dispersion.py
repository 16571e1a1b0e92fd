#!/usr/bin/python3
"""Von Neumann analysis of a lattice of gas at rest (doc/theory.md section 15, Smoothing):
the growth rate of the fastest lattice mode of the linearised semi-discrete momentum equation,
by kernel, lattice and smoothing eta.

At rest every contact solver of sph/riemann returns P* = P (the pair means), so the momentum
equation of a lattice at rest is standard SPH's, m dv_i/dt = -sum_j m^2 (P_i + P_j) / rho^2
grad_i W(r_ij, h), h = eta D, with the summed density rho_i = m sum_j W_ij (method muscl; the
continuity equation gives the same first-order density change) and P = P(rho) at fixed
entropy (dP = C^2 d rho).  A displacement xi_j = xi exp(i k . x_j) gives
    d^2 xi / dt^2 = -Omega(k) xi,
    Omega(k) = (2 P / rho^2) m sum_j H(r_j) (1 - cos k.r_j)
               - (C^2 m / rho^2) m sum_j grad W(r_j) (1 + exp(i k.r_j)) S(k)^T,
    S(k) = -sum_j grad W(r_j) (1 - exp(i k.r_j)),
with H = grad grad W the kernel's Hessian, r_j the lattice vectors from a particle to its
neighbours.  The first term is the uniform pressure acting through the curvature of the
kernel (the pairing or tensile term of Swegle et al. 1995, negative across a pair where
W'/r < 0), the second the acoustic restoring force.  A negative eigenvalue -lambda of Omega
at some k is a mode growing as exp(sqrt(lambda) t); the rate is reported in C / D (D the
particle diameter, C the sound speed).  The contact dissipation of sph/riemann damps the
modes but does not move the windows: measured with LAMMPS (tools/lattice_stability.py) the
lattices grow exactly where this analysis finds a negative eigenvalue.

    tools/lattice_dispersion.py --lattice sq hex --shape cubic wendland --smoothing 1.2 1.25
"""

import argparse
import math
import sys

import numpy as np

import kernel_moments

GAMMA = 1.4    # the measured lattices' diatomic gas; P / (rho C^2) = 1 / gamma


def kernel_radial(shape, dim, h):
    """(dW/dr, d2W/dr2) as functions of r for kernel (47) ('cubic', tools/kernel_moments.py)
    or Wendland C2 of support 2h (src/core/kernel.h)."""
    if shape == "cubic":
        norm = kernel_moments.inverse_norm(dim, h)
        first = np.vectorize(kernel_moments.shape_derivative, otypes=[float])
        second = np.vectorize(kernel_moments.shape_second_derivative, otypes=[float])
        return (lambda r: norm / h * first(r / h)), (lambda r: norm / h ** 2 * second(r / h))
    # Wendland C2: (1-q)^n (1+nq), q = r/(2h), n = 3 (1D) or 4 (2D, 3D); its derivatives in q
    # are -n(n+1) q (1-q)^(n-1) and -n(n+1) [(1-q)^(n-1) - (n-1) q (1-q)^(n-2)]
    norm = kernel_moments.wendland_inverse_norm(dim, h)
    n = 3 if dim == 1 else 4
    c = n * (n + 1)

    def d1(r):
        q = r / (2.0 * h)
        return norm / (2.0 * h) * np.where(q < 1, -c * q * (1.0 - q) ** (n - 1), 0.0)

    def d2(r):
        q = r / (2.0 * h)
        return norm / (2.0 * h) ** 2 * np.where(
            q < 1, -c * ((1.0 - q) ** (n - 1) - (n - 1) * q * (1.0 - q) ** (n - 2)), 0.0)
    return d1, d2


def lattice(kind):
    """Neighbour vectors (within 6 spacings) and reciprocal basis of a lattice of one
    particle per unit volume: 'line' (1D), 'sq', 'hex' (2D), 'sc', 'fcc', 'bcc' (3D)."""
    if kind == "line":
        basis = np.eye(1)
    elif kind == "sq":
        basis = np.eye(2)
    elif kind == "hex":
        s = math.sqrt(2.0 / math.sqrt(3.0))
        basis = np.array([[s, 0.0], [0.5 * s, 0.5 * math.sqrt(3.0) * s]])
    elif kind == "sc":
        basis = np.eye(3)
    elif kind == "fcc":    # primitive vectors of a cube of side a holding 4 particles
        a = 4.0 ** (1.0 / 3.0)
        basis = 0.5 * a * np.array([[0.0, 1.0, 1.0], [1.0, 0.0, 1.0], [1.0, 1.0, 0.0]])
    elif kind == "bcc":
        a = 2.0 ** (1.0 / 3.0)
        basis = 0.5 * a * np.array([[-1.0, 1.0, 1.0], [1.0, -1.0, 1.0], [1.0, 1.0, -1.0]])
    else:
        raise ValueError("lattice %s" % kind)
    dim = basis.shape[0]
    span = range(-7, 8)
    grid = np.array(np.meshgrid(*[span] * dim, indexing="ij")).reshape(dim, -1).T
    points = grid @ basis
    r = np.linalg.norm(points, axis=1)
    points = points[(r > 1e-9) & (r < 6.0)]
    reciprocal = 2.0 * math.pi * np.linalg.inv(basis).T    # columns b_k: a_i . b_k = 2 pi d_ik
    return points, reciprocal


def growth_rate(kind, eta, shape="cubic", nk=None):
    """The largest growth rate (C / D) of a lattice mode, and the k (in reciprocal-basis
    coordinates) where it is; 0 where every mode oscillates."""
    points, reciprocal = lattice(kind)
    dim = points.shape[1]
    nk = nk or {1: 256, 2: 48, 3: 16}[dim]
    d1, d2 = kernel_radial(shape, dim, eta)    # D = 1: one particle per unit volume
    r = np.linalg.norm(points, axis=1)
    e = points / r[:, None]
    w1, w2 = d1(r), d2(r)
    keep = (w1 != 0.0) | (w2 != 0.0)
    points, e, r, w1, w2 = points[keep], e[keep], r[keep], w1[keep], w2[keep]
    hessian = (np.einsum("n,ni,nj->nij", w2 - w1 / r, e, e)
               + np.einsum("n,ij->nij", w1 / r, np.eye(dim)))
    gradient = w1[:, None] * e    # grad W at r_j; grad_i W(x_i - x_j) = -gradient
    pressure, c2 = 1.0 / GAMMA, 1.0    # rho = m = C = 1
    axes = np.meshgrid(*[np.arange(nk) / nk] * dim, indexing="ij")
    fractions = np.stack([a.ravel() for a in axes], axis=1)
    ks = fractions @ reciprocal.T
    phase = ks @ points.T    # (k, neighbour)
    curvature = 2.0 * pressure * np.einsum("nij,kn->kij", hessian, 1.0 - np.cos(phase))
    s = -np.einsum("ni,kn->ki", gradient, 1.0 - np.exp(1j * phase))
    t = np.einsum("ni,kn->ki", gradient, 1.0 + np.exp(1j * phase))
    omega = curvature - c2 * np.einsum("ki,kj->kij", t, s)
    lowest = np.linalg.eigvals(omega).real.min(axis=1)
    worst = int(np.argmin(lowest))
    rate = math.sqrt(max(0.0, -lowest[worst]))
    return rate, tuple(float(f) for f in fractions[worst])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lattice", nargs="+", default=["sq", "hex"])
    ap.add_argument("--shape", nargs="+", default=["cubic"])
    ap.add_argument("--smoothing", type=float, nargs="+", default=[1.2, 1.25, 1.3])
    a = ap.parse_args(argv)
    for kind in a.lattice:
        for shape in a.shape:
            rates = [growth_rate(kind, eta, shape)[0] for eta in a.smoothing]
            print("%-4s %-8s " % (kind, shape)
                  + " ".join("%.3g:%s" % (eta, "stable" if g < 1e-6 else "%.3f" % g)
                             for eta, g in zip(a.smoothing, rates)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
