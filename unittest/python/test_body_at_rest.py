"""Free elastic bodies at rest stay at rest with the defaults (method muscl, kdk).

A body of aluminium at rest, its particles given a random velocity of 1 mm/s,
has no energy but that kinetic energy: its elastic waves can only carry it
about and the contact dissipation turn it into heat, so its kinetic energy
never exceeds the initial one.  The particles of a free face, edge or corner
have correction matrices L = M^-1 whose largest eigenvalue is 2 (a face) to
4.3 (a square lattice's corner) or 5.7 (a simple cubic one's): they answer
their own displacement more steeply than the bulk, and with the bulk's step
they oscillated out of control (a cube blew up to 100 m/s within 400 steps at
the former default beta 0.5).  The time step (B.17) takes each solid
particle's sound speed times sqrt(lambda_max(L)) (core/correction_stiffness.h,
doc/theory.md section 17).  Measured before it: the 3D cube below reached a
kinetic energy 1.4e9 times its initial one within 1000 steps; the 2D block
held at the former 2D default 0.5 and blew up from 0.65 (the 2D default is
now 0.75)."""

import pytest

from conftest import commands, new_lammps

BODY = """
units si
dimension {dim}
boundary f f {zbound}
atom_style sph/riemann
atom_modify map array
region box block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box
create_box 1 box
lattice {lattice} 0.00255 origin 0.5 0.5 {zorigin}
region body block {lo} {hi} {lo} {hi} {zlo} {zhi} units box
create_atoms 1 region body
set type 1 sph/rho 2700
set type 1 sph/e 0
set type 1 mass {mass}
variable vx atom 1e-3*normal(0,1,4928)
variable vy atom 1e-3*normal(0,1,2817)
velocity all set v_vx v_vy 0 units box
pair_style sph/riemann
pair_coeff * * parshikov-medin.materials aluminium-elastic
fix integrate all sph/riemann
"""


def body(dim, n):
    half = n * 0.00255 / 2
    if dim == 3:
        return BODY.format(dim=3, zbound="f", lattice="sc", zorigin=0.5, lo=-half, hi=half,
                           zlo=-half, zhi=half, mass=2700 * 0.00255 ** 3)
    return BODY.format(dim=2, zbound="p", lattice="sq", zorigin=0.0, lo=-half, hi=half,
                       zlo=-0.5, zhi=0.5, mass=2700 * 0.00255 ** 2)


@pytest.mark.parametrize("dim, n, steps", [(3, 8, 1000), (2, 16, 2000)])
def test_free_block_at_rest_gains_no_kinetic_energy(dim, n, steps):
    lmp = new_lammps()
    try:
        commands(lmp, body(dim, n))
        lmp.command("run 0")
        ke0 = lmp.get_thermo("ke")
        lmp.command(f"run {steps}")
        assert lmp.get_thermo("ke") <= ke0
    finally:
        lmp.close()
