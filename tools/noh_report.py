#!/usr/bin/python3
"""Measure a planar Noh run (examples/noh) against the exact solution.

Cold gas (gamma 5/3, rho 1, P 0) colliding at u = +1 | -1 at x0 = 0.5: two shocks
at x0 -+ t/3 leave gas at rest with rho 4, P 4/3, e 1/2; outside them the gas flows
in unchanged (planar: rho 1).  Printed (and with --json written):

    L1 rho    integral over [x0, x0 + 1] of |rho - rho_exact| dx, each particle
              weighted by its length along x (Spheral's planar-Noh measure, nx = 100:
              GSPH 0.0484, CRKSPH 0.0506, SPH 0.0538)
    L1 u      the same for the velocity
    plateau   mean and largest deviation of rho over the shocked gas away from the
              centre and the shock (x0 + [0.25, 0.75] t/3, both sides)
    dip       the lowest density within 0.25 t/3 of the centre (wall heating)
"""

import argparse
import json
import sys

import numpy as np

from riemann_sph_tools.dumps import read_last_snapshot
from riemann_sph_tools.profile_errors import length_weights

X0, RHO_SHOCKED, SHOCK_SPEED = 0.5, 4.0, 1.0 / 3.0


def exact(x, t):
    """Density and velocity of the exact solution at positions x."""
    x = np.asarray(x, dtype=float)
    inside = np.abs(x - X0) < SHOCK_SPEED * t
    rho = np.where(inside, RHO_SHOCKED, 1.0)
    u = np.where(inside, 0.0, np.where(x < X0, 1.0, -1.0))
    return rho, u


def measure(x, rho, u, t):
    """The numbers of the module docstring, as a dict."""
    w = length_weights(x)
    window = (x >= X0) & (x <= X0 + 1.0)
    rho_ex, u_ex = exact(x, t)
    shock = SHOCK_SPEED * t
    offset = np.abs(x - X0)
    plateau = (offset >= 0.25 * shock) & (offset <= 0.75 * shock)
    centre = offset < 0.25 * shock
    return {
        "l1_rho": float(np.sum(w[window] * np.abs(rho - rho_ex)[window])),
        "l1_u": float(np.sum(w[window] * np.abs(u - u_ex)[window])),
        "plateau_rho": float(np.mean(rho[plateau])),
        "plateau_deviation": float(np.max(np.abs(rho[plateau] - RHO_SHOCKED))),
        "dip_rho": float(np.min(rho[centre])),
        "n_window": int(np.count_nonzero(window)),
        "t": t,
    }


def plot(path, x, rho, u, t, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    grid = np.linspace(X0 - 1.0, X0 + 1.0, 4001)
    rho_ex, u_ex = exact(grid, t)
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    for ax, num, ex, name in ((axes[0], rho, rho_ex, "density"), (axes[1], u, u_ex, "velocity")):
        ax.plot(grid, ex, "k-", lw=1, label="exact")
        ax.plot(x, num, ".", ms=3, label="SPH")
        ax.set_xlim(X0 - 0.5, X0 + 0.5)
        ax.set_xlabel("x")
        ax.set_ylabel(name)
    axes[0].legend()
    fig.suptitle(title or "planar Noh, t = %g" % t)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dump", required=True, help="LAMMPS text dump (x, vx, c_state[1])")
    ap.add_argument("--t", type=float, required=True, help="time of the snapshot")
    ap.add_argument("--png", help="write the profiles")
    ap.add_argument("--title", help="figure title")
    ap.add_argument("--json", help="write the numbers as JSON")
    args = ap.parse_args(argv)
    _, _, cols = read_last_snapshot(args.dump)
    x, u, rho = cols["x"], cols["vx"], cols["c_state[1]"]
    m = measure(x, rho, u, args.t)
    print("# planar Noh at t = %g, %d particles in [0.5, 1.5]" % (args.t, m["n_window"]))
    print("L1 rho %.4e" % m["l1_rho"])
    print("L1 u %.4e" % m["l1_u"])
    print("plateau rho %.5f (largest deviation %.4f)" % (m["plateau_rho"], m["plateau_deviation"]))
    print("dip rho %.4f" % m["dip_rho"])
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(m, fh, indent=1)
    if args.png:
        plot(args.png, x, rho, u, args.t, args.title)
    return 0


if __name__ == "__main__":
    sys.exit(main())
