"""The tensile instability of SPH solids and the artificial stress of method muscl
(core/artificial_stress.h).

A periodic 2D block of an elastic solid (beam-gray2001) at rest in uniform hydrostatic
tension (1 % below its reference density: P = -K/100, no yield) with its particles displaced
at random by 2 % of the spacing.  In the continuum the state is stable: the perturbation's
kinetic energy can only be radiated and exchanged, not grow.  Under tension the SPH pair
force attracts neighbours more the closer they are (Swegle et al. 1995), so the perturbation
grows until particles pair up: with `artificial_stress 0` its kinetic energy rises over 100x
within 0.05 s (about 200 crossings of the 16 mm block at C^l = 65 m/s).  With the default
artificial stress it falls over the 0.077 s of the test; a slower mode, measured growing at
21-24 1/s whatever the step (beta 0.5 to 0.75), lifts it past its start after about 0.1 s.
The runs are in time, not steps, so that they do not depend on the default step.  (Under 1 %
compression, where the artificial stress does not act, the block is not at rest either: a
uniform stress exerts a force on a disordered lattice, whose kinetic energy then rises as t^2
for a while and oscillates, bounded; doc/pair_sph_riemann.md, Restrictions.)
"""

from conftest import new_lammps


def block(rho_ratio, extra):
    return f"""
units si
dimension 2
boundary p p p
atom_style sph/riemann
atom_modify map array
variable dx equal 0.001
region box block 0 $(16*v_dx) 0 $(16*v_dx) -0.5 0.5 units box
create_box 1 box
lattice sq ${{dx}} origin 0.5 0.5 0
create_atoms 1 box
displace_atoms all random $(0.02*v_dx) $(0.02*v_dx) 0 4711 units box
set type 1 sph/rho {1000.0 * rho_ratio}
set type 1 sph/e 0
set type 1 mass $(1000*v_dx^2)
pair_style sph/riemann {extra}
pair_coeff * * elastic-benchmarks.materials beam-gray2001
fix integrate all sph/riemann
thermo_style custom step ke
"""


def kinetic_energies(rho_ratio, extra, chunks=10, duration=0.0774):
    lmp = new_lammps()
    try:
        lmp.commands_string(block(rho_ratio, extra))
        lmp.command("variable t equal time")
        out = []
        for k in range(1, chunks + 1):
            t = k * duration / chunks
            lmp.command(f"fix integrate all sph/riemann tstop {t}")
            lmp.command(f"fix stop all halt 1 v_t >= {t * (1 - 1e-12)} error continue")
            lmp.command("run 100000")
            out.append(lmp.get_thermo("ke"))
        return out
    finally:
        lmp.close()


def test_tension_without_artificial_stress_is_unstable():
    ke = kinetic_energies(0.99, "artificial_stress 0")
    assert max(ke) > 100.0 * ke[0], ke


def test_artificial_stress_holds_the_block_in_tension():
    ke = kinetic_energies(0.99, "")
    assert max(ke[1:]) <= ke[0], ke
