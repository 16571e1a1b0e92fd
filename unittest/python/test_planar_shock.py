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

import numpy as np
import pytest

import planar_compression
from conftest import run_example


def run_planar(tmp_path, case, lattice, hold, extra=""):
    done = run_example("planar-shock/in.planar", tmp_path, "case", case, "lattice", lattice,
                       "hold", hold, "extra", extra)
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
    """Noh on a square lattice held in rows, with the kernel following the mean spacing
    (spacing mean: the 3D default, and the 2D one before spacing sparsest): the particles'
    spacing gives the exact shocked density 4 to 2 % (the plateau's ends and the wall-heated
    centre are excluded by the report's margin; its scatter is the rest) and the shock is
    where the exact one is, to a column (a captured shock's centre); the summed density's
    mean is the lattice fixed point of tools/planar_compression.py at c = 4 to 2 % (the rows
    stay exactly square when held: the run's bias is the lattice's)."""
    m = run_planar(tmp_path, "noh", "sq", "yes", "spacing mean")
    assert m["plateau_spacing"] == pytest.approx(1.0, abs=0.02), m
    assert abs(m["shock_offset"]) <= 1.0, m
    lattice_bias, _ = planar_compression.summed_density("sq", 4.0)
    assert m["plateau_summed"] == pytest.approx(lattice_bias, rel=0.02), m


# spacing sparsest (core/kernel_sampling.h): the kernel follows the sparsest spacing where the
# neighbours' second moment says the support misses a direction

def test_spacing_sparsest_reads_the_shocked_density(tmp_path):
    """With spacing sparsest the held square lattice's Noh plateau reads the exact density 4
    to 2 % (the rule stops enlarging where the moment ratio has risen to 0.7, where the
    lattice sum is within 1-3 %: tools/planar_compression.py), the spacing still the exact
    compression, and the shock in place to a column."""
    done = run_example("planar-shock/in.planar", tmp_path, "case", "noh", "lattice", "sq",
                       "extra", "spacing sparsest")
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    m = json.loads((tmp_path / "planar_noh_sq_holdyes.json").read_text())
    assert m["plateau_summed"] == pytest.approx(1.0, abs=0.02), m
    assert m["plateau_spacing"] == pytest.approx(1.0, abs=0.02), m
    assert abs(m["shock_offset"]) <= 1.0, m


PLANAR_NOH = """
units lj
atom_style sph/riemann
atom_modify map array
dimension 2
boundary s p p
lattice sq 1.0
region box block -60 61 0 4 -0.1 0.1 units box
create_box 1 box
create_atoms 1 box
region right block 0.25 EDGE EDGE EDGE EDGE EDGE units box
group right region right
group left subtract all right
set group all mass 1.0
set group all sph/rho 1.0
set group all sph/e 1.0e-6
velocity left set 1.0 0 0 units box
velocity right set -1.0 0 0 units box
pair_style sph/riemann kernel 2d spacing sparsest
pair_coeff * * lammps-shock2d.materials shock2d-monatomic
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
fix integrate all sph/riemann
fix hold all setforce NULL 0.0 0.0
compute sampling all sph/riemann/atom
thermo_style custom step time ke pe
"""


def test_spacing_sparsest_restarts_and_runs_in_parts(tmp_path):
    """Each particle's factor lives with the atom (the pair's fix STORE/ATOM): run 100,
    write_restart, run 100 is read_restart, the commands given again, run 100; and run 100,
    run 100 is run 200 (the second run's setup does not advance the factors). The flow did
    enlarge kernels (else this would hold trivially): behind the shocks a reaches >= 1.2."""
    from conftest import commands, new_lammps
    from test_parallel_restart import assert_same_state, state
    restart = tmp_path / "planar.restart"
    a = new_lammps()
    commands(a, PLANAR_NOH)
    a.command("run 100")
    a.command(f"write_restart {restart}")
    a.command("run 100")
    uninterrupted = state(a)
    a.command("run 0")
    assert np.max(np.array(a.numpy.extract_compute("sampling", 1, 2))[:, 3]) >= 1.2
    a.close()

    b = new_lammps()
    b.command(f"read_restart {restart}")
    for line in PLANAR_NOH.splitlines():
        if line.startswith(("pair_", "neigh", "fix ")):
            b.command(line)
    b.command("run 100")
    assert_same_state(uninterrupted, state(b))
    b.close()

    parts = new_lammps()
    commands(parts, PLANAR_NOH)
    parts.command("run 100")
    parts.command("run 100")
    assert_same_state(uninterrupted, state(parts))
    parts.close()


def test_spacing_sparsest_one_and_two_ranks_agree(tmp_path):
    """The factors of the ghosts come by the pair's forward communication and the sampling
    sums of ghost pairs by its reverse one: 1 and 2 ranks agree to round-off (1e-10 relative
    over 200 steps, test_parallel_restart.py), and the run did split the particles."""
    from conftest import one_and_two_ranks
    text = PLANAR_NOH + """
fix initial all store/state 0 x y
run 200
write_dump all custom {out} x y vx c_sampling[4] f_initial[1] f_initial[2] proc modify sort id format float %.17g
"""
    columns = ("x", "y", "vx", "c_sampling[4]", "f_initial[1]", "f_initial[2]", "proc")
    one, two = one_and_two_ranks(text, tmp_path, columns,
                                 order=lambda c: np.lexsort((np.round(c["f_initial[2]"], 6),
                                                             np.round(c["f_initial[1]"], 6))))
    scale = np.abs(one[:4]).max(axis=1, keepdims=True)
    assert np.all(np.abs(one[:4] - two[:4]) <= 1e-10 * scale + 1e-300)
    assert set(two[-1]) == {0, 1}
    assert one[3].max() >= 1.2    # kernels were enlarged


def test_spacing_sparsest_factors_round_trip_through_data_files(tmp_path):
    """write_data writes each enlarged factor in the tail of its Atoms line (after A, or 0 where
    there is none) and read_data gives it back to the particle, bit for bit."""
    from conftest import commands, new_lammps
    data = tmp_path / "planar.data"

    def factors(lmp):
        lmp.command("run 0")
        values = np.array(lmp.numpy.extract_compute("sampling", 1, 2))[:, 3]
        ids = np.array(lmp.numpy.extract_atom("id")[:lmp.extract_global("nlocal")])
        return values[np.argsort(ids)]

    a = new_lammps()
    commands(a, PLANAR_NOH)
    a.command("run 100")
    before = factors(a)
    a.command(f"write_data {data}")
    a.close()
    assert before.max() >= 1.2
    # 11 fields (id type rho esph mass x y z and the image flags), '#', the style, 9 values
    assert any(len(line.split()) == 22 for line in data.read_text().splitlines()
               if "# sph/riemann" in line)

    b = new_lammps()
    for line in PLANAR_NOH.splitlines():
        if line.startswith(("units", "atom_style", "atom_modify", "dimension", "boundary")):
            b.command(line)
    b.command(f"read_data {data}")
    for line in PLANAR_NOH.splitlines():
        if line.startswith(("pair_", "neigh", "fix ", "compute")):
            b.command(line)
    np.testing.assert_array_equal(factors(b), before)
    b.close()
