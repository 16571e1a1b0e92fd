"""Shared helpers of the pytest suite: LAMMPS instances with the plugin loaded.

The environment comes from ctest (unittest/CMakeLists.txt) or from
`source tools/env.sh`: LAMMPS_PLUGIN_PATH (the plugin build folder),
LAMMPS_BINARY_DIR (lmp, liblammps.so), LAMMPS_POTENTIALS, PYTHONPATH.
"""

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))

for var in ("LAMMPS_PLUGIN_PATH", "LAMMPS_BINARY_DIR"):
    if not os.environ.get(var):
        raise RuntimeError(f"{var} is not set: run the suite with tools/test "
                           "(or source tools/env.sh first)")

from lammps import lammps  # noqa: E402

LMP = os.path.join(os.environ["LAMMPS_BINARY_DIR"], "lmp")


def new_lammps():
    return lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])


@pytest.fixture
def lmp():
    instance = new_lammps()
    yield instance
    instance.close()


def clean_environment():
    """The environment for a child lmp or mpirun: without the variables that
    this (MPI-initialised, through liblammps) Python process got from Open MPI,
    which would make a child mpirun fail."""
    prefixes = ("OMPI_", "PMIX_", "OPAL_", "PRTE_", "HYDRA_", "PMI_")
    return {k: v for k, v in os.environ.items() if not k.startswith(prefixes)}


def run_example(example, out, *args, nprocs=1):
    """Runs examples/EXAMPLE (as a user would, from the repository root) with its
    outputs in OUT and extra -var pairs given as 'name', 'value', ...; returns the
    completed process (the caller checks the return code)."""
    cmd = [LMP, "-in", f"examples/{example}", "-log", "none", "-nocite", "-var", "out", str(out)]
    for name, value in zip(args[::2], args[1::2]):
        cmd += ["-var", name, str(value)]
    if nprocs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)] + cmd
    return subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=600,
                          env=clean_environment())


def run_lmp(input_text, tmp_path, nprocs=1, args=(), name="in.test"):
    """Runs the lmp binary on an input; returns its stdout (raises on failure)."""
    path = tmp_path / name
    path.write_text(input_text)
    cmd = [LMP, "-in", str(path), "-log", "none", "-nocite", *args]
    if nprocs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)] + cmd
    done = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=600,
                          env=clean_environment())
    if done.returncode != 0:
        raise RuntimeError(f"lmp failed ({done.returncode}):\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    return done.stdout


def one_and_two_ranks(input_text, tmp_path, columns, order=None):
    """Runs INPUT_TEXT, whose last command writes the dump {out}, on 1 and on 2 MPI ranks;
    returns the two arrays of the dump's COLUMNS (one row per column), the particles in the
    dump's order or in the order ORDER(columns) gives (create_atoms numbers the particles by
    rank, so such runs match them by something rank-independent)."""
    import sod_report
    results = []
    for nprocs in (1, 2):
        out = tmp_path / f"ranks_{nprocs}.dump"
        run_lmp(input_text.replace("{out}", str(out)), tmp_path, nprocs=nprocs,
                name=f"in.{nprocs}")
        _, _, cols = sod_report.read_last_snapshot(out)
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


# Air at 1e5 Pa: rho = 1.2 kg/m^3, E = P / ((gamma - 1) rho), C = 342 m/s.
AIR_RHO = 1.2
AIR_E = 1.0e5 / (0.4 * AIR_RHO)


def gas_box_commands(n=6, dx=0.01, speed=20.0, seed=4928, jitter=0.1, newton="on",
                     scheme="euler", energy="conservative", extra_pair=""):
    """A closed periodic 3D box of n^3 air particles with a random velocity field.

    The velocities are a deterministic function of the (randomly displaced)
    positions, so that the initial state does not depend on the number of ranks.
    """
    L = n * dx
    return f"""
units si
atom_style sph/riemann
atom_modify map array
newton {newton}
boundary p p p
region box block 0 {L} 0 {L} 0 {L} units box
create_box 1 box
lattice sc {dx} origin 0.5 0.5 0.5
create_atoms 1 box
displace_atoms all random {jitter * dx} {jitter * dx} {jitter * dx} {seed} units box
set type 1 sph/rho {AIR_RHO}
set type 1 sph/e {AIR_E}
set type 1 mass {AIR_RHO * dx ** 3}
variable vx atom {speed}*sin({1e3 / dx}*(12.9898*x+78.233*y+37.719*z))
variable vy atom {speed}*sin({1e3 / dx}*(39.346*x+11.135*y+83.155*z))
variable vz atom {speed}*sin({1e3 / dx}*(73.156*x+52.235*y+9.151*z))
velocity all set v_vx v_vy v_vz
pair_style sph/riemann {extra_pair}
pair_coeff * * parshikov-medin.materials gas-gamma1.4
neighbor {0.3 * dx} bin
neigh_modify every 1 delay 0 check yes
fix integrate all sph/riemann scheme {scheme} energy {energy}
"""


def commands(lmp, text):
    """Runs a block of input lines (with LAMMPS's '&' continuation lines)."""
    lmp.commands_string(text.strip())


def per_atom(lmp, name):
    """Per-atom array of the local atoms, sorted by atom ID (serial runs)."""
    nlocal = lmp.extract_global("nlocal")
    ids = np.array(lmp.numpy.extract_atom("id")[:nlocal])
    data = np.array(lmp.numpy.extract_atom(name)[:nlocal])
    return data[np.argsort(ids)]


def totals(lmp):
    """Mass, momentum vector, kinetic + internal energy of the local atoms."""
    m = per_atom(lmp, "rmass")
    v = per_atom(lmp, "v")
    e = per_atom(lmp, "esph")
    momentum = (m[:, None] * v).sum(axis=0)
    energy = 0.5 * (m * (v * v).sum(axis=1)).sum() + (m * e).sum()
    return m.sum(), momentum, energy, (m * np.abs(v).sum(axis=1)).sum()
