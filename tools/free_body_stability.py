#!/usr/bin/python3
"""Free elastic bodies of aluminium at rest (doc/theory.md section 17): a body with free faces,
edges and corners, its particles seeded with a random velocity of SEED m/s, run with method
muscl's defaults (kdk) for STEPS steps at a Courant factor beta; its kinetic energy at the end
over the initial one (an elastic body at rest has no other energy: above 1 the step feeds a
mode) and its largest speed.  A run that loses atoms or stops is reported as stopped.

    tools/free_body_stability.py --body bar cube fcc block disc --beta default 0.85 0.9
                                 [--steps 2000] [--seed 1e-3] [--json FILE]

Bodies (spacing 2.55 mm, Fig. 12's): bar, the elastic bar of examples/elastic-bar at N = 50
(3D, periodic across, free end faces); cube, 10^3 simple cubic; fcc, 5^3 fcc cells; block, a
20^2 square block in plane strain (2D); disc, a disc of radius 20 spacings in plane stress.
"""

import argparse
import math
import os
import sys
import tempfile

from riemann_sph_tools import reports, runner as lammps

DX = 2.55e-3
RHO = 2700.0
BODIES = ("bar", "cube", "fcc", "block", "disc")


def body_input(body, beta, steps, seed):
    half = 10 * DX
    if body == "bar":    # examples/elastic-bar's geometry: L = 50 spacings, 4 x 4 across
        dim, bound, lattice = 3, "f p p", f"sc {DX} origin 0.5 0.5 0.5"
        box = f"{-5 * DX} {55 * DX} 0 {4 * DX} 0 {4 * DX}"
        region, mass = f"block 0 {50 * DX} EDGE EDGE EDGE EDGE", RHO * DX ** 3
    elif body in ("cube", "fcc"):
        dim, bound, box = 3, "f f f", f"{-3 * half} {3 * half} {-3 * half} {3 * half} " \
            f"{-3 * half} {3 * half}"
        if body == "cube":
            lattice, mass = f"sc {DX} origin 0.5 0.5 0.5", RHO * DX ** 3
        else:    # 5^3 cells of 4 particles, DX^3 per particle
            a = DX * 4.0 ** (1.0 / 3.0)
            half = 2.5 * a
            lattice, mass = f"fcc {a} origin 0.25 0.25 0.25", RHO * DX ** 3
        region = f"block {-half} {half} {-half} {half} {-half} {half}"
    else:
        dim, bound, lattice, mass = 2, "f f p", f"sq {DX} origin 0.5 0.5 0.0", RHO * DX ** 2
        box = f"{-3 * half} {3 * half} {-3 * half} {3 * half} -0.5 0.5"
        region = (f"block {-half} {half} {-half} {half} -0.5 0.5" if body == "block" else
                  f"cylinder z 0 0 {half} INF INF")
    plane = "plane stress" if body == "disc" else ""
    fix = "" if beta == "default" else f"beta {beta}"
    vz = "v_vz" if dim == 3 else "0"
    return f"""
units si
dimension {dim}
boundary {bound}
atom_style sph/riemann
atom_modify map array
region box block {box} units box
create_box 1 box
lattice {lattice}
region body {region} units box
create_atoms 1 region body
set type 1 sph/rho {RHO}
set type 1 sph/e 0
set type 1 mass {mass}
variable vx atom {seed}*normal(0,1,4928)
variable vy atom {seed}*normal(0,1,2817)
variable vz atom {seed}*normal(0,1,7331)
velocity all set v_vx v_vy {vz} units box
pair_style sph/riemann {plane}
pair_coeff * * parshikov-medin.materials aluminium-elastic
neighbor {0.3 * DX} bin
fix integrate all sph/riemann {fix}
variable speed atom sqrt(vx*vx+vy*vy+vz*vz)
compute vmax all reduce max v_speed
thermo_style custom step dt ke c_vmax
thermo_modify format float %.10e norm no
thermo {steps}
run {steps}
"""


def run(body, beta, steps=2000, seed=1e-3):
    """KE_end / KE_0, the largest speed at the end (m/s), the first step's dt in D/C^l, the
    number of steps run and whether the run stopped."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "in.body")
        with open(path, "w") as f:
            f.write(body_input(body, beta, steps, seed))
        done = lammps.run(lammps.command(["-in", path, "-log", "none"]), cwd=tmp)
    out = done.stdout
    rows = list(zip(*(lammps.thermo_column(out, n) for n in ("Step", "Dt", "KinEng", "c_vmax"))))
    stopped = done.returncode != 0 or len(rows) < 2
    c_l = math.sqrt((73e9 + 4.0 * 23e9 / 3.0) / RHO)
    result = dict(body=body, beta=beta, steps=int(rows[-1][0]) if rows else 0, stopped=stopped,
                  dt=rows[0][1] * c_l / DX if rows else None)
    if rows:
        result.update(ke_ratio=rows[-1][2] / rows[0][2], vmax=rows[-1][3])
    if stopped:
        result["error"] = (lammps.error_line(out + "\n" + done.stderr) or "stopped")[:120]
    return result


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--body", nargs="+", default=list(BODIES), choices=BODIES)
    ap.add_argument("--beta", nargs="+", default=["default"])
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--seed", type=float, default=1e-3)
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    results = []
    for body in args.body:
        for beta in args.beta:
            r = run(body, beta, args.steps, args.seed)
            results.append(r)
            print(f"{body:6s} beta={beta:8s} dt={r['dt'] or 0:.3f} D/C steps={r['steps']} "
                  + (f"stopped: {r['error']}" if r["stopped"] else
                     f"KE/KE0={r['ke_ratio']:.2e} vmax={r['vmax']:.1e} m/s"), flush=True)
    reports.write_json(results, args.json, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
