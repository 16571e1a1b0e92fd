"""The reference solutions the LAMMPS tests compare with, checked on their own
against closed forms:

- tools/elastic_plastic_riemann.py (the linearised elastic-perfectly-plastic
  Riemann problem of Fig. 4): the precursor amplitude from the von Mises yield
  condition in uniaxial strain, the linear acoustic relation
  [sigma] = -/+ rho0 C [u] across each of the four waves with that wave's speed,
  the star state on the plastic branch of both sides (the strains from the wave
  kinematics), mirror symmetry, and the fluid limit Y0 -> 0;
- the insulated-rod reference of tools/heat_report.py (finite volumes,
  Crank-Nicolson): for one material against the exact method-of-images series
  of the insulated rod at the tests' time, for aluminium | brass against the
  infinite-medium erf solution (42)-(43) while the diffusion lengths stay far
  from the ends, both at second order in the cell size, and its energy
  conservation to round-off;
- tools/sedov.py (the Sedov-Taylor similarity solution): xi0 against the published
  constants, the energy integral recovering E, and the profile's shock and centre limits.
"""

import math

import numpy as np
import pytest

import elastic_plastic_riemann as ep
import heat_report
import sedov
from conftest import REPO

# ---------------------------------------------------------------------------
# elastic-plastic Riemann problem (Fig. 4: -4 GPa | 0, aluminium of Table I)

K, G, RHO0, Y0 = ep.K, ep.G, ep.RHO0, ep.Y0
FIG4 = (-4.0e9, 0.0)


def yield_strain():
    """Uniaxial strain eps: the deviator is S = 2 G eps diag(2/3, -1/3, -1/3); the
    strain at which sqrt(3/2 S:S) reaches Y0, found by bisection (not from the
    tool's Y0/(2G))."""
    def von_mises(eps):
        s = 2.0 * G * eps * np.array([2.0 / 3.0, -1.0 / 3.0, -1.0 / 3.0])
        return math.sqrt(1.5 * (s * s).sum())
    lo, hi = 0.0, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if von_mises(mid) < Y0 else (lo, mid)
    return 0.5 * (lo + hi)


@pytest.mark.parametrize("stresses", [FIG4, FIG4[::-1]])
def test_precursor_amplitude_is_the_hugoniot_elastic_limit(stresses):
    """The elastic precursor raises |sigma_xx| by (K + 4G/3) eps_Y, the uniaxial-strain
    elastic modulus times the yield strain, on both sides."""
    sol = ep.solution(*stresses)
    amplitude = (K + 4.0 * G / 3.0) * yield_strain()
    assert abs(sol["sigma_l1"] - sol["sigma_l"]) == pytest.approx(amplitude, rel=1e-12)
    assert abs(sol["sigma_r1"] - sol["sigma_r"]) == pytest.approx(amplitude, rel=1e-12)
    assert sol["c_l"] == pytest.approx(math.sqrt((K + 4.0 * G / 3.0) / RHO0), rel=1e-14)
    assert sol["c_b"] == pytest.approx(math.sqrt(K / RHO0), rel=1e-14)


@pytest.mark.parametrize("stresses", [FIG4, FIG4[::-1], (-1.0e9, -6.0e9)])
def test_linear_acoustic_relation_across_each_wave(stresses):
    """Sampled just either side of each of the four waves: a left-going wave at
    speed C has [sigma] = rho0 C [u], a right-going one [sigma] = -rho0 C [u] (the
    linear acoustic stress -rho0 C v of a wave running into material at rest)."""
    sol = ep.solution(*stresses)
    t, x0, eps = 1e-6, 0.05, 1e-9
    for speed, sign in ((-sol["c_l"], 1.0), (-sol["c_b"], 1.0), (sol["c_b"], -1.0),
                        (sol["c_l"], -1.0)):
        x = x0 + speed * t * np.array([1.0 - eps, 1.0 + eps])
        sigma, u = ep.sample(x, t, x0, sol)
        jump_sigma, jump_u = sigma[1] - sigma[0], u[1] - u[0]
        assert abs(jump_sigma) > 0.1 * sol["hel"]    # a wave is there
        assert jump_sigma == pytest.approx(sign * RHO0 * abs(speed) * jump_u, rel=1e-12)


