"""Elastic-perfectly-plastic solids: contact stresses (23)-(28) in the pair loop,
stress rate (A.4), rotation (A.6)/(A.8) and the von Mises return (A.9)-(A.10).

Bounds and why (examples/solid-bar: two aluminium bars colliding at -/+ v,
uniaxial strain, 400 particles of 0.25 mm, t = 5 us):
- elastic (v = 1 m/s): the front runs at C^l = sqrt((K + 4G/3)/rho) = 6196 m/s
  within one particle spacing over 5 us (50 m/s; the fluid speed sqrt(K/rho) is
  5200 m/s), and the plateau S_xx = -(4/3) G U/C^l (uniaxial strain, acoustic
  impedance relation) within 0.1 %;
- elastic-plastic (v = 100 m/s, Y0 = 0.3 GPa): sqrt(3/2 S:S) <= Y0 everywhere to
  round-off, the plastic plateau is on the yield surface, |S_xx| = 2 Y0/3 (to 1 %
  near the collision point, whose start-up unloads it slightly); the
  elastic precursor at C^l and the plastic wave at sqrt(K/rho) within 3 spacings;
  the precursor carries U_HEL = C^l Y0/(2G) (its median between the fronts to 5 %:
  both fronts are smeared over a few of its ~14 particles).
- a closed periodic 3D box of elastic aluminium with random velocities conserves
  momentum and energy to round-off; 1 and 2 MPI ranks agree to round-off (the
  deviatoric stress goes to ghosts, its rates come back).
"""


import numpy as np
import pytest

import sod_report
from conftest import (commands, gas_box_commands, new_lammps, one_and_two_ranks, per_atom,
                      run_example, run_lmp, totals)

K, G, RHO, Y0 = 73e9, 23e9, 2700.0, 0.3e9
C_L = np.sqrt((K + 4.0 * G / 3.0) / RHO)
C_B = np.sqrt(K / RHO)
T_END, DX = 5e-6, 0.1 / 400


def run_bar(tmp_path, v, mat, method="paper", tend=T_END):
    done = run_example("solid-bar/in.bar", tmp_path, "v", v, "mat", mat, "method", method,
                       "tend", tend)
    assert done.returncode == 0, done.stdout[-3000:]
    _, _, cols = sod_report.read_last_snapshot(tmp_path / f"bar_{mat}_v{v}.dump")
    order = np.argsort(cols["x"])
    return {k: np.asarray(v_)[order] for k, v_ in cols.items()}


def elastic_front(c):
    x, u = c["x"], c["vx"]
    right = x > 0.05
    return x[right][u[right] > -0.5].max()


@pytest.mark.parametrize("method", ["paper", "muscl"])
def test_elastic_wave_speed_and_stress(tmp_path, method):
    """Method muscl's fronts start ~1.45 spacings late (its central gradient spreads
    the initial velocity step; 1.47 at t/2, 1.45 at t: the offset does not grow): its
    front speed is measured between t/2 and t, to one spacing over t/2."""
    c = run_bar(tmp_path, 1, "aluminium-elastic", method)
    x, sxx = c["x"], c["c_s[1]"]
    front = elastic_front(c)
    if method == "paper":
        assert abs((front - 0.05) / T_END - C_L) < DX / T_END
    else:
        half = tmp_path / "half"
        half.mkdir()
        front_half = elastic_front(run_bar(half, 1, "aluminium-elastic", method, 0.5 * T_END))
        assert abs((front - front_half) / (0.5 * T_END) - C_L) < DX / (0.5 * T_END)
    plateau = sxx[np.abs(x - 0.05) < 0.01]
    np.testing.assert_allclose(plateau, -4.0 / 3.0 * G * 1.0 / C_L, rtol=1e-3)


