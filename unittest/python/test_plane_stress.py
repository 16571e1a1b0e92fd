"""Thin plates: pair_style sph/riemann ... plane stress (sigma^zz = 0, P = S^zz and
the plate's thinning rate added to the deviatoric rate, core/strength.h), against
plane strain (the 2D default), and the rotating disc of the paper's Fig. 12.

Bounds and why:
- a 2D aluminium strip, periodic across, two halves colliding at -/+ 1 m/s
  (uniaxial in-plane strain): the front runs at the plate speed
  sqrt(E / (rho (1 - nu^2))) = 5149 m/s in plane stress and at C^l = 6196 m/s in
  plane strain, within one particle spacing over the run (the two differ by 10
  spacings); the plateau sigma_xx = -rho C U (acoustic impedance of the contact
  solution) within 0.1 % as the 1D bar; the lateral stress sigma_yy/sigma_xx is
  nu = 0.357 (plane stress) or lambda/(lambda + 2G) = 0.556 (plane strain), both
  within 1 % (the in-plane and the lateral stress come from different discrete
  equations, (A.4) and the EOS on (14): measured 0.2 %); sigma_zz is 0 in plane
  stress, exactly.
- the rotating disc at t = 0: the rotating-disc stresses (Timoshenko & Goodier)
  balance the centripetal acceleration.  They are quadratic in x, y, so on the
  square lattice the SPH divergence of (31) is exact up to the lattice sum of the
  kernel (47), g = sum_j D^2 |W'(r_j)| x_j^2 / (h r_j) = 1.0131 at h = D (computed
  from (47) by tools/kernel_moments.py, not from the plugin): interior particles (support inside the disc)
  accelerate at g Omega^2 r towards the axis, to 1e-9.
- the disc conserves linear momentum (zero) and total energy to round-off over a
  run; with the paper's scheme its angular momentum decays (the paper's Fig. 12
  finding, reproduced and documented; the contact solution's tangential part damps
  rigid rotation); method muscl keeps it to 1e-10 (its torques cancel exactly).
- each case runs both methods; method muscl's corrected force is exact for the
  disc's quadratic stresses (g = 1 instead of the lattice sum), and its fronts
  start 1.45 spacings late (START_UP_SPACINGS).
"""


import numpy as np
import pytest
from lammps import LMP_STYLE_ATOM, LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY, LMP_TYPE_SCALAR

from conftest import REPO, commands, new_lammps, one_and_two_ranks, per_atom, totals

import kernel_moments  # noqa: E402

K, G, RHO = 73e9, 23e9, 2700.0
NU = (3 * K - 2 * G) / (2 * (3 * K + G))
YOUNG = 9 * K * G / (3 * K + G)
C_PLATE = np.sqrt(YOUNG / (RHO * (1 - NU ** 2)))
C_L = np.sqrt((K + 4 * G / 3) / RHO)
LAME = K - 2 * G / 3


def strip_commands(mode, n=200, v=1.0, tend=5e-6, method="muscl"):
    text = open(REPO / "examples/plate-wave/in.strip").read().split("\nshell")[0]
    return (f"variable mode string {mode}\nvariable N string {n}\nvariable v string {v}\n"
            f"variable tend string {tend}\nvariable method string {method}\n" + text)


def local_compute(lmp, name):
    n = lmp.extract_global("nlocal")
    ids = np.array(lmp.numpy.extract_atom("id")[:n])
    data = np.array(lmp.numpy.extract_compute(name, LMP_STYLE_ATOM, LMP_TYPE_ARRAY)[:n])
    return data[np.argsort(ids)]


def strip_state(mode, n, v, tend, method):
    lmp = new_lammps()
    try:
        commands(lmp, strip_commands(mode, n=n, v=v, tend=tend, method=method))
        x = per_atom(lmp, "x")[:, 0]
        vx = per_atom(lmp, "v")[:, 0]
        s = local_compute(lmp, "s")
        p = local_compute(lmp, "eos")[:, 0]
    finally:
        lmp.close()
    right = x > 0.05
    return x, vx, s, p, x[right][vx[right] > -0.5 * v].max()


@pytest.mark.parametrize("method", ["muscl", "paper"])
@pytest.mark.parametrize("mode, speed, lateral",
                         [("stress", C_PLATE, NU), ("strain", C_L, LAME / (LAME + 2 * G))])
