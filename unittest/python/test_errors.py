"""Bad input gives a clear LAMMPS error that names the command and the value.

Each case runs the lmp binary (the Python module truncates error messages
to 100 characters) and checks that it exits with a LAMMPS ERROR line that
contains the expected pieces, not a crash or a hang.
"""

import subprocess

import pytest

from conftest import LMP, REPO, SMALL_AIR_BOX as BOX, clean_environment, gas_box_commands


def expect_error(text, *fragments):
    done = subprocess.run([LMP, "-log", "none", "-nocite"], input=text + "\n", cwd=REPO,
                          capture_output=True, text=True, timeout=300,
                          env=clean_environment())
    output = done.stdout + done.stderr
    assert done.returncode == 1, f"exit code {done.returncode}:\n{output[-2000:]}"
    errors = [line for line in output.splitlines() if line.startswith("ERROR")]
    assert errors, output[-2000:]
    for fragment in fragments:
        assert fragment in errors[0], errors[0]


def expect_run_error(pair_options, material, fix_options, *fragments):
    """The small air box with pair_style sph/riemann PAIR_OPTIONS on MATERIAL, fix
    sph/riemann FIX_OPTIONS and run 0 stops with an ERROR containing FRAGMENTS."""
    expect_error(BOX + f"""pair_style sph/riemann {pair_options}
pair_coeff * * parshikov-medin.materials {material}
fix integrate all sph/riemann {fix_options}
run 0""", *fragments)


def test_pair_needs_atom_style():
    expect_error("""
units si
atom_style atomic
region box block 0 1 0 1 0 1
create_box 1 box
pair_style sph/riemann
""" + "pair_coeff * * parshikov-medin.materials gas-gamma1.4\nmass 1 1\ncreate_atoms 1 single 0.5 0.5 0.5\nrun 0",
                 "requires atom_style sph/riemann")


def test_fix_needs_atom_style():
    expect_error("""
units si
atom_style atomic
region box block 0 1 0 1 0 1
create_box 1 box
fix integrate all sph/riemann
""", "Fix sph/riemann requires atom_style sph/riemann")


def test_unknown_material():
    expect_error(BOX + "pair_style sph/riemann\npair_coeff * * parshikov-medin.materials unobtainium",
                 "material 'unobtainium'", "atom type 1", "gas-gamma3")


def test_missing_materials_file():
    expect_error(BOX + "pair_style sph/riemann\npair_coeff * * no-such-file.materials gas",
                 "cannot open materials file no-such-file.materials")


def test_malformed_materials_file_names_the_line(tmp_path):
    """The error names the file and the line."""
    bad = tmp_path / "bad.materials"
    bad.write_text("# UNITS: si\ngas ideal_gas gamma 1.4\nsteel linear rho0 7900\n")
    expect_error(BOX + f"pair_style sph/riemann\npair_coeff * * {bad} gas",
                 "line 3", "lacks required key 'K'")


def test_units_of_materials_file_must_match(tmp_path):
    expect_error(BOX + "pair_style sph/riemann\npair_coeff * * lammps-shock2d.materials shock2d-gas",
                 "lammps-shock2d.materials requires lj units but si units are in use")


def test_wrong_number_of_material_names():
    expect_error(BOX + "pair_style sph/riemann\npair_coeff * * parshikov-medin.materials gas-gamma3 rubber",
                 "1 material names")


@pytest.mark.parametrize("what,value,message", [
    ("mass", "0.0", "mass 0"),
    ("mass", "-1.0", "mass -1"),
    ("rho", "0.0", "density 0"),
    ("rho", "-2.0", "density -2"),
])
def test_bad_mass_or_density_in_data_file(tmp_path, what, value, message):
    mass, rho = ("1.0", "1.2")
    if what == "mass":
        mass = value
    else:
        rho = value
    data = tmp_path / "bad.data"
    data.write_text(f"""test

2 atoms
1 atom types

0 1 xlo xhi
0 1 ylo yhi
0 1 zlo zhi

Atoms # sph/riemann

1 1 1.2 2e5 1.0 0.25 0.5 0.5
2 1 {rho} 2e5 {mass} 0.75 0.5 0.5
""")
    expect_error(f"units si\natom_style sph/riemann\nread_data {data}", "Atoms section", "atom 2", message)


