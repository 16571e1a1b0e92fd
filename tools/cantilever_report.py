#!/usr/bin/python3
"""Report of the oscillating cantilever (examples/cantilever): from the tip
deflection y(t) (the mean y of the last particle column), the period of each
full swing (between successive downward zero crossings, linearly interpolated)
against the Euler-Bernoulli period, and the amplitude lost per period (the
ratio of successive maxima of y).

    /usr/bin/python3 tools/cantilever_report.py --tip FILE --period T [--json F] [--png F]
"""

import argparse
import json
import sys

import numpy as np


def euler_bernoulli_period(length, thickness, youngs, poisson, rho, kl=1.875104):
    """First-mode period of a clamped-free plate in plane strain,
    omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), k = kl / L."""
    k = kl / length
    omega = np.sqrt(youngs * thickness ** 2 * k ** 4 / (12.0 * rho * (1.0 - poisson ** 2)))
    return 2.0 * np.pi / omega


def crossings(t, y):
    """Times where y falls through zero (linear interpolation)."""
    out = []
    for a in range(len(y) - 1):
        if y[a] > 0.0 >= y[a + 1]:
            out.append(t[a] + (t[a + 1] - t[a]) * y[a] / (y[a] - y[a + 1]))
    return np.array(out)


def swing_maxima(t, y, down):
    """The largest y between successive downward crossings (one per period)."""
    return np.array([y[(t >= a) & (t < b)].max() for a, b in zip(down[:-1], down[1:])])


def analyse(t, y, period):
    """Periods, their mean over the expected one, maxima and the loss per period."""
    y = y - y[0]    # the tip starts at its rest position
    down = crossings(t, y)
    result = {"analytic_period": period, "swings": int(max(len(down) - 1, 0))}
    if len(down) >= 2:
        periods = np.diff(down)
        result["periods"] = periods.tolist()
        result["period_ratio"] = float(periods.mean() / period)
    # first maximum: before the first downward crossing (the tip starts at 0 moving up)
    first = y[t < down[0]].max() if len(down) else y.max()
    maxima = np.concatenate([[first], swing_maxima(t, y, down)]) if len(down) >= 2 else [first]
    result["maxima"] = [float(m) for m in maxima]
    if len(maxima) >= 2:
        result["amplitude_loss_per_period"] = float(1.0 - (maxima[-1] / maxima[0]) **
                                                    (1.0 / (len(maxima) - 1)))
    return result


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tip", required=True, help="file of lines 'time tip_y'")
    ap.add_argument("--period", type=float, required=True, help="analytic period [s]")
    ap.add_argument("--json")
    ap.add_argument("--png")
    args = ap.parse_args(argv)
    t, y = np.loadtxt(args.tip, comments="#").T
    r = analyse(t, y, args.period)
    print(f"CANTILEVER analytic period {args.period:.6g} s")
    if "period_ratio" in r:
        print(f"CANTILEVER periods {' '.join(f'{p:.6g}' for p in r['periods'])} s: "
              f"mean / analytic {r['period_ratio']:.4f}")
    else:
        print("CANTILEVER no full swing: the tip did not cross its rest position twice")
    if "amplitude_loss_per_period" in r:
        print(f"CANTILEVER maxima {' '.join(f'{m:.4g}' for m in r['maxima'])} m: amplitude "
              f"lost per period {r['amplitude_loss_per_period']:.4f}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(r, fh, indent=1)
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 3))
        ax.plot(t / args.period, y - y[0])
        ax.set_xlabel("t / T (Euler-Bernoulli)")
        ax.set_ylabel("tip deflection [m]")
        fig.tight_layout()
        fig.savefig(args.png, dpi=110)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