@pytest.mark.parametrize("stresses", [FIG4, FIG4[::-1], (-1.0e9, -6.0e9)])
def test_star_state_lies_on_the_plastic_branch_of_both_sides(stresses):
    """The strain from the wave kinematics (a wave at speed s carries
    [eps] = -[u]/s) is elastic up to the yield strain and plastic beyond, so on each
    side sigma* - sigma_K = K eps + sign(eps) 2 Y0/3 (uniaxial strain, |S_xx| = 2 Y0/3)."""
    sol = ep.solution(*stresses)
    for sigma_k, u1, sign in ((sol["sigma_l"], sol["u_l1"], -1.0),
                              (sol["sigma_r"], sol["u_r1"], 1.0)):
        # waves at sign * C: precursor from rest to u1, plastic wave from u1 to u*
        eps = -u1 / (sign * sol["c_l"]) - (sol["u_star"] - u1) / (sign * sol["c_b"])
        assert abs(eps) > yield_strain()
        plastic = K * eps + math.copysign(2.0 * Y0 / 3.0, eps)
        assert sol["sigma_star"] - sigma_k == pytest.approx(plastic, rel=1e-9)
        # and the precursor state is the elastic limit
        eps_1 = -u1 / (sign * sol["c_l"])
        assert abs(eps_1) == pytest.approx(yield_strain(), rel=1e-12)


def test_mirror_symmetry():
    a, b = ep.solution(*FIG4), ep.solution(*FIG4[::-1])
    x = np.linspace(0.0, 0.1, 1001)
    t, x0 = 5e-6, 0.05
    sigma_a, u_a = ep.sample(x, t, x0, a)
    sigma_b, u_b = ep.sample(2 * x0 - x, t, x0, b)
    inside = np.abs(np.abs(x - x0) / t - np.array([[a["c_l"]], [a["c_b"]]])).min(axis=0) > 1.0
    np.testing.assert_allclose(sigma_a[inside], sigma_b[inside], rtol=1e-12)
    np.testing.assert_allclose(u_a[inside], -u_b[inside], rtol=1e-12)


def test_fluid_limit_without_strength():
    """Y0 -> 0: the precursor vanishes and the star state tends to the acoustic
    fluid solution sigma* = (sigma_L + sigma_R)/2, u* = (sigma_R - sigma_L)/(2 rho0 C_b);
    the precursor of amplitude hel moves them by less than 2 hel and 2 hel/(rho0 C_b)."""
    sol = ep.solution(*FIG4, y0=1.0e3)
    z_b = RHO0 * sol["c_b"]
    assert sol["sigma_star"] == pytest.approx(0.5 * sum(FIG4), abs=2.0 * sol["hel"])
    assert sol["u_star"] == pytest.approx((FIG4[1] - FIG4[0]) / (2.0 * z_b),
                                          abs=2.0 * sol["hel"] / z_b)


def test_weak_jump_is_refused():
    """Below twice the elastic limit one family stays elastic, which the tool does not
    solve: it says so instead of returning a wrong state."""
    with pytest.raises(ValueError, match="too weak"):
        ep.solution(-0.5e9, 0.0)


# ---------------------------------------------------------------------------
# the insulated-rod heat reference

L, X0 = 0.1, 0.05
MATERIALS = heat_report.read_materials(REPO / "potentials/parshikov-medin.materials")


def side(temperature, rho, name):
    return heat_report.Side(temperature, rho, MATERIALS[name])


def rod(cells, t, left, right):
    """Cell centres and the reference's temperatures there (cells = steps)."""
    x = (np.arange(cells) + 0.5) * L / cells
    return x, heat_report.finite_rod_reference(x, t, X0, L, left, right, cells=cells,
                                               steps=cells)


def images(x, t, left, right, terms=5):
    """Exact insulated rod [0, L] of one material, step T_l | T_r at X0: the initial
    profile extended evenly about 0 and L (period 2L) evolves by the heat kernel,
    a sum of erf steps at X0 + 2kL (up) and 2L - X0 + 2kL (down)."""
    s = 2.0 * math.sqrt(left.diffusivity * t)
    erf = np.vectorize(math.erf, otypes=[float])
    total = sum(0.5 * (erf((x - X0 - 2 * k * L) / s) - erf((x - (2 * L - X0) - 2 * k * L) / s))
                for k in range(-terms, terms + 1))
    return left.T + (right.T - left.T) * total


def order(errors):
    return math.log2(errors[0] / errors[1])


def test_one_material_rod_against_the_image_series():
    """Aluminium | aluminium at t = 2 s (the heat tests' time: the ends matter,
    erfc(0.05 / (2 sqrt(a t))) = 0.8 %): the reference converges to the exact
    series at second order (centred finite volumes, Crank-Nicolson with
    dt = t/cells), and its error is below 1e-3 of the jump already at 2000 cells
    (a tenth of the 1 % bound of the heat tests that compare with it)."""
    left, right = side(300.0, 2700.0, "aluminium"), side(1000.0, 2700.0, "aluminium")
    errors = []
    for cells in (1000, 2000):
        x, reference = rod(cells, 2.0, left, right)
        exact = images(x, 2.0, left, right)
        errors.append(np.abs(reference - exact).max() / 700.0)
    # the images change the profile at the ends: the test sees the insulation
    assert np.abs(images(x, 2.0, left, right) - heat_report.exact_temperature(
        x, 2.0, X0, left, right)).max() > 1e-3 * 700.0
    assert 1.8 < order(errors) < 2.2, errors
    assert errors[1] < 1e-3


