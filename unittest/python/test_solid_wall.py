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
- on two MPI ranks (the wall's particles ghosts of the bar's) the same to round-off;
- a wall moved by fix move is the wall at rest seen from a moving frame.
"""

import json

import numpy as np
import pytest

from conftest import REPO, new_lammps, per_atom, run_example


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


def moved_or_resting_wall(moving):
    """The example's bar and wall at a fixed step (fix move cannot follow an adaptive one):
    the bar onto the wall at rest at -1 m/s, or at rest with the wall carried onto it at
    +1 m/s by fix move (its velocity set too, for the setup's force call)."""
    head = (REPO / "examples/solid-wall/in.wall").read_text().split("pair_style      sph/riemann")[0]
    if moving:
        head = head.replace("velocity        bar set -${v} 0 0 units box", "")
    lmp = new_lammps()
    try:
        lmp.commands_string("variable out string unused\n" + head + """
pair_style sph/riemann wall 2
pair_coeff * * parshikov-medin.materials aluminium-elastic aluminium-elastic
neighbor $(0.3*v_dx) bin
neigh_modify every 1 delay 0 check yes
fix integrate bar sph/riemann adapt no
timestep 5e-8
""")
        if moving:
            lmp.command("group wall type 2")
            lmp.command("velocity wall set 1.0 0 0 units box")
            lmp.command("fix push wall move linear 1.0 0 0 units box")
        lmp.command("run 80")
        return per_atom(lmp, "x")[:, 0], per_atom(lmp, "v")[:, 0], per_atom(lmp, "type")
    finally:
        lmp.close()


def test_a_moving_wall_is_the_resting_wall_in_a_moving_frame():
    """A wall carried by fix move (outside the fix group: the pair sees its velocity) at +1 m/s
    onto a bar at rest is the wall at rest seen from a frame moving at +1 m/s: after 80 steps
    (4 us, the front halfway along the bar) every bar particle has the velocity less 1 m/s
    and the position less 1 m/s x t of the resting wall's run, to round-off (1e-10 m/s; the
    mirror image takes the wall particle's own velocity, and the scheme sees only relative
    velocities)."""
    x_rest, v_rest, types = moved_or_resting_wall(False)
    x_moved, v_moved, _ = moved_or_resting_wall(True)
    bar = types == 1
    assert np.abs(v_rest[bar]).max() > 0.5    # the impact happened
    np.testing.assert_allclose(v_moved[bar] - 1.0, v_rest[bar], rtol=0, atol=1e-10)
    np.testing.assert_allclose(x_moved[bar] - 80 * 5e-8, x_rest[bar], rtol=0, atol=1e-12)