def test_elastic_plastic_waves_and_yield(tmp_path):
    """The paper's scheme (its Fig. 4 case); method muscl rings behind the plastic
    front and unloads the plateau to 0.95 of the yield stress (doc/validation.md
    section 8)."""
    c = run_bar(tmp_path, 100, "aluminium-fig4")
    x, u = c["x"], c["vx"]
    s = np.stack([c["c_s[1]"], c["c_s[2]"], c["c_s[3]"]])
    von_mises = np.sqrt(1.5 * (s ** 2).sum(axis=0))
    assert von_mises.max() <= Y0 * (1 + 1e-12)
    # the plastic plateau sits on the yield surface (within 1 %: the start-up at
    # the collision point unloads its particles slightly), some particles exactly
    assert np.abs(c["c_s[1]"]).max() == pytest.approx(2.0 * Y0 / 3.0, rel=1e-9)
    centre = np.abs(x - 0.05) < 0.01
    np.testing.assert_allclose(c["c_s[1]"][centre], -2.0 * Y0 / 3.0, rtol=1e-2)
    u_hel = C_L * Y0 / (2.0 * G)
    right = x > 0.05
    precursor = x[right][u[right] > -100 + 0.5 * u_hel].max()
    plastic = x[right][u[right] > -100 + u_hel + 0.5 * (100 - u_hel)].max()
    assert abs(precursor - (0.05 + C_L * T_END)) < 3 * DX
    assert abs(plastic - (0.05 + C_B * T_END)) < 3 * DX
    between = (x > 0.05 + C_B * T_END + 3 * DX) & (x < 0.05 + C_L * T_END - 3 * DX)
    assert np.median(u[between] + 100) == pytest.approx(u_hel, rel=0.05)


def solid_box(n=6, speed=20.0, scheme="euler"):
    return (gas_box_commands(n=n, speed=speed, scheme=scheme)
            .replace("gas-gamma1.4", "aluminium-elastic")
            .replace("set type 1 sph/rho 1.2", "set type 1 sph/rho 2700")
            .replace(f"set type 1 sph/e {1.0e5 / (0.4 * 1.2)}", "set type 1 sph/e 0")
            .replace(f"set type 1 mass {1.2 * 0.01 ** 3}", f"set type 1 mass {2700 * 0.01 ** 3}"))


@pytest.mark.parametrize("scheme", ["kdk", "euler"])
def test_closed_solid_box_conserves_momentum_and_energy(scheme):
    """kdk (the default of method muscl) carries the deviatoric stress in its half kicks;
    euler is the paper's scheme."""
    lmp = new_lammps()
    try:
        commands(lmp, solid_box(scheme=scheme))
        lmp.command("run 0")
        _, p0, e0, pscale = totals(lmp)
        lmp.command("run 500")
        _, p1, e1, _ = totals(lmp)
        np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-11 * pscale)
        assert abs(e1 - e0) <= 1e-11 * abs(e0)
        assert e0 > 0
    finally:
        lmp.close()


@pytest.mark.parametrize("scheme", ["kdk", "euler"])
def test_solid_one_and_two_ranks_agree(tmp_path, scheme):
    text = solid_box(n=8, scheme=scheme) + """
compute s all property/atom sxx syy szz sxy sxz syz
run 200
write_dump all custom {out} id x y z vx c_s[1] c_s[4] c_s[6] modify format float %.17g sort id
"""
    results = one_and_two_ranks(text, tmp_path, ("x", "vx", "c_s[1]", "c_s[4]", "c_s[6]"))
    scale = np.abs(results[0]).max(axis=1, keepdims=True)
    assert np.all(np.abs(results[0] - results[1]) <= 1e-10 * scale)
    assert np.abs(results[0][3]).max() > 0    # shear stresses did develop


def test_fig4_elastic_plastic_riemann_problem(tmp_path):
    """Paper Fig. 4 against the linearised exact solution (tools/elastic_plastic_riemann.py):
    the elastic precursor and the plastic wave within 2 spacings of their exact positions
    (first-order capturing smears each front over a few particles; the linearisation
    itself moves them by O(strain) ~ 5 % of a spacing here), L1 of sigma_xx below 0.03 of
    the 4 GPa jump (two fronts each side smeared over ~5 of 200 particles), falling with N,
    and the yield surface never exceeded."""
    import json
    l1 = []
    for n in (200, 400):
        done = run_example("fig4/in.fig4", tmp_path, "N", n)
        assert done.returncode == 0, done.stdout[-3000:]
        r = json.loads((tmp_path / f"fig4_N{n}.json").read_text())
        dx = 0.1 / n
        assert abs(r["elastic_front"] - r["elastic_front_exact"]) < 2 * dx
        assert abs(r["plastic_front"] - r["plastic_front_exact"]) < 2 * dx
        assert r["max_von_mises_over_y0"] <= 1 + 1e-12
        l1.append(r["l1_sigma"])
    assert l1[0] < 0.03
    assert l1[1] < l1[0]


