"""The collapse of a water column on a dry floor (examples/dam-break: Martin & Moyce's n^2 = 2
column, walls of boundary particles whose pressure pair_style ... wall extrapolates from the
water at every step, with the water's velocity mirrored in the wall), to T = t sqrt(2 g / a) = 3:
- the wall holds: no water particle's centre gets below the floor's surface (y = 0; the top
  wall layer's centres lie half a spacing below it);
- the front stays behind Ritter's shallow-water bound Z/a = 1 + 2 T (a reservoir of depth 2a
  on a dry, frictionless bed: no surge runs faster);
- with the paper's scheme, at 20 particles across the front agrees with the measured ones
  (Martin & Moyce 1952, both column sizes, and Koshizuka & Oka 1996) at every measured T from
  1 to 3 within 17 %, its resolution error there (its front at T = 3 moves by 17 % between 20
  and 80 particles across, doc/validation.md section 14);
- with the default the front converges: the fronts at T = 3 at 10, 20 and 40 across rise
  towards a limit with an observed order of at least 0.5 (measured 1.2; the limiter turns
  first order at the thin tongue's free surface, so first order is what theory promises
  there, and 0.5 leaves room for the irregular tongue). The converged inviscid front runs
  ahead of the measured ones, which carry the gate's opening and the bed's friction (by 15-21 %
  at the largest over 1 <= T <= 3 with the default at 20-80 across, doc/validation.md section
  14), so the measurements bound no resolution error of the default;
- on 2 MPI ranks the front is that of 1 rank to round-off (the wall pass communicates the
  wall's sums, pressures and normals).
"""

import json

import numpy as np
import pytest

from conftest import run_example

import dambreak_report


def front(tmp_path, n, nprocs=1, extra=(), method="default"):
    done = run_example("dam-break/in.dambreak", tmp_path, "N", str(n), "method", method, *extra,
                       nprocs=nprocs)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return dambreak_report.read_front(tmp_path / f"front_N{n}_{method}.txt")


def test_paper_front_against_the_measurements(tmp_path):
    t, z, lowest = front(tmp_path, 20, method="paper")
    e = json.loads((tmp_path / "dambreak_N20_paper.json").read_text())
    assert t[-1] >= 3.0, e
    assert lowest.min() > 0.0, e
    assert np.all(z <= 1.0 + 2.0 * t + 1e-12), e
    td, zd, _ = dambreak_report.measured()
    pick = (td >= 1.0) & (td <= 3.0)
    ratio = np.interp(td[pick], t, z) / zd[pick]
    assert np.all(np.abs(ratio - 1.0) <= 0.17), (td[pick], ratio)


def test_default_front_converges(tmp_path):
    ends = []
    for n in (10, 20, 40):
        t, z, lowest = front(tmp_path / str(n), n)
        assert t[-1] >= 3.0
        assert lowest.min() > 0.0
        assert np.all(z <= 1.0 + 2.0 * t + 1e-12)
        ends.append(np.interp(3.0, t, z))
    steps = np.diff(ends)
    assert np.all(steps > 0.0), ends
    assert np.log2(steps[0] / steps[1]) >= 0.5, ends


@pytest.mark.parametrize("extra", [(), ("extra", "dissipation limited")])
def test_dam_break_on_two_ranks_is_that_of_one(tmp_path, extra):
    one = front(tmp_path / "one", 10, extra=extra)
    two = front(tmp_path / "two", 10, nprocs=2, extra=extra)
    assert len(one[0]) == len(two[0])
    assert np.max(np.abs(one[1] - two[1])) == pytest.approx(0.0, abs=1e-10)


def test_limited_dissipation_front_converges_at_coarse_resolution(tmp_path):
    """With dissipation limited (the low-dissipation contact of Zhang, Hu & Adams 2017) the
    thin tongue at the front is no longer braked by the paper's first-order contact damping:
    the front at T = 3 moves by less than 5 % from 10 to 20 particles across (the resolution
    study of doc/validation.md section 14: 2.8 % from 10 to 20, 1.1 % from 20 to 40; the
    paper's full contact moves by 17 %), while the wall holds and no surge outruns Ritter's
    bound.  (Given without a method, dissipation limited selects method paper.)"""
    ends = []
    for n in (10, 20):
        t, z, lowest = front(tmp_path / str(n), n, extra=("extra", "dissipation limited"))
        assert t[-1] >= 3.0
        assert lowest.min() > 0.0
        assert np.all(z <= 1.0 + 2.0 * t + 1e-12)
        ends.append(np.interp(3.0, t, z))
    assert ends[1] == pytest.approx(ends[0], rel=0.05), ends
