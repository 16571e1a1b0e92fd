#!/usr/bin/python3
"""Exact solution of the 1D Riemann problem for ideal gases.

Each side K in {L, R} is an ideal gas with its own ratio of specific heats,
P = (gamma_K - 1) rho e, so the solver also covers problems such as a blast
wave with gamma 1.3 on the left and 1.4 on the right.  A different gamma on
each side changes nothing in the structure of the solution: the left wave only
"sees" the left gas and the right wave the right gas; the two are coupled only
through the continuity of pressure and velocity across the contact.

All formulas follow E.F. Toro, "Riemann Solvers and Numerical Methods for
Fluid Dynamics", 3rd ed., Springer 2009, chapter 4 (sec. 4.2: pressure
function f_K and star velocity; 4.3: Newton iteration and initial guesses;
4.4-4.5: wave structure and sampling), with gamma replaced by gamma_K inside
everything that belongs to side K.

Library use::

    from exact_riemann import star_state, sample
    p_star, u_star = star_state(1.0, 0.0, 1.0, 1.4, 0.125, 0.0, 0.1, 1.4)
    sol = sample(x, t, 0.5, (1.0, 0.0, 1.0, 1.4), (0.125, 0.0, 0.1, 1.4))
    sol["rho"], sol["u"], sol["p"], sol["e"]

Command line::

    /usr/bin/python3 tools/exact_riemann.py --left 1 0 1 1.4 \
        --right 0.125 0 0.1 1.4 --x0 0.5 --t 0.2 --xmin 0 --xmax 1 --n 101

prints comment lines starting with '#' (star state and column names
"# x rho u p e") followed by one row "x rho u p e" per sample point.
"""

import argparse
import math
import sys
from collections import namedtuple

import numpy as np

GasState = namedtuple("GasState", ["rho", "u", "p", "gamma"])
GasState.__doc__ = "Primitive state of one side: density, velocity, pressure, gamma."


# ---------------------------------------------------------------------------
# States
# ---------------------------------------------------------------------------

def as_state(obj):
    """Return a validated GasState from a dict (keys rho, u, p, gamma),
    a 4-sequence (rho, u, p, gamma) or a GasState."""
    if isinstance(obj, dict):
        state = GasState(*(float(obj[k]) for k in GasState._fields))
    else:
        values = tuple(float(v) for v in obj)
        if len(values) != 4:
            raise ValueError("a state needs 4 values (rho, u, p, gamma), got %d"
                             % len(values))
        state = GasState(*values)
    _check_state(state)
    return state


def _check_state(s):
    if not all(math.isfinite(v) for v in s):
        raise ValueError("state has non-finite values: %r" % (s,))
    if s.rho <= 0.0 or s.p <= 0.0:
        raise ValueError("density and pressure must be positive: %r" % (s,))
    if s.gamma <= 1.0:
        raise ValueError("gamma must be > 1: %r" % (s,))


def sound_speed(s):
    """Ideal-gas sound speed c = sqrt(gamma p / rho) (Toro sec. 3.1)."""
    return math.sqrt(s.gamma * s.p / s.rho)


def internal_energy(p, rho, gamma):
    """Specific internal energy e = p / ((gamma - 1) rho) (Toro sec. 1.2)."""
    return p / ((gamma - 1.0) * rho)


# ---------------------------------------------------------------------------
# Star region: pressure function and Newton iteration
# ---------------------------------------------------------------------------

def _shock_coefficient(p, s):
    """(g_K(p), B_K): g_K = sqrt(A_K / (p + B_K)), A_K = 2/((gamma+1) rho_K),
    B_K = (gamma-1)/(gamma+1) p_K (Toro sec. 4.2)."""
    b = (s.gamma - 1.0) / (s.gamma + 1.0) * s.p
    return math.sqrt(2.0 / ((s.gamma + 1.0) * s.rho * (p + b))), b


