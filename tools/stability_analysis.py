#!/usr/bin/python3
"""Von Neumann analysis of the paper's scheme (euler (B.11)-(B.16), 1D kernel, h = D) linearised
about a lattice at rest (doc/theory.md section 17): the largest Courant factor beta for which
no Fourier mode of density, velocity and position grows, against the closed form
min(1, rho C^2 / (2 P)) = min(1, gamma / 2) of core/courant_limit.h.

    tools/stability_analysis.py [--gamma G ...]
"""

import argparse
import sys

import numpy as np


def amplification(beta, theta, p):
    """One euler step of the mode of phase THETA per spacing; units D = C = rho = 1, P = p."""
    s2 = np.sin(0.5 * theta) ** 2
    central = 1j * np.sin(theta)    # (f_{i+1} - f_{i-1}) / 2
    second = -4.0 * s2              # f_{i+1} - 2 f_i + f_{i-1}
    rate = np.zeros((3, 3), complex)    # rows: density, velocity, position
    rate[0, 0] = 0.5 * second           # (14): the pressure diffusion of U*
    rate[0, 1] = -central               # (14): the central divergence
    rate[1, 0] = -central + 2.0 * p * central    # (15): -C^2 d rho and P d(1/(rho_i rho_j))
    rate[1, 1] = 0.5 * second                    # (15): the acoustic damping of P*
    rate[1, 2] = 2.0 * p * second                # (15): P W'' d2 x
    m = np.eye(3, dtype=complex) + beta * rate
    m[2, :] = np.eye(3)[2] + 0.5 * beta * (np.eye(3)[1] + m[1, :])    # (B.16)
    return m


def largest_growth(beta, p, modes=800):
    return max(np.abs(np.linalg.eigvals(amplification(beta, t, p))).max()
               for t in np.linspace(np.pi / modes, np.pi, modes))


def limit(p, tol=1e-6):
    """The largest beta in (0, 1.5) with no growing mode (bisection)."""
    lo, hi = 0.0, 1.5
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if largest_growth(mid, p) > 1.0 + 1e-9:
            hi = mid
        else:
            lo = mid
    return lo


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gamma", type=float, nargs="*", default=[1.1, 1.3, 1.4, 5.0 / 3.0, 3.0])
    a = ap.parse_args(argv)
    print("gamma  analysis  closed form min(1, gamma/2)")
    for g in a.gamma:
        print("%.4f  %.5f   %.5f" % (g, limit(1.0 / g), min(1.0, 0.5 * g)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