ROTATING_BLOCK = """
units si
atom_style sph/riemann
atom_modify map array
boundary f f f
region box block -0.02 0.02 -0.02 0.02 -0.02 0.02 units box
create_box 1 box
lattice sc 0.001 origin 0.5 0.5 0.5
region block block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_atoms 1 region block
set type 1 sph/rho 2700
set type 1 sph/e 0
set type 1 mass 2.7e-6
variable omega equal 5000.0
variable vx atom -v_omega*y
variable vy atom v_omega*x
velocity all set v_vx v_vy 0
variable sxx atom 1.0e9
variable syy atom -0.6e9
variable szz atom -0.4e9
variable zero atom 0.0
pair_style sph/riemann
pair_coeff * * parshikov-medin.materials aluminium-elastic
neighbor 0.0003 bin
fix integrate all sph/riemann stress v_sxx v_syy v_szz v_zero v_zero v_zero
compute s all property/atom sxx syy szz sxy sxz syz
variable t equal time
"""


def test_prestressed_body_rotates_its_stress_rigidly(tmp_path):
    """A pre-stressed aluminium block (S = diag(1, -0.6, -0.4) GPa) spinning at
    Omega = 5000 1/s about z, set up with fix sph/riemann stress: at its centre
    (r < 2.5 mm), at t = 0.5 us, before the unloading waves from the free surfaces
    (7.5 mm away, 6.2 mm/us) arrive, the deviator has turned with the body:
    S_xy = (S_xx - S_yy) theta, theta = Omega t, to 5 % (method muscl's corrected
    gradient gives the rotation rate Omega exactly, the paper's (A.6) on h = D gives
    1.02 Omega on this lattice), and S:S is that of the same block at rest to 1e-3: the
    centrifugal stress rho Omega^2 r^2 is below 4e-4 of |S| at r = 2.5 mm (twice that in
    S:S), the first-order rotation (B.14) changes S:S by n theta_step^2 ~ 1e-6.  (Against the
    initial S:S both blocks are off by the smeared precursor of the unloading waves, 5e-4 to
    1.3e-3 at beta 0.15-0.5: the block at rest takes that out.)"""
    invariants = []
    for omega in (5000.0, 0.0):
        out = tmp_path / f"block_{omega:g}.dump"
        text = ROTATING_BLOCK.replace("variable omega equal 5000.0",
                                      f"variable omega equal {omega}").replace(
            "sph/riemann stress", "sph/riemann tstop 5.0e-7 stress") + f"""
run 0
fix stop all halt 1 v_t >= $(5.0e-7*(1.0-1.0e-12)) error continue
run 10000
write_dump all custom {out} id x y z c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6] modify sort id format float %.17g
print "final time $(v_t:%.17g)"
"""
        stdout = run_lmp(text, tmp_path)
        t = float([line for line in stdout.splitlines() if line.startswith("final time")][0].split()[2])
        assert abs(t - 5.0e-7) <= 1e-12
        _, _, c = sod_report.read_last_snapshot(out)
        r = np.sqrt(c["x"] ** 2 + c["y"] ** 2 + c["z"] ** 2)
        centre = r < 0.0025
        if omega > 0.0:
            sxy = c["c_s[4]"][centre]
            np.testing.assert_allclose(sxy, (1.0e9 - -0.6e9) * omega * t, rtol=0.05)
            spinning_centre = centre
        invariants.append((c["c_s[1]"] ** 2 + c["c_s[2]"] ** 2 + c["c_s[3]"] ** 2
                           + 2 * (c["c_s[4]"] ** 2 + c["c_s[5]"] ** 2 + c["c_s[6]"] ** 2)))
    np.testing.assert_allclose(invariants[0][spinning_centre], invariants[1][spinning_centre],
                               rtol=1e-3)