def pressure_function(p, s):
    """Toro's f_K(p) and its derivative f_K'(p) for side state s.

    Shock branch (p > p_K), Toro Proposition 4.1 (eqs. 4.6-4.8), with the
    derivative of sec. 4.3.1:
        f_K = (p - p_K) sqrt(A_K / (p + B_K)),
        A_K = 2 / ((gamma+1) rho_K),  B_K = (gamma-1)/(gamma+1) p_K.
    Rarefaction branch (p <= p_K):
        f_K = 2 c_K / (gamma-1) [ (p/p_K)^((gamma-1)/(2 gamma)) - 1 ].
    """
    g, c = s.gamma, sound_speed(s)
    if p > s.p:
        q, b = _shock_coefficient(p, s)
        return (p - s.p) * q, q * (1.0 - 0.5 * (p - s.p) / (p + b))
    ratio = p / s.p
    f = 2.0 * c / (g - 1.0) * (ratio ** ((g - 1.0) / (2.0 * g)) - 1.0)
    df = ratio ** (-(g + 1.0) / (2.0 * g)) / (s.rho * c)
    return f, df


def _total_function(p, left, right):
    """f(p) = f_L(p) + f_R(p) + (u_R - u_L) and f'(p) (Toro eq. 4.5)."""
    fl, dfl = pressure_function(p, left)
    fr, dfr = pressure_function(p, right)
    return fl + fr + (right.u - left.u), dfl + dfr


def _rarefaction_coefficient(s):
    """2 c_K / (gamma_K - 1): the velocity a rarefaction can add before the
    pressure reaches zero (f_K(0) = -2 c_K/(gamma_K - 1))."""
    return 2.0 * sound_speed(s) / (s.gamma - 1.0)


def check_no_vacuum(left, right):
    """Raise ValueError if the data generate vacuum.

    Pressure positivity condition, Toro sec. 4.3.1:
        2 c_L/(gamma_L-1) + 2 c_R/(gamma_R-1) > u_R - u_L.
    """
    critical = _rarefaction_coefficient(left) + _rarefaction_coefficient(right)
    du = right.u - left.u
    if critical <= du:
        raise ValueError(
            "vacuum is generated: pressure positivity condition violated "
            "(2c_L/(gamma_L-1) + 2c_R/(gamma_R-1) = %.6g <= u_R - u_L = %.6g); "
            "see Toro sec. 4.3.1 and 4.6" % (critical, du))


def two_rarefaction_guess(left, right):
    """Initial pressure from the two-rarefaction approximation (Toro sec. 4.3.2).

    Setting both f_K to their rarefaction branches gives, for equal gamma,
        p^z (c_L/p_L^z + c_R/p_R^z) = c_L + c_R - (gamma-1)/2 (u_R - u_L),
    z = (gamma-1)/(2 gamma).  For different gammas the exponent is replaced
    by the mean z = (z_L + z_R)/2 and each side keeps its own coefficient
    a_K = 2 c_K/(gamma_K-1):  p^z sum_K a_K / p_K^z = sum_K a_K - (u_R - u_L),
    which reduces to Toro's formula when gamma_L = gamma_R.
    """
    z = 0.25 * ((left.gamma - 1.0) / left.gamma + (right.gamma - 1.0) / right.gamma)
    al, ar = _rarefaction_coefficient(left), _rarefaction_coefficient(right)
    numerator = al + ar - (right.u - left.u)
    denominator = al / left.p ** z + ar / right.p ** z
    return (numerator / denominator) ** (1.0 / z)


def pvrs_guess(left, right):
    """Linearised (primitive variable) estimate, Toro secs. 4.3.2 and 9.3:
    p_PV = (p_L + p_R)/2 - (u_R - u_L)(rho_L + rho_R)(c_L + c_R)/8."""
    return (0.5 * (left.p + right.p) - 0.125 * (right.u - left.u)
            * (left.rho + right.rho) * (sound_speed(left) + sound_speed(right)))


