"""No silent bad input: input that used to run into nonsense (free flight, dt ~ 1e-104 s,
negative pressures, nothing moving, lost atoms) stops with a LAMMPS ERROR that names the
command, the value and the cause, or runs with a documented WARNING.

The cases run the lmp binary (the Python module truncates error messages to 100
characters) and check the first ERROR line, or the WARNING lines of a run that succeeds.
"""

import subprocess

import pytest

from conftest import LMP, REPO, SMALL_AIR_BOX as BOX, clean_environment

AIR = "pair_coeff * * parshikov-medin.materials gas-gamma1.4"


def lmp_output(text):
    done = subprocess.run([LMP, "-log", "none", "-nocite"], input=text + "\n", cwd=REPO,
                          capture_output=True, text=True, timeout=300, env=clean_environment())
    return done.returncode, done.stdout + done.stderr


def expect_error(text, *fragments):
    code, output = lmp_output(text)
    assert code == 1, f"exit code {code}:\n{output[-2000:]}"
    errors = [line for line in output.splitlines() if line.startswith("ERROR")]
    assert errors, output[-2000:]
    for fragment in fragments:
        assert fragment in errors[0], errors[0]


def expect_success(text):
    """Runs TEXT, which must succeed; returns its WARNING lines."""
    code, output = lmp_output(text)
    assert code == 0, f"exit code {code}:\n{output[-2000:]}"
    return [line for line in output.splitlines() if line.startswith("WARNING")]


def air_run(pair="", fix="", before_run="", run="run 0"):
    return BOX + f"""pair_style sph/riemann {pair}
{AIR}
fix integrate all sph/riemann {fix}
{before_run}
{run}"""


# 100 air particles on a 2d square lattice of 1 cm (m = rho dx^2, per unit thickness)
AIR_SQUARE = """
units si
dimension 2
atom_style sph/riemann
atom_modify map array
region box block 0 0.1 0 0.1 -0.005 0.005 units box
create_box 1 box
lattice sq 0.01 origin 0.5 0.5 0
create_atoms 1 box
set type 1 sph/rho 1.2
set type 1 sph/e 2e5
set type 1 mass 1.2e-4
"""


# ---------------------------------------------------------------- kernel dimension

@pytest.mark.parametrize("kernel,spread", [
    ("1d", "x = 0.005 to 0.035, y = 0.005 to 0.035, z = 0.005 to 0.035"),
    ("2d", "x = 0.005 to 0.035, y = 0.005 to 0.035, z = 0.005 to 0.035")])
def test_lower_dimensional_kernel_on_a_3d_lattice(kernel, spread):
    """m = rho dx^3 makes D = m/rho = dx^3 (1d) or dx^1.5 (2d): no particle would have a
    neighbour (and the neighbour bins of that cutoff overflow)."""
    where = "on one line along x, y or z" if kernel == "1d" else "in one coordinate plane"
    expect_error(air_run(pair=f"kernel {kernel}"),
                 f"with kernel {kernel} in a 3d simulation the particles must lie {where}",
                 f"spread over {spread}", f"does not match the diameter of a {kernel} kernel",
                 "use kernel 3d with m = rho dx^3")


def test_1d_kernel_on_a_2d_lattice():
    expect_error(AIR_SQUARE + f"pair_style sph/riemann kernel 1d\n{AIR}\n"
                 "fix integrate all sph/riemann\nrun 0",
                 "with kernel 1d in a 2d simulation the particles must lie on one line along x, y",
                 "spread over x = 0.005 to 0.095, y = 0.005 to 0.095", "use kernel 2d with m = rho dx^2")


def line_along_y(boundary):
    """20 air particles on a line along y (kernel 1d) in a box one spacing wide across it."""
    return f"""
units si
atom_style sph/riemann
boundary {boundary}
region box block -0.005 0.005 0 0.2 -0.005 0.005 units box
create_box 1 box
lattice sc 0.01 origin 0.5 0.5 0.5
create_atoms 1 box
set type 1 sph/rho 1.2
set type 1 sph/e 2e5
set type 1 mass 0.012
pair_style sph/riemann kernel 1d
{AIR}
fix integrate all sph/riemann
run 2"""


def test_kernel_1d_on_a_line_along_y_runs():
    assert expect_success(line_along_y("f p f")) == []


def test_kernel_1d_line_with_periodic_images_across_it():
    """The same line in a box periodic along x and z with the width of one spacing: each
    particle would meet its own images there (a 3D lattice seen by a 1D kernel)."""
    expect_error(line_along_y("p p p"),
                 "with kernel 1d the particles lie on a line, but the box is periodic along x "
                 "with length 0.01", "less than the kernel support 2h = 0.02",
                 "make x non-periodic (boundary f)")


def test_masses_that_do_not_match_the_spacing():
    """m = rho dx^3 / 1000: D = dx/10, no particle has a neighbour within 2h."""
    expect_error(air_run(before_run="set type 1 mass 1.2e-9"),
                 "none of the 64 particles has a neighbour within the kernel support",
                 "D = cbrt(m/rho) = 0.001)", "the masses do not match the particle spacing",
                 "kernel 3d needs m = rho dx^3")


def test_matching_kernels_run():
    assert expect_success(air_run(run="run 2")) == []
    assert expect_success(AIR_SQUARE + f"pair_style sph/riemann\n{AIR}\n"
                          "fix integrate all sph/riemann\nrun 2") == []


