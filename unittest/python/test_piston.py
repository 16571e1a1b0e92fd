"""A piston driving a shock into gas at rest (examples/piston): boundaries moved by
another fix, and particles outside the fix group seen with their velocity.

Bounds and why: the exact piston solution (tools/piston_report.py) leaves a uniform
state between piston and shock; a shock-capturing scheme reproduces it exactly away
from the start-up (entropy) layer at the piston face, which the plateau excludes
(5 spacings), so density, pressure and velocity must be within 1 % (measured 0.04 %,
0.2 %, 0.2 % with method muscl at N = 400); the shock within 3 spacings of W t
(measured -1.8 and -2.0: the start-up offset of its first steps).
- piston setforce: the piston particles are in fix sph/riemann's group (their state
  follows the gas) and fix setforce holds their velocity;
- piston move: fix move carries them outside the group with a fixed step; were their
  velocity not passed to the pair (vest), the gas would see a wall at rest and no shock;
- piston move with volume entropy: the particles outside the group have no entropy function
  and are not weighted (their energy does not take the dissipation A would follow: with it,
  the piston's outermost particle grew past the run's neighbour reach at step 50);
- piston setforce with volume entropy: the held block heats at its free back face and the
  weights grow its outermost particle; the reach is enlarged for it within the run.
"""

import json

import pytest

from conftest import run_example


@pytest.mark.parametrize("piston, extra", [("setforce", ""), ("move", ""),
                                           ("move", "volume entropy"),
                                           ("setforce", "volume entropy")])
def test_piston_shock_matches_the_exact_solution(tmp_path, piston, extra):
    done = run_example("piston/in.piston", tmp_path, "piston", piston, "extra", extra)
    assert done.returncode == 0, done.stdout[-3000:]
    r = json.loads((tmp_path / f"piston_N400_{piston}_muscl.json").read_text())
    assert r["rho_plateau"] == pytest.approx(r["rho1"], rel=0.01)
    assert r["P_plateau"] == pytest.approx(r["P1"], rel=0.01)
    assert r["u_plateau"] == pytest.approx(1.0, rel=0.01)
    assert abs(r["shock_offset_spacings"]) < 3.0
