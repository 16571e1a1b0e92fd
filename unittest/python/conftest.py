"""Shared helpers of the pytest suite: LAMMPS instances with the plugin loaded.

The environment comes from ctest (unittest/CMakeLists.txt) or from
`source tools/env.sh`: LAMMPS_PLUGIN_PATH (the plugin build folder),
LAMMPS_BINARY_DIR (lmp, liblammps.so), LAMMPS_POTENTIALS, PYTHONPATH.
"""

import os
import pathlib
import sys

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
# the one path setup of the suite: the tests import tools/ modules and its library,
# riemann_sph_tools, from here
sys.path.insert(0, str(REPO / "tools"))

for var in ("LAMMPS_PLUGIN_PATH", "LAMMPS_BINARY_DIR"):
    if not os.environ.get(var):
        raise RuntimeError(f"{var} is not set: run the suite with tools/test "
                           "(or source tools/env.sh first)")

from riemann_sph_tools import dumps, runner  # noqa: E402
from riemann_sph_tools.runner import clean_environment  # noqa: E402,F401
from riemann_sph_tools.scenes import (AIR_E, AIR_RHO, commands, gas_box_commands,  # noqa: E402,F401
                                      liquid_box_commands, new_lammps, per_atom, totals)

LMP = str(runner.lmp_binary())


@pytest.fixture
def lmp():
    instance = new_lammps()
    yield instance
    instance.close()


def run_example(example, out, *args, nprocs=1):
    """Runs examples/EXAMPLE (as a user would, from the repository root) with its
    outputs in OUT and extra -var pairs given as 'name', 'value', ...; returns the
    completed process (the caller checks the return code)."""
    return runner.run_example(example, [("out", out)] + list(zip(args[::2], args[1::2])),
                              nprocs=nprocs, timeout=600, check=False)


def run_lmp(input_text, tmp_path, nprocs=1, args=(), name="in.test"):
    """Runs the lmp binary on an input; returns its stdout (raises on failure)."""
    path = tmp_path / name
    path.write_text(input_text)
    cmd = runner.command(["-in", path, "-log", "none", "-nocite", *args], nprocs=nprocs)
    done = runner.run(cmd, timeout=600)
    if done.returncode != 0:
        raise RuntimeError(f"lmp failed ({done.returncode}):\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    return done.stdout


def one_and_two_ranks(input_text, tmp_path, columns, order=None):
    """Runs INPUT_TEXT, whose last command writes the dump {out}, on 1 and on 2 MPI ranks;
    returns the two arrays of the dump's COLUMNS (one row per column), the particles in the
    dump's order or in the order ORDER(columns) gives (create_atoms numbers the particles by
    rank, so such runs match them by something rank-independent)."""
    results = []
    for nprocs in (1, 2):
        out = tmp_path / f"ranks_{nprocs}.dump"
        run_lmp(input_text.replace("{out}", str(out)), tmp_path, nprocs=nprocs,
                name=f"in.{nprocs}")
        _, _, cols = dumps.read_last_snapshot(out)
        rows = np.stack([np.asarray(cols[k]) for k in columns])
        results.append(rows if order is None else rows[:, order(cols)])
    return results


# 64 air particles of 1 cm in a 4 cm box, no pair style yet
SMALL_AIR_BOX = """
units si
atom_style sph/riemann
atom_modify map array
region box block 0 0.04 0 0.04 0 0.04 units box
create_box 1 box
lattice sc 0.01 origin 0.5 0.5 0.5
create_atoms 1 box
set type 1 sph/rho 1.2
set type 1 sph/e 2e5
set type 1 mass 1.2e-6
"""
