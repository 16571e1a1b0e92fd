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

from conftest import run_example


def test_gas_sphere_expands_homologously(tmp_path):
    done = run_example("vacuum-sphere/in.vacuum-sphere", tmp_path)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    e = json.loads((tmp_path / "vacuum_sphere_dx0.1_vanleer.json").read_text())
    assert abs(e["R_over_R0"] - 10.0) < 1e-6
    assert abs(e["rms_radius"] - 1.0) < 0.01, e
    assert e["velocity_l1"] < 0.02, e
    assert e["density_l1_inner"] < 0.1, e