@pytest.mark.parametrize("t", [0.05, 0.3])
def test_two_material_rod_against_the_erf_solution_at_early_times(t):
    """Aluminium | brass while the diffusion lengths sqrt(a t) <= 5.2 mm stay far
    from the ends 50 mm away (erfc(4.9) < 1e-10): the reference converges to the
    infinite-medium solution (42)-(43) at second order (the contact lies on a
    face, harmonic face conductances)."""
    left, right = side(300.0, 2700.0, "aluminium"), side(1000.0, 8700.0, "brass")
    assert math.erfc(X0 / (2.0 * math.sqrt(max(left.diffusivity, right.diffusivity) * t))) < 1e-10
    errors = []
    for cells in (1000, 2000):
        x, reference = rod(cells, t, left, right)
        exact = heat_report.exact_temperature(x, t, X0, left, right)
        errors.append(np.abs(reference - exact).max() / 700.0)
    assert 1.8 < order(errors) < 2.2, errors


def test_rod_reference_conserves_energy():
    """Insulated ends and conductances shared by neighbouring cells: the heat
    content sum rho Cv d T is conserved to round-off (2000 steps of sums of
    2000 terms, each with relative round-off ~1e-15: 1e-12; we allow 1e-11)."""
    left, right = side(300.0, 2700.0, "aluminium"), side(1000.0, 8700.0, "brass")
    x, reference = rod(2000, 3.0, left, right)
    capacity = np.where(x < X0, left.rho * left.cv, right.rho * right.cv)
    initial = np.where(x < X0, left.T, right.T)
    assert (capacity * reference).sum() == pytest.approx((capacity * initial).sum(), rel=1e-11)
    assert np.abs(reference - initial).max() > 100.0    # heat did flow


# ---------------------------------------------------------------------------
# Sedov-Taylor blast (tools/sedov.py)

# xi0 = alpha^(-1/(nu + 2)) from Kamm & Timmes, LA-UR-07-2849 (2007), Table 4 (gamma 1.4:
# alpha 0.984 cylindrical, 0.851 spherical) and, for gamma 5/3 spherical, the 1.15167 of
# Sedov's tables; three significant digits of alpha give xi0 to 1.5e-3 (cylindrical 1.3e-3)
@pytest.mark.parametrize("gamma, nu, xi0, tol", [
    (1.4, 2, 0.984 ** -0.25, 2e-4), (1.4, 3, 0.851 ** -0.2, 2e-4), (5.0 / 3.0, 3, 1.15167, 1e-4)])
def test_sedov_constant_matches_published_values(gamma, nu, xi0, tol):
    assert sedov.similarity_profile(gamma, nu)[4] == pytest.approx(xi0, rel=tol)


@pytest.mark.parametrize("nu", [2, 3])
def test_sedov_profile_holds_the_blast_energy(nu):
    """Kinetic plus internal energy of the exact fields at some t is the E released (to the
    accuracy of the quadrature on the profile's grid), and the shocked gas holds the mass the
    shock swept (mass conservation of the similarity solution)."""
    gamma, energy, rho0, t = 5.0 / 3.0, 2.5, 1.3, 0.07
    lam, v, g, p, xi0 = sedov.similarity_profile(gamma, nu)
    radius = sedov.shock_radius(gamma, nu, energy, rho0, t)
    rdot = 2.0 / (nu + 2.0) * radius / t
    r = lam * radius
    shell = sedov.SIGMA[nu] * r ** (nu - 1)
    e = -np.trapz((0.5 * rho0 * g * (rdot * v) ** 2 + rho0 * rdot ** 2 * p / (gamma - 1.0))
                  * shell, r)
    mass = -np.trapz(rho0 * g * shell, r)
    assert e == pytest.approx(energy, rel=1e-6)
    assert mass == pytest.approx(rho0 * sedov.SIGMA[nu] * radius ** nu / nu, rel=1e-4)
    assert g[0] == pytest.approx((gamma + 1.0) / (gamma - 1.0))
    assert sedov.density(gamma, nu, energy, rho0, t, [0.0, 1.1 * radius])[1] == rho0
    assert sedov.density(gamma, nu, energy, rho0, t, [1e-3 * radius])[0] < 1e-6
