"""The oscillating cantilever (examples/cantilever; Gray, Monaghan & Swift 2001): an
elastic plate clamped at one end and set swinging in its first mode.

Bounds and why:
- method muscl swings back: the plate crosses its rest position twice within 2
  analytic periods, and loses less than 5 % of its amplitude per period (the issue's
  target; nothing in the physics dissipates, the measured loss is 0.6 % with 6 rows);
- its period converges to the Euler-Bernoulli period from above as the rows across
  the thickness double: the error with 12 rows is below 0.4 of that with 6 (second
  order in h/H would give 0.25, first order 0.5; measured 0.30), and below 10 % with
  12 rows (measured 6.4 %; 5 % needs ~16 rows, doc/validation.md section 13);
- the paper's scheme freezes the plate bent (its numerical viscosity): the tip never
  comes back through its rest position.
"""

import json

from conftest import run_example


def swing(tmp_path, rows, method):
    done = run_example("cantilever/in.cantilever", tmp_path, "rows", rows, "periods", 2,
                       "method", method)
    assert done.returncode == 0, done.stdout[-3000:]
    return json.loads((tmp_path / "cantilever.json").read_text())


def test_muscl_cantilever_swings_at_a_converging_period(tmp_path):
    coarse_dir, fine_dir = tmp_path / "6", tmp_path / "12"
    coarse_dir.mkdir()
    fine_dir.mkdir()
    coarse, fine = swing(coarse_dir, 6, "muscl"), swing(fine_dir, 12, "muscl")
    for r in (coarse, fine):
        assert r["swings"] >= 1
        assert r["amplitude_loss_per_period"] < 0.05
    assert coarse["period_ratio"] > 1.0 and fine["period_ratio"] > 1.0
    assert fine["period_ratio"] - 1.0 < 0.4 * (coarse["period_ratio"] - 1.0)
    assert fine["period_ratio"] - 1.0 < 0.10


def test_paper_cantilever_stays_bent(tmp_path):
    r = swing(tmp_path, 6, "paper")
    assert r["swings"] == 0
    assert "period_ratio" not in r
