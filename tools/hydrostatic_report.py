#!/usr/bin/python3
"""Errors of a liquid column at rest under gravity (examples/hydrostatic) against the exact
hydrostatic state rho = rho0 (1 + g (H - y) / C0^2): the largest speed against sqrt(2 g H)
(the dam-break front speed of the column), the density error relative to the hydrostatic
range rho0 g H / C0^2 (L1 and largest, over the bulk: all but the two top rows, whose summed
density lacks the neighbours above the free surface; the top row reported on its own), the
slope d rho / dy of a least-squares line through the bulk against -rho0 g / C0^2, and the
drift of the column's centre of mass in spacings."""

import argparse
import sys

import numpy as np

from riemann_sph_tools import dumps, reports


def errors(x, y, vx, vy, rho, rho0, c0, g, height, dx):
    exact = rho0 * (1.0 + g * (height - y) / c0 ** 2)
    scale = rho0 * g * height / c0 ** 2
    bulk = y < height - 2.0 * dx
    top = y > height - dx
    slope = np.polyfit(y[bulk], rho[bulk], 1)[0]
    return {
        "speed_max": float(np.hypot(vx, vy).max() / np.sqrt(2.0 * g * height)),
        "rho_l1": float(np.mean(np.abs(rho - exact)[bulk]) / scale),
        "rho_max": float(np.abs(rho - exact)[bulk].max() / scale),
        "rho_top": float(np.mean(rho[top] - exact[top]) / scale),
        "slope": float(slope / (-rho0 * g / c0 ** 2)),
        "centre_drift": float((y.mean() - 0.5 * height) / dx),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dump", required=True)
    for name in ("rho0", "c0", "g", "H", "dx"):
        ap.add_argument("--" + name, type=float, required=True)
    ap.add_argument("--json")
    a = ap.parse_args(argv)
    _, _, c = dumps.read_last_snapshot(a.dump)
    e = errors(*(np.asarray(c[k]) for k in ("x", "y", "vx", "vy", "c_state")),
               a.rho0, a.c0, a.g, a.H, a.dx)
    reports.emit(e, a.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