@pytest.mark.parametrize("scheme", ["kdk", "euler"])
def test_solid_restart_continues_the_run(tmp_path, scheme):
    """The deviatoric stress is in the restart file (with kdk also its half-step
    value, in the fix's per-atom restart data): a continued run repeats the
    uninterrupted one (to round-off: only the order of sums may change)."""
    restart = tmp_path / "solid.restart"
    a = new_lammps()
    commands(a, solid_box(scheme=scheme))
    a.command("compute s all property/atom sxx sxy")
    a.command("run 50")
    a.command(f"write_restart {restart}")
    a.command("run 50")
    x_a, v_a = per_atom(a, "x"), per_atom(a, "v")
    a.close()
    b = new_lammps()
    b.command(f"read_restart {restart}")
    b.command("pair_style sph/riemann")
    b.command("pair_coeff * * parshikov-medin.materials aluminium-elastic")
    b.command("neighbor 0.003 bin")
    b.command("neigh_modify every 1 delay 0 check yes")
    b.command(f"fix integrate all sph/riemann scheme {scheme} energy conservative")
    b.command("run 50")
    x_b, v_b = per_atom(b, "x"), per_atom(b, "v")
    b.close()
    np.testing.assert_allclose(x_b, x_a, rtol=0, atol=1e-12 * np.abs(x_a).max())
    np.testing.assert_allclose(v_b, v_a, rtol=0, atol=1e-10 * np.abs(v_a).max())


SLIDING = """
units si
atom_style sph/riemann
atom_modify map array
boundary f f f
region box block -0.0005 0.0005 -0.011 0.011 -0.0005 0.0005 units box
create_box 2 box
lattice sc 0.001 origin 0.0 0.5 0.0    # the column at x = z = 0, inside the box
region column block INF INF -0.01 0.01 INF INF units box
create_atoms 1 region column
region top block INF INF 0 INF INF INF units box
set region top type 2
set type * sph/rho 2700
set type * sph/e 0
set type * mass 2.7    # 1D kernel: mass per unit area, rho dx
variable vx atom 10.0*(y>0)-10.0*(y<0)
velocity all set v_vx 0 0
pair_style sph/riemann kernel 1d method {method} {interface}
pair_coeff * * parshikov-medin.materials aluminium-elastic aluminium-elastic-b
fix integrate all sph/riemann
run 100
"""


PAIR = "interface/pair aluminium-elastic-b aluminium-elastic"


@pytest.mark.parametrize("keywords, interface", [
    ("interface bonded", "bonded"), ("interface slip", "slip"), ("", "bonded"),
    (f"{PAIR} slip", "slip"), (f"interface slip {PAIR} bonded", "bonded"),
    (f"interface bonded {PAIR} slip", "slip")])
def test_interface_between_materials(keywords, interface):
    """A column of particles along y (1D kernel), the upper half of a second
    material moving at +10 m/s in x, the lower at -10 m/s: every pair lies along
    y. Bonded, the contact pair feels the tangential traction of (25)-(28),
    Z_i Z_j/(Z_i + Z_j) (U_j - U_i) per unit area; with free slip (55) no
    tangential stress crosses the contact: the x force of the first force call
    is zero on every particle. interface/pair (materials in either order)
    overrides the interface default.  (After that the particles slide apart and tilt
    the pair axis, a geometric coupling that pairwise SPH keeps.)"""
    lmp = new_lammps()
    try:
        commands(lmp, SLIDING.replace("{interface}", keywords).replace("{method}", "paper")
                 .replace("run 100", "run 0"))
        lmp.command("compute f all property/atom fsphx")
        lmp.command("run 0")
        ids = np.array(lmp.numpy.extract_atom("id")[:lmp.extract_global("nlocal")])
        fx = np.array(lmp.numpy.extract_compute("f", 1, 1))[np.argsort(ids)]
        if interface == "slip":
            np.testing.assert_array_equal(fx, 0.0)
        else:
            z_t = 2700.0 * np.sqrt(23e9 / 2700.0)
            # two particles feel it, +/- the traction times the 1D kernel factor
            # 2 m_i m_j |W'| / (rho_i rho_j h) = 2 dx^2 (0.5/dx) / dx = 1 (per unit area)
            assert np.abs(fx).max() == pytest.approx(0.5 * z_t * 20.0, rel=1e-9)
    finally:
        lmp.close()


@pytest.mark.parametrize("interface", ["bonded", "slip"])
def test_muscl_bodies_slip_or_stick(interface):
    """Method muscl on the column above (its bonded pairs carry shear only through
    the stress that the velocity gradient builds): after 100 steps (~4 us, the
    shear wave crosses ~13 particles) a bonded contact has slowed the two halves'
    relative sliding (the x velocity of the particles next to the contact has
    fallen below 0.9 of the initial 10 m/s), while across a slipping contact no
    shear is carried: the column keeps its +/- 10 m/s to round-off."""
    lmp = new_lammps()
    try:
        commands(lmp, SLIDING.replace("{interface}", f"interface {interface}")
                 .replace("{method}", "muscl"))
        y = per_atom(lmp, "x")[:, 1]
        vx = per_atom(lmp, "v")[:, 0]
    finally:
        lmp.close()
    next_to_contact = np.abs(y) < 0.0015
    if interface == "slip":
        np.testing.assert_allclose(np.abs(vx), 10.0, rtol=1e-12)
    else:
        assert np.abs(vx[next_to_contact]).max() < 9.0


