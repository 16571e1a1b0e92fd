"""The paper's Fig. 3 shock tube against the exact solution (tools/exact_riemann.py).

Bounds and why:
- L1 errors (normalised by each jump, tools/sod_report.py) at N = 200 below
  0.05: a first-order scheme smears each of the three waves over a few
  particles; three waves of ~6 particles at half the jump on average give
  3 * 6 * 0.5 / 200 = 0.045.
- The errors fall monotonically from N = 200 to 400 to 800.
- Plateaus: the pressure between rarefaction tail and contact within 0.5 %
  of the exact p* (a plateau far from the waves carries only round-off and
  the start-up error, which is a shrinking fraction of the particles), and
  the shock within 3 particle spacings of its exact position.
- The shocked plateau's pressure within 3 % of p* with the paper's continuity
  equation (14) (`continuity contact`, named in run_sod's input): its known
  limitation (doc/validation.md) is a post-shock pressure ~1.5 % low at every
  resolution, since behind the shock the density from (14) departs from
  m/spacing; 3 % is twice that deficit, an upper bound only (a scheme without
  the deficit passes).  With the standard continuity equation
  (`continuity mean`) the Rankine-Hugoniot state is recovered: post-shock
  density within 0.5 % of the exact value.
- `transport contact` (particles move with the kernel mean of their contact
  velocity corrections) keeps (14) and the spacing consistent in 1D: the
  shocked density and pressure within 0.5 % of Rankine-Hugoniot (as for
  `continuity mean`; the paper's method is 1-2 % off), and the L1 density
  error keeps falling: by at least 1.4x per doubling of N from 400 to 1600
  (observed order 0.6; the paper's method falls by 1.2x and 1.17x).
- Method muscl (the default): a second-order scheme's L1 density error on a
  Riemann problem converges at about 0.65-0.8 in N, not 2, because the
  contact discontinuity smears over a number of particles that grows as
  N^(1/2) to N^(1/3) (doc/theory.md); the issue's target, order >= 0.6 from
  N = 100 to 800, for Fig. 3 and for Sod's (1978) gamma 1.4 problem, and the
  shocked plateau within 0.5 % of Rankine-Hugoniot, as for the consistent
  continuity forms of the paper's method.
"""

import json
import re

import numpy as np
import pytest

import exact_riemann
import sod_report
from conftest import run_example

LEFT = (1500.0, 0.0, 3.0e4, 3.0)
RIGHT = (1200.0, 0.0, 1.0e4, 3.0)
X0 = 0.05


def run_sod(tmp_path, n, continuity="contact", scheme="euler", transport="particle",
            method="paper", case="paper", keywords=""):
    """Runs examples/sod; method paper (the default here: most tests below are about the
    paper's scheme) or muscl (then continuity and transport do not apply and the scheme is
    the method's default, kdk); KEYWORDS: more pair_style keywords (-var extra)."""
    extra = ("N", n, "method", method, "case", case)
    if keywords:
        extra += ("extra", keywords)
    if method == "paper":
        extra += ("continuity", continuity, "scheme", scheme, "transport", transport)
    else:
        scheme = "default"
    done = run_example("sod/in.sod", tmp_path, *extra)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    printed = dict(re.findall(r"^L1 (\w+) (\S+)$", done.stdout, re.M))
    tag = method if method != "paper" else continuity + ("-transport" if transport == "contact" else "")
    name = {"sod": "sod1978", "toro123": "toro123", "shock2d": "shock2d"}.get(case, "sod")
    stem = tmp_path / f"{name}_N{n}_{scheme}_{tag}"
    errors = json.loads(stem.with_suffix(".json").read_text())
    assert set(printed) == {"rho", "u", "p", "e"}
    for q in printed:
        assert float(printed[q]) == pytest.approx(errors[q], rel=1e-3)
    assert stem.with_suffix(".png").stat().st_size > 10000
    _, _, columns = sod_report.read_last_snapshot(stem.with_suffix(".dump"))
    return errors, columns


def plateau_values(columns, t, xa, xb):
    x = columns["x"]
    inside = (x > xa) & (x < xb)
    rho = columns["c_state[1]"][inside]
    e = columns["c_state[2]"][inside]
    return rho.mean(), ((3.0 - 1.0) * rho * e).mean()


@pytest.fixture(scope="module")
def sod_runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sod")
    return {n: run_sod(tmp, n) for n in (200, 400, 800)}


def test_sod_error_bound_at_paper_resolution(sod_runs):
    errors, _ = sod_runs[200]
    for q in ("rho", "u", "p", "e"):
        assert errors[q] < 0.05, (q, errors[q])


