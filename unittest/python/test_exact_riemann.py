"""Tests of tools/exact_riemann.py (exact ideal-gas Riemann solver, Toro ch. 4)
and of the small analysis helpers built on it (tools/convergence.py,
tools/sod_report.py).

Run from the repository root:  /usr/bin/python3 -m pytest unittest/python

Reference values: E.F. Toro, "Riemann Solvers and Numerical Methods for Fluid
Dynamics", 3rd ed., Table 4.3 (exact star values of Tests 1-5, gamma = 1.4),
quoted there to 5-6 significant digits.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")

import convergence  # noqa: E402
import exact_riemann as er  # noqa: E402
import sod_report  # noqa: E402

SOD = ((1.0, 0.0, 1.0, 1.4), (0.125, 0.0, 0.1, 1.4))
TORO_123 = ((1.0, -2.0, 0.4, 1.4), (1.0, 2.0, 0.4, 1.4))
TORO_3 = ((1.0, 0.0, 1000.0, 1.4), (1.0, 0.0, 0.01, 1.4))
# Parshikov & Medin 2002 shock tube (SI units)
PAPER = ((1500.0, 0.0, 3.0e4, 3.0), (1200.0, 0.0, 1.0e4, 3.0))
# blast wave with different gammas (SI units)
BLAST = ((1.0, 0.0, 30.0e9, 1.3), (1.0, 0.0, 0.1e6, 1.4))
PROBLEMS = [SOD, TORO_123, TORO_3, PAPER, BLAST]
# hard for a plain Newton iteration: gamma close to 1 with a strong collision
# (two-rarefaction guess far too high) and a near-vacuum expansion (p* ~ 1e-42)
HARD = [((0.5196, 166.908, 1.3077e-05, 1.0784), (21.373, -200.05, 6.2255e-06, 1.1238)),
        ((0.42035, -0.070712, 5.4377e-06, 2.0692), (176.10, 0.0047160, 8.8362e-04, 1.0658))]


def star(problem, **kw):
    left, right = problem
    return er.star_state(*left, *right, **kw)


def energy_density(sol):
    return sol["rho"] * (sol["e"] + 0.5 * sol["u"] ** 2)


# ---------------------------------------------------------------------------
# Star state against Toro's Table 4.3
# ---------------------------------------------------------------------------

def test_sod_star_state():
    p_star, u_star = star(SOD)
    assert p_star == pytest.approx(0.30313, abs=5e-6)
    assert u_star == pytest.approx(0.92745, abs=5e-6)
    pattern = er.wave_pattern(*SOD)
    assert pattern["rho_star_l"] == pytest.approx(0.42632, abs=5e-6)
    assert pattern["rho_star_r"] == pytest.approx(0.26557, abs=5e-6)
    assert pattern["left"][0] == "rarefaction"
    assert pattern["right"][0] == "shock"


def test_toro_123_star_state():
    p_star, u_star = star(TORO_123)
    assert p_star == pytest.approx(0.00189, abs=5e-6)
    assert u_star == pytest.approx(0.0, abs=1e-12)
    pattern = er.wave_pattern(*TORO_123)
    assert pattern["rho_star_l"] == pytest.approx(0.02185, abs=5e-6)
    assert pattern["left"][0] == pattern["right"][0] == "rarefaction"


def test_toro_3_strong_blast_star_state():
    p_star, u_star = star(TORO_3)
    assert p_star == pytest.approx(460.894, abs=5e-4)
    assert u_star == pytest.approx(19.5975, abs=5e-5)
    pattern = er.wave_pattern(*TORO_3)
    assert pattern["rho_star_l"] == pytest.approx(0.57506, abs=5e-6)
    assert pattern["rho_star_r"] == pytest.approx(5.99924, abs=5e-6)


def test_toro_4_and_5_star_pressure():
    # Toro's input data are themselves rounded, hence the looser tolerance.
    test4 = ((5.99924, 19.5975, 460.894, 1.4), (5.99242, -6.19633, 46.0950, 1.4))
    p4, u4 = star(test4)
    assert p4 == pytest.approx(1691.64, rel=1e-5)
    assert u4 == pytest.approx(8.68975, rel=1e-5)
    test5 = ((1.0, -19.59745, 1000.0, 1.4), (1.0, -19.59745, 0.01, 1.4))
    p5, u5 = star(test5)
    assert p5 == pytest.approx(460.894, abs=5e-4)
    assert abs(u5) < 1e-5


@pytest.mark.parametrize("problem", PROBLEMS + HARD)
def test_star_pressure_is_root_of_pressure_function(problem):
    left, right = (er.as_state(s) for s in problem)
    p_star, u_star = star(problem)
    fl = er.pressure_function(p_star, left)[0]
    fr = er.pressure_function(p_star, right)[0]
    scale = er.sound_speed(left) + er.sound_speed(right) + abs(left.u) + abs(right.u)
    assert abs(fl + fr + right.u - left.u) < 1e-12 * scale
    # u* seen from either side agrees (Toro eqs. 4.2-4.3)
    assert left.u - fl == pytest.approx(u_star, abs=1e-12 * scale)
    assert right.u + fr == pytest.approx(u_star, abs=1e-12 * scale)


def _wave_relation_residual(side, p_star, u_star, sign):
    """Relative residual of the star state against one side's wave, from first
    principles with that side's own gamma (not through the solver's pressure
    function). Shock (p* > p_K): the momentum jump gives the mass flux
    m = (p* - p_K)/(u_K - u*), mass gives the shock speed S and rho*, and the
    energy jump (enthalpy + kinetic energy in the shock frame) must balance.
    Rarefaction: the isentrope and the Riemann invariant u -/+ 2c/(gamma - 1).
    sign: -1 left wave, +1 right wave."""
    rho, u, p, g = side
    c = np.sqrt(g * p / rho)
    if p_star > p:
        m = (p_star - p) / (u - u_star)
        s = u - m / rho
        rho_star = m / (u_star - s)
        assert rho_star > rho and sign * (s - u) > 0    # compressive, runs into the side
        ahead = g / (g - 1) * p / rho + 0.5 * (u - s) ** 2
        behind = g / (g - 1) * p_star / rho_star + 0.5 * (u_star - s) ** 2
        return abs(behind - ahead) / ahead
    rho_star = rho * (p_star / p) ** (1 / g)
    c_star = np.sqrt(g * p_star / rho_star)
    invariant = u_star - sign * 2 * c_star / (g - 1)
    return abs(invariant - (u - sign * 2 * c / (g - 1))) / (c + abs(u))


UNEQUAL = [HARD[0], HARD[1], ((1.0, 2.0, 1.0, 3.0), (0.5, -1.0, 2.0, 1.4)),
           ((1.0, -0.5, 1.0, 1.3), (1.0, 0.5, 0.5, 3.0))]


@pytest.mark.parametrize("problem", PROBLEMS + UNEQUAL)
def test_star_state_satisfies_each_sides_wave_relations(problem):
    """Independent of the pressure function: the star state satisfies the
    Rankine-Hugoniot or isentropic relations of each side, with each side's own
    gamma (gamma 3, 1.3 | 1.4, ...), for shocks and rarefactions on either side.
    The solver converges to 1e-12 relative in p, so the residuals are ~1e-12;
    1e-9 leaves room for the cancellation in p* - p_K of the weaker waves."""
    left, right = problem
    p_star, u_star = star(problem)
    assert _wave_relation_residual(left, p_star, u_star, -1) < 1e-9
    assert _wave_relation_residual(right, p_star, u_star, +1) < 1e-9


@pytest.mark.parametrize("problem", PROBLEMS)
def test_mirror_symmetry(problem):
    (rl, ul, pl, gl), (rr, ur, pr, gr) = problem
    p_star, u_star = er.star_state(rl, ul, pl, gl, rr, ur, pr, gr)
    p_mirror, u_mirror = er.star_state(rr, -ur, pr, gr, rl, -ul, pl, gl)
    assert p_mirror == pytest.approx(p_star, rel=1e-12)
    assert u_mirror == pytest.approx(-u_star, rel=1e-12, abs=1e-14)
    x = np.linspace(-1.0, 1.0, 201)
    t = 0.3 / (er.sound_speed(er.as_state(problem[0]))
               + er.sound_speed(er.as_state(problem[1])) + abs(u_star))
    sol = er.sample(x, t, 0.0, problem[0], problem[1])
    mirrored = er.sample(-x, t, 0.0, (rr, -ur, pr, gr), (rl, -ul, pl, gl))
    for key in ("rho", "p", "e"):
        assert np.allclose(sol[key], mirrored[key], rtol=1e-9)
    assert np.allclose(sol["u"], -mirrored["u"], rtol=1e-9, atol=1e-12 * abs(u_star))


def test_isolated_contact_is_exact():
    left, right = (2.0, 0.3, 5.0, 1.4), (0.5, 0.3, 5.0, 1.67)
    p_star, u_star = er.star_state(*left, *right)
    assert p_star == 5.0
    assert u_star == 0.3
    sol = er.sample(np.linspace(0.0, 1.0, 11), 1.0, 0.45, left, right)
    assert np.all(sol["p"] == 5.0) and np.all(sol["u"] == 0.3)
    assert np.all(sol["rho"][:8] == 2.0) and np.all(sol["rho"][8:] == 0.5)


# ---------------------------------------------------------------------------
# Error handling
# ---------------------------------------------------------------------------

def test_vacuum_generation_raises():
    with pytest.raises(ValueError, match="vacuum"):
        er.star_state(1.0, -20.0, 0.4, 1.4, 1.0, 20.0, 0.4, 1.4)


@pytest.mark.parametrize("bad", [(0.0, 0.0, 1.0, 1.4), (1.0, 0.0, -1.0, 1.4),
                                 (1.0, 0.0, 1.0, 1.0), (1.0, np.nan, 1.0, 1.4)])
def test_invalid_state_raises(bad):
    with pytest.raises(ValueError):
        er.star_state(*bad, *SOD[1])


def test_iteration_limit_raises():
    with pytest.raises(RuntimeError, match="converge"):
        star(TORO_3, max_iter=1)


# ---------------------------------------------------------------------------
# Sampled solution
# ---------------------------------------------------------------------------

def test_sample_accepts_dicts_scalars_and_initial_time():
    keys = ("rho", "u", "p", "gamma")
    left, right = (dict(zip(keys, s)) for s in SOD)
    sol = er.sample(0.7, 0.2, 0.5, left, right)
    assert np.shape(sol["rho"]) == ()
    assert float(sol["p"]) == pytest.approx(0.30313, abs=5e-6)
    init = er.sample(np.array([0.2, 0.8]), 0.0, 0.5, left, right)
    assert list(init["rho"]) == [1.0, 0.125]
    assert list(init["e"]) == pytest.approx([2.5, 2.0])


def test_rarefaction_fan_joins_neighbouring_states():
    pattern = er.wave_pattern(*SOD)
    _, head, tail = pattern["left"]
    eps = 1e-9
    s = np.array([head - eps, head + eps, tail - eps, tail + eps])
    sol = er.sample(s, 1.0, 0.0, *SOD)
    for key in ("rho", "u", "p"):
        assert sol[key][0] == pytest.approx(sol[key][1], rel=1e-7, abs=1e-7)
        assert sol[key][2] == pytest.approx(sol[key][3], rel=1e-7, abs=1e-7)


def test_different_gammas_contact_conditions():
    """Blast wave, gamma 1.3 | 1.4: p and u continuous across the contact,
    e computed with each side's own gamma."""
    pattern = er.wave_pattern(*BLAST)
    p_star, u_star = pattern["p_star"], pattern["u_star"]
    t, eps = 1e-6, 1e-9
    x = np.array([u_star - eps, u_star + eps]) * t
    sol = er.sample(x, t, 0.0, *BLAST)
    assert np.allclose(sol["p"], p_star, rtol=1e-12)
    assert np.allclose(sol["u"], u_star, rtol=1e-12)
    assert sol["rho"][0] == pytest.approx(pattern["rho_star_l"], rel=1e-12)
    assert sol["rho"][1] == pytest.approx(pattern["rho_star_r"], rel=1e-12)
    assert sol["e"][0] == pytest.approx(p_star / (0.3 * pattern["rho_star_l"]), rel=1e-12)
    assert sol["e"][1] == pytest.approx(p_star / (0.4 * pattern["rho_star_r"]), rel=1e-12)


