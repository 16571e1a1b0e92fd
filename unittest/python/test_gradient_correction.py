"""pair_style sph/riemann ... correction gradient: the kernel gradient renormalised per
particle, L_i = M_i^-1 with M_i = sum_j V_j |W'|/h r e (x) e (the SPH gradient of a
linear field is M times the exact one), and each pair using L_ij e = (L_i + L_j)/2 e.

Bounds and why:
- a static gas whose pressure grows linearly along x, on a lattice stretched by a = 1.67
  along x (the left plateau of LAMMPS's shock tube): without the correction the interior
  particles accelerate at g(a) times -grad P / rho, g from kernel (47) by
  tools/kernel_moments.py (0.81); with it at 1.  Both within 1e-3: the acoustic contact
  pressure weights each pair by the impedances rho C, which vary with the energy along x,
  and moves P* off the pair mean by a small second-order amount (measured 3e-4), two orders
  below the 19 % it corrects.  On the square lattice the same holds with g = 1.0131.
- the pair terms stay antisymmetric (L_ij is symmetric in i and j) and the energy balance
  of a pair holds for any direction, so a closed box conserves momentum and energy to
  round-off; 1 and 2 MPI ranks agree to round-off (L goes to ghosts).
"""


import numpy as np
import pytest
from lammps import LMP_STYLE_ATOM, LMP_TYPE_ARRAY

from conftest import commands, gas_box_commands, new_lammps, one_and_two_ranks, per_atom, totals

import kernel_moments  # noqa: E402


def stretched_gas_acceleration(correction, aspect):
    d = 0.01
    dx = aspect * d
    lmp = new_lammps()
    try:
        lmp.commands_string(f"""
units si
dimension 2
atom_style sph/riemann
atom_modify map array
region box block 0 {40 * dx} 0 {40 * d} -0.5 0.5 units box
create_box 1 box
lattice custom 1.0 a1 {dx} 0 0 a2 0 {d} 0 a3 0 0 1 basis 0.5 0.5 0
create_atoms 1 box
set type 1 sph/rho 1.2
variable e atom (1e5+1e6*x)/(0.4*1.2)
set type 1 sph/e v_e
set type 1 mass {1.2 * dx * d}
pair_style sph/riemann method paper correction {correction}
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann
compute f all property/atom fsphx fsphy
run 0
""")
        x = per_atom(lmp, "x")
        m = per_atom(lmp, "rmass")
        n = lmp.extract_global("nlocal")
        ids = np.array(lmp.numpy.extract_atom("id")[:n])
        fx = np.array(lmp.numpy.extract_compute("f", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)[:n])
        fx = fx[np.argsort(ids), 0]
    finally:
        lmp.close()
    reach = 3 * np.sqrt(dx * d) + 3 * dx    # kernel support inside the block
    inner = ((x[:, 0] > reach) & (x[:, 0] < 40 * dx - reach) & (x[:, 1] > reach)
             & (x[:, 1] < 40 * d - reach))
    assert inner.sum() > 300
    return fx[inner] / m[inner] / (-1e6 / 1.2)


@pytest.mark.parametrize("aspect", [1.0, 1.67])
def test_correction_makes_the_pressure_gradient_exact_on_a_stretched_lattice(aspect):
    g = kernel_moments.gradient_moment(aspect, 1.0)
    plain = stretched_gas_acceleration("none", aspect)
    np.testing.assert_allclose(plain, g, rtol=1e-3)
    corrected = stretched_gas_acceleration("gradient", aspect)
    np.testing.assert_allclose(corrected, 1.0, rtol=1e-3)


@pytest.mark.parametrize("extra", ["correction gradient",
                                   "correction gradient transport contact"])
def test_corrected_closed_box_conserves_momentum_and_energy(extra):
    lmp = new_lammps()
    try:
        commands(lmp, gas_box_commands(extra_pair=extra))
        lmp.command("run 0")
        m0, p0, e0, pscale = totals(lmp)
        lmp.command("run 500")
        m1, p1, e1, _ = totals(lmp)
    finally:
        lmp.close()
    np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-11 * pscale)
    assert abs(e1 - e0) <= 1e-11 * e0


def test_corrected_one_and_two_ranks_agree(tmp_path):
    text = gas_box_commands(n=8, extra_pair="correction gradient") + """
compute state all property/atom rho esph
run 200
write_dump all custom {out} id x y z vx c_state[1] c_state[2] modify format float %.17g sort id
"""
    results = one_and_two_ranks(text, tmp_path, ("x", "vx", "c_state[1]", "c_state[2]"))
    scale = np.abs(results[0]).max(axis=1, keepdims=True)
    assert np.all(np.abs(results[0] - results[1]) <= 1e-10 * scale)