def test_created_atoms_without_mass():
    expect_error("""
units si
atom_style sph/riemann
region box block 0 0.04 0 0.04 0 0.04 units box
create_box 1 box
lattice sc 0.01 origin 0.5 0.5 0.5
create_atoms 1 box
set type 1 sph/rho 1.2
pair_style sph/riemann
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann
run 0
""", "has mass 0")


def test_missing_pair_coeff():
    expect_error(BOX + "pair_style sph/riemann\nfix integrate all sph/riemann\nrun 0",
                 "pair coeffs are not set")


@pytest.mark.parametrize("style,message", [
    ("sph/riemann kernel 4d", "kernel must be 1d, 2d or 3d, not '4d'"),
    ("sph/riemann kernel_shape gauss", "kernel_shape must be cubic or wendland, not 'gauss'"),
    ("sph/riemann solver hllc", "solver must be acoustic, exact, mean or twoshock, not 'hllc'"),
    ("sph/riemann growth 0.5", "growth must be >= 1, not 0.5"),
    ("sph/riemann continuity sideways", "continuity must be contact or mean, not 'sideways'"),
    ("sph/riemann continuity_factor -1", "continuity factor must be > 0, not -1"),
    ("sph/riemann smoothing 9", "smoothing must be in [0.5, 3], not 9"),
    ("sph/riemann artificial_stress 2", "artificial_stress must be in [0, 1], not 2"),
    ("sph/riemann bogus 1", "unknown keyword 'bogus'"),
    ("sph/riemann kernel", "pair_style sph/riemann kernel"),
])
def test_bad_pair_style_arguments(style, message):
    expect_error(BOX + f"pair_style {style}", message)


@pytest.mark.parametrize("args,message", [
    ("beta 0", "beta must be in (0, 1], not 0"),
    ("beta 1.5", "beta must be in (0, 1], not 1.5"),
    ("beta -0.1", "beta must be in (0, 1], not -0.1"),
    ("scheme rk4", "scheme must be euler or kdk, not 'rk4'"),
    ("energy total", "energy must be conservative or paper, not 'total'"),
    ("dtmax 0", "dtmax must be > 0, not 0"),
    ("adapt maybe", "'maybe'"),
    ("colour red", "unknown keyword 'colour'"),
])
def test_bad_fix_arguments(args, message):
    expect_error(BOX + f"fix integrate all sph/riemann {args}", message)


def test_pair_requires_the_fix():
    expect_error(BOX + "pair_style sph/riemann\npair_coeff * * parshikov-medin.materials gas-gamma1.4\nrun 0",
                 "requires fix sph/riemann")


@pytest.mark.parametrize("method", ["muscl", "paper"])
def test_two_particles_at_the_same_position(method):
    """Method muscl's gradient pass finds them (the pair loop walks the pairs it kept),
    method paper's pair loop."""
    expect_error(BOX + f"""
create_atoms 1 single 0.005 0.005 0.005 units box
set atom 65 sph/rho 1.2
set atom 65 sph/e 2e5
set atom 65 mass 1.2e-6
pair_style sph/riemann method {method}
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann
run 0
""", "atoms", "65", "same position")


def test_blow_up_is_reported_with_atom_and_step():
    """A time step far beyond (B.17) compresses a particle to negative density:
    the run stops with the atom ID and the step instead of carrying NaNs."""
    expect_error(gas_box_commands(speed=50.0, extra_pair="method paper") + """
unfix integrate
fix integrate all sph/riemann adapt no
timestep 1.0e-3
run 10
""", "Fix sph/riemann: atom", "at step", "unstable")