def two_shock_guess(left, right):
    """Two-shock estimate (Toro sec. 4.3.2, 9.4.2): both f_K on their shock
    branches with g_K frozen at p0 = max(0, p_PV) give
    p_TS = (g_L p_L + g_R p_R - (u_R - u_L)) / (g_L + g_R)."""
    p0 = max(0.0, pvrs_guess(left, right))
    gl, gr = _shock_coefficient(p0, left)[0], _shock_coefficient(p0, right)[0]
    return (gl * left.p + gr * right.p - (right.u - left.u)) / (gl + gr)


def initial_guess(left, right):
    """Starting pressure for the Newton iteration.

    The two-rarefaction value is exact when both waves are rarefactions, but
    for strong compressions (it predicts p > max(p_L, p_R)) it overestimates
    p* by orders of magnitude when gamma is close to 1; there the smaller of
    it and the two-shock estimate is used (cf. Toro's adaptive choice,
    sec. 9.5.2).
    """
    p_tr = two_rarefaction_guess(left, right)
    if p_tr <= max(left.p, right.p):
        return p_tr
    p_ts = two_shock_guess(left, right)
    return min(p_tr, p_ts) if p_ts > 0.0 else p_tr


def _newton_step(p, f, df, lower):
    """One Newton step p - f/f', kept positive and above `lower`, the largest
    pressure known to lie below the root.

    An overshoot (only possible from the right, f > 0, as f is concave) is
    replaced by the Newton step in log p, p exp(-f/(p f')), which is always
    positive and reaches roots many decades below p in a few steps (near
    vacuum, or gamma close to 1); if that also falls below `lower`, the
    interval (lower, p) is bisected.
    """
    p_new = p - f / df
    if p_new <= lower:
        p_new = p * math.exp(-f / (p * df))
    if p_new <= lower:
        p_new = 0.5 * (lower + p)
    return p_new


def star_state(rho_l, u_l, p_l, gamma_l, rho_r, u_r, p_r, gamma_r,
               tol=1e-12, max_iter=100):
    """Return (p_star, u_star) of the Riemann problem (Toro sec. 4.3.1).

    Solves f(p) = f_L(p) + f_R(p) + u_R - u_L = 0 by Newton's method started
    from initial_guess (the two-rarefaction guess, corrected by the
    two-shock estimate for strong compressions).  f is monotone increasing and
    concave
    (Toro sec. 4.3.1), f(0) < 0 when no vacuum forms, so iterates are kept
    positive by bisecting towards the largest pressure known to give f < 0.
    Converged when the relative change 2|p_new - p|/(p_new + p) < tol
    (Toro sec. 4.3.2).  u_star from Toro eq. 4.9.

    Raises ValueError for invalid states or vacuum generation and
    RuntimeError if max_iter iterations do not converge.
    """
    left = as_state((rho_l, u_l, p_l, gamma_l))
    right = as_state((rho_r, u_r, p_r, gamma_r))
    check_no_vacuum(left, right)
    p = initial_guess(left, right)
    p_star = _solve_pressure(p, left, right, tol, max_iter)
    return p_star, star_velocity(p_star, left, right)


def _solve_pressure(p, left, right, tol, max_iter):
    """Newton iteration for f(p) = 0 from the guess p (see star_state).

    A data pressure p_L or p_R that is already an exact root (an isolated
    contact, p_L = p_R and u_L = u_R) is returned unchanged, so that case is
    reproduced to the last bit instead of to round-off.
    """
    for candidate in (left.p, right.p):
        if _total_function(candidate, left, right)[0] == 0.0:
            return candidate
    lower = 0.0  # f(0) < 0 by the positivity condition
    for _ in range(max_iter):
        f, df = _total_function(p, left, right)
        if f == 0.0:
            return p
        if f < 0.0:
            lower = max(lower, p)
        p_new = _newton_step(p, f, df, lower)
        if 2.0 * abs(p_new - p) / (p_new + p) < tol:
            return p_new
        p = p_new
    raise RuntimeError("star pressure did not converge in %d iterations "
                       "(last p = %.17g)" % (max_iter, p))


