"""Planar Noh problem (examples/noh, tools/noh_report.py) with the default method muscl.

Cold gas colliding at +-1 (gamma 5/3): the exact shocked state is rho 4, P 4/3 behind shocks
at speed 1/3, a test of the Rankine-Hugoniot density a scheme converges to.  Bounds (issue
"Shocks that converge"):
- L1 = integral over [0.5, 1.5] of |rho - rho_exact| dx at N = 100 at most 0.035, below
  Spheral's published GSPH value 0.0484 (same measure and resolution);
- the shocked plateau away from the centre and the shock within 1 % of 4: a continuity
  equation integrated through the shock misses it by 4-25 % (doc/validation.md), a density
  tied to the particle positions recovers it;
- the paper's method, for contrast, misses the plateau by more than 10 %.
"""

import json

import numpy as np

from conftest import run_example


def run_noh(tmp_path, n, method):
    done = run_example("noh/in.noh", tmp_path, "N", n, "method", method)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return json.loads((tmp_path / f"noh_N{n}_{method}.json").read_text())


def test_muscl_recovers_the_noh_state(tmp_path):
    m = run_noh(tmp_path, 100, "muscl")
    assert m["l1_rho"] <= 0.035, m
    assert abs(m["plateau_rho"] - 4.0) <= 0.04, m
    assert m["plateau_deviation"] <= 0.04, m


def test_paper_method_misses_the_noh_state(tmp_path):
    m = run_noh(tmp_path, 100, "paper")
    assert abs(m["plateau_rho"] - 4.0) > 0.4, m


def test_muscl_converges_on_noh(tmp_path):
    """L1 at N = 400 at most 0.013 and an observed order of at least 0.7 from N = 100 to 400
    (the issue's targets; a first-order scheme's shock and wall-heating dip, each a fixed
    number of particles wide, give order 1)."""
    coarse = run_noh(tmp_path / "n100", 100, "muscl")
    fine = run_noh(tmp_path / "n400", 400, "muscl")
    assert fine["l1_rho"] <= 0.013, fine
    order = np.log(coarse["l1_rho"] / fine["l1_rho"]) / np.log(4.0)
    assert order >= 0.7, (coarse["l1_rho"], fine["l1_rho"], order)
    assert abs(fine["plateau_rho"] - 4.0) <= 0.04, fine