FREE_EXPANSION = """
units si
atom_style sph/riemann
boundary s m m
region box block 0 0.05 -0.0005 0.0005 -0.0005 0.0005 units box
create_box 1 box
lattice sc 0.001 origin 0.5 0.5 0.5
create_atoms 1 box
set type 1 sph/rho 1.2
set type 1 sph/e 2e5
set type 1 mass 1.2e-3
pair_style sph/riemann kernel 1d method paper
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann
"""


def test_cutoff_past_what_lammps_can_bin_is_reported():
    """Free expansion into vacuum: the edge particles grow without bound and the neighbour
    cutoff is enlarged with them (core/neighbour_reach.h) until LAMMPS could no longer bin it
    (a bin over 100 times the box's length across a box one spacing wide): the pair says so
    and names the axis, instead of LAMMPS's 'box size << cutoff'. The boundaries across the
    line are shrink-wrapped with a minimum (m), which the pair style does not widen (fixed
    ones it widens to the reach: test_neighbour_list.py)."""
    expect_error(FREE_EXPANSION + "run 2000\n", "need a neighbour cutoff of",
                 "more than 200 times the box's length along y (0.001", "widen the box along y")


def test_cutoff_is_not_enlarged_under_other_neighbour_lists():
    """The cutoff is enlarged within a run by re-initialising LAMMPS's neighbour lists with
    this pair's request alone; with another style's list (here compute rdf) in the run that
    would drop it, so the run stops and names the remedies."""
    expect_error(FREE_EXPANSION + "compute g all rdf 10\nrun 2000\n",
                 "cannot be enlarged within a run while other styles hold neighbour lists",
                 "run N every M NULL sizes it again every M steps", "raise pair_style growth")


def test_viscosity_only_with_solver_mean():
    expect_error(BOX + "pair_style sph/riemann solver exact viscosity 20 0.5",
                 "viscosity applies to solver mean only")


def test_negative_viscosity():
    expect_error(BOX + "pair_style sph/riemann solver mean viscosity -1 0.5",
                 "viscosity coefficients must be >= 0, not -1 0.5")


def test_exact_solver_needs_ideal_gas():
    expect_run_error("solver exact", "rubber", "",
                     "solver exact needs ideal_gas materials", "rubber")


def test_limited_dissipation_belongs_to_liquids_under_method_paper():
    # the low-dissipation contact (Zhang, Hu & Adams 2017) of weakly compressible liquids: a
    # gas's shock tube oscillates with it, method muscl reconstructs instead, solids' contacts
    # are those of (23)-(28)
    expect_run_error("method paper dissipation limited", "gas-gamma1.4", "",
                     "dissipation limited is the low-dissipation contact of weakly compressible "
                     "liquids", "atom type 1 is the ideal gas 'gas-gamma1.4'")
    expect_run_error("method muscl dissipation limited", "aluminium-fluid", "",
                     "dissipation limited applies to method paper's contacts")
    expect_run_error("dissipation limited", "aluminium-elastic", "",
                     "dissipation limited applies to method paper's contacts")
    expect_error(BOX + "pair_style sph/riemann dissipation low",
                 "dissipation must be full or limited, not 'low'")


def test_heat_without_thermal_parameters():
    expect_run_error("heat contact", "gas-gamma1.4", "",
                     "heat contact needs cv and lambda", "gas-gamma1.4")


def test_negative_conductivity_in_materials_file(tmp_path):
    bad = tmp_path / "bad.materials"
    bad.write_text("# UNITS: si\nrock none cv 800 lambda -2\n")
    expect_error(BOX + f"pair_style sph/riemann mechanics no heat cleary\npair_coeff * * {bad} rock",
                 "line 2", "lambda = -2", "must be > 0")


def test_negative_heat_capacity_in_materials_file(tmp_path):
    bad = tmp_path / "bad.materials"
    bad.write_text("# UNITS: si\nrock none cv -800 lambda 2\n")
    expect_error(BOX + f"pair_style sph/riemann mechanics no heat cleary\npair_coeff * * {bad} rock",
                 "line 2", "cv = -800", "must be > 0")