def star_velocity(p_star, left, right):
    """u* = (u_L + u_R)/2 + (f_R(p*) - f_L(p*))/2 (Toro eq. 4.9)."""
    fl = pressure_function(p_star, left)[0]
    fr = pressure_function(p_star, right)[0]
    return 0.5 * (left.u + right.u) + 0.5 * (fr - fl)


# ---------------------------------------------------------------------------
# Wave pattern and sampling (Toro sec. 4.5)
# ---------------------------------------------------------------------------
# The right side is handled by mirroring: x -> -x, u -> -u maps a right-facing
# wave onto a left-facing one, so only the left-wave formulas are coded.

def _mirror(s):
    return GasState(s.rho, -s.u, s.p, s.gamma)


def _left_wave(s, p_star, u_star):
    """(kind, head speed, tail speed, rho in star region) of the left wave.

    Toro sec. 4.4 (left shock, left rarefaction):
    Shock (p* > p_L): speed S_L = u_L - c_L sqrt((g+1)/(2g) p*/p_L + (g-1)/(2g)),
    rho*_L = rho_L (p*/p_L + g6)/(g6 p*/p_L + 1) with g6 = (g-1)/(g+1);
    head = tail = S_L.
    Rarefaction: head u_L - c_L, tail u* - c*_L, c*_L = c_L (p*/p_L)^((g-1)/(2g)),
    rho*_L = rho_L (p*/p_L)^(1/g) (isentropic).
    """
    g, c, ratio = s.gamma, sound_speed(s), p_star / s.p
    if p_star > s.p:
        speed = s.u - c * math.sqrt((g + 1.0) / (2.0 * g) * ratio
                                    + (g - 1.0) / (2.0 * g))
        g6 = (g - 1.0) / (g + 1.0)
        return "shock", speed, speed, s.rho * (ratio + g6) / (g6 * ratio + 1.0)
    c_star = c * ratio ** ((g - 1.0) / (2.0 * g))
    return "rarefaction", s.u - c, u_star - c_star, s.rho * ratio ** (1.0 / g)


def _right_wave(s, p_star, u_star):
    kind, head, tail, rho_star = _left_wave(_mirror(s), p_star, -u_star)
    return kind, -head, -tail, rho_star


def wave_pattern(left, right, tol=1e-12):
    """Describe the solution: dict with p_star, u_star, rho_star_l,
    rho_star_r, and for each wave ('left', 'right') a tuple
    (kind, head_speed, tail_speed); kind is 'shock' or 'rarefaction'
    (for a shock head == tail == shock speed).  Speeds are dx/dt."""
    left, right = as_state(left), as_state(right)
    p_star, u_star = star_state(*left, *right, tol=tol)
    kl, hl, tl, rl = _left_wave(left, p_star, u_star)
    kr, hr, tr, rr = _right_wave(right, p_star, u_star)
    return {"p_star": p_star, "u_star": u_star,
            "rho_star_l": rl, "rho_star_r": rr,
            "left": (kl, hl, tl), "right": (kr, hr, tr)}


def _sample_left_side(s, state, p_star, u_star):
    """rho, u, p at similarity speeds s = (x - x0)/t, all assumed <= u*.

    Inside the rarefaction fan (Toro sec. 4.4, left fan):
        rho = rho_L [2/(g+1) + (g-1)/((g+1) c_L) (u_L - s)]^(2/(g-1))
        u   = 2/(g+1) [c_L + (g-1)/2 u_L + s]
        p   = p_L  [2/(g+1) + (g-1)/((g+1) c_L) (u_L - s)]^(2g/(g-1))
    """
    kind, head, tail, rho_star = _left_wave(state, p_star, u_star)
    rho = np.full_like(s, state.rho)
    u = np.full_like(s, state.u)
    p = np.full_like(s, state.p)
    star = s > tail
    rho[star], u[star], p[star] = rho_star, u_star, p_star
    if kind == "rarefaction":
        fan = (s > head) & ~star
        g, c = state.gamma, sound_speed(state)
        base = 2.0 / (g + 1.0) + (g - 1.0) / ((g + 1.0) * c) * (state.u - s[fan])
        rho[fan] = state.rho * base ** (2.0 / (g - 1.0))
        u[fan] = 2.0 / (g + 1.0) * (c + 0.5 * (g - 1.0) * state.u + s[fan])
        p[fan] = state.p * base ** (2.0 * g / (g - 1.0))
    return rho, u, p


