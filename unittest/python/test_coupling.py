"""Forces go into atom->f, so other LAMMPS fixes compose with the scheme."""

import numpy as np

from conftest import AIR_E, AIR_RHO, commands, gas_box_commands, per_atom

G = 9.81


def test_gravity_accelerates_the_centre_of_mass_at_g(lmp):
    """Pair forces sum to zero, so the centre of mass of a closed periodic box
    under fix gravity moves with U_cm(t) = U_cm(0) - g t (to round-off)."""
    commands(lmp, gas_box_commands())
    lmp.command(f"fix down all gravity {G} vector 0 0 -1")
    lmp.command("run 0")
    m = per_atom(lmp, "rmass")
    u0 = (m[:, None] * per_atom(lmp, "v")).sum(axis=0) / m.sum()
    lmp.command("run 500")
    t = lmp.get_thermo("time")
    u1 = (m[:, None] * per_atom(lmp, "v")).sum(axis=0) / m.sum()
    expected = u0 + np.array([0.0, 0.0, -G * t])
    # round-off: 500 steps of sums of O(20 m/s) velocities, 2.2e-16 each
    np.testing.assert_allclose(u1, expected, rtol=0, atol=1e-10)
    assert G * t > 1e6 * 1e-10    # g t is far above the round-off tolerance


def test_gravity_work_does_not_enter_internal_energy(lmp):
    """The energy-consistent update uses the pair force alone: with gravity,
    kinetic + internal energy changes by the work of gravity only,
    sum m g . dz (to round-off), not by any gravity-induced heating."""
    commands(lmp, gas_box_commands())
    lmp.command(f"fix down all gravity {G} vector 0 0 -1")
    lmp.command("run 0")
    m = per_atom(lmp, "rmass")

    def energy():
        v = per_atom(lmp, "v")
        return 0.5 * (m * (v * v).sum(axis=1)).sum() + (m * per_atom(lmp, "esph")).sum()


    e0 = energy()
    lmp.command("compute dsp all displace/atom")
    lmp.command("run 300")
    dz = np.array(lmp.numpy.extract_compute("dsp", 1, 2))[:, 2]
    ids = np.array(lmp.numpy.extract_atom("id")[:lmp.extract_global("nlocal")])
    dz = dz[np.argsort(ids)]
    gravity_work = -(m * G * dz).sum()
    e1 = energy()
    assert abs((e1 - e0) - gravity_work) <= 1e-11 * e0


def test_setforce_holds_a_quasi_1d_line(lmp):
    """fix setforce NULL 0 0 keeps a line of particles exactly on its line."""
    text = open(__import__("conftest").REPO / "examples/sod/in.sod").read()
    text = text.split("fix             stop")[0]
    commands(lmp, text)
    y0 = per_atom(lmp, "x")[:, 1:].copy()
    lmp.command("run 40")
    assert np.all(per_atom(lmp, "v")[:, 1:] == 0.0)
    assert np.all(per_atom(lmp, "x")[:, 1:] == y0)
    assert np.abs(per_atom(lmp, "v")[:, 0]).max() > 0.5    # the shock tube did run


def test_compute_pressure_sound_speed_diameter(lmp):
    """compute sph/riemann/atom gives the equation of state (49) of each particle."""
    commands(lmp, gas_box_commands())
    lmp.command("compute eos all sph/riemann/atom")
    lmp.command("run 20")
    values = np.array(lmp.numpy.extract_compute("eos", 1, 2))
    ids = np.array(lmp.numpy.extract_atom("id")[:lmp.extract_global("nlocal")])
    values = values[np.argsort(ids)]
    rho, e, m = per_atom(lmp, "rho"), per_atom(lmp, "esph"), per_atom(lmp, "rmass")
    np.testing.assert_allclose(values[:, 0], 0.4 * rho * e, rtol=1e-14)
    np.testing.assert_allclose(values[:, 1], np.sqrt(1.4 * 0.4 * e), rtol=1e-14)
    np.testing.assert_allclose(values[:, 2], np.cbrt(m / rho), rtol=1e-14)


def test_default_skin_follows_particle_size(tmp_path):
    """LAMMPS's unit-default skin (0.001 m in SI) is replaced by 0.3 D; a
    skin chosen with the neighbor command is kept."""
    from conftest import run_lmp
    base = gas_box_commands(n=4).replace("neighbor 0.003 bin\n", "")
    out = run_lmp(base + "run 0\n", tmp_path)
    assert "neighbor skin set to 0.003 (0.3 particle diameters)" in out
    out = run_lmp(base + "neighbor 0.002 bin\nrun 0\n", tmp_path)
    assert "neighbor skin set" not in out


def test_mie_gruneisen_pressure_through_the_compute(lmp):
    """The Mie-Gruneisen EOS (A.11) of the steel material, read from the
    materials file and evaluated by the pair style, against the formula."""
    text = gas_box_commands(n=4)
    for old, new in (("gas-gamma1.4", "steel"), (f"sph/rho {AIR_RHO}", "sph/rho 8300.0"),
                     (f"sph/e {AIR_E}", "sph/e 1.0e5")):
        assert old in text
        text = text.replace(old, new)
    commands(lmp, text)
    lmp.command("set type 1 mass 8.3e-3")    # rho dx^3: the diameters match the spacing
    lmp.command("compute eos all sph/riemann/atom")
    lmp.command("run 0")
    p = np.array(lmp.numpy.extract_compute("eos", 1, 2))[:, 0]
    rho0, ca, sa, gamma, rho, e = 7900.0, 4570.0, 1.49, 2.0, 8300.0, 1.0e5
    eta = (rho - rho0) / rho
    p_h = rho0 * ca ** 2 * eta / (1 - sa * eta) ** 2
    e_h = p_h * eta / (2 * rho0)
    np.testing.assert_allclose(p, p_h + gamma * rho * (e - e_h), rtol=1e-12)
