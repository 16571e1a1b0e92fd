#!/usr/bin/python3
"""Errors of a gas sphere expanding into vacuum (examples/vacuum-sphere) against the exact
homologous solution for gamma = 5/3, K = rho_c = R0 = 1 (doc/validation.md section 15):
R(t)^2 = R0^2 + 5 t^2, u = r (dR/dt) / R, rho = (R0/R)^3 (1 - r^2/R^2)^(3/2).  Printed:
R / R0; the mass-weighted rms radius against its exact value sqrt(3/8) R; the radial velocity
error (mean over the particles of |u_r - r dR/dt / R|, over dR/dt); the density error of the
particles inside r < 0.8 R (mean |rho / rho_exact - 1|) and at the centre (the innermost
particle's rho over the exact central density)."""

import argparse
import sys

import numpy as np

from riemann_sph_tools import dumps, reports

A = 5.0    # 2 gamma K rho_c^(gamma - 1) / (gamma - 1) for gamma = 5/3, K = rho_c = 1
R0 = 1.0


def exact_radius(t):
    return np.sqrt(R0 ** 2 + A * t ** 2)


def errors(t, x, v, rho, mass):
    radius = exact_radius(t)
    rdot = A * t / radius
    r = np.linalg.norm(x, axis=1)
    ur = np.einsum("ij,ij->i", v, x) / np.where(r > 0, r, 1.0)
    exact_rho = (R0 / radius) ** 3 * np.clip(1.0 - (r / radius) ** 2, 0.0, None) ** 1.5
    inner = r < 0.8 * radius
    centre = np.argmin(r)
    rms = np.sqrt(np.sum(mass * r ** 2) / np.sum(mass))
    return {
        "t": float(t), "R_over_R0": float(radius / R0),
        "rms_radius": float(rms / (np.sqrt(3.0 / 8.0) * radius)),
        "velocity_l1": float(np.mean(np.abs(ur - r * rdot / radius)) / rdot),
        "density_l1_inner": float(np.mean(np.abs(rho[inner] / exact_rho[inner] - 1.0))),
        "centre_density": float(rho[centre] / (R0 / radius) ** 3),
        "particles": int(len(r)),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dump", required=True)
    ap.add_argument("--t", type=float, required=True)
    ap.add_argument("--json")
    a = ap.parse_args(argv)
    _, _, c = dumps.read_last_snapshot(a.dump)
    x = np.stack([np.asarray(c[k]) for k in ("x", "y", "z")], axis=1)
    v = np.stack([np.asarray(c[k]) for k in ("vx", "vy", "vz")], axis=1)
    e = errors(a.t, x, v, np.asarray(c["c_state"]), np.asarray(c["mass"]))
    reports.emit(e, a.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
