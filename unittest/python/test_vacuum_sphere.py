"""A gas sphere (gamma 5/3) expanding freely into vacuum to 10 times its radius
(examples/vacuum-sphere: 3544 particles, dx = R0/10, run 7 steps at a time so that LAMMPS
sizes ghosts and bins anew as every particle grows 10x) against the exact homologous
solution R^2 = R0^2 + 5 t^2: the mass-weighted rms radius within 1 % of sqrt(3/8) R (the
homologous flow carries every particle with R), the radial velocity within 2 % of r dR/dt / R
(mean over the particles), the density inside 0.8 R within dx / R0 = 10 % (mean).  With the
defaults (limiter vanleer): the positivity bound of the reconstruction keeps the edge
particles' internal energy positive (without it an edge particle's energy went negative at
R = 2.1 R0, doc/validation.md section 15)."""

import json

import pytest

import free_expansion
from conftest import run_example


def test_gas_sphere_expands_homologously(tmp_path):
    done = run_example("vacuum-sphere/in.vacuum-sphere", tmp_path)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    e = json.loads((tmp_path / "vacuum_sphere_dx0.1_vanleer.json").read_text())
    assert abs(e["R_over_R0"] - 10.0) < 1e-6
    assert abs(e["rms_radius"] - 1.0) < 0.01, e
    assert e["velocity_l1"] < 0.02, e
    assert e["density_l1_inner"] < 0.1, e



@pytest.mark.parametrize("lattice", ["sc", "hex"])
def test_hot_block_expands_into_vacuum_with_positive_energies(lattice, tmp_path):
    """A block of hot air (rho 1.2, e 2e5, at rest) expanding freely into vacuum with the
    defaults (tools/free_expansion.py: 400 steps of a 7^3 simple cubic block, 240 of a
    hexagonal one), until its cloud has grown some thousand times in size (density below
    1e-8 of the start): every particle's energy stays positive and its entropy function
    A = e / rho^(gamma - 1) stays above half its value after the start-up (step 20; the flow
    has no shocks then, and the second law would keep it there: measured 0.74 on the
    hexagonal block, in 3D every particle's rises).  Without the reconstruction's expansion
    fallback (core/reconstruction.h) the lowest particle's entropy fell to 0.02 of the median
    and its energy below zero (step 170 on this cube, ~100 on the hexagonal block).  Kinetic
    plus internal energy stays exact, and the expansion turns the internal energy into
    kinetic: at least 90 % of the total at the end (the exact isentropic flow: over 99 %;
    limiter none, the first-order scheme, keeps 80 % on the cube)."""
    r = free_expansion.run(lattice, tmp_path)
    assert r["stopped"] is None, r
    assert r["lowest_energy"] > 0.0
    assert r["densest"] < 1e-8, r
    assert r["lowest_entropy_ratio"] >= 0.5, r
    assert r["energy_drift"] <= 1e-10, r
    assert r["kinetic_share"] >= 0.9, r