def _shock_position_on_grid(x, p):
    """Right-most strong pressure jump of a sampled profile."""
    jumps = np.abs(np.diff(p)) > 0.1 * (p.max() - p.min())
    k = np.nonzero(jumps)[0][-1]
    return 0.5 * (x[k] + x[k + 1])


@pytest.mark.parametrize("problem", [SOD, BLAST, PAPER], ids=["sod", "blast", "paper"])
def test_rankine_hugoniot_across_right_shock(problem):
    """Mass, momentum and energy fluxes balance across the right shock."""
    pattern = er.wave_pattern(*problem)
    assert pattern["right"][0] == "shock"
    speed = pattern["right"][1]
    t = 1.0 / abs(speed)
    # shock located from the sampled solution on a fine grid
    x = np.linspace(-2.0, 2.0, 40001)
    sol = er.sample(x, t, 0.0, *problem)
    assert _shock_position_on_grid(x, sol["p"]) / t == pytest.approx(speed, abs=1e-4 * abs(speed))
    # states immediately behind (1) and ahead of (2) the shock
    pair = er.sample(np.array([speed * t * (1 - 1e-9), speed * t * (1 + 1e-9)]),
                     t, 0.0, *problem)
    rho, u, p = pair["rho"], pair["u"], pair["p"]
    mass = rho * u
    s_mass = (mass[1] - mass[0]) / (rho[1] - rho[0])
    assert s_mass == pytest.approx(speed, rel=1e-8)
    momentum_flux = rho * u ** 2 + p
    assert s_mass * (mass[1] - mass[0]) == pytest.approx(
        momentum_flux[1] - momentum_flux[0], rel=1e-8)
    energy = energy_density(pair)
    assert s_mass * (energy[1] - energy[0]) == pytest.approx(
        u[1] * (energy[1] + p[1]) - u[0] * (energy[0] + p[0]), rel=1e-8)


