#!/usr/bin/python3
"""Measure a planar strong shock on a 2D or 3D lattice (examples/planar-shock).

The shocked gas of the exact solution (tools/exact_riemann.py) is a plateau of density
rho_s between the contact (Noh: the centre) and the shock. Printed (and with --json
written), for the particles of that plateau more than MARGIN from its ends:

    plateau_summed   mean summed density / rho_s (the pair style's rho)
    plateau_scatter  standard deviation of the summed density / rho_s
    plateau_spacing  the density the particles' positions give there / rho_s: m times the
                     slope of their cumulative count along x (least squares) per unit
                     CROSS section (the quasi-1D tube's rows and layers)
    shock_offset     where the density first falls below the mean of the plateau and the
                     gas ahead, against the exact shock position, in units of the initial
                     column spacing (> 0: ahead)

The positions carry the mass exactly (SPH moves mass with the particles): plateau_spacing
is the shock compression the flow has made; plateau_summed is what the kernel sum reads
from it.
"""

import argparse
import sys

import numpy as np

import exact_riemann
from riemann_sph_tools.dumps import read_last_snapshot
from riemann_sph_tools.reports import emit

# case -> (left, right) states (rho, u, p, gamma) of examples/planar-shock/in.planar
CASES = {
    "noh": ((1.0, 1.0, 2.0 / 3.0 * 1.0e-6, 5.0 / 3.0), (1.0, -1.0, 2.0 / 3.0 * 1.0e-6, 5.0 / 3.0)),
    "toro3": ((1.0, 0.0, 1.0, 1.4), (1.0, 0.0, 1.0e-5, 1.4)),
}
MARGIN = 2.0    # lattice units kept away from the plateau's ends (a captured front's width)


def plateau_bounds(case, t, x0):
    """(lo, hi, rho_s, x_shock) of the right-hand shocked plateau at time t."""
    left, right = CASES[case]
    waves = exact_riemann.wave_pattern(left, right)
    _, shock_speed, _ = waves["right"]
    contact = x0 + waves["u_star"] * t
    shock = x0 + shock_speed * t
    return contact, shock, waves["rho_star_r"], shock


def measure(x, rho, mass, case, t, x0, cross):
    """The numbers of the module docstring, as a dict."""
    contact, shock, rho_s, x_shock = plateau_bounds(case, t, x0)
    inside = (x > contact + MARGIN) & (x < shock - MARGIN)
    if np.count_nonzero(inside) < 2:
        raise SystemExit("planar_report: fewer than 2 particles in the plateau")
    xs = np.sort(x[inside])
    count = np.count_nonzero(inside)
    slope = np.polyfit(xs, np.arange(count), 1)[0]    # particles per unit length
    spacing_density = slope * np.mean(mass[inside]) / cross
    ahead = CASES[case][1][0]
    level = 0.5 * (np.mean(rho[inside]) + ahead)
    order = np.argsort(x)
    beyond = order[x[order] > contact + MARGIN]
    below = beyond[rho[beyond] < level]
    front = float(x[below[0]]) if below.size else float("nan")
    return {
        "plateau_summed": float(np.mean(rho[inside]) / rho_s),
        "plateau_scatter": float(np.std(rho[inside]) / rho_s),
        "plateau_spacing": float(spacing_density / rho_s),
        "shock_offset": (front - x_shock) / (2.0 * x0),
        "particles": float(count),
        "t": t,
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dump", required=True, help="LAMMPS text dump (x, c_state[1])")
    ap.add_argument("--case", required=True, choices=sorted(CASES))
    ap.add_argument("--t", type=float, required=True, help="time of the snapshot")
    ap.add_argument("--x0", type=float, required=True, help="position of the initial jump")
    ap.add_argument("--cross", type=float, required=True,
                    help="cross section of the tube (area in 3D, width in 2D)")
    ap.add_argument("--mass", type=float, default=1.0, help="particle mass (the input's 1)")
    ap.add_argument("--json", help="write the numbers as JSON")
    args = ap.parse_args(argv)
    _, _, cols = read_last_snapshot(args.dump)
    x, rho = cols["x"], cols["c_state[1]"]
    mass = np.full_like(x, args.mass)
    emit(measure(x, rho, mass, args.case, args.t, args.x0, args.cross), args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
