#!/usr/bin/python3
"""LAMMPS's own SPH shock tube, run with pair sph/idealgas and with pair
sph/riemann in the same LAMMPS binary, both compared with that example's
exact_solution.dat (x, rho, u, p at t = 20, gamma = 1.4).

    /usr/bin/python3 tools/shock_tube_compare.py [--out DIR] [--png F] [--json F]

Needs the environment of tools/env.sh (tools/lmp and tools/validate set it).
Prints, for each style, the L1 density error normalised by the density jump
(0.75) over the range of the exact solution, the number of steps and the
wall time of the run (LAMMPS 'Loop time'), and where the error lies: the
shares of that L1 (with the jump where the lattice puts it) from each region of
the exact solution at t = 20. The runs and the measure are
riemann_sph_tools/shock_tube.py's.
"""

import argparse
import json
import os
import pathlib
import sys

from riemann_sph_tools import REPO, shock_tube


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(REPO / "examples/lammps-shock-tube/out"))
    parser.add_argument("--png", default=None)
    parser.add_argument("--json", default=None)
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    source = os.environ["LAMMPS_SOURCE_DIR"]
    ideal, ideal_profile = shock_tube.run_idealgas(out, source)
    riemann, riemann_profile = shock_tube.run_riemann(out, source)
    print(f"{'style':28s} {'L1 rho':>9s} {'steps':>6s} {'loop s':>8s} {'neigh/atom':>10s}")
    for r in (ideal, riemann):
        print(f"{r['style']:28s} {r['l1_rho']:9.3e} {r['steps']:6d} {r['loop_time']:8.3f} "
              f"{r['neighbours_per_atom']:10.2f}")
    dat = shock_tube.exact_solution_dat(source)
    print("shares of L1 rho (jump where the lattice puts it) by region of the exact solution:")
    for r, (x, rho) in ((ideal, ideal_profile), (riemann, riemann_profile)):
        total, _, shares = shock_tube.l1(x, rho, 1.0, dat)
        parts = ", ".join(f"{name} {share:.4f}" for name, share in shares.items())
        print(f"  {r['style']:26s} {total:.4f}: {parts}")
    print(f"error ratio idealgas/riemann {ideal['l1_rho'] / riemann['l1_rho']:.2f}, "
          f"time-to-solution ratio idealgas/riemann {ideal['loop_time'] / riemann['loop_time']:.2f}")
    if args.png:
        shock_tube.plot_profiles(args.png, {"sph/idealgas": ideal_profile,
                                            "sph/riemann": riemann_profile}, source)
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps({"idealgas": ideal, "riemann": riemann}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
