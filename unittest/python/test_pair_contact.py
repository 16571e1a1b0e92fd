"""Across one pair the pair style uses the contact solution of eqs. (10)-(11).

Two particles at rest with a pressure step: the density rate of (14) is
d rho_i/dt = 2 m_j rho_i / (rho_j h) U* W'(r/h), so U* can be read back
from LAMMPS's drho.  It must equal the acoustic formula to round-off, and
for a weak step it must approach the exact Riemann contact velocity: the
acoustic solution is the first-order expansion, so the relative difference
is O(dP/(gamma P)); we bound it by dP/P.
"""

import numpy as np
import pytest

import exact_riemann
from conftest import commands, per_atom

DX = 1.0e-3
GAMMA = 1.4


def two_particles(lmp, p_left, p_right, rho_left=1.2, rho_right=1.0):
    e_left = p_left / ((GAMMA - 1) * rho_left)
    e_right = p_right / ((GAMMA - 1) * rho_right)
    commands(lmp, f"""
units si
atom_style sph/riemann
atom_modify map array
boundary f f f
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 2 box
create_atoms 1 single 0.0 0.0 0.0 units box
create_atoms 2 single {DX} 0.0 0.0 units box
set type 1 sph/rho {rho_left}
set type 1 sph/e {e_left}
set type 1 mass {rho_left * DX}
set type 2 sph/rho {rho_right}
set type 2 sph/e {e_right}
set type 2 mass {rho_right * DX}
pair_style sph/riemann kernel 1d method paper
pair_coeff * * parshikov-medin.materials gas-gamma1.4 gas-gamma1.4
fix integrate all sph/riemann
run 0
""")
    drho = per_atom(lmp, "drho")
    rho = np.array([rho_left, rho_right])
    m = rho * DX
    d = m / rho                               # 1D diameters
    h = 0.5 * (d[0] + d[1])
    phi = DX / h
    dw = (-0.75 * (2 - phi) ** 2 if phi >= 1 else (-3 + 2.25 * phi) * phi) / (1.5 * h)
    u_star_i = drho[0] * rho[1] * h / (2 * m[1] * rho[0] * dw)          # along e_R = +x
    u_star_j = -drho[1] * rho[0] * h / (2 * m[0] * rho[1] * dw)         # j's axis is -x
    return u_star_i, u_star_j


def acoustic_u_star(p_left, p_right, rho_left=1.2, rho_right=1.0):
    zl = np.sqrt(GAMMA * p_left * rho_left)
    zr = np.sqrt(GAMMA * p_right * rho_right)
    return (p_left - p_right) / (zl + zr)


@pytest.mark.parametrize("dp", [1e-3, 1e-2, 1e-1])
def test_contact_velocity_of_a_pressure_step(lmp, dp):
    p_right = 1.0e5
    p_left = p_right * (1 + dp)
    u_i, u_j = two_particles(lmp, p_left, p_right)
    u_acoustic = acoustic_u_star(p_left, p_right)
    assert u_i == pytest.approx(u_acoustic, rel=1e-12)
    assert u_j == pytest.approx(u_acoustic, rel=1e-12)
    _, u_exact = exact_riemann.star_state(1.2, 0.0, p_left, GAMMA, 1.0, 0.0, p_right, GAMMA)
    assert abs(u_i - u_exact) <= dp * abs(u_exact)
