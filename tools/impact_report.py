#!/usr/bin/python3
"""Report of the steel cube impacts (paper Figs. 13-15, examples/impact): the
outcome at the last frame (perforation with a plug, embedding, or ricochet),
the cube's velocity, and a PNG of the frames (side views of the particles).

Outcome, from the last frame. Particles closer than the kernel support 2 D
(D the initial spacing) interact; the connected groups of interacting
particles are the bodies. With the plate normal along +x:
- perforation: the cube is not connected to the bulk of the plate (its
  largest group) and is beyond the bulk's back face; the plug is the plate
  material in the cube's group or in other groups beyond that face;
- ricochet: the cube is free of the plate on the impact side and moves away
  from it (normal velocity < 0); deflection: free on the impact side with a
  normal velocity >= 0 (it glanced off along the plate);
- embedded: the cube is still connected to the bulk of the plate.

    /usr/bin/python3 tools/impact_report.py --out DIR --angle A --spacing D [--png F] [--json F]

reads DIR/impact_A_t*us.dump (one frame each, t in microseconds).
"""

import argparse
import json
import pathlib
import sys

import numpy as np

from riemann_sph_tools.dumps import frames


def groups(points, reach):
    """Connected groups of points closer than reach: a label per point."""
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree
    pairs = cKDTree(points).query_pairs(reach, output_type="ndarray")
    from scipy.sparse import coo_matrix
    n = len(points)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    return connected_components(graph, directed=False)[1]


def outcome(f, spacing):
    cube, plate = f["type"] == 1, f["type"] == 2
    label = groups(np.column_stack([f["x"], f["y"], f["z"]]), 2.0 * spacing)
    bulk = np.bincount(label[plate]).argmax()
    in_bulk = label == bulk
    cube_x, cube_vx = f["x"][cube].mean(), f["vx"][cube].mean()
    attached = bool(np.any(in_bulk & cube))
    back = np.percentile(f["x"][plate & in_bulk], 99)    # the bulk's back face
    if attached:
        kind, plug = "embedded", np.zeros_like(plate)
    elif cube_x > back:
        kind = "perforation"
        plug = plate & ~in_bulk & (f["x"] > back - spacing)
    else:
        kind = "ricochet" if cube_vx < 0 else "deflection"
        plug = np.zeros_like(plate)
    return {"outcome": kind, "cube_x": float(cube_x), "cube_vx": float(cube_vx),
            "cube_vy": float(f["vy"][cube].mean()), "plug_particles": int(plug.sum()),
            "plug_vx": float(f["vx"][plug].mean()) if plug.any() else 0.0,
            "plate_back_face": float(back), "cube_attached_to_plate": attached}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--angle", type=float, required=True)
    ap.add_argument("--spacing", type=float, required=True)
    ap.add_argument("--speed", type=float, default=2000.0)
    ap.add_argument("--png")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    paths = pathlib.Path(args.out).glob(f"impact_{args.angle:g}_t*us.dump")
    timed = sorted((float(p.name.rsplit("_t", 1)[1][:-len("us.dump")]), p) for p in paths)
    snaps = [(t, frames(p)[-1][1]) for t, p in timed]
    last = snaps[-1][1]
    result = outcome(last, args.spacing)
    result["angle"] = args.angle
    result["frames_us"] = [t for t, _ in snaps]
    print(f"IMPACT angle {args.angle:g}: {result['outcome']}; cube velocity "
          f"({result['cube_vx']:.0f}, {result['cube_vy']:.0f}) m/s; plug particles "
          f"{result['plug_particles']} at {result['plug_vx']:.0f} m/s")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(result, indent=1))
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(2, len(snaps), figsize=(2.6 * len(snaps), 5.4))
        for k, (t_us, f) in enumerate(snaps):
            for row, (a, b) in enumerate((("x", "y"), ("x", "z"))):
                ax = axes[row, k]
                order = np.argsort(f["z" if b == "y" else "y"])    # far particles first
                colours = np.where(f["type"][order] == 1, "k", "0.75")
                ax.scatter(f[a][order], f[b][order], s=2, c=colours)
                ax.set_aspect("equal")
                ax.set_xlim(-0.03, 0.05)
                ax.set_ylim(-0.04, 0.04 + (0.1 if b == "y" and args.angle > 45 else 0.0))
                if row == 0:
                    ax.set_title(f"t = {t_us:g} us", fontsize=8)
                ax.tick_params(labelsize=6)
        fig.suptitle(f"steel cube on steel plate, {args.angle:g} degrees: {result['outcome']} "
                     f"(top: x-y, bottom: x-z)", fontsize=9)
        fig.tight_layout()
        fig.savefig(args.png, dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