def _integrate_exact(field, problem, x0, t, a, b, order=20):
    """Integral of a sampled field over [a, b] by Gauss-Legendre quadrature
    on segments whose ends include every wave position at time t."""
    pattern = er.wave_pattern(*problem)
    waves = [pattern["left"][1], pattern["left"][2], pattern["u_star"],
             pattern["right"][1], pattern["right"][2]]
    cuts = sorted({a, b, *(x0 + s * t for s in waves if a < x0 + s * t < b)})
    nodes, weights = np.polynomial.legendre.leggauss(order)
    total = 0.0
    for lo, hi in zip(cuts[:-1], cuts[1:]):
        xs = 0.5 * (hi - lo) * nodes + 0.5 * (hi + lo)
        total += 0.5 * (hi - lo) * np.dot(weights, field(er.sample(xs, t, x0, *problem)))
    return total


def test_paper_case_conserves_mass_momentum_energy():
    """Parshikov & Medin shock tube on [0, 0.1] m, jump at 0.05 m, t = 4 ms:
    the waves stay inside, so mass and energy are conserved and momentum grows
    by the boundary pressure difference (P1 - P2) t."""
    (rho1, _, p1, g1), (rho2, _, p2, g2) = PAPER
    a, b, x0, t = 0.0, 0.1, 0.05, 0.004
    pattern = er.wave_pattern(*PAPER)
    assert x0 + pattern["left"][1] * t > a and x0 + pattern["right"][1] * t < b
    mass = _integrate_exact(lambda s: s["rho"], PAPER, x0, t, a, b)
    assert mass == pytest.approx((rho1 + rho2) * 0.05, rel=1e-6)
    momentum = _integrate_exact(lambda s: s["rho"] * s["u"], PAPER, x0, t, a, b)
    assert momentum == pytest.approx((p1 - p2) * t, rel=1e-6)
    energy = _integrate_exact(energy_density, PAPER, x0, t, a, b)
    assert energy == pytest.approx((p1 / (g1 - 1) + p2 / (g2 - 1)) * 0.05, rel=1e-6)


