"""L1 errors of 1D profiles against the exact Riemann solution (tools/exact_riemann.py).

For q in rho, u, p, e:

    L1(q) = sum_i w_i |q_num,i - q_exact(x_i)| / sum_i w_i   (xmin <= x_i <= xmax)
            divided by a scale of q,

with w_i the particle's length along x (half the distance between its two
neighbours in x), so that the norm is the usual integral over x, whatever
the particle spacing (a compressed shell of many particles is not
over-weighted).  The scale of q is the range (max - min) of the exact
solution over [xmin, xmax]: for a Sod-type problem that is the initial jump
of rho, p and e and |u*| for the velocity; for a blast wave with equal
initial densities it is the height of the density spike.  Should a range
vanish it falls back to max |q_exact| and then to 1.

Pressure of each particle: P = (gamma - 1) rho e, with gamma_L for particles
left of (or on) the exact contact position x0 + u* t and gamma_R right of it.

Used by tools/sod_report.py (the Sod and blast examples) and
tools/elastic_plastic_riemann.py (length_weights).
"""

import math

import numpy as np

import exact_riemann

QUANTITIES = ("rho", "u", "p", "e")



def contact_position(t, x0, left, right):
    """Exact contact position x0 + u* t."""
    left, right = exact_riemann.as_state(left), exact_riemann.as_state(right)
    u_star = exact_riemann.star_state(*left, *right)[1]
    return x0 + u_star * t


def particle_pressure(x, rho, e, x_contact, gamma_l, gamma_r):
    """P = (gamma - 1) rho e with the gamma of the particle's side."""
    gamma = np.where(np.asarray(x) <= x_contact, gamma_l, gamma_r)
    return (gamma - 1.0) * np.asarray(rho) * np.asarray(e)


def _first_nonzero(*values):
    for v in values:
        if v > 0.0:
            return v
    return 1.0


def window(x, xmin, xmax):
    lo = -math.inf if xmin is None else xmin
    hi = math.inf if xmax is None else xmax
    mask = (x >= lo) & (x <= hi)
    if not mask.any():
        raise ValueError("no particles in [%s, %s]" % (xmin, xmax))
    return mask


def length_weights(x):
    """Length along x of each particle: half the distance between its
    neighbours in x (one-sided at the ends of the set)."""
    x = np.asarray(x, dtype=float)
    if x.size < 2:
        return np.ones_like(x)
    order = np.argsort(x)
    xs = x[order]
    edges = np.concatenate(([xs[0] - 0.5 * (xs[1] - xs[0])], 0.5 * (xs[1:] + xs[:-1]),
                            [xs[-1] + 0.5 * (xs[-1] - xs[-2])]))
    w = np.empty_like(x)
    w[order] = np.diff(edges)
    return w


def exact_scales(t, x0, left, right, xmin, xmax, n=20001):
    """Range of each exact profile over the window (see module docstring)."""
    grid = np.linspace(xmin, xmax, n)
    exact = exact_riemann.sample(grid, t, x0, left, right)
    scales = {}
    for q in QUANTITIES:
        scales[q] = _first_nonzero(float(np.ptp(exact[q])), float(np.abs(exact[q]).max()))
    return scales


def l1_errors(x, num, t, x0, left, right, xmin=None, xmax=None):
    """Normalised, length-weighted L1 errors of num = {'rho','u','p','e':
    arrays} against the exact solution at the particle positions x.  Returns
    a dict with keys rho, u, p, e, n_particles (particles in the window), t
    and scales."""
    x = np.asarray(x, dtype=float)
    mask = window(x, xmin, xmax)
    exact = exact_riemann.sample(x[mask], t, x0, left, right)
    lo = x[mask].min() if xmin is None else xmin
    hi = x[mask].max() if xmax is None else xmax
    scales = exact_scales(t, x0, left, right, lo, hi)
    w = length_weights(x[mask])
    out = {}
    for q in QUANTITIES:
        diff = np.abs(np.asarray(num[q], dtype=float)[mask] - exact[q])
        out[q] = float((w * diff).sum() / w.sum() / scales[q])
    out["n_particles"] = int(mask.sum())
    out["t"] = float(t)
    out["scales"] = scales
    return out


def numerical_profiles(columns, t, x0, left, right):
    """{'x','rho','u','p','e'} from picked dump columns (x, u, rho, e)."""
    left, right = exact_riemann.as_state(left), exact_riemann.as_state(right)
    x_c = contact_position(t, x0, left, right)
    prof = {k: np.asarray(columns[k], dtype=float) for k in ("x", "u", "rho", "e")}
    prof["p"] = particle_pressure(prof["x"], prof["rho"], prof["e"], x_c,
                                  left.gamma, right.gamma)
    return prof