def test_mechanics_off_needs_a_heat_model():
    expect_error(BOX + "pair_style sph/riemann mechanics no", "nothing to compute")


def test_material_without_eos_needs_mechanics_off():
    expect_run_error("heat cleary", "aluminium", "", "has no equation of state", "mechanics no")


def test_bad_heat_keyword():
    expect_error(BOX + "pair_style sph/riemann heat fourier",
                 "heat must be none, cleary or contact, not 'fourier'")


def test_bad_beta_heat():
    expect_error(BOX + "fix integrate all sph/riemann beta_heat 2", "beta_heat must be in (0, 1], not 2")


def test_from_temperature_needs_heat_capacity():
    expect_run_error("", "gas-gamma1.4", "from_temperature yes",
                     "from_temperature needs cv", "gas-gamma1.4")


def test_strength_needs_the_acoustic_solver():
    expect_run_error("solver mean", "aluminium-elastic", "", "strength (G) need solver acoustic")


def test_solid_muscl_needs_the_acoustic_solver():
    # method muscl dissipates in solids by the acoustic breakup (23)-(24) only
    expect_run_error("method muscl solver twoshock", "aluminium-elastic", "",
                     "solver acoustic, not twoshock")


def test_artificial_stress_belongs_to_solids_under_method_muscl():
    # the tensile instability is one of solids; the paper's solid scheme has no such term
    expect_run_error("artificial_stress 0.3", "gas-gamma1.4", "",
                     "artificial_stress 0.3 applies to materials with a shear modulus")
    expect_run_error("method paper artificial_stress 0.3", "aluminium-elastic", "",
                     "artificial_stress 0.3 applies to method muscl")


def test_continuity_contact_belongs_to_liquids_under_method_muscl():
    # method muscl sums a gas's density and integrates a solid's by -rho div v; a liquid's
    # follows (14) with the reconstructed contact velocity
    expect_run_error("method muscl continuity contact", "gas-gamma1.4", "",
                     "method muscl for gases uses the continuity form (6)")
    expect_run_error("method muscl continuity contact", "aluminium-elastic", "",
                     "method muscl for solids uses the continuity form (6)")


def test_volume_entropy_belongs_to_gases_under_method_muscl():
    # the entropy weights of the summed density (core/volume_weights.h) enter the volumes whose
    # changes work volume shares the work by
    expect_run_error("method paper volume entropy", "gas-gamma1.4", "",
                     "volume entropy belongs to method muscl")
    expect_run_error("work contact volume entropy", "gas-gamma1.4", "",
                     "volume entropy weights the volumes")
    expect_run_error("volume entropy", "aluminium-elastic", "", "a shear modulus")
    expect_error(BOX + "pair_style sph/riemann volume mass",
                 "volume must be number or entropy, not 'mass'")


def test_spacing_sparsest_belongs_to_summed_gas_densities_in_2d_and_3d():
    # spacing sparsest enlarges the kernel of the summed density where its support misses a
    # direction (core/kernel_sampling.h): a 1d kernel has one direction, method paper and the
    # solids integrate their densities
    expect_run_error("spacing sparsest kernel 1d", "gas-gamma1.4", "", "spacing sparsest",
                     "the kernel is 1d")
    expect_run_error("spacing sparsest", "aluminium-elastic", "", "spacing sparsest",
                     "not an ideal gas")
    expect_run_error("method paper spacing sparsest", "gas-gamma1.4", "",
                     "spacing sparsest belongs to method muscl")
    expect_error(BOX + "pair_style sph/riemann spacing widest",
                 "spacing must be mean or sparsest, not 'widest'")


