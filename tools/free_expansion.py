#!/usr/bin/env python3
"""Hot blocks of air expanding freely into vacuum (doc/theory.md section 15, 'Expansion
fallback'; doc/validation.md section 15): a lattice block at rest (rho 1.2, e 2e5 J/kg,
gamma 1.4) with free surfaces, run with pair_style sph/riemann's defaults (or more keywords)
until its cloud has grown some thousand times in size.  The isentropic expansion turns the
internal energy into kinetic (over 99 % once the density is below 1e-6 of the start) and,
having no shocks after the start-up, keeps each particle's entropy function
A = e / rho^(gamma - 1).  Measured: whether the run got there (a negative energy stops it),
the lowest A at the end over its value at step 20 (after the start-up), the kinetic share of
the total energy and the total energy's drift.

Usage: tools/free_expansion.py [--lattice sc|fcc|hex|sq ...] [--extra "pair keywords"]
"""

import argparse
import pathlib
import re
import sys
import tempfile

import numpy as np

from riemann_sph_tools import dumps, runner

GAMMA = 1.4
RHO0 = 1.2
# lattice -> (dimension, lattice command, region, boundary, mass per particle, steps): the 2D
# boxes are deep along z (LAMMPS bins no cutoff past 200 times the box there)
BLOCKS = {
    "sc": ("3", "sc 0.01", "block 0 6 0 6 0 6", "s s s", RHO0 * 1.0e-6, 400),
    "fcc": ("3", "fcc %.10g" % (0.01 * 4.0 ** (1.0 / 3.0)), "block 0 4 0 4 0 4", "s s s",
            RHO0 * 1.0e-6, 400),
    "hex": ("2", "hex 0.01", "block 0 12 0 12 -5000 5000", "s s p",
            RHO0 * 1.0e-4 * np.sqrt(3.0) / 2.0, 240),
    "sq": ("2", "sq 0.01", "block 0 12 0 12 -5000 5000", "s s p", RHO0 * 1.0e-4, 240),
}
START_STEPS = 20    # the start-up, after which the flow has no shocks


def block_input(lattice, out, extra="", steps=None):
    """The LAMMPS input of one block: dumps of rho and e at step 20 (start.dump) and at the
    end (end.dump) in folder OUT, thermo with the kinetic and total energies."""
    dim, lattice_line, region, boundary, mass, default_steps = BLOCKS[lattice]
    steps = steps or default_steps
    return f"""
units si
atom_style sph/riemann
dimension {dim}
boundary {boundary}
atom_modify map array
lattice {lattice_line}
region box {region}
create_box 1 box
create_atoms 1 box
set type 1 sph/rho {RHO0}
set type 1 sph/e 2e5
set type 1 mass {mass:.10g}
pair_style sph/riemann {extra}
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann
{"fix 2d all enforce2d" if dim == "2" else ""}
compute s all property/atom rho esph
compute e all reduce sum c_s[2]
variable etotal equal ke+{mass:.10g}*c_e
thermo_style custom step time ke v_etotal
thermo_modify format float %.15g
thermo {steps}
run {START_STEPS}
write_dump all custom {out}/start.dump id c_s[1] c_s[2] modify sort id format float %.17g
run {steps - START_STEPS}
write_dump all custom {out}/end.dump id c_s[1] c_s[2] modify sort id format float %.17g
"""


def measure(stdout, out):
    """The figures of a run's output STDOUT and dumps in OUT (None where it stopped)."""
    error = re.search(r"ERROR.*", stdout)
    steps = re.findall(r"^\s+(\d+)\s+\S+\s+\S+\s+\S+\s*$", stdout, re.M)
    result = {"stopped": error.group(0)[:160] if error else None,
              "last_step": int(steps[-1]) if steps else 0}
    if error:
        return result
    entropy = []
    for name in ("start", "end"):
        _, _, cols = dumps.read_last_snapshot(pathlib.Path(out) / f"{name}.dump")
        rho, e = np.asarray(cols["c_s[1]"]), np.asarray(cols["c_s[2]"])
        entropy.append(e / rho ** (GAMMA - 1.0))
        result["lowest_energy"] = float(e.min())
        result["densest"] = float(rho.max() / RHO0)
    energies = runner.thermo_column(stdout, "v_etotal")
    kinetic = runner.thermo_column(stdout, "KinEng")
    result["lowest_entropy_ratio"] = float((entropy[1] / entropy[0]).min())
    result["kinetic_share"] = kinetic[-1] / energies[-1]
    result["energy_drift"] = (max(energies) - min(energies)) / max(energies)
    return result


def run(lattice, out, extra="", steps=None):
    """Runs one block in folder OUT; returns measure's figures."""
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "in.block"
    path.write_text(block_input(lattice, out, extra, steps))
    done = runner.run(runner.command(["-in", path, "-log", "none", "-nocite"]), timeout=600)
    return measure(done.stdout + done.stderr, out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--lattice", nargs="+", default=sorted(BLOCKS), choices=sorted(BLOCKS))
    parser.add_argument("--extra", default="", help="more pair_style keywords")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        for lattice in args.lattice:
            print(lattice, run(lattice, pathlib.Path(tmp) / lattice, args.extra))
    return 0


if __name__ == "__main__":
    sys.exit(main())
