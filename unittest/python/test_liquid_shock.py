"""Two halves of a liquid (aluminium-fluid: P = (rho - rho0) C0^2, rho0 = 2700 kg/m^3,
C0 = 5200 m/s, no shear modulus) collide at -/+ 1000 m/s (a 2 km/s impact) on a line (1D
kernel, 400 particles over 0.1 m), to t = 4 us.  Exact: two shocks leave the liquid at rest
between them at P1, from rho0 (u + D) = rho1 D, P1 = rho0 (u + D) u = C0^2 (rho1 - rho0)
(D = 4724 m/s, P1 = 15.45 GPa).  With the default (method muscl for a liquid) the plateau
(particles more than 4 spacings from the centre, whose start-up layer it excludes, and within
half the shock's distance) must hold P1 to 1 % at every particle (measured 0.34 %, no
overshoot) and be at rest to 1 % of u (measured 0.1 m/s); the paper's scheme is 1.4 % low
there on average and 2.3 % at worst (measured), which this bound would not pass."""

import numpy as np
import pytest
from scipy.optimize import brentq

from conftest import new_lammps, per_atom

RHO0, C0, U, T = 2700.0, 5200.0, 1000.0, 4.0e-6
DX = 0.1 / 400


def collision(method=""):
    lmp = new_lammps()
    lmp.commands_string(f"""
units si
atom_style sph/riemann
dimension 3
boundary f f f
atom_modify map array
region box block -0.06 0.06 -0.002 0.002 -0.002 0.002 units box
create_box 1 box
lattice sc {DX} origin 0.5 0.0 0.0
region line block -0.05 0.05 -0.0001 0.0001 -0.0001 0.0001 units box
create_atoms 1 region line
set type 1 sph/rho {RHO0}
set type 1 sph/e 0
set type 1 mass {RHO0 * DX}
variable vx0 atom -{U}*x/abs(x)
velocity all set v_vx0 0 0
pair_style sph/riemann kernel 1d {method}
pair_coeff * * parshikov-medin.materials aluminium-fluid
fix integrate all sph/riemann tstop {T}
fix line all setforce NULL 0 0
variable t equal time
fix stop all halt 1 v_t >= {T * (1 - 1e-12)} error continue
compute state all sph/riemann/atom
run 100000
""")
    x = per_atom(lmp, "x")[:, 0]
    vx = per_atom(lmp, "v")[:, 0]
    pressure = lmp.numpy.extract_compute("state", 1, 2)[:, 0].copy()
    assert lmp.get_thermo("time") == pytest.approx(T, rel=1e-9)
    lmp.close()
    return x, vx, pressure


def exact_plateau():
    def mismatch(d):
        return C0 ** 2 * (RHO0 * (U + d) / d - RHO0) - RHO0 * (U + d) * U
    d = brentq(mismatch, 1.0, 1.0e5)
    return d, RHO0 * (U + d) * U


def test_default_holds_the_shocked_state_of_a_2_km_per_s_impact():
    d, p1 = exact_plateau()
    x, vx, pressure = collision()
    plateau = (np.abs(x) > 4 * DX) & (np.abs(x) < 0.5 * d * T)
    assert plateau.sum() > 20
    assert np.all(np.abs(pressure[plateau] / p1 - 1.0) < 0.01), pressure[plateau] / p1
    assert np.abs(vx[plateau]).max() < 0.01 * U
