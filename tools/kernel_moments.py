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
"""

import argparse
import json
import math
import sys


def shape_derivative(phi):
    """N dW/dphi of eq. (47)."""
    if phi < 1.0:
        return (-3.0 + 2.25 * phi) * phi
    if phi < 2.0:
        return -0.75 * (2.0 - phi) ** 2
    return 0.0


def gradient_moment(aspect, smoothing, dim=2):
    """g for the 2D kernel on the lattice (aspect, 1) with h = smoothing sqrt(aspect)."""
    assert dim == 2
    dx, dy = aspect, 1.0
    area = dx * dy
    h = smoothing * math.sqrt(area)
    norm = 1.0 / (0.7 * math.pi * h * h)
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


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoothing", type=float, nargs="+", default=[1.0, 1.5, 2.0])
    ap.add_argument("--aspect", type=float, nargs="+",
                    default=[0.5, 0.625, 0.8, 1.0, 1.25, 1.6, 2.0])
    ap.add_argument("--json")
    args = ap.parse_args(argv)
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