def test_work_belongs_to_fluids_under_method_muscl():
    # work volume shares a pair's work by the summed density's volume changes: method paper
    # integrates (14) instead, and solids take method muscl's solid path
    expect_run_error("method paper work volume", "gas-gamma1.4", "",
                     "work volume belongs to method muscl")
    expect_run_error("work contact", "aluminium-elastic", "", "work contact applies to fluid")
    # method muscl integrates a liquid's density by (14): no summed density whose volumes
    # work volume or volume entropy could use
    expect_run_error("work volume", "aluminium-fluid", "",
                     "work volume shares a pair's work by the volume changes of the summed "
                     "density", "here a material is not an ideal gas")
    expect_run_error("volume entropy", "aluminium-fluid", "", "volume entropy weights the volumes")
    expect_error(BOX + "pair_style sph/riemann work godunov",
                 "work must be contact or volume, not 'godunov'")


def test_yield_stress_without_shear_modulus(tmp_path):
    bad = tmp_path / "bad.materials"
    bad.write_text("# UNITS: si\nal linear rho0 2700 K 73e9 Y0 3e8\n")
    expect_error(BOX + f"pair_style sph/riemann\npair_coeff * * {bad} al", "line 2",
                 "yield stress Y0 but no shear modulus G")


def test_non_positive_yield_stress(tmp_path):
    bad = tmp_path / "bad.materials"
    bad.write_text("# UNITS: si\nal linear rho0 2700 K 73e9 G 23e9 Y0 0\n")
    expect_error(BOX + f"pair_style sph/riemann\npair_coeff * * {bad} al", "line 2", "Y0 = 0",
                 "must be > 0")


def test_negative_shear_modulus(tmp_path):
    bad = tmp_path / "bad.materials"
    bad.write_text("# UNITS: si\nal linear rho0 2700 K 73e9 G -23e9\n")
    expect_error(BOX + f"pair_style sph/riemann\npair_coeff * * {bad} al", "line 2", "G = -23e9",
                 "must be > 0")


def test_initial_stress_must_be_deviatoric():
    expect_error(BOX + """variable a atom 1e8
variable z atom 0
pair_style sph/riemann
pair_coeff * * parshikov-medin.materials aluminium-elastic
fix integrate all sph/riemann stress v_a v_a v_a v_z v_z v_z
run 0""", "not deviatoric")


def test_initial_stress_needs_strength():
    expect_error(BOX + """variable a atom 1e8
variable b atom -1e8
variable z atom 0
pair_style sph/riemann
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann stress v_a v_b v_z v_z v_z v_z
run 0""", "cannot carry a deviatoric stress")


def test_initial_stress_variable_missing():
    expect_run_error("", "aluminium-elastic", "stress v_a v_b v_c v_d v_e v_f",
                     "stress variable a does not exist")


def test_initial_stress_needs_variables():
    expect_error(BOX + "fix integrate all sph/riemann stress 1 2 3 4 5 6",
                 "six atom-style variables v_NAME, not '1'")


def test_bad_interface_keyword():
    expect_error(BOX + "pair_style sph/riemann interface glued",
                 "interface must be bonded or slip, not 'glued'")


def test_interface_pair_of_one_material():
    expect_error(BOX + "pair_style sph/riemann interface/pair steel-cube steel-cube slip",
                 "interface/pair steel-cube steel-cube", "always bonded to itself")


def test_interface_pair_bad_mode():
    expect_error(BOX + "pair_style sph/riemann interface/pair steel-cube steel-plate glued",
                 "interface/pair must be bonded or slip, not 'glued'")


def test_interface_pair_unknown_material():
    expect_run_error("interface/pair steel-cube unobtainium slip", "steel-cube", "",
                     "interface/pair names material 'unobtainium'", "parshikov-medin.materials")


def test_interface_pair_missing_arguments():
    expect_error(BOX + "pair_style sph/riemann interface/pair steel-cube steel-plate",
                 "Illegal pair_style sph/riemann interface/pair command: missing argument")


def test_plane_stress_needs_2d():
    expect_run_error("plane stress", "aluminium-elastic", "", "plane stress needs a 2d simulation")