@pytest.mark.parametrize("interface", ["bonded", "slip"])
def test_separating_bodies_hold_no_tension_with_slip(interface):
    """Two touching particles of different materials moving apart at 1 m/s: a
    bonded contact resists (the acoustic solution puts it in tension, sigma* =
    Z/2 (U_j - U_i) > 0, pulling them together); separate bodies (slip) feel no
    force at all."""
    lmp = new_lammps()
    try:
        commands(lmp, f"""
units si
atom_style sph/riemann
atom_modify map array
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 2 box
create_atoms 1 single 0.0 0.0 0.0 units box
create_atoms 2 single 0.001 0.0 0.0 units box
set type * sph/rho 2700
set type * sph/e 0
set type * mass 2.7
set type 1 vx -1.0
set type 2 vx 1.0
pair_style sph/riemann kernel 1d method paper interface {interface}
pair_coeff * * parshikov-medin.materials aluminium-elastic aluminium-elastic-b
fix integrate all sph/riemann
compute f all property/atom fsphx
run 0
""")
        ids = np.array(lmp.numpy.extract_atom("id")[:2])
        fx = np.array(lmp.numpy.extract_compute("f", 1, 1))[np.argsort(ids)]
        if interface == "slip":
            np.testing.assert_array_equal(fx, 0.0)
        else:
            assert fx[0] > 0 and fx[1] < 0    # pulled towards each other
    finally:
        lmp.close()


def test_rubber_impact_conserves_and_stays_whole(tmp_path):
    """Fig. 10 (examples/rubber): the run completes, both rings stay in one piece in
    every frame, and momentum is conserved: the rings have the same number of
    particles of one mass (mirror images on the lattice) and the total momentum is
    zero, so their mean velocities stay equal and opposite, to the 6 digits that
    the example prints (half a unit in the 6th digit of each: 1e-5 of the larger),
    while the collision changes them.  That the rings do not bounce, unlike the
    paper's, is measured and documented in doc/validation.md section 9, not asserted."""
    import json
    done = run_example("rubber/in.rubber", tmp_path)
    assert done.returncode == 0, done.stdout[-3000:]
    r = json.loads((tmp_path / "rubber.json").read_text())
    assert r["rings_intact"]
    ke = np.loadtxt(tmp_path / "rubber_ke.txt")
    v_left, v_right = ke[:, 2], ke[:, 3]
    printed = 1e-5 * np.maximum(np.abs(v_left), np.abs(v_right))
    assert np.all(np.abs(v_left + v_right) <= printed + 1e-300)
    assert v_left.min() < 0.5 * v_left[0]    # they collided


def test_sliding_half_spaces_spread_like_a_viscous_fluid(tmp_path):
    """Fig. 11 (examples/sliding) with the paper's scheme: with no physical viscosity the
    velocity still spreads across the contact, and it does so like the first Stokes problem,
    with one numerical viscosity (the first-order contact damps every velocity jump between
    neighbours alike): the erf profile fits to 1 % of U0 at 32 us, and the fitted nu agrees
    between 32 and 70 us to 15 % (later the free surfaces of the 20-row slab bend the
    profile)."""
    import json
    done = run_example("sliding/in.sliding", tmp_path, "method", "paper")
    assert done.returncode == 0, done.stdout[-3000:]
    fits = json.loads((tmp_path / "sliding.json").read_text())
    assert fits[0]["rms_residual"] < 0.01
    assert fits[1]["nu"] == pytest.approx(fits[0]["nu"], rel=0.15)


