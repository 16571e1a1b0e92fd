"""Planar strong shocks on lattices (examples/planar-shock, tools/planar_report.py,
tools/planar_compression.py; doc/validation.md section 18, doc/theory.md section 15).

A planar shock squeezes a lattice along the flow only. The particles' positions carry the
exact Rankine-Hugoniot compression, while the summed density reads a squeezed row whose
neighbours across have left the kernel's support. These tests assert the first (mass moves
with the particles), the closed form of the second (the sum over one row of spacing 1/c is
c I / h, I the line integral of the 2D kernel (47) through its centre, whose fixed point
with h = eta / sqrt(n) is n = (I c / eta)^2), and that the run's bias is the lattice's.
"""

import json
import math

import pytest

import planar_compression
from conftest import run_example


def run_planar(tmp_path, case, lattice, hold):
    done = run_example("planar-shock/in.planar", tmp_path, "case", case, "lattice", lattice,
                       "hold", hold)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return json.loads((tmp_path / f"planar_{case}_{lattice}_hold{hold}.json").read_text())


@pytest.mark.parametrize("lattice", ["sq", "hex", "sc", "fcc"])
def test_lattice_at_rest_sums_its_density(lattice):
    """Uncompressed, the fixed point is the lattice's density: within 0.2 % for kernel (47)
    in 2D, and within the Wendland C2 kernel's own bias of +0.7-1.4 % at eta 1.25-1.4 (pair
    doc) in 3D."""
    bias, ratio = planar_compression.summed_density(lattice, 1.0)
    bound = 0.002 if planar_compression.LATTICES[lattice] == 2 else 0.014
    assert abs(bias - 1.0) <= bound, bias
    assert ratio == pytest.approx(1.0, abs=1e-9)    # the lattices' symmetry


def test_one_row_sum_has_its_closed_form():
    """At c = 8 on the square lattice the support (2h = 0.53) misses the rows at 1: the fixed
    point is (I c / eta)^2 / c with I = 1.5 * 10 / (7 pi) (the line integral through the
    centre of kernel (47) in 2D at h = 1), to the quadrature error of the row's sum (its
    spacing 1/8 is half of h: well below 1 %)."""
    eta = planar_compression.DEFAULTS[2][1]
    line_integral = 1.5 * 10.0 / (7.0 * math.pi)
    c = 8.0
    bias, ratio = planar_compression.summed_density("sq", c)
    assert bias == pytest.approx((line_integral * c / eta) ** 2 / c, rel=0.01)
    assert ratio < 1e-6    # the support sees the row only


def test_planar_noh_keeps_the_compression_in_the_positions(tmp_path):
    """Noh on a square lattice held in rows: the particles' spacing gives the exact shocked
    density 4 to 2 % (the plateau's ends and the wall-heated centre are excluded by the
    report's margin; its scatter is the rest) and the shock is where the exact one is, to a
    column (a captured shock's centre); the summed density's mean is the lattice fixed
    point of tools/planar_compression.py at c = 4 to 2 % (the rows stay exactly square when
    held: the run's bias is the lattice's)."""
    m = run_planar(tmp_path, "noh", "sq", "yes")
    assert m["plateau_spacing"] == pytest.approx(1.0, abs=0.02), m
    assert abs(m["shock_offset"]) <= 1.0, m
    lattice_bias, _ = planar_compression.summed_density("sq", 4.0)
    assert m["plateau_summed"] == pytest.approx(lattice_bias, rel=0.02), m