# ---------------------------------------------------------------- run styles

def test_run_style_respa_is_refused():
    expect_error(air_run(before_run="run_style respa 2 2"),
                 "Fix sph/riemann integrate: run_style respa is not supported",
                 "use run_style verlet")


def test_minimize_is_refused():
    expect_error(air_run(run="minimize 0 0 10 10"),
                 "Fix sph/riemann integrate: minimize is not supported", "unfix integrate")


# ---------------------------------------------------------------- fixes

def test_two_fixes_sph_riemann():
    expect_error(air_run(before_run="fix second all sph/riemann"),
                 "fixes integrate and second are both sph/riemann")


def test_fix_dt_reset_beside_adaptive_step():
    expect_error(air_run(before_run="fix step all dt/reset 1 NULL 1e-6 1e-4 units box"),
                 "Fix sph/riemann integrate sets the time step", "fix step (dt/reset)",
                 "adapt no")


def test_fix_dt_reset_with_adapt_no_runs():
    assert expect_success(air_run(fix="adapt no", before_run="timestep 1e-6\n"
                                  "fix step all dt/reset 1 NULL 1e-6 1e-4 units box",
                                  run="run 2")) == []


def test_empty_fix_group():
    text = BOX + f"""pair_style sph/riemann
{AIR}
group nobody id 1000
fix integrate nobody sph/riemann
run 0"""
    expect_error(text, "Fix sph/riemann integrate: its group 'nobody' has no atoms")


# ---------------------------------------------------------------- solver mean

def test_solver_mean_with_smoothing_1_warns():
    warnings = expect_success(air_run(pair="solver mean", run="run 2"))
    assert any("solver mean with smoothing 1: standard SPH needs smoothing > 1" in w
               for w in warnings), warnings
    assert expect_success(air_run(pair="solver mean smoothing 1.5", run="run 2")) == []


# ---------------------------------------------------------------- particle state

def test_negative_gas_energy_from_set():
    expect_error(air_run(before_run="set atom 5 sph/e -1e3"),
                 "atom 5 of ideal gas 'gas-gamma1.4' has internal energy E = -1000 < 0",
                 "an ideal gas needs E >= 0")


def data_file(tmp_path, lines, velocities=""):
    path = tmp_path / "state.data"
    path.write_text(f"""test

{len(lines)} atoms
1 atom types

0 0.04 xlo xhi
0 0.01 ylo yhi
0 0.01 zlo zhi

Atoms # sph/riemann

""" + "\n".join(lines) + "\n" + velocities)
    return path


def four_particles(e3=2e5):
    return [f"{i} 1 1.2 {e3 if i == 3 else 2e5} 1.2e-6 {0.01 * i - 0.005} 0.005 0.005"
            for i in range(1, 5)]


def data_run(path):
    return f"""units si
atom_style sph/riemann
atom_modify map array
boundary p p p
read_data {path}
pair_style sph/riemann
{AIR}
fix integrate all sph/riemann
run 0"""


def test_negative_gas_energy_from_data_file(tmp_path):
    expect_error(data_run(data_file(tmp_path, four_particles(e3=-5.0))),
                 "atom 3 of ideal gas 'gas-gamma1.4' has internal energy E = -5 < 0")


def test_absurd_density():
    expect_error(air_run(before_run="set atom 7 sph/rho 1e300"),
                 "atom 7 has density 1e+300", "times smaller than the distance 0.01",
                 "the density does not match the particle spacing")


def test_non_finite_velocity():
    expect_error(air_run(before_run="variable vy atom (id==2)*1e308*10\n"
                                    "velocity all set 0 v_vy 0"),
                 "atom 2 has velocity (0 inf 0), not a finite number")


def test_gas_energy_going_negative_during_the_run(tmp_path):
    """Heat conduction far above its stable beta_heat makes the temperatures oscillate: the
    hot particle's energy goes negative in the first step, which stops the run there."""
    materials = tmp_path / "conductive.materials"
    materials.write_text("# UNITS: si\nconductive-gas ideal_gas gamma 1.4 cv 718 lambda 1e6\n")
    expect_error(BOX + f"""set type 1 sph/e 2e3
set atom 22 sph/e 2e5
pair_style sph/riemann heat contact
pair_coeff * * {materials} conductive-gas
fix integrate all sph/riemann beta_heat 1
run 20""", "atom 22 of ideal gas 'conductive-gas' has internal energy E = ", "< 0 at step 1",
                 "its pressure (gamma - 1) rho E = ", "would be negative",
                 "lower beta, now 0.5, or beta_heat, now 1")    # the 3D gas default


def test_standard_sph_negative_energy_is_a_warning(tmp_path):
    """The AV baseline (solver mean) drives one particle at the blast wave's contact below
    E = 0 at its first step and recovers: a warning, not an error (doc/fix_sph_riemann.md)."""
    from conftest import run_example
    done = run_example("blast/in.blast", tmp_path, "method", "paper", "solver", "mean",
                       "smoothing", "1.5")
    assert done.returncode == 0, done.stdout[-3000:]
    warnings = [line for line in done.stdout.splitlines() if line.startswith("WARNING")]
    assert any("internal energy E = " in w and "standard SPH (solver mean) overshoots" in w
               for w in warnings), warnings