def test_paper_case_wave_pattern():
    pattern = er.wave_pattern(*PAPER)
    assert pattern["left"][0] == "rarefaction" and pattern["right"][0] == "shock"
    assert 1.0e4 < pattern["p_star"] < 3.0e4 and pattern["u_star"] > 0.0
    # rarefaction head moves with the left sound speed sqrt(3 * 3e4 / 1500)
    assert pattern["left"][1] == pytest.approx(-np.sqrt(60.0), rel=1e-14)


def test_cli_prints_table():
    script = os.path.join(TOOLS, "exact_riemann.py")
    out = subprocess.run(
        [sys.executable, script, "--left", "1", "0", "1", "1.4",
         "--right", "0.125", "0", "0.1", "1.4", "--x0", "0.5", "--t", "0.2",
         "--xmin", "0", "--xmax", "1", "--n", "11"],
        check=True, capture_output=True, text=True).stdout
    assert "# x rho u p e" in out
    table = np.loadtxt(out.splitlines())
    assert table.shape == (11, 5)
    sol = er.sample(table[:, 0], 0.2, 0.5, *SOD)
    for k, key in enumerate(("rho", "u", "p", "e"), start=1):
        assert np.allclose(table[:, k], sol[key], rtol=1e-11, atol=1e-12)


