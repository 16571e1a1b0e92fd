#!/usr/bin/python3
"""The Sedov-Taylor point blast in a cold uniform ideal gas: the exact similarity solution.

An energy E released at a point (nu = 3, spherical), on a line (nu = 2, cylindrical, E per
unit length) or a plane (nu = 1, E per unit area) of a gas of density rho0 and zero pressure
drives a strong shock to R(t) = xi0 (E t^2 / rho0)^(1/(nu + 2)) (Sedov, Similarity and
dimensional methods in mechanics, 1959, ch. IV; Taylor, Proc. R. Soc. A 201 (1950) 159).
Behind it, with lambda = r / R and Rdot = dR/dt = delta R / t, delta = 2 / (nu + 2):

    u = Rdot V(lambda),  rho = rho0 G(lambda),  p = rho0 Rdot^2 P(lambda).

The Euler equations become three ordinary differential equations in lambda (continuity,
momentum, and entropy conserved along the flow; R Rddot / Rdot^2 = -nu / 2):

    (V - lambda) G' + G V'                 = -(nu - 1) G V / lambda
    (V - lambda) V' + P' / G               =  nu V / 2
    (V - lambda) (P' / P - gamma G' / G)   =  nu

with the strong-shock (Rankine-Hugoniot) values at lambda = 1: V = 2 / (gamma + 1),
G = (gamma + 1) / (gamma - 1), P = 2 / (gamma + 1).  They are integrated from the shock to
the centre (scipy's solve_ivp, a linear solve for the three derivatives at each lambda), and
the energy E = rho0 Rdot^2 R^nu sigma_nu I, I = int_0^1 (G V^2 / 2 + P / (gamma - 1))
lambda^(nu - 1) d lambda, sigma = 2, 2 pi, 4 pi, gives xi0 = (delta^2 sigma I)^(-1/(nu + 2)).
Checks (unittest/python/test_references.py): xi0 = 1.0328 (gamma 1.4, spherical) and 1.0040
(gamma 1.4, cylindrical), the values of Kamm & Timmes, LA-UR-07-2849 (2007) (alpha =
xi0^-(nu + 2) = 0.851 and 0.984).

Command line: tools/sedov.py --gamma G --nu NU [--E E --rho0 RHO --t T] prints xi0, and with
--t the shock radius and the peak density."""

import argparse
import functools
import sys

import numpy as np
from scipy.integrate import solve_ivp

SIGMA = {1: 2.0, 2: 2.0 * np.pi, 3: 4.0 * np.pi}
LAMBDA_MIN = 1.0e-6    # the integration stops here: G ~ lambda^(nu/(gamma-1)) is 0 to round-off


def _derivatives(lam, y, gamma, nu):
    v, g, p = y
    w = v - lam
    a = np.array([[w, g, 0.0],
                  [0.0, w, 1.0 / g],
                  [-gamma * w / g, 0.0, w / p]])
    b = np.array([-(nu - 1) * g * v / lam, 0.5 * nu * v, nu])
    dg, dv, dp = np.linalg.solve(a, b)
    return [dv, dg, dp]


@functools.lru_cache(maxsize=None)
def similarity_profile(gamma, nu, points=4000):
    """(lambda, V, G, P, xi0): the similarity functions on `points` values of lambda from 1
    down to LAMBDA_MIN (decreasing) and the shock-radius constant xi0."""
    if nu not in SIGMA:
        raise ValueError("nu must be 1, 2 or 3, not %r" % (nu,))
    if not gamma > 1.0:
        raise ValueError("gamma must exceed 1, not %r" % (gamma,))
    y0 = [2.0 / (gamma + 1.0), (gamma + 1.0) / (gamma - 1.0), 2.0 / (gamma + 1.0)]
    lam = np.concatenate([np.linspace(1.0, 0.01, points), np.geomspace(0.01, LAMBDA_MIN, 200)[1:]])
    sol = solve_ivp(_derivatives, (1.0, LAMBDA_MIN), y0, t_eval=lam, args=(gamma, nu),
                    method="LSODA", rtol=1e-11, atol=1e-14)
    if not sol.success:
        raise RuntimeError("Sedov similarity ODEs: %s" % sol.message)
    v, g, p = sol.y
    integrand = (0.5 * g * v ** 2 + p / (gamma - 1.0)) * lam ** (nu - 1)
    energy_integral = -np.trapz(integrand, lam)    # lambda decreases
    delta = 2.0 / (nu + 2.0)
    xi0 = (delta ** 2 * SIGMA[nu] * energy_integral) ** (-1.0 / (nu + 2.0))
    return lam, v, g, p, xi0


def shock_radius(gamma, nu, energy, rho0, t):
    xi0 = similarity_profile(gamma, nu)[4]
    return xi0 * (energy * t ** 2 / rho0) ** (1.0 / (nu + 2.0))


def time_of_radius(gamma, nu, energy, rho0, radius):
    """The time at which the shock reaches `radius`."""
    xi0 = similarity_profile(gamma, nu)[4]
    return (radius / xi0) ** (0.5 * (nu + 2.0)) * np.sqrt(rho0 / energy)


def density(gamma, nu, energy, rho0, t, r):
    """The exact density at radii r (rho0 outside the shock)."""
    lam, _, g, _, _ = similarity_profile(gamma, nu)
    radius = shock_radius(gamma, nu, energy, rho0, t)
    x = np.asarray(r, dtype=float) / radius
    inside = np.interp(x, lam[::-1], g[::-1], left=0.0)
    return rho0 * np.where(x <= 1.0, inside, 1.0)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gamma", type=float, required=True)
    ap.add_argument("--nu", type=int, required=True, help="1 planar, 2 cylindrical, 3 spherical")
    ap.add_argument("--E", type=float, default=1.0)
    ap.add_argument("--rho0", type=float, default=1.0)
    ap.add_argument("--t", type=float)
    a = ap.parse_args(argv)
    xi0 = similarity_profile(a.gamma, a.nu)[4]
    print("xi0 %.6f" % xi0)
    if a.t is not None:
        print("R %.6g" % shock_radius(a.gamma, a.nu, a.E, a.rho0, a.t))
        print("peak_density %.6g" % (a.rho0 * (a.gamma + 1.0) / (a.gamma - 1.0)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
