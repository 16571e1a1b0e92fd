#!/usr/bin/python3
"""Report of the rubber-cylinder impact (paper Fig. 10, examples/rubber): the
kinetic-energy history, the rebound (coefficient of restitution: the rings'
final separation speed over the impact speed), whether each ring stays in one
piece (every particle within the kernel support 2 dx of another particle of
its ring, in every frame), and a PNG of the frames and of the energy history.

    /usr/bin/python3 tools/rubber_report.py --out DIR [--dx DX] [--png F] [--json F]
"""

import argparse
import json
import pathlib
import sys

import numpy as np

from riemann_sph_tools.dumps import frames


def connected(x, y, reach):
    """Every particle has another within reach."""
    d2 = (x[:, None] - x[None, :]) ** 2 + (y[:, None] - y[None, :]) ** 2
    np.fill_diagonal(d2, np.inf)
    return bool(np.all(d2.min(axis=1) < reach ** 2))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--dx", type=float, default=0.005)
    ap.add_argument("--png")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    out = pathlib.Path(args.out)
    ke = np.loadtxt(out / "rubber_ke.txt")
    t, energy, v_left, v_right = ke.T
    impact = v_left[0] - v_right[0]
    restitution = (v_right[-1] - v_left[-1]) / impact
    snaps = frames(out / "rubber.dump")
    pieces = all(connected(f["x"][f["type"] == k], f["y"][f["type"] == k], 2 * args.dx)
                 for _, f in snaps for k in (1, 2))
    result = {"impact_speed": float(impact), "restitution": float(restitution),
              "kinetic_energy_final_fraction": float(energy[-1] / energy[0]),
              "kinetic_energy_min_fraction": float(energy.min() / energy[0]),
              "rings_intact": pieces, "frames": len(snaps)}
    print(f"impact speed {impact:g} m/s, coefficient of restitution {restitution:.3f}")
    print(f"kinetic energy at the end {result['kinetic_energy_final_fraction']:.3e} of the initial")
    print(f"rings in one piece in all {len(snaps)} frames: {pieces}")
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(2, 4, figsize=(14, 6))
        for ax, (step, f) in zip(axes.flat, snaps):
            for k, colour in ((1, "tab:blue"), (2, "tab:red")):
                sel = f["type"] == k
                ax.plot(f["x"][sel], f["y"][sel], "o", ms=2, color=colour)
            ax.set_aspect("equal")
            ax.set_xlim(-0.15, 0.15)
            ax.set_ylim(-0.08, 0.08)
            ax.set_title(f"step {step}")
        ax = axes.flat[-1]
        ax.semilogy(t * 1e3, energy / energy[0])
        ax.set_xlabel("t [ms]")
        ax.set_ylabel("kinetic energy / initial")
        axes.flat[-2].axis("off")
        fig.tight_layout()
        fig.savefig(args.png, dpi=100)
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
