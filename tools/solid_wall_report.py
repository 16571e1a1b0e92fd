#!/usr/bin/python3
"""Errors of an elastic bar hitting a rigid wall (examples/solid-wall) against the exact
one-dimensional solution: a front from the wall at C^l leaves the bar at rest under
sigma_xx = -rho C^l v; at t = 2 L / C^l the bar leaves the wall at +v.  Printed:

- plateau: at t1 (the dump, the front L/2 from the wall) the mean sigma_xx of the particles
  between 2 spacings from the wall and half the front distance, over -rho C^l v, less 1;
- rest: the largest |v_x| there, over v;
- l1: the mean over the bar of |sigma_xx - exact| at t1, over rho C^l v (the smearing of the
  front and of the wall layer);
- reversal: when the bar's mean velocity changes sign, over L / C^l (exact 1);
- rebound: the bar's mean velocity at the end (t = 3 L / C^l) over v (exact 1), and
  kinetic_fraction, its kinetic energy then over the initial one;
- energy_drift: (kinetic + internal) at the end over the initial, less 1 (a wall at rest does
  no work)."""

import argparse
import sys
from pathlib import Path

import numpy as np

from riemann_sph_tools import dumps, reports


def errors(out, speed, length, wave_speed, density, spacing):
    plateau = -density * wave_speed * speed
    history = np.loadtxt(Path(out) / "wall_history.txt", ndmin=2)
    t, v, ke, eint = history.T
    _, _, c = dumps.read_last_snapshot(Path(out) / "wall_t1.dump")    # written at t1
    bar = c["type"] == 1
    x, vx, sigma = c["x"][bar], c["vx"][bar], c["v_sigma"][bar]
    face = x.min() - 0.5 * spacing                     # the wall's face: the bar's first layer
    t1 = 0.5 * length / wave_speed                     # the input's L / (2 C^l)
    reach = wave_speed * t1
    behind = (x - face > 2.0 * spacing) & (x - face < 0.5 * reach)
    exact = np.where(x - face < reach, plateau, 0.0)
    sign = np.nonzero(np.sign(v[1:]) != np.sign(v[:-1]))[0]
    if len(sign):
        k = sign[0]
        reversal = t[k] + (t[k + 1] - t[k]) * v[k] / (v[k] - v[k + 1])
    else:
        reversal = float("nan")
    return {
        "plateau": float(sigma[behind].mean() / plateau - 1.0),
        "rest": float(np.abs(vx[behind]).max() / speed),
        "l1": float(np.mean(np.abs(sigma - exact)) / abs(plateau)),
        "reversal": float(reversal / (length / wave_speed)),
        "rebound": float(v[-1] / speed),
        "kinetic_fraction": float(ke[-1] / ke[0]),
        "energy_drift": float((ke[-1] + eint[-1]) / (ke[0] + eint[0]) - 1.0),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="the example's output folder")
    ap.add_argument("--speed", type=float, default=1.0)
    ap.add_argument("--length", type=float, default=0.05)
    ap.add_argument("--density", type=float, default=2700.0)
    ap.add_argument("--wave-speed", type=float, default=np.sqrt((73e9 + 4 * 23e9 / 3) / 2700.0))
    ap.add_argument("--spacing", type=float, required=True)
    ap.add_argument("--json", help="write the results here")
    a = ap.parse_args(argv)
    reports.emit(errors(a.out, a.speed, a.length, a.wave_speed, a.density, a.spacing), a.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
