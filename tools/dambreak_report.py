#!/usr/bin/python3
"""Surge front of a collapsing water column (examples/dam-break) against the measurements of
Martin & Moyce (1952, n^2 = 2) and Koshizuka & Oka (1996): the simulated front Z/a, linearly
interpolated at each measured T = t sqrt(2 g / a) within the run, over the measured one
(mean and largest relative difference over the points with T >= 1, where the collapse of the
column has turned into a surge; before that the measured fronts carry the lifting of the
gate), the front at T = 2 and T = 3, and the largest front speed dZ/dT against 2, the
shallow-water bound of Ritter's dry-bed solution (Z/a = 1 + 2 T for a reservoir of depth
2a), and the lowest water particle's height over the floor in spacings (the wall holds
when it stays above -0.5)."""

import argparse
import os
import sys

import numpy as np

from riemann_sph_tools import reports

DATA = os.path.join(os.path.dirname(__file__), "..", "examples", "dam-break",
                    "martin_moyce_1952.txt")


def measured(path=DATA):
    """(T, Z/a, source) of the data file."""
    t, z, source = [], [], []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            a, b, c = line.split()
            t.append(float(a))
            z.append(float(b))
            source.append(c)
    return np.array(t), np.array(z), np.array(source)


def read_front(path):
    """T, Z/a and the lowest water particle's y/dx of the example's front file."""
    d = np.loadtxt(path, comments="#", ndmin=2)
    return d[:, 0], d[:, 1], d[:, 2]


def compare(t, z, lowest, data=None, t_from=1.0):
    td, zd, source = measured() if data is None else data
    out = {}
    inside = (td >= t_from) & (td <= t[-1])
    for tag in ("mm1", "mm2", "ko"):
        pick = inside & (source == tag)
        if not pick.any():
            continue
        ratio = np.interp(td[pick], t, z) / zd[pick] - 1.0
        out["%s_mean" % tag] = float(np.mean(ratio))
        out["%s_largest" % tag] = float(ratio[np.argmax(np.abs(ratio))])
        out["%s_points" % tag] = int(pick.sum())
    for tt in (2.0, 3.0):
        if t[-1] >= tt:
            out["Z_at_T%g" % tt] = float(np.interp(tt, t, z))
    keep = np.concatenate(([True], np.diff(t) > 0))
    t, z = t[keep], z[keep]
    # the speed over windows of 0.1 in T (the front moves by whole particles)
    grid = np.arange(t[0], t[-1], 0.1)
    if len(grid) > 1:
        out["speed_max"] = float(np.max(np.diff(np.interp(grid, t, z)) / 0.1))
    out["lowest_water"] = float(np.min(lowest))
    out["T_end"] = float(t[-1])
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--front", required=True)
    ap.add_argument("--json")
    a = ap.parse_args(argv)
    reports.emit(compare(*read_front(a.front)), a.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