def test_plate_and_plane_strain_waves(mode, speed, lateral, method):
    """Method paper: the front at v/2 within one spacing of C t.  Method muscl
    starts its fronts late (its corrected, central gradient spreads the initial
    velocity step over the neighbours: an offset of ~2 spacings that does not
    grow), and rings behind them (the central force has no upwinding of its own):
    its front speed is measured between t/2 and t, within one spacing over t/2,
    and its plateau is the mean over the centre."""
    n, v, tend = 200, 1.0, 5e-6
    dx = 0.1 / n
    x, vx, s, p, front = strip_state(mode, n, v, tend, method)
    if method == "paper":
        assert abs((front - 0.05) / tend - speed) < dx / tend
    else:
        front_half = strip_state(mode, n, v, 0.5 * tend, method)[4]
        assert abs((front - front_half) / (0.5 * tend) - speed) < dx / (0.5 * tend)
    centre = np.abs(x - 0.05) < 0.01
    sxx, syy, szz = -p + s[:, 0], -p + s[:, 1], -p + s[:, 2]
    if method == "paper":
        np.testing.assert_allclose(sxx[centre], -RHO * speed * v, rtol=1e-3)
    else:
        assert np.mean(sxx[centre]) == pytest.approx(-RHO * speed * v, rel=1e-3)
    assert np.mean(syy[centre] / sxx[centre]) == pytest.approx(lateral, rel=1e-2)
    if mode == "stress":
        assert np.all(szz == 0.0)
    else:
        assert np.mean(szz[centre] / sxx[centre]) == pytest.approx(lateral, rel=1e-2)


def disc_commands(d, method="muscl"):
    text = open(REPO / "examples/disc/in.disc").read().split("\nrun             0")[0]
    return (f"variable out string /tmp\nvariable method string {method}\n" +
            text.replace("variable        d index 2.55e-3", f"variable        d index {d}"))


@pytest.mark.parametrize("method", ["muscl", "paper"])
def test_rotating_disc_stresses_balance_the_centripetal_acceleration(method):
    """Method muscl's corrected force divides by the lattice's M = g I: exact (g = 1)."""
    d, omega, b = 5.1e-3, 3.0e3, 0.1
    lmp = new_lammps()
    try:
        commands(lmp, disc_commands(d, method))
        lmp.command("compute f all property/atom fsphx fsphy")
        lmp.command("run 0")
        x = per_atom(lmp, "x")[:, :2]
        m = per_atom(lmp, "rmass")
        f = local_compute(lmp, "f")
    finally:
        lmp.close()
    r = np.hypot(x[:, 0], x[:, 1])
    interior = r < b - 2.5 * d
    g = kernel_moments.gradient_moment(1.0, 1.0)    # from (47), not from the plugin
    assert g == pytest.approx(1.0131, abs=1e-4)
    if method == "muscl":
        # two supports (3 d at smoothing 1.5) inside: the neighbours' L are the lattice's too
        g, interior = 1.0, r < b - 6.0 * d
    assert interior.sum() > 500
    np.testing.assert_allclose(f[interior] / m[interior, None], -g * omega ** 2 * x[interior],
                               rtol=0, atol=1e-9 * omega ** 2 * b)


@pytest.mark.parametrize("method", ["muscl", "paper"])
def test_rotating_disc_conserves_momentum_and_energy_and_spins_down(method):
    """The paper's scheme spins down; method muscl keeps L_z to 1e-10."""
    lmp = new_lammps()
    try:
        commands(lmp, disc_commands(5.1e-3, method))
        lmp.command("run 0")
        _, p0, e0, pscale = totals(lmp)
        l0 = lmp.extract_compute("lz", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR)
        lmp.command("fix stop all halt 1 v_t >= 0.33e-3 error continue")
        lmp.command("run 100000")
        _, p1, e1, _ = totals(lmp)
        l1 = lmp.extract_compute("lz", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR)
    finally:
        lmp.close()
    np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-11 * pscale)
    assert abs(e1 - e0) <= 1e-11 * abs(e0)
    if method == "paper":
        assert 0.0 < l1 < l0
    else:
        assert abs(l1 - l0) <= 1e-10 * l0


def test_rotating_disc_one_and_two_ranks_agree(tmp_path):
    """Plane stress takes P = S^zz of ghosts too: 1 and 2 ranks agree to round-off.
    create_atoms numbers the particles by rank, so they are matched by their
    initial positions."""
    text = disc_commands(5.1e-3) + """
variable x0 atom x
variable y0 atom y
fix initial all store/state 0 v_x0 v_y0
run 0
run 300
write_dump all custom {out} id f_initial[1] f_initial[2] x y vx vy c_s[1] c_s[3] c_s[4] modify format float %.17g sort id
"""

    def by_initial_lattice_cell(cols):
        return np.lexsort((np.floor(np.asarray(cols["f_initial[2]"]) / 5.1e-3),
                           np.floor(np.asarray(cols["f_initial[1]"]) / 5.1e-3)))

    results = one_and_two_ranks(text, tmp_path,
                                ("x", "y", "vx", "vy", "c_s[1]", "c_s[3]", "c_s[4]"),
                                order=by_initial_lattice_cell)
    scale = np.abs(results[0]).max(axis=1, keepdims=True)
    assert np.all(np.abs(results[0] - results[1]) <= 1e-10 * scale)