def test_sod_errors_fall_with_resolution(sod_runs):
    for q in ("rho", "u", "p", "e"):
        e200, e400, e800 = (sod_runs[n][0][q] for n in (200, 400, 800))
        assert e200 > e400 > e800, (q, e200, e400, e800)


def test_sod_waves_and_plateaus(sod_runs):
    errors, columns = sod_runs[800]
    t = errors["t"]
    wave = exact_riemann.wave_pattern(LEFT, RIGHT)
    p_star, u_star = wave["p_star"], wave["u_star"]
    contact = X0 + u_star * t
    rarefaction_tail = X0 + wave["left"][2] * t
    shock = X0 + wave["right"][1] * t
    dx = 0.1 / 800
    # between rarefaction tail and contact: pressure = p*
    _, p_left = plateau_values(columns, t, rarefaction_tail + 10 * dx, contact - 10 * dx)
    assert p_left == pytest.approx(p_star, rel=5e-3)
    # shock position: where the velocity crosses u*/2
    x, u = columns["x"], columns["vx"]
    order = np.argsort(x)
    x, u = x[order], u[order]
    right = x > contact + 10 * dx
    crossing = x[right][np.argmax(u[right] < 0.5 * u_star)]
    assert abs(crossing - shock) < 3 * dx
    # the shocked plateau: within 3 % of p* (eq. (14) of the paper is 1-2 % low)
    _, p_shocked = plateau_values(columns, t, contact + 10 * dx, shock - 10 * dx)
    assert abs(p_star - p_shocked) / p_star < 0.03


def assert_rankine_hugoniot_plateau(errors, columns, n):
    """The shocked plateau (between contact and shock) within 0.5 % of the exact state."""
    t = errors["t"]
    wave = exact_riemann.wave_pattern(LEFT, RIGHT)
    contact = X0 + wave["u_star"] * t
    shock = X0 + wave["right"][1] * t
    dx = 0.1 / n
    rho_shocked, p_shocked = plateau_values(columns, t, contact + 20 * dx, shock - 10 * dx)
    assert rho_shocked == pytest.approx(wave["rho_star_r"], rel=5e-3)
    assert p_shocked == pytest.approx(wave["p_star"], rel=5e-3)


def test_mean_continuity_recovers_the_shocked_state(tmp_path):
    assert_rankine_hugoniot_plateau(*run_sod(tmp_path, 800, continuity="mean"), 800)


def test_kdk_scheme_runs_the_shock_tube(tmp_path):
    errors, _ = run_sod(tmp_path, 200, scheme="kdk")
    for q in ("rho", "u", "p", "e"):
        assert errors[q] < 0.05, (q, errors[q])


def test_transport_contact_recovers_the_shocked_state_and_converges(tmp_path):
    runs = {n: run_sod(tmp_path, n, transport="contact") for n in (400, 800, 1600)}
    assert_rankine_hugoniot_plateau(*runs[800], 800)
    l1 = [runs[n][0]["rho"] for n in (400, 800, 1600)]
    assert l1[0] / l1[1] > 1.4 and l1[1] / l1[2] > 1.4, l1


def observed_order(l1, ns):
    """Least-squares slope of -log L1 against log N."""
    return -np.polyfit(np.log(ns), np.log(l1), 1)[0]


@pytest.mark.parametrize("case", ["paper", "sod"])
def test_muscl_converges_at_second_order_rates(tmp_path, case):
    ns = (100, 200, 400, 800)
    runs = {n: run_sod(tmp_path, n, method="muscl", case=case) for n in ns}
    l1 = [runs[n][0]["rho"] for n in ns]
    assert observed_order(l1, ns) >= 0.6, l1
    if case == "paper":
        assert_rankine_hugoniot_plateau(*runs[800], 800)


def test_double_rarefaction_to_near_vacuum(tmp_path):
    """Toro's 123 problem (examples/sod -var case toro123: the gas between the fans thins to
    rho* = 0.0219, its particles grow 46x; one run with the pair's default growth, which
    enlarges the neighbour reach as they grow): method muscl stays
    stable and positive near vacuum, converges (L1 rho at N = 400 below 0.01, about 1.5x
    the 6.4e-3 measured, and falling from N = 200), and keeps the problem's mirror symmetry
    about x = 0.5 (u(x) = -u(1 - x)) to the dump's digits."""
    l1 = {}
    for n in (200, 400):
        errors, columns = run_sod(tmp_path, n, method="muscl", case="toro123")
        l1[n] = errors["rho"]
        x, u, rho = columns["x"], columns["vx"], columns["c_state[1]"]
        assert (rho > 0).all() and np.isfinite(rho).all()
        order = np.argsort(x)
        inside = (x[order] > -0.4) & (x[order] < 1.4)    # away from the periodic seam
        xs, us = x[order][inside], u[order][inside]
        # to the 6 significant digits of the example's dump
        np.testing.assert_allclose(1.0 - xs[::-1], xs, rtol=0, atol=2e-6)
        np.testing.assert_allclose(-us[::-1], us, rtol=0, atol=2e-5)
    assert l1[400] < 0.01 and l1[400] < l1[200], l1


