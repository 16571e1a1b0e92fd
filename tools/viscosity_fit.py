#!/usr/bin/python3
"""Numerical viscosity from the sliding half-spaces of Fig. 11 (examples/sliding):
fit U(y) = U0 erf(y / (2 sqrt(nu t))), the first Stokes problem, to the x
velocities of the particles at each dumped time, and print nu with the fit's
residual.  Frames in the dump are matched to --times in order.

    /usr/bin/python3 tools/viscosity_fit.py --dump F --u0 U0 --times T1 T2 ... [--png F] [--json F]
"""

import argparse
import json
import math
import pathlib
import sys

import numpy as np
from scipy.optimize import curve_fit
from scipy.special import erf

from riemann_sph_tools import dumps


def fit_viscosity(y, u, u0, t):
    model = lambda yy, nu: u0 * erf(yy / (2.0 * np.sqrt(nu * t)))
    (nu,), _ = curve_fit(model, y, u, p0=[1.0], bounds=(1e-6, 1e6))
    residual = float(np.sqrt(np.mean((u - model(y, nu)) ** 2)) / u0)
    return float(nu), residual, model


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dump", required=True)
    ap.add_argument("--u0", type=float, required=True)
    ap.add_argument("--times", type=float, nargs="+", required=True)
    ap.add_argument("--png")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    frames = dumps.frames(args.dump)
    if len(frames) != len(args.times):
        print(f"expected {len(args.times)} frames, found {len(frames)}", file=sys.stderr)
        return 2
    results = []
    for (step, f), t in zip(frames, args.times):
        nu, residual, model = fit_viscosity(f["y"], f["vx"], args.u0, t)
        results.append({"t": t, "nu": nu, "rms_residual": residual, "step": step})
        print(f"t = {t:.3g} s: numerical viscosity nu = {nu:.3g} m^2/s "
              f"(rms misfit {residual:.2%} of U0)")
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for (step, f), r in zip(frames, results):
            line, = ax.plot(f["y"], f["vx"], "o", ms=3, mfc="none", label=f"t = {r['t']:.3g} s")
            yy = np.linspace(f["y"].min(), f["y"].max(), 400)
            ax.plot(yy, args.u0 * erf(yy / (2 * math.sqrt(r["nu"] * r["t"]))), "-",
                    color=line.get_color(), lw=1, label=f"erf fit, nu = {r['nu']:.3g} m$^2$/s")
        ax.set_xlabel("y [m]")
        ax.set_ylabel("U$_x$ [m/s]")
        ax.set_title("sliding half-spaces (Fig. 11)")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.png, dpi=110)
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