def _sample_right_side(s, state, p_star, u_star):
    rho, u, p = _sample_left_side(-s, _mirror(state), p_star, -u_star)
    return rho, -u, p


def sample(x, t, x0, left, right):
    """Exact solution at positions x and time t for a jump at x0.

    left, right: dicts (rho, u, p, gamma keys) or tuples (rho, u, p, gamma).
    Returns a dict of numpy arrays shaped like x: 'rho', 'u', 'p' and 'e'
    (specific internal energy p/((gamma-1) rho) with the gamma of the gas
    the point lies in: gamma_L left of the contact, gamma_R right of it).
    A point exactly on a discontinuity takes the state on its left side
    (Toro sec. 4.5 uses S <= u* for the left of the contact).
    At t <= 0 the initial data are returned (x <= x0 is left).
    """
    left, right = as_state(left), as_state(right)
    shape = np.shape(x)
    x = np.atleast_1d(np.asarray(x, dtype=float))
    if t <= 0.0:
        return {k: v.reshape(shape)
                for k, v in _sample_initial(x, x0, left, right).items()}
    p_star, u_star = star_state(*left, *right)
    s = (x - x0) / t
    is_left = s <= u_star
    rho, u, p = (np.empty_like(s) for _ in range(3))
    for mask, state, sampler in ((is_left, left, _sample_left_side),
                                 (~is_left, right, _sample_right_side)):
        rho[mask], u[mask], p[mask] = sampler(s[mask], state, p_star, u_star)
    gamma = np.where(is_left, left.gamma, right.gamma)
    out = {"rho": rho, "u": u, "p": p, "e": internal_energy(p, rho, gamma)}
    return {k: v.reshape(shape) for k, v in out.items()}


def _sample_initial(x, x0, left, right):
    is_left = x <= x0
    out = {}
    for key in ("rho", "u", "p", "gamma"):
        out[key] = np.where(is_left, getattr(left, key), getattr(right, key))
    gamma = out.pop("gamma")
    out["e"] = internal_energy(out["p"], out["rho"], gamma)
    return out


# ---------------------------------------------------------------------------
# Command line
# ---------------------------------------------------------------------------

def _parse_args(argv):
    ap = argparse.ArgumentParser(
        description="Exact ideal-gas Riemann solution (Toro ch. 4), "
                    "a different gamma allowed on each side.")
    state = dict(nargs=4, type=float, required=True,
                 metavar=("RHO", "U", "P", "GAMMA"))
    ap.add_argument("--left", help="left state", **state)
    ap.add_argument("--right", help="right state", **state)
    ap.add_argument("--x0", type=float, required=True, help="initial jump position")
    ap.add_argument("--t", type=float, required=True, help="time")
    ap.add_argument("--xmin", type=float, required=True)
    ap.add_argument("--xmax", type=float, required=True)
    ap.add_argument("--n", type=int, default=201, help="number of points (>= 2)")
    args = ap.parse_args(argv)
    if args.n < 2:
        ap.error("--n must be at least 2")
    return args


def main(argv=None):
    args = _parse_args(argv)
    try:
        p_star, u_star = star_state(*args.left, *args.right)
        x = np.linspace(args.xmin, args.xmax, args.n)
        sol = sample(x, args.t, args.x0, args.left, args.right)
    except ValueError as err:
        print("exact_riemann.py: error: %s" % err, file=sys.stderr)
        return 2
    print("# p_star = %.12e  u_star = %.12e" % (p_star, u_star))
    print("# x rho u p e")
    for row in zip(x, sol["rho"], sol["u"], sol["p"], sol["e"]):
        print(" ".join("%.12e" % v for v in row))
    return 0


if __name__ == "__main__":
    sys.exit(main())
