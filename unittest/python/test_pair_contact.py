"""Across one pair the pair style uses the contact solution of eqs. (10)-(11).

Two particles at rest with a pressure step: the density rate of (14) is
d rho_i/dt = 2 m_j rho_i / (rho_j h) U* W'(r/h), so U* can be read back
from LAMMPS's drho.  It must equal the acoustic formula to round-off, and
for a weak step it must approach the exact Riemann contact velocity: the
acoustic solution is the first-order expansion, so the relative difference
is O(dP/(gamma P)); we bound it by dP/P.
"""

import pytest

import exact_riemann
from riemann_sph_tools.scenes import PAIR_GAMMA as GAMMA, acoustic_u_star, two_particles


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