def test_default_sliding_half_spaces_keep_their_shear(tmp_path):
    """Fig. 11 with the defaults (method muscl for a liquid: the contact states reconstructed
    from each particle's velocity gradient, limited by van Leer): the contact damps only the
    part of a jump that the linear profiles do not carry, so the numerical viscosity is within
    the issue's 0.5 m^2/s at every frame (measured 0.47, 0.33, 0.28 at 32, 70, 99 us against
    the paper's 2.4-2.7), and it does not grow as the layer widens over more particles (a
    limited second-order scheme dissipates less where the profile is better resolved); the
    profile still fits the first Stokes problem to 1 % of U0 (measured 0.15 % or less)."""
    import json
    done = run_example("sliding/in.sliding", tmp_path)
    assert done.returncode == 0, done.stdout[-3000:]
    fits = json.loads((tmp_path / "sliding.json").read_text())
    for f in fits:
        assert f["nu"] <= 0.5, fits
        assert f["rms_residual"] < 0.01, fits
    assert all(b["nu"] <= a["nu"] for a, b in zip(fits, fits[1:])), fits


def test_limited_dissipation_takes_the_numerical_viscosity_away(tmp_path):
    """Fig. 11 with the low-dissipation contact (dissipation limited, Zhang, Hu & Adams 2017):
    it scales the contact's damping Z (U_L - U_R) / 2 by eta = min(3 max(U_L - U_R, 0) / C0, 1).
    On this square lattice (h = D) the pairs across a shear are the diagonal ones, which close
    at most at 2 U0 / sqrt(2) = 354 m/s, so eta <= 3 x 354 / 5200 = 0.20, and the opening ones
    carry none: the numerical viscosity falls below 0.20 of the paper's full contact at every
    frame, within the issue's 0.5 m^2/s, and the profile still fits the first Stokes problem to
    2 % of U0."""
    import json
    full_dir, limited_dir = tmp_path / "full", tmp_path / "limited"
    full_dir.mkdir()
    limited_dir.mkdir()
    assert run_example("sliding/in.sliding", full_dir, "method", "paper").returncode == 0
    done = run_example("sliding/in.sliding", limited_dir, "extra", "dissipation limited")
    assert done.returncode == 0, done.stdout[-3000:]
    full = json.loads((full_dir / "sliding.json").read_text())
    limited = json.loads((limited_dir / "sliding.json").read_text())
    for f, g in zip(full, limited):
        assert g["nu"] < 3 * 2 * 250.0 / np.sqrt(2) / 5200.0 * f["nu"], (f, g)
        assert g["nu"] <= 0.5, g
        assert g["rms_residual"] < 0.02, g


FREE_DISC = """
units si
dimension 2
atom_style sph/riemann
boundary f f p
atom_modify map array
region box block -0.03 0.03 -0.03 0.03 -0.5 0.5 units box
create_box 1 box
lattice sq 2.55e-3 origin 0.5 0.5 0.0
region disc cylinder z 0 0 0.02 INF INF units box
create_atoms 1 region disc
set type 1 sph/rho 2700
set type 1 sph/e 0
set type 1 mass $(2700*2.55e-3^2)
variable vx atom -3.0e3*y
variable vy atom 3.0e3*x
velocity all set v_vx v_vy 0 units box
pair_style sph/riemann plane stress method {method}
pair_coeff * * parshikov-medin.materials aluminium-elastic
variable lz_atom atom mass*(x*vy-y*vx)
compute lz all reduce sum v_lz_atom
fix integrate all sph/riemann
thermo_style custom step c_lz
"""


@pytest.mark.parametrize("method", ["muscl", "paper"])
def test_free_rotating_disc_keeps_its_angular_momentum(lmp, method):
    """Fig. 12 on a disc of radius 0.02 m (the paper's spacing 2.55 mm and
    Omega = 3e3 1/s, no initial stress), 1000 steps (~0.15 ms, 0.45 rad): a free
    body keeps L_z.  Method muscl's forces are central or of the Bonet-Lok form,
    whose torques cancel exactly: L_z to 1e-10 (round-off of 1000 steps is
    ~1e-13; the issue's bound).  The paper's scheme brakes the rigid rotation by
    the tangential contact traction of its first-order velocity jumps: it loses
    more than 1 % (measured 0.57 of L0 left on the paper's disc at 0.33 ms)."""
    commands(lmp, FREE_DISC.format(method=method))
    lmp.command("run 0")
    l0 = lmp.extract_compute("lz", 0, 0)
    lmp.command("run 1000")
    change = abs(lmp.extract_compute("lz", 0, 0) - l0) / l0
    if method == "muscl":
        assert change < 1e-10
    else:
        assert change > 0.01


