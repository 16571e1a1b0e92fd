#!/usr/bin/python3
"""Growth rate of round-off on a periodic lattice of gas at rest (doc/theory.md section 15,
Smoothing): a square (2D) or simple cubic (3D) lattice of diatomic gas (rho 1.4, P 1, C 1,
spacing D = 0.01) with method muscl's defaults, its velocities seeded at SEED of C (a
pseudo-random field of position), run until the largest speed passes 1e-5 C or STEPS; the
growth rate of the largest speed fitted (least squares on its log) where it lies between
1e-12 and 1e-5 C after its last minimum, in units C/D per unit time.

    tools/lattice_stability.py --dim 2 --n 16 --shape cubic wendland --smoothing 1.25 1.4
                               [--steps 20000] [--seed 1e-8] [--hex (2D hex, 3D fcc)] [--json FILE]

Each run is printed as one line: dim n shape eta rate (C/D) steps vmax_end/C, and the
growth per step.  A negative rate: decay (no growing mode seen within STEPS).
"""

import argparse
import math
import os
import sys
import tempfile

from riemann_sph_tools import reports, runner as lammps

DX = 0.01


def lattice_input(dim, n, shape, eta, steps, seed, every, hexagonal=False, pair="", fix=""):
    """HEXAGONAL: hex in 2D (n x n/2 cells), fcc in 3D (n^3 cells of 4 particles)."""
    length = n * DX
    ylength = length
    zlo, zhi = (0.0, length) if dim == 3 else (-0.5 * DX, 0.5 * DX)
    lattice = f"sc {DX}" if dim == 3 else f"sq {DX}"
    origin = "0.5 0.5 0.5" if dim == 3 else "0.5 0.5 0.0"
    if hexagonal and dim == 3:    # fcc: n^3 cubes of side a, four particles each
        a = DX * 4.0 ** (1.0 / 3.0)
        length = ylength = zhi = n * a
        lattice, origin = f"fcc {a}", "0.25 0.25 0.25"
    elif hexagonal:    # 2D: n x n/2 cells of a x sqrt(3) a, two particles each, DX^2 per particle
        a = DX * math.sqrt(2.0 / math.sqrt(3.0))
        length, ylength = n * a, 0.5 * n * math.sqrt(3.0) * a
        lattice, origin = f"hex {a}", "0.25 0.25 0.0"
    vz = "v_vz" if dim == 3 else "NULL"
    # shape "default": the pair style's own kernel and smoothing (method muscl's for gases)
    kernel = "" if shape == "default" else f"kernel_shape {shape} smoothing {eta}"
    return f"""
units si
atom_style sph/riemann
dimension {dim}
boundary p p p
atom_modify map array
region box block 0 {length} 0 {ylength} {zlo} {zhi} units box
create_box 1 box
lattice {lattice} origin {origin}
create_atoms 1 box
set group all sph/rho 1.4
set group all mass {1.4 * DX ** dim}
set group all sph/e {1.0 / (0.4 * 1.4)}
variable vx atom {seed}*sin(1e5*(12.9898*x+78.233*y+37.719*z))
variable vy atom {seed}*sin(1e5*(39.346*x+11.135*y+83.155*z))
variable vz atom {seed}*sin(1e5*(73.156*x+52.235*y+9.151*z))
velocity all set v_vx v_vy {vz}
pair_style sph/riemann {kernel} {pair}
pair_coeff * * gas-dynamics.materials diatomic-gas
neighbor {0.3 * DX} bin
fix integrate all sph/riemann {fix}
variable speed atom sqrt(vx*vx+vy*vy+vz*vz)
compute vmax all reduce max v_speed
variable vmax equal c_vmax
thermo_style custom step time c_vmax
thermo_modify format float %.10e
thermo {every}
fix stop all halt {every} v_vmax > 1e-5 error continue
run {steps}
"""


def run(dim, n, shape, eta, steps, seed, every, hexagonal=False, pair="", fix=""):
    text = lattice_input(dim, n, shape, eta, steps, seed, every, hexagonal, pair, fix)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "in.lattice")
        with open(path, "w") as f:
            f.write(text)
        done = lammps.run(lammps.command(["-in", path, "-log", "none"]), cwd=tmp)
    if done.returncode != 0:
        raise lammps.LammpsError(done.stdout[-2000:] + done.stderr[-2000:])
    columns = [lammps.thermo_column(done.stdout, name) for name in ("Step", "Time", "c_vmax")]
    rows = [(int(a), b, c) for a, b, c in zip(*columns)]
    loops = lammps.loops(done.stdout)
    return rows, loops[-1].time if loops else None


def fit(rows):
    """Slope of ln vmax against time (C/D per unit time: C = 1, D = DX) after the last
    minimum, within [1e-12, 1e-5]; and the growth per step."""
    speeds = [r[2] for r in rows]
    last_min = min(range(len(speeds)), key=lambda k: speeds[k])
    if last_min >= len(rows) - 3:    # still falling at the end: the decay of the late part
        pts = rows[len(rows) // 2:]
    else:
        pts = [r for r in rows[last_min:] if 1e-12 <= r[2] <= 1e-5]
        if len(pts) < 3: pts = rows[last_min:]
    t = [p[1] for p in pts]
    y = [math.log(max(p[2], 1e-300)) for p in pts]
    tm, ym = sum(t) / len(t), sum(y) / len(y)
    stt = sum((a - tm) ** 2 for a in t)
    slope = sum((a - tm) * (b - ym) for a, b in zip(t, y)) / stt if stt > 0 else 0.0
    steps = pts[-1][0] - pts[0][0]
    per_step = slope * (pts[-1][1] - pts[0][1]) / steps if steps else 0.0
    return slope * DX, per_step


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dim", type=int, default=2)
    ap.add_argument("--n", type=int, default=16)
    ap.add_argument("--shape", nargs="+", default=["cubic", "wendland"])
    ap.add_argument("--smoothing", type=float, nargs="+", default=[1.25])
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--seed", type=float, default=1e-8)
    ap.add_argument("--every", type=int, default=200)
    ap.add_argument("--hex", action="store_true", help="a hexagonal lattice (2D, n even) or fcc (3D, n cells)")
    ap.add_argument("--pair", default="", help="more pair_style keywords, e.g. 'limiter none'")
    ap.add_argument("--fix", default="", help="fix sph/riemann keywords, e.g. 'beta 0.1'")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    results = []
    for shape in args.shape:
        for eta in args.smoothing:
            rows, loop = run(args.dim, args.n, shape, eta, args.steps, args.seed, args.every,
                             args.hex, args.pair, args.fix)
            rate, per_step = fit(rows)
            res = dict(dim=args.dim, n=args.n, hex=args.hex, shape=shape, eta=eta, rate=rate,
                       per_step=per_step, steps=rows[-1][0], vmax_end=rows[-1][2],
                       vmin=min(r[2] for r in rows), loop=loop)
            results.append(res)
            name = ("hex" if args.dim == 2 else "fcc") if args.hex else ""
            print(f"{args.dim}D {name} n={args.n} {shape:8s} eta={eta:.3f} rate={rate:+.2e} C/D "
                  f"({per_step:+.2e}/step) steps={res['steps']} vmin={res['vmin']:.1e} "
                  f"vend={res['vmax_end']:.1e} loop={loop}s", flush=True)
    reports.write_json(results, args.json, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