# ---------------------------------------------------------------------------
# Helpers: convergence.py and sod_report.py
# ---------------------------------------------------------------------------

def test_convergence_orders():
    ns = [100, 200, 400, 800]
    errs = [3.0 * n ** -1.5 for n in ns]
    assert convergence.fit_order(ns, errs) == pytest.approx(1.5, rel=1e-12)
    assert convergence.observed_orders(ns, errs) == pytest.approx([1.5] * 3, rel=1e-12)
    with pytest.raises(ValueError):
        convergence.fit_order([100], [1.0])


def test_error_at_cost_is_log_log_inside_the_range():
    # a power law err = cost^-2 is a straight line in log-log: exact at any cost inside,
    # whatever order the points come in; outside the range, or from one point, no value
    costs, errors = [4.0, 1.0, 16.0], [4.0 ** -2, 1.0, 16.0 ** -2]
    assert convergence.error_at_cost(costs, errors, 2.0) == pytest.approx(0.25, rel=1e-12)
    assert convergence.error_at_cost(costs, errors, 16.0) == pytest.approx(16.0 ** -2, rel=1e-12)
    assert convergence.error_at_cost(costs, errors, 0.5) is None
    assert convergence.error_at_cost(costs, errors, 17.0) is None
    assert convergence.error_at_cost([1.0], [1.0], 1.0) is None


def _write_dump(path, snapshots):
    header = "ITEM: ATOMS id x vx c_state[1] c_state[2]"
    with open(path, "w") as fh:
        for step, x, sol in snapshots:
            fh.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n" % (step, len(x)))
            fh.write("ITEM: BOX BOUNDS pp ss ss\n0 1\n-0.5 0.5\n-0.5 0.5\n%s\n" % header)
            for i, row in enumerate(zip(x, sol["u"], sol["rho"], sol["e"])):
                fh.write("%d %s\n" % (i + 1, " ".join("%.16g" % v for v in row)))
        fh.write("ITEM: TIMESTEP\n9999\nITEM: NUMBER OF ATOMS\n5\n")  # truncated


def test_sod_report_on_exact_data(tmp_path):
    x = np.linspace(0.0, 1.0, 301)
    dump = tmp_path / "sod.dump"
    _write_dump(dump, [(0, x, er.sample(x, 0.0, 0.5, *SOD)),
                       (2000, x, er.sample(x, 0.2, 0.5, *SOD))])
    out_json, out_png = tmp_path / "e.json", tmp_path / "p.png"
    script = os.path.join(TOOLS, "sod_report.py")
    args = ["--dump", str(dump), "--t", "0.2", "--x0", "0.5",
            "--left", "1", "0", "1", "1.4", "--right", "0.125", "0", "0.1", "1.4",
            "--xmin", "0.1", "--xmax", "0.9", "--json", str(out_json), "--png", str(out_png)]
    out = subprocess.run([sys.executable, script] + args, check=True,
                         capture_output=True, text=True).stdout
    lines = [ln.split() for ln in out.splitlines() if ln.startswith("L1 ")]
    assert [ln[1] for ln in lines] == ["rho", "u", "p", "e"]
    assert all(float(ln[2]) < 1e-12 for ln in lines)
    errors = json.loads(out_json.read_text())
    assert errors["n_particles"] == np.count_nonzero((x >= 0.1) & (x <= 0.9))
    assert errors["t"] == 0.2
    assert out_png.stat().st_size > 0


def test_sod_report_error_normalisation():
    """A uniform density offset d gives L1(rho) = d / |rho_L - rho_R|, and a
    velocity offset d gives L1(u) = d / |u*|."""
    x = np.linspace(0.0, 1.0, 101)
    num = {k: v.copy() for k, v in er.sample(x, 0.2, 0.5, *SOD).items()}
    num["rho"] += 0.0875
    num["u"] += 0.01
    errors = sod_report.l1_errors(x, num, 0.2, 0.5, *SOD)
    assert errors["rho"] == pytest.approx(0.1, rel=1e-12)
    assert errors["u"] == pytest.approx(0.01 / star(SOD)[1], rel=1e-12)
    assert errors["p"] == 0.0 and errors["e"] == 0.0
