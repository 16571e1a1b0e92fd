"""A rigid wall for solids (pair_style sph/riemann wall TYPES with a material that has a shear
modulus, examples/solid-wall): an elastic aluminium bar (3D, 50 particles along its 0.05 m,
4 x 4 periodic across) hits three layers of wall particles at rest at 1 m/s.  The exact
one-dimensional solution, and why the bounds:
- behind the front that runs from the wall the bar is at rest under sigma_xx = -rho C^l v:
  the plateau within 1 % and no velocity above 5 % of v there (method muscl; the bar halves
  of test_strength.py, whose plane of symmetry is this wall, hold the same bounds);
- the bar's mean velocity changes sign at t = L / C^l: within 5 % (the front starts up to
  1.5 spacings late, doc/validation.md section 13: 3 % of the bar at 50 particles);
- at 3 L / C^l the bar has left the wall at +v (restitution 1): above 0.9 of v with method
  muscl (the rest rings behind the fronts), above 0.8 with the paper's scheme (its numerical
  viscosity);
- a wall at rest does no work: kinetic plus internal energy stays at round-off (1e-12);
- on two MPI ranks (the wall's particles ghosts of the bar's) the same to round-off.
"""

import json

import pytest

from conftest import run_example


@pytest.mark.parametrize("method, rebound", [("muscl", 0.9), ("paper", 0.8)])
def test_elastic_bar_rebounds_from_a_rigid_wall(tmp_path, method, rebound):
    done = run_example("solid-wall/in.wall", tmp_path, "method", method)
    assert done.returncode == 0, done.stdout[-3000:]
    r = json.loads((tmp_path / "wall.json").read_text())
    assert abs(r["plateau"]) < 0.01
    assert r["rest"] < 0.05
    assert r["reversal"] == pytest.approx(1.0, abs=0.05)
    assert r["rebound"] > rebound
    assert abs(r["energy_drift"]) < 1e-12


def test_rigid_wall_on_one_and_two_ranks(tmp_path):
    results = []
    for nprocs in (1, 2):
        out = tmp_path / f"np{nprocs}"
        done = run_example("solid-wall/in.wall", out, "N", 25, nprocs=nprocs)
        assert done.returncode == 0, done.stdout[-3000:]
        results.append(json.loads((out / "wall.json").read_text()))
    for key in ("plateau", "l1", "rebound", "kinetic_fraction"):
        assert results[1][key] == pytest.approx(results[0][key], rel=1e-9, abs=1e-12), key