HALVES = """
units si
dimension 3
boundary f p p
atom_style sph/riemann
atom_modify map array
region box block -0.01 0.11 0 0.004 0 0.004 units box
create_box 2 box
region bar block 0 0.1 EDGE EDGE EDGE EDGE units box
lattice sc 0.001 origin 0.5 0.5 0.5
create_atoms 1 region bar
set type 1 sph/rho 2700
set type 1 sph/e 0
set type 1 mass 2.7e-6
variable right atom x>0.05
group right variable right
set group right type 2
variable vx atom 1.0*(x<0.05)-1.0*(x>=0.05)
velocity all set v_vx 0 0 units box
pair_style sph/riemann interface {interface}
pair_coeff * * parshikov-medin.materials aluminium-elastic aluminium-elastic-b
neighbor 0.0003 bin
neigh_modify every 1 delay 0 check yes
compute s all property/atom sxx
compute eos all sph/riemann/atom
variable sigma atom -c_eos[1]+c_s
variable t equal time
"""


@pytest.mark.parametrize("interface", ["bonded", "slip"])
def test_muscl_head_on_collision_across_a_slipping_contact(interface):
    """Two halves of an elastic aluminium bar (3D, 4 x 4 periodic, 100 particles along x)
    collide at -/+ 1 m/s (method muscl).  A head-on contact carries no shear, so free slip
    (55) must give what a bonded contact gives: the exact plateau sigma_xx = -rho C^l v at
    rest behind the two fronts at 4 us (within 1 %, where the bonded contact holds 0.3 %;
    the particles within 2 spacings of the contact excluded, whose relative velocity along
    each pair alone enters their gradients), and after the fronts have come back from the
    free ends (2 x 0.05 m / C^l = 16 us) an elastic rebound: at 24 us the slipping halves
    separate at more than 0.9 of the impact speed (exact: 1), where the bonded bar holds
    together (below 0.1)."""
    c_l = np.sqrt((73e9 + 4 * 23e9 / 3) / 2700.0)
    lmp = new_lammps()
    try:
        commands(lmp, HALVES.replace("{interface}", interface))
        lmp.command("fix integrate all sph/riemann tstop 4e-6")
        lmp.command("fix stop all halt 1 v_t >= 3.999999e-6 error continue")
        lmp.command("run 1000")
        x = per_atom(lmp, "x")[:, 0]
        v = per_atom(lmp, "v")[:, 0]
        ids = np.array(lmp.numpy.extract_atom("id")[:len(x)])
        sigma = np.array(lmp.extract_variable("sigma", "all", 1))[:len(x)][np.argsort(ids)]
        lmp.command("fix integrate all sph/riemann tstop 24e-6")
        lmp.command("fix stop all halt 1 v_t >= 23.99999e-6 error continue")
        lmp.command("run 10000")
        assert lmp.get_thermo("time") == pytest.approx(24e-6, rel=1e-9)
        types = per_atom(lmp, "type")
        v_end = per_atom(lmp, "v")[:, 0]
    finally:
        lmp.close()
    behind = (np.abs(x - 0.05) < 0.5 * c_l * 4e-6) & (np.abs(x - 0.05) > 0.002)
    assert sigma[behind].mean() == pytest.approx(-2700.0 * c_l, rel=0.01)
    assert np.abs(v[behind]).max() < 0.05
    separation = v_end[types == 2].mean() - v_end[types == 1].mean()
    if interface == "slip":
        assert separation > 2 * 0.9
    else:
        assert abs(separation) < 2 * 0.1


def test_slipping_contact_on_one_and_two_ranks(tmp_path):
    """The head-on halves above in free slip on 1 and 2 MPI ranks (the contact's pairs cross
    the ranks' boundary: the open test and the projected gradients see ghost states): the
    same positions, velocities and stresses to round-off (1e-10 of each field's scale)."""
    text = HALVES.replace("{interface}", "slip") + """
fix integrate all sph/riemann tstop 6e-6
fix stop all halt 1 v_t >= 5.999999e-6 error continue
run 1000
write_dump all custom {out} id x y z vx v_sigma modify sort id format float %.17g
"""

    def by_place(cols):    # create_atoms numbers the particles by rank: match them by place
        return np.lexsort([np.floor(np.asarray(cols[k]) / 0.001) for k in ("z", "y", "x")])

    one, two = one_and_two_ranks(text, tmp_path, ("x", "vx", "v_sigma"), order=by_place)
    scale = np.abs(one).max(axis=1, keepdims=True)
    assert np.all(np.abs(one - two) <= 1e-10 * scale)
    assert np.abs(one[1]).max() > 0.5    # the impact happened
