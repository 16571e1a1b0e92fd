#!/usr/bin/python3
"""Observed order of convergence from a resolution study.

Sign convention: the order p is defined by err ~ C N^-p, so a method whose
error halves when the particle number N doubles has p = 1 (errors that fall
with N give positive orders).

    from convergence import error_at_cost, fit_order, observed_orders
    fit_order([100, 200, 400], [4e-2, 2e-2, 1e-2])        # -> 1.0
    observed_orders([100, 200, 400], [4e-2, 2e-2, 1e-2])  # -> [1.0, 1.0]
    error_at_cost([1.0, 4.0], [1e-1, 1e-3], 2.0)          # -> 1e-2 (log-log)

Command line::

    /usr/bin/python3 tools/convergence.py --n 100 200 400 --err 4e-2 2e-2 1e-2
"""

import argparse
import sys

import numpy as np


def _validated(ns, errs, minimum):
    ns = np.asarray(ns, dtype=float)
    errs = np.asarray(errs, dtype=float)
    if ns.ndim != 1 or ns.shape != errs.shape:
        raise ValueError("ns and errs must be 1D sequences of equal length")
    if ns.size < minimum:
        raise ValueError("need at least %d (N, err) pairs, got %d"
                         % (minimum, ns.size))
    if np.any(ns <= 0) or np.any(errs <= 0):
        raise ValueError("N and errors must be positive")
    if np.unique(ns).size != ns.size:
        raise ValueError("N values must be distinct")
    return ns, errs


def fit_order(ns, errs):
    """Least-squares order: minus the slope of log(err) against log(N)."""
    ns, errs = _validated(ns, errs, 2)
    slope = np.polyfit(np.log(ns), np.log(errs), 1)[0]
    return float(-slope)


def observed_orders(ns, errs):
    """Pairwise orders between consecutive entries:
    p_i = -log(err[i+1]/err[i]) / log(N[i+1]/N[i]); returns a list of
    len(ns) - 1 floats."""
    ns, errs = _validated(ns, errs, 2)
    orders = -np.diff(np.log(errs)) / np.diff(np.log(ns))
    return [float(p) for p in orders]


def error_at_cost(costs, errors, cost):
    """The error at COST on the curve through the points (costs, errors), interpolated
    linearly in log error against log cost (the measure of an "error at equal wall time");
    None where COST lies outside the range of COSTS or fewer than two points are given."""
    if len(costs) < 2:
        return None
    order = np.argsort(costs)
    logc = np.log(np.asarray(costs, dtype=float)[order])
    loge = np.log(np.asarray(errors, dtype=float)[order])
    t = np.log(cost)
    if not logc[0] <= t <= logc[-1]:
        return None
    return float(np.exp(np.interp(t, logc, loge)))


def main(argv=None):
    ap = argparse.ArgumentParser(description="observed convergence order")
    ap.add_argument("--n", type=float, nargs="+", required=True,
                    help="resolutions (e.g. particle numbers)")
    ap.add_argument("--err", type=float, nargs="+", required=True,
                    help="errors, one per resolution")
    args = ap.parse_args(argv)
    try:
        pairwise = observed_orders(args.n, args.err)
        fitted = fit_order(args.n, args.err)
    except ValueError as err:
        ap.error(str(err))
    for n0, n1, p in zip(args.n, args.n[1:], pairwise):
        print("order %g -> %g %.4f" % (n0, n1, p))
    print("order fit %.4f" % fitted)
    return 0


if __name__ == "__main__":
    sys.exit(main())
