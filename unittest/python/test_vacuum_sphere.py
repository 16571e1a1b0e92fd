"""A gas sphere (gamma 5/3) expanding freely into vacuum to 10 times its radius
(examples/vacuum-sphere: 3544 particles, dx = R0/10, run 7 steps at a time so that LAMMPS
sizes ghosts and bins anew as every particle grows 10x) against the exact homologous
solution R^2 = R0^2 + 5 t^2: the mass-weighted rms radius within 1 % of sqrt(3/8) R (the
homologous flow carries every particle with R), the radial velocity within 2 % of r dR/dt / R
(mean over the particles), the density inside 0.8 R within dx / R0 = 10 % (mean).  With the
defaults (limiter vanleer): the positivity bound of the reconstruction keeps the edge
particles' internal energy positive (without it an edge particle's energy went negative at
R = 2.1 R0, doc/validation.md section 15)."""

import json

import numpy as np
import pytest

from conftest import run_example, run_lmp
from riemann_sph_tools import dumps, runner


def test_gas_sphere_expands_homologously(tmp_path):
    done = run_example("vacuum-sphere/in.vacuum-sphere", tmp_path)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    e = json.loads((tmp_path / "vacuum_sphere_dx0.1_vanleer.json").read_text())
    assert abs(e["R_over_R0"] - 10.0) < 1e-6
    assert abs(e["rms_radius"] - 1.0) < 0.01, e
    assert e["velocity_l1"] < 0.02, e
    assert e["density_l1_inner"] < 0.1, e


HOT_BLOCK = {
    # a block of hot air at rest (lattice, box, mass per particle), expanding into vacuum
    "sc": ("3", "sc 0.01", "block 0 6 0 6 0 6", "s s s", 1.2e-6),
    "hex": ("2", "hex 0.01", "block 0 12 0 12 -5000 5000", "s s p", 1.2e-4 * np.sqrt(3) / 2),
}


@pytest.mark.parametrize("lattice,steps", [("sc", 400), ("hex", 240)])
def test_hot_block_expands_into_vacuum_with_positive_energies(lattice, steps, tmp_path):
    """A block of hot air (rho 1.2, e 2e5, at rest) expanding freely into vacuum with the
    defaults, until its cloud has grown some thousand times in size (density 1e-9 of the
    start and less): every particle's energy stays positive and its entropy function
    A = e / rho^(gamma - 1) stays above half its value after the start-up (step 20; the flow
    has no shocks then, and the second law would keep it there: measured 0.74 on the
    hexagonal block, in 3D every particle's rises).  Without the reconstruction's expansion
    fallback (core/reconstruction.h) the lowest particle's entropy fell to 0.02 of the median
    and its energy below zero (step 170 on this cube, ~100 on the hexagonal block).  Kinetic plus
    internal energy stays exact, and the expansion turns the internal energy into kinetic: at
    least 90 % of the total at the end (the exact isentropic flow: over 99 %; limiter none,
    the first-order scheme, keeps 80 %).  (The 2D box is deep along z: LAMMPS bins no
    cutoff past 200 times the box there.)"""
    dim, lattice_line, region, boundary, mass = HOT_BLOCK[lattice]
    text = run_lmp(f"""
units si
atom_style sph/riemann
dimension {dim}
boundary {boundary}
atom_modify map array
lattice {lattice_line}
region box {region}
create_box 1 box
create_atoms 1 box
set type 1 sph/rho 1.2
set type 1 sph/e 2e5
set type 1 mass {mass}
pair_style sph/riemann
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann
{"fix 2d all enforce2d" if dim == "2" else ""}
compute s all property/atom rho esph
compute e all reduce sum c_s[2]
variable etotal equal ke+{mass}*c_e
thermo_style custom step time ke v_etotal
thermo_modify format float %.15g
thermo {steps}
run 20
write_dump all custom {tmp_path}/start.dump id c_s[1] c_s[2] modify sort id format float %.17g
run {steps - 20}
write_dump all custom {tmp_path}/end.dump id c_s[1] c_s[2] modify sort id format float %.17g
""", tmp_path)
    entropy = []
    for name in ("start", "end"):
        _, _, cols = dumps.read_last_snapshot(tmp_path / f"{name}.dump")
        rho, e = np.asarray(cols["c_s[1]"]), np.asarray(cols["c_s[2]"])
        assert (e > 0.0).all()
        entropy.append(e / rho ** 0.4)
        last_rho = rho
    assert last_rho.max() < 1e-8 * 1.2, last_rho.max()    # the cloud did expand
    assert (entropy[1] >= 0.5 * entropy[0]).all(), (entropy[1] / entropy[0]).min()
    energies = runner.thermo_column(text, "v_etotal")
    kinetic = runner.thermo_column(text, "KinEng")
    assert max(energies) - min(energies) <= 1e-10 * max(energies)
    assert kinetic[-1] >= 0.9 * energies[-1], kinetic[-1] / energies[-1]
