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

Error measure.  For q in rho, u, p, e:

    L1(q) = sum_i w_i |q_num,i - q_exact(x_i)| / sum_i w_i   (xmin <= x_i <= xmax)
            divided by a scale of q,

with w_i the particle's length along x (half the distance between its two
neighbours in x), so that the norm is the usual integral over x, whatever
the particle spacing (a compressed shell of many particles is not
over-weighted).  The scale of q is the range (max - min) of the exact
solution over [xmin, xmax]: for a Sod-type problem that is the initial jump
of rho, p and e and |u*| for the velocity; for a blast wave with equal
initial densities it is the height of the density spike.  Should a range
vanish it falls back to max |q_exact| and then to 1; the scales used are
printed as comment lines.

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
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import exact_riemann  # noqa: E402  (tools/ sibling module)

QUANTITIES = ("rho", "u", "p", "e")


# ---------------------------------------------------------------------------
# Dump reading
# ---------------------------------------------------------------------------

def _snapshots(lines):
    """Yield (timestep, time or None, column names, data lines) for every
    complete snapshot; a truncated final snapshot is skipped."""
    timestep, time, natoms, i = None, None, None, 0
    while i < len(lines):
        item = lines[i].strip()
        if item.startswith("ITEM: TIMESTEP"):
            timestep, time, i = int(lines[i + 1].split()[0]), None, i + 2
        elif item.startswith("ITEM: TIME"):
            time, i = float(lines[i + 1].split()[0]), i + 2
        elif item.startswith("ITEM: NUMBER OF ATOMS"):
            natoms, i = int(lines[i + 1].split()[0]), i + 2
        elif item.startswith("ITEM: BOX BOUNDS"):
            i += 4
        elif item.startswith("ITEM: ATOMS"):
            rows = lines[i + 1:i + 1 + natoms]
            if len(rows) < natoms:
                return
            yield timestep, time, item.split()[2:], rows
            i += 1 + natoms
        else:
            i += 1


def read_last_snapshot(path):
    """Return (timestep, time, columns) of the last complete snapshot.

    columns maps each ITEM: ATOMS column name to a float numpy array; time is
    the value of an 'ITEM: TIME' section or None if the dump has none."""
    with open(path) as fh:
        lines = fh.readlines()
    last = None
    for last in _snapshots(lines):
        pass
    if last is None:
        raise ValueError("no complete snapshot found in %s" % path)
    timestep, time, names, rows = last
    data = np.loadtxt(rows, dtype=float, ndmin=2)
    if data.shape[1] != len(names):
        raise ValueError("%s: %d columns in the ATOMS header but %d in the rows"
                         % (path, len(names), data.shape[1]))
    return timestep, time, {name: data[:, k] for k, name in enumerate(names)}


def pick_columns(columns, names):
    """Return {quantity: array} for names = {quantity: column name}."""
    missing = [col for col in names.values() if col not in columns]
    if missing:
        raise ValueError("column(s) %s not in dump; available: %s"
                         % (", ".join(missing), " ".join(columns)))
    return {q: columns[col] for q, col in names.items()}


# ---------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------

def contact_position(t, x0, left, right):
    """Exact contact position x0 + u* t."""
    left, right = exact_riemann.as_state(left), exact_riemann.as_state(right)
    u_star = exact_riemann.star_state(*left, *right)[1]
    return x0 + u_star * t


def particle_pressure(x, rho, e, x_contact, gamma_l, gamma_r):
    """P = (gamma - 1) rho e with the gamma of the particle's side."""
    gamma = np.where(np.asarray(x) <= x_contact, gamma_l, gamma_r)
    return (gamma - 1.0) * np.asarray(rho) * np.asarray(e)


def _first_nonzero(*values):
    for v in values:
        if v > 0.0:
            return v
    return 1.0


def _window(x, xmin, xmax):
    lo = -math.inf if xmin is None else xmin
    hi = math.inf if xmax is None else xmax
    mask = (x >= lo) & (x <= hi)
    if not mask.any():
        raise ValueError("no particles in [%s, %s]" % (xmin, xmax))
    return mask


def length_weights(x):
    """Length along x of each particle: half the distance between its
    neighbours in x (one-sided at the ends of the set)."""
    x = np.asarray(x, dtype=float)
    if x.size < 2:
        return np.ones_like(x)
    order = np.argsort(x)
    xs = x[order]
    edges = np.concatenate(([xs[0] - 0.5 * (xs[1] - xs[0])], 0.5 * (xs[1:] + xs[:-1]),
                            [xs[-1] + 0.5 * (xs[-1] - xs[-2])]))
    w = np.empty_like(x)
    w[order] = np.diff(edges)
    return w


def exact_scales(t, x0, left, right, xmin, xmax, n=20001):
    """Range of each exact profile over the window (see module docstring)."""
    grid = np.linspace(xmin, xmax, n)
    exact = exact_riemann.sample(grid, t, x0, left, right)
    scales = {}
    for q in QUANTITIES:
        scales[q] = _first_nonzero(float(np.ptp(exact[q])), float(np.abs(exact[q]).max()))
    return scales


def l1_errors(x, num, t, x0, left, right, xmin=None, xmax=None):
    """Normalised, length-weighted L1 errors of num = {'rho','u','p','e':
    arrays} against the exact solution at the particle positions x.  Returns
    a dict with keys rho, u, p, e, n_particles (particles in the window), t
    and scales."""
    x = np.asarray(x, dtype=float)
    mask = _window(x, xmin, xmax)
    exact = exact_riemann.sample(x[mask], t, x0, left, right)
    lo = x[mask].min() if xmin is None else xmin
    hi = x[mask].max() if xmax is None else xmax
    scales = exact_scales(t, x0, left, right, lo, hi)
    w = length_weights(x[mask])
    out = {}
    for q in QUANTITIES:
        diff = np.abs(np.asarray(num[q], dtype=float)[mask] - exact[q])
        out[q] = float((w * diff).sum() / w.sum() / scales[q])
    out["n_particles"] = int(mask.sum())
    out["t"] = float(t)
    out["scales"] = scales
    return out


def numerical_profiles(columns, t, x0, left, right):
    """{'x','rho','u','p','e'} from picked dump columns (x, u, rho, e)."""
    left, right = exact_riemann.as_state(left), exact_riemann.as_state(right)
    x_c = contact_position(t, x0, left, right)
    prof = {k: np.asarray(columns[k], dtype=float) for k in ("x", "u", "rho", "e")}
    prof["p"] = particle_pressure(prof["x"], prof["rho"], prof["e"], x_c,
                                  left.gamma, right.gamma)
    return prof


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
    mask = _window(prof["x"], xmin, xmax)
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
