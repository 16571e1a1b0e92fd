#!/usr/bin/python3
"""LAMMPS's own SPH shock tube, run with pair sph/idealgas and with pair
sph/riemann in the same LAMMPS binary, both compared with that example's
exact_solution.dat (x, rho, u, p at t = 20, gamma = 1.4).

    /usr/bin/python3 tools/shock_tube_compare.py [--out DIR] [--png F] [--json F]

Needs the environment of tools/env.sh (tools/lmp and tools/validate set it).
Prints, for each style, the L1 density error normalised by the density jump
(0.75) over the range of the exact solution, the number of steps and the
wall time of the run (LAMMPS 'Loop time').
"""

import argparse
import json
import os
import pathlib
import re
import subprocess
import sys

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tools"))
import sod_report  # noqa: E402

DENSITY_JUMP = 1.0 - 0.25
LOOP = re.compile(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms")
NEIGHS = re.compile(r"Ave neighs/atom = (\S+)")


def lammps_example_dir():
    return pathlib.Path(os.environ["LAMMPS_SOURCE_DIR"]) / "examples/PACKAGES/sph/shock_tube"


def run(cmd, cwd):
    done = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=1200)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} failed:\n{done.stdout[-3000:]}{done.stderr[-2000:]}")
    return done.stdout


def timing(output):
    loops = LOOP.findall(output)
    seconds, procs, steps, atoms = loops[-1]
    neighs = NEIGHS.findall(output)
    return {"loop_time": float(seconds), "steps": int(steps), "atoms": int(atoms),
            "procs": int(procs), "neighbours_per_atom": float(neighs[-1]) if neighs else None}


def exact_solution():
    data = np.loadtxt(lammps_example_dir() / "exact_solution.dat")
    return data[:, 0], data[:, 1], data[:, 2]


def l1_density(x, rho):
    """Against LAMMPS's exact_solution.dat (its jump at x = 0)."""
    xe, rhoe, _ = exact_solution()
    inside = (x >= xe.min()) & (x <= xe.max())
    return float(np.mean(np.abs(rho[inside] - np.interp(x[inside], xe, rhoe))) / DENSITY_JUMP)


# The lattice of shock2d.lmp puts the jump between the columns x = 0 and x = 1
# (region right starts at x = 1), i.e. at x = 0.5, while exact_solution.dat has
# it at x = 0: against the file even the exact solution scores 0.005.
LATTICE_JUMP = 0.5


def l1_density_lattice_jump(x, rho, t=20.0):
    """Against the exact Riemann solution (tools/exact_riemann.py) with the jump at x = 0.5."""
    import exact_riemann
    inside = (x >= -50.0) & (x <= 50.0)
    exact = exact_riemann.sample(x[inside], t, LATTICE_JUMP, (1.0, 0.0, 1.0, 1.4),
                                 (0.25, 0.0, 0.25, 1.4))
    return float(np.mean(np.abs(rho[inside] - exact["rho"])) / DENSITY_JUMP)


def run_idealgas(out):
    lmp = pathlib.Path(os.environ["LAMMPS_BINARY_DIR"]) / "lmp"
    workdir = out / "idealgas"
    workdir.mkdir(parents=True, exist_ok=True)
    output = run([str(lmp), "-in", str(lammps_example_dir() / "shock2d.lmp"), "-nocite"], workdir)
    _, _, cols = sod_report.read_last_snapshot(workdir / "dump.2d")
    x, rho = cols["x"], cols["c_rhoatom"]
    result = timing(output)
    result.update(style="sph/rhosum + sph/idealgas", l1_rho=l1_density(x, rho),
                  l1_rho_lattice=l1_density_lattice_jump(x, rho))
    return result, (x, rho)


def run_riemann(out):
    output = run([str(REPO / "tools/lmp"), "-in", "examples/lammps-shock-tube/in.shock2d",
                  "-log", "none", "-nocite", "-var", "out", str(out)], REPO)
    _, _, cols = sod_report.read_last_snapshot(out / "riemann.dump")
    x, rho = cols["x"], cols["c_state[1]"]
    result = timing(output)
    result.update(style="sph/riemann", l1_rho=l1_density(x, rho),
                  l1_rho_lattice=l1_density_lattice_jump(x, rho))
    return result, (x, rho)


def plot(path, profiles):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    xe, rhoe, _ = exact_solution()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for (label, (x, rho)), marker in zip(profiles.items(), ("o", "s")):
        ax.plot(x, rho, marker, ms=3, mfc="none", label=label)
    ax.plot(xe, rhoe, "k-", lw=1.5, label="exact (exact_solution.dat)")
    ax.set_xlim(-60, 60)
    ax.set_xlabel("x (LJ units)")
    ax.set_ylabel("density")
    ax.set_title("LAMMPS SPH shock tube (shock2d.lmp), t = 20")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(REPO / "examples/lammps-shock-tube/out"))
    parser.add_argument("--png", default=None)
    parser.add_argument("--json", default=None)
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    ideal, ideal_profile = run_idealgas(out)
    riemann, riemann_profile = run_riemann(out)
    print(f"{'style':28s} {'L1 rho':>9s} {'steps':>6s} {'loop s':>8s} {'neigh/atom':>10s}")
    for r in (ideal, riemann):
        print(f"{r['style']:28s} {r['l1_rho']:9.3e} {r['steps']:6d} {r['loop_time']:8.3f} "
              f"{r['neighbours_per_atom']:10.2f}")
    print(f"error ratio idealgas/riemann {ideal['l1_rho'] / riemann['l1_rho']:.2f}, "
          f"time-to-solution ratio idealgas/riemann {ideal['loop_time'] / riemann['loop_time']:.2f}")
    if args.png:
        plot(args.png, {"sph/idealgas": ideal_profile, "sph/riemann": riemann_profile})
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps({"idealgas": ideal, "riemann": riemann}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
