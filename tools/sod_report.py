#!/usr/bin/python3
"""Compare a 1D shock-tube run (LAMMPS text dump) with the exact solution.

Reads the LAST complete snapshot of a LAMMPS text dump whose ATOMS section
holds at least position, velocity, density and specific internal energy, e.g.

    ITEM: TIMESTEP / ITEM: NUMBER OF ATOMS / ITEM: BOX BOUNDS ... (3 lines) /
    ITEM: ATOMS id x vx c_state[1] c_state[2]

Columns are found by their names in the ITEM: ATOMS header (defaults x, vx,
c_state[1] = density, c_state[2] = specific internal energy; see --col-*).

Pressure of each particle: P = (gamma - 1) rho e, with gamma_L for particles
left of (or on) the exact contact position x0 + u* t and gamma_R right of it.

Error measure: the length-weighted L1 error of rho, u, p and e over [xmin, xmax], each
divided by the range of its exact profile (riemann_sph_tools/profile_errors.py); the
scales used are printed as comment lines.

The exact solution is exact_riemann.sample (Toro, "Riemann Solvers and
Numerical Methods for Fluid Dynamics", ch. 4).

Output: comment lines starting with '#', then one line per quantity exactly
like "L1 rho 1.234e-02" (rho, u, p, e).  --json writes the same numbers with
keys rho, u, p, e, n_particles, t; --png draws a 2x2 figure of the profiles.

Example::

    /usr/bin/python3 tools/sod_report.py --dump sod.dump --t 0.2 --x0 0.5 \
        --left 1 0 1 1.4 --right 0.125 0 0.1 1.4 --xmin 0.1 --xmax 0.9 \
        --png sod.png --json sod.json
"""

import argparse
import json
import sys

import numpy as np

import exact_riemann
from riemann_sph_tools.dumps import pick_columns, read_last_snapshot
from riemann_sph_tools.profile_errors import (QUANTITIES, l1_errors, numerical_profiles,
                                              window)


# ---------------------------------------------------------------------------
# Plot
# ---------------------------------------------------------------------------

LABELS = {"rho": r"density $\rho$ [kg/m$^3$]", "u": r"velocity $u$ [m/s]",
          "p": r"pressure $P$ [Pa]", "e": r"specific internal energy $e$ [J/kg]"}


def plot_profiles(path, prof, t, x0, left, right, xmin=None, xmax=None,
                  title=None):
    """Write a 2x2 figure: particles as markers, exact solution as lines."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lo = prof["x"].min() if xmin is None else xmin
    hi = prof["x"].max() if xmax is None else xmax
    xf = np.linspace(lo, hi, 4001)
    exact = exact_riemann.sample(xf, t, x0, left, right)
    mask = window(prof["x"], xmin, xmax)
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True)
    for ax, q in zip(axes.flat, QUANTITIES):
        ax.plot(xf, exact[q], "k-", lw=1.2, label="exact")
        ax.plot(prof["x"][mask], prof[q][mask], "o", ms=2.5, mfc="none",
                color="tab:red", label="SPH")
        ax.set_ylabel(LABELS[q])
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel(r"$x$ [m]")
    axes[0, 0].legend(loc="best")
    fig.suptitle(title if title else "t = %.6g s" % t)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


# ---------------------------------------------------------------------------
# Command line
# ---------------------------------------------------------------------------

def _parse_args(argv):
    ap = argparse.ArgumentParser(
        description="L1 errors and profiles of a shock-tube dump "
                    "against the exact Riemann solution")
    state = dict(nargs=4, type=float, required=True,
                 metavar=("RHO", "U", "P", "GAMMA"))
    ap.add_argument("--dump", required=True, help="LAMMPS text dump file")
    ap.add_argument("--t", type=float,
                    help="time of the last snapshot [s] (default: the dump's "
                         "ITEM: TIME, else timestep * --dt)")
    ap.add_argument("--dt", type=float, help="timestep size, used if no --t")
    ap.add_argument("--x0", type=float, required=True, help="initial jump [m]")
    ap.add_argument("--left", help="left state", **state)
    ap.add_argument("--right", help="right state", **state)
    ap.add_argument("--xmin", type=float, help="error window start [m]")
    ap.add_argument("--xmax", type=float, help="error window end [m]")
    ap.add_argument("--png", help="write a 2x2 profile figure")
    ap.add_argument("--title", help="figure title")
    ap.add_argument("--json", help="write the errors as JSON")
    ap.add_argument("--col-x", default="x", help="position column")
    ap.add_argument("--col-u", default="vx", help="velocity column")
    ap.add_argument("--col-rho", default="c_state[1]", help="density column")
    ap.add_argument("--col-e", default="c_state[2]",
                    help="specific internal energy column")
    return ap, ap.parse_args(argv)


def _snapshot_time(args, timestep, time):
    if args.t is not None:
        return args.t
    if time is not None:
        return time
    if args.dt is not None:
        return timestep * args.dt
    raise ValueError("time unknown: give --t (or --dt; the dump has no ITEM: TIME)")


def report(args):
    """Run the comparison described by parsed args; return the error dict."""
    timestep, time, columns = read_last_snapshot(args.dump)
    t = _snapshot_time(args, timestep, time)
    cols = pick_columns(columns, {"x": args.col_x, "u": args.col_u,
                                  "rho": args.col_rho, "e": args.col_e})
    prof = numerical_profiles(cols, t, args.x0, args.left, args.right)
    errors = l1_errors(prof["x"], prof, t, args.x0, args.left, args.right,
                       args.xmin, args.xmax)
    scales = errors["scales"]
    print("# timestep %d  t %.6g  n_particles %d" % (timestep, t, errors["n_particles"]))
    print("# scales " + " ".join("%s %.6g" % (q, scales[q]) for q in QUANTITIES))
    for q in QUANTITIES:
        print("L1 %s %.3e" % (q, errors[q]))
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(errors, fh, indent=2)
            fh.write("\n")
    if args.png:
        plot_profiles(args.png, prof, t, args.x0, args.left, args.right,
                      args.xmin, args.xmax, args.title)
    return errors


def main(argv=None):
    ap, args = _parse_args(argv)
    try:
        report(args)
    except (OSError, ValueError) as err:
        ap.exit(2, "sod_report.py: error: %s\n" % err)
    return 0


if __name__ == "__main__":
    sys.exit(main())