def entropy_errors(columns, n):
    """|A / A_exact - 1| of the particles of Sod's (1978) star region at t = 0.2 (between the
    rarefaction tail and the shock, 4 spacings clear of both), A = P / rho^gamma the specific
    entropy: exact 1 for the left gas (ids 1..n: the example creates the high-pressure half
    [-L/2, L/2] first) and p* / rho*_R^gamma for the shocked right gas."""
    left, right = dict(rho=1.0, u=0.0, p=1.0, gamma=1.4), dict(rho=0.125, u=0.0, p=0.1, gamma=1.4)
    waves = exact_riemann.wave_pattern(left, right)
    x, rho, e = columns["x"], columns["c_state[1]"], columns["c_state[2]"]
    entropy = 0.4 * rho * e / rho ** 1.4
    exact = np.where(columns["id"] <= n, 1.0, waves["p_star"] / waves["rho_star_r"] ** 1.4)
    dx, t = 1.0 / n, 0.2
    star = (x > 0.5 + waves["left"][2] * t + 4 * dx) & (x < 0.5 + waves["right"][1] * t - 4 * dx)
    return np.abs(entropy[star] / exact[star] - 1.0)


def test_contact_keeps_each_gas_entropy(tmp_path):
    """Sod (1978) at N = 400, method muscl: between the rarefaction and the shock every
    particle keeps its own gas's specific entropy (both gases are isentropic there; the right
    one was shocked once) within 10 %, but for the two particles of the initial jump, whose
    start-up error (as Noh's wall heating, every scheme without initial smoothing has one)
    stays with them. With `work contact` (the paper's energy shares (16) at the contact
    velocity) the contact's energy flux moves energy across the contact discontinuity, which
    the summed volumes cannot follow: the error spreads beyond those two particles (the light
    gas's next particles end with tens of per cent too much entropy, doc/pair_sph_riemann.md)."""
    off = {}
    for keywords in ("", "work contact"):
        _, columns = run_sod(tmp_path / (keywords or "default").replace(" ", "_"), 400,
                             method="muscl", case="sod", keywords=keywords)
        off[keywords] = int((entropy_errors(columns, 400) > 0.1).sum())
    assert off[""] <= 2, off
    assert off["work contact"] > 2, off


def contact_pressure_error(columns, n):
    """The largest |P / p* - 1| of the particles within 2 spacings of the exact contact of
    examples/sod -var case shock2d (LAMMPS's shock tube on a line) at t = 20."""
    left, right = dict(rho=1.0, u=0.0, p=1.0, gamma=1.4), dict(rho=0.25, u=0.0, p=0.25, gamma=1.4)
    waves = exact_riemann.wave_pattern(left, right)
    dx = 100.0 / n
    x, rho, e = columns["x"], columns["c_state[1]"], columns["c_state[2]"]
    near = np.abs(x - (50.0 + waves["u_star"] * 20.0)) < 2.0 * dx
    return float(np.abs(0.4 * rho[near] * e[near] / waves["p_star"] - 1.0).max())


def test_volume_entropy_joins_unequal_masses_at_equal_pressure(tmp_path):
    """LAMMPS's shock tube on a line (one lattice: the masses, 1 | 0.25 per spacing, carry the
    density step): the contact the flow forms joins particles of unequal masses and spacings.
    With the number density each of the two particles there takes in the other side's
    spacing, and their pressures stay off p* by 18 % and 15 % at N = 100 and 200 (measured);
    with the entropy-weighted volumes (volume entropy, core/volume_weights.h: at equal
    pressure a neighbour counts by its volume) by 7.6 % at both (0.43x and 0.51x): we require
    less than 2/3 of the number density's error, a margin above those ratios for the start-up
    that sets this error; the L1 density error is lower at both resolutions and still
    converges (order >= 0.6, the issue's bound for the default)."""
    l1, off = {}, {}
    for keywords in ("", "volume entropy"):
        for n in (100, 200):
            errors, columns = run_sod(tmp_path / f"{keywords or 'number'}_{n}".replace(" ", "_"),
                                      n, method="muscl", case="shock2d", keywords=keywords)
            l1[keywords, n] = errors["rho"]
            off[keywords, n] = contact_pressure_error(columns, n)
    for n in (100, 200):
        assert off["volume entropy", n] < 2.0 / 3.0 * off["", n], off
        assert l1["volume entropy", n] < l1["", n], l1
    assert observed_order([l1["volume entropy", n] for n in (100, 200)], (100, 200)) >= 0.6, l1
