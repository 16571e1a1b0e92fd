#!/usr/bin/python3
"""Errors of a Sedov-Taylor blast (examples/sedov) against the exact similarity solution
(tools/sedov.py), gamma 5/3.  Printed:

- shock_radius: the blast front's radius over the exact R: the radius where the mean density
  of thin shells (one lattice spacing dx wide), outward of its peak, falls to half-way
  between the peak and rho0 (a captured shock is spread over a few particles; the mid-height
  of its front is where the jump sits, the peak lies behind it), linear between shells;
- peak_density: the highest shell density over the exact post-shock (gamma+1)/(gamma-1) rho0,
  and particle_peak_density, the densest particle's;
- the same front radius and shell peak in two cones about the lattice's rows (the directions
  to a particle's nearest neighbours, through the particle at the origin: hex 0, 60, 120
  degrees, sq the axes, sc the axes, fcc <110>): within 10 degrees of a row (row_*) and at
  least 2/3 of the largest angle away from every row (between_*); anisotropy = (row -
  between) front radius over R;
- density_l1: the mean of |rho - rho_exact| over the volume inside 1.1 R (each particle weighted
  by its volume m / rho), over rho0;
- centre_density: the innermost particle's density over rho0 (exact: 0)."""

import sys

import numpy as np

import sedov
from riemann_sph_tools import dumps, reports

GAMMA = 5.0 / 3.0
ROW_CONE = 10.0    # degrees


def lattice_rows(lattice):
    """Unit vectors (3D) along the nearest-neighbour rows of a LAMMPS lattice, one per +- pair,
    and the largest angle (degrees) a direction of its plane or space can make with them."""
    if lattice == "hex":
        a = np.radians([0.0, 60.0, 120.0])
        return np.stack([np.cos(a), np.sin(a), 0 * a], axis=1), 30.0
    if lattice in ("sq", "sc"):
        rows = np.eye(3)[:2 if lattice == "sq" else 3]
        return rows, 45.0 if lattice == "sq" else np.degrees(np.arccos(1.0 / np.sqrt(3.0)))
    if lattice == "fcc":
        rows = np.array([[1, 1, 0], [1, -1, 0], [1, 0, 1], [1, 0, -1], [0, 1, 1], [0, 1, -1]],
                        dtype=float) / np.sqrt(2.0)
        return rows, 45.0    # <100> is 45 degrees from its nearest <110>
    raise ValueError("no rows known for lattice %r" % (lattice,))


def shell_profile(r, rho, volume, width, rmax):
    """The volume-weighted mean density of shells [k w, (k + 1) w) out to rmax: (centres,
    means), shells without particles dropped."""
    edges = np.arange(0.0, rmax + width, width)
    k = np.digitize(r, edges) - 1
    inside = (k >= 0) & (k < len(edges) - 1)
    vol = np.bincount(k[inside], weights=volume[inside], minlength=len(edges) - 1)
    mass = np.bincount(k[inside], weights=(rho * volume)[inside], minlength=len(edges) - 1)
    keep = vol > 0
    return 0.5 * (edges[:-1] + edges[1:])[keep], mass[keep] / vol[keep]


def front(centres, means, rho0):
    """(front radius, peak) of a shell profile: where it falls, outward of its peak, to half-way
    between the peak and rho0."""
    top = int(np.argmax(means))
    peak = means[top]
    half = 0.5 * (peak + rho0)
    for k in range(top, len(means) - 1):
        if means[k + 1] <= half:
            a, b = means[k], means[k + 1]
            return centres[k] + (a - half) / (a - b) * (centres[k + 1] - centres[k]), peak
    return float("nan"), peak


def errors(t, dim, energy, rho0, x, rho, mass, spacing, lattice):
    radius = sedov.shock_radius(GAMMA, dim, energy, rho0, t)
    peak_exact = rho0 * (GAMMA + 1.0) / (GAMMA - 1.0)
    x = x[:, :dim]
    r = np.linalg.norm(x, axis=1)
    volume = mass / rho
    rmax = 1.5 * radius
    out = {"t": float(t), "R_exact": float(radius), "particles": int(len(r))}
    c, m = shell_profile(r, rho, volume, spacing, rmax)
    front_r, peak = front(c, m, rho0)
    out["shock_radius"] = front_r / radius
    out["peak_density"] = peak / peak_exact
    out["particle_peak_density"] = float(rho.max() / peak_exact)
    # the angle from the nearest lattice row
    rows, widest = lattice_rows(lattice)
    cosine = np.max(np.abs(x @ rows[:, :dim].T), axis=1) / np.where(r > 0, r, 1.0)
    off_row = np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))
    for name, cone in (("row", off_row <= ROW_CONE), ("between", off_row >= 2.0 / 3.0 * widest)):
        c, m = shell_profile(r[cone], rho[cone], volume[cone], spacing, rmax)
        front_r, peak = front(c, m, rho0)
        out[name + "_shock_radius"] = front_r / radius
        out[name + "_peak_density"] = peak / peak_exact
    out["anisotropy"] = out["row_shock_radius"] - out["between_shock_radius"]
    inner = r < 1.1 * radius
    exact = sedov.density(GAMMA, dim, energy, rho0, t, r[inner])
    out["density_l1"] = float(np.sum(volume[inner] * np.abs(rho[inner] - exact))
                              / np.sum(volume[inner]) / rho0)
    out["centre_density"] = float(rho[np.argmin(r)] / rho0)
    return out


def main(argv=None):
    ap = dumps.snapshot_parser(__doc__)
    ap.add_argument("--dim", type=int, choices=(2, 3), required=True)
    ap.add_argument("--energy", type=float, default=1.0)
    ap.add_argument("--rho0", type=float, default=1.0)
    ap.add_argument("--lattice", choices=("hex", "sq", "sc", "fcc"), required=True)
    a = ap.parse_args(argv)
    _, _, c = dumps.read_last_snapshot(a.dump)
    x = np.stack([np.asarray(c[k]) for k in ("x", "y", "z")], axis=1)
    mass = np.asarray(c["mass"])
    spacing = (mass[0] / a.rho0) ** (1.0 / a.dim)    # the lattice's, from the uniform mass
    e = errors(a.t, a.dim, a.energy, a.rho0, x, np.asarray(c["c_state[1]"]), mass, spacing,
               a.lattice)
    reports.emit(e, a.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
