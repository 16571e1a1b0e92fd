"""The von Neumann analysis of a lattice at rest (tools/lattice_dispersion.py, doc/theory.md
section 15) predicts which lattices of gas at rest LAMMPS keeps at rest with method muscl:
where it finds every mode oscillating, velocities seeded at 1e-8 C stay at that size for 3000
steps; where it finds a mode growing at 0.1 C/D or more, they grow by more than 100x within
3000 steps (a growth of exp(0.1 t C/D) reaches that within 50 D/C, a few hundred steps, even
damped several-fold by the contact dissipation).  The 2D default (1.2) is among the
stable ones on the square lattice."""

import pytest

import lattice_dispersion
import lattice_stability


@pytest.mark.parametrize("kind,eta", [("sq", 1.2), ("sq", 1.25), ("hex", 1.15), ("hex", 1.3)])
def test_the_analysis_predicts_the_lattices_that_stay_at_rest(kind, eta):
    rate, _ = lattice_dispersion.growth_rate(kind, eta)
    assert rate < 1e-6 or rate > 0.1, (kind, eta, rate)    # the cases are clear-cut
    rows, _ = lattice_stability.run(2, 16, "cubic", eta, 3000, 1e-8, 100, kind == "hex")
    seed = rows[0][2]
    largest = max(r[2] for r in rows)
    if rate < 1e-6:
        assert largest < 10.0 * seed, (kind, eta, rows[-1])
    else:
        assert largest > 100.0 * seed, (kind, eta, rows[-1])


def test_a_line_is_stable_at_every_smoothing():
    for eta in (1.0, 1.25, 1.5, 2.0):
        assert lattice_dispersion.growth_rate("line", eta)[0] < 1e-6


@pytest.mark.parametrize("hexagonal", [False, True], ids=["simple-cubic", "fcc"])
def test_3d_gas_default_keeps_a_lattice_at_rest_close_to_rest(hexagonal):
    """Method muscl's 3D gas default (Wendland C2 at eta 1.4, doc/theory.md section 15) on a
    periodic lattice at rest seeded with 1e-8 C: the analysis gives no growth on the simple
    cubic lattice and 5.7e-3 C/D on fcc, i.e. at most e^2.9 = 18x in 1000 steps of 0.5 D/C;
    the bound 1e-6 C leaves 5x more.  Kernel (47) at 1.3, the default before, grows at 0.14
    C/D on fcc (the seed reaches 7e-5 C within 200 steps on this box) and 1.6e-2 C/D on the
    simple cubic one (doc/validation.md section 5)."""
    rows, _ = lattice_stability.run(3, 6, "default", None, 1000, 1e-8, 100, hexagonal)
    assert rows[-1][0] == 1000
    assert max(r[2] for r in rows) < 1e-6