def test_plane_stress_needs_strength_materials():
    expect_error("""
units si
dimension 2
atom_style sph/riemann
region box block 0 0.04 0 0.04 -0.5 0.5 units box
create_box 1 box
lattice sq 0.01 origin 0.5 0.5 0.0
create_atoms 1 box
set type 1 sph/rho 2700
set type 1 sph/e 0
set type 1 mass 0.27
pair_style sph/riemann plane stress
pair_coeff * * parshikov-medin.materials aluminium-linear
fix integrate all sph/riemann
run 0""", "plane stress needs a shear modulus G", "aluminium-linear")


def test_bad_plane_keyword():
    expect_error(BOX + "pair_style sph/riemann plane strange",
                 "plane must be strain or stress, not 'strange'")


@pytest.mark.parametrize("pair_options, material", [
    ("solver mean transport contact", "gas-gamma1.4"),
    ("continuity mean transport contact", "gas-gamma1.4"),
    ("transport contact", "aluminium-elastic")])
def test_transport_contact_needs_a_contact_solver_and_fluids(pair_options, material):
    expect_run_error(pair_options, material, "",
                     "transport contact needs solver acoustic or exact")


def test_bad_transport_keyword():
    expect_error(BOX + "pair_style sph/riemann transport fast",
                 "transport must be particle or contact, not 'fast'")


def test_gradient_correction_needs_fluids():
    expect_run_error("method paper correction gradient", "aluminium-elastic", "",
                     "correction gradient is implemented for fluids")


def test_bad_correction_keyword():
    expect_error(BOX + "pair_style sph/riemann correction full",
                 "correction must be none or gradient, not 'full'")


def test_fix_move_needs_a_fixed_step():
    # fix move cannot follow the adaptive step (it would stop with "Resetting timestep size
    # is not allowed with fix move" at the first step): the fix says what to do instead
    expect_error(BOX + """pair_style sph/riemann
pair_coeff * * parshikov-medin.materials gas-gamma1.4
group one id 1
group rest subtract all one
fix integrate rest sph/riemann
fix push one move linear 1.0 0.0 0.0 units box
run 0""", "fix push (move) cannot follow", "adapt no")


# the small box with half its particles of type 2, as water
TWO_TYPE_BOX = BOX.replace("create_box 1 box", "create_box 2 box") + """
set type 1 sph/rho 1000
set type 1 mass 1e-3
set type 1 sph/e 0
set group all type/fraction 2 0.5 7
fix integrate all sph/riemann
"""


@pytest.mark.parametrize("types,fragment", [
    ("3", "wall 3: not a range of the atom types 1-2"),
    ("0", "wall 0: not a range of the atom types 1-2"),
    ("2*1", "wall 2*1: not a range of the atom types 1-2"),
    ("x", "wall x: not a range of the atom types 1-2"),
    ("*", "wall * makes every atom type a wall"),
])
def test_wall_types_must_leave_a_fluid(types, fragment):
    expect_error(TWO_TYPE_BOX + f"""pair_style sph/riemann wall {types}
pair_coeff * * liquids.materials water-c20 water-c20
run 0""", fragment)


def test_wall_needs_one_gravity():
    expect_error(TWO_TYPE_BOX + """pair_style sph/riemann wall 2
pair_coeff * * liquids.materials water-c20 water-c20
fix g1 all gravity 9.81 vector 0 0 -1
fix g2 all gravity 1.0 vector 1 0 0
run 0""", "wall 2 takes the fluid's acceleration from its fix gravity; there are 2")


# a fluid's walls (pressure extrapolated) and a solid's (mirrors, examples/solid-wall)
@pytest.mark.parametrize("materials", ["liquids.materials water-c20 water-c20",
                                       "parshikov-medin.materials aluminium-elastic "
                                       "aluminium-elastic"])
def test_wall_particles_stay_outside_the_fix_group(materials):
    expect_error(TWO_TYPE_BOX + f"""pair_style sph/riemann wall 2
pair_coeff * * {materials}
run 0""", "of wall type 2 (pair_style sph/riemann wall) is in its group 'all'")
