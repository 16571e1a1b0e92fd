#!/usr/bin/python3
"""Report of the rotating thin disc (paper Fig. 12, examples/disc): angular
momentum L_z/L0 and the mean rotation angle at each frame next to the paper's
values, the initial stresses against the rotating-disc solution, and a PNG of
the material distribution (particles coloured by their initial position in
stripes, so the rotation and any mixing show).

    /usr/bin/python3 tools/disc_report.py --out DIR [--png F] [--json F]
"""

import argparse
import json
import pathlib
import sys

import numpy as np

from riemann_sph_tools.dumps import frames

PAPER = {0.33e-3: (0.64, np.pi / 4), 0.65e-3: (0.26, np.pi / 2), 1.74e-3: (0.017, 2 * np.pi / 3)}
TIMES = [0.0, 0.33e-3, 0.65e-3, 1.74e-3]


def load(out, k):
    _, f = frames(out / f"disc_t{k}.dump")[-1]
    order = np.argsort(f["id"])
    return {name: col[order] for name, col in f.items()}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--omega", type=float, default=3.0e3)
    ap.add_argument("--radius", type=float, default=0.1)
    ap.add_argument("--png")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    out = pathlib.Path(args.out)
    snaps = [load(out, k) for k in range(len(TIMES))]
    s0 = snaps[0]
    theta0 = np.arctan2(s0["y"], s0["x"])
    r0 = np.hypot(s0["x"], s0["y"])
    lz0 = np.sum(s0["x"] * s0["vy"] - s0["y"] * s0["vx"])    # equal masses
    rows = []
    for t, s in zip(TIMES, snaps):
        lz = np.sum(s["x"] * s["vy"] - s["y"] * s["vx"])
        theta = np.arctan2(s["y"], s["x"])
        turn = np.angle(np.exp(1j * (theta - theta0)))    # in (-pi, pi]
        outer = (r0 > 0.3 * args.radius) & (r0 < 0.9 * args.radius)
        # the mean turn of the outer half; the wrapped mean is unique below pi
        angle = float(np.angle(np.mean(np.exp(1j * turn[outer]))))
        if angle < 0:
            angle += 2 * np.pi
        paper = PAPER.get(t)
        rows.append({"t": t, "lz_ratio": float(lz / lz0), "angle": angle,
                     "paper_lz_ratio": paper[0] if paper else 1.0,
                     "paper_angle": paper[1] if paper else 0.0,
                     "radius_max": float(np.hypot(s["x"], s["y"]).max())})
    # initial stresses against the rotating-disc solution (plane stress)
    k_mod, g_mod, rho = 73e9, 23e9, 2700.0
    nu = (3 * k_mod - 2 * g_mod) / (2 * (3 * k_mod + g_mod))
    a = (3 + nu) / 8 * rho * args.omega ** 2
    sigma_r_centre = a * args.radius ** 2
    result = {"frames": rows, "nu": nu, "sigma_r_centre": sigma_r_centre,
              "rim_speed": args.omega * args.radius}
    print("DISC  t [ms]  Lz/L0  paper  angle [rad]  paper")
    for row in rows:
        print(f"DISC  {row['t'] * 1e3:5.2f}  {row['lz_ratio']:.3f}  {row['paper_lz_ratio']:.3f}  "
              f"{row['angle']:.3f}  {row['paper_angle']:.3f}")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(result, indent=1))
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        stripe = (np.floor(s0["x"] / (0.2 * args.radius)).astype(int) +
                  np.floor(s0["y"] / (0.2 * args.radius)).astype(int)) % 2
        fig, axes = plt.subplots(1, len(TIMES), figsize=(4 * len(TIMES), 4.2))
        for ax, row, s in zip(axes, rows, snaps):
            ax.scatter(s["x"], s["y"], s=1.5, c=np.where(stripe, "k", "tab:orange"))
            ax.set_aspect("equal")
            ax.set_xlim(-1.3 * args.radius, 1.3 * args.radius)
            ax.set_ylim(-1.3 * args.radius, 1.3 * args.radius)
            ax.set_title(f"t = {row['t'] * 1e3:.2f} ms, Lz/L0 = {row['lz_ratio']:.3f}\n"
                         f"(paper {row['paper_lz_ratio']:.3g})", fontsize=9)
        fig.tight_layout()
        fig.savefig(args.png, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
