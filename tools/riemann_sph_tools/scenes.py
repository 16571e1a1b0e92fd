"""LAMMPS instances through its Python module (liblammps, with the plugin from
LAMMPS_PLUGIN_PATH), and the small scenes that the pytest suite (through conftest.py) and
tools/validate set up in them: the closed periodic air box, the two-particle pressure step.
"""

import numpy as np

# Air at 1e5 Pa: rho = 1.2 kg/m^3, E = P / ((gamma - 1) rho), C = 342 m/s.
AIR_RHO = 1.2
AIR_E = 1.0e5 / (0.4 * AIR_RHO)


def new_lammps():
    """A LAMMPS instance without log file, screen output or citation notice."""
    from lammps import lammps
    return lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])


def commands(lmp, text):
    """Runs a block of input lines (with LAMMPS's '&' continuation lines)."""
    lmp.commands_string(text.strip())


def per_atom(lmp, name):
    """Per-atom array of the local atoms, sorted by atom ID (serial runs)."""
    nlocal = lmp.extract_global("nlocal")
    ids = np.array(lmp.numpy.extract_atom("id")[:nlocal])
    data = np.array(lmp.numpy.extract_atom(name)[:nlocal])
    return data[np.argsort(ids)]


def totals(lmp):
    """Mass, momentum vector, kinetic + internal energy of the local atoms, and sum m|U|."""
    m = per_atom(lmp, "rmass")
    v = per_atom(lmp, "v")
    e = per_atom(lmp, "esph")
    momentum = (m[:, None] * v).sum(axis=0)
    energy = 0.5 * (m * (v * v).sum(axis=1)).sum() + (m * e).sum()
    return m.sum(), momentum, energy, (m * np.abs(v).sum(axis=1)).sum()


def gas_box_commands(n=6, dx=0.01, speed=20.0, seed=4928, jitter=0.1, newton="on",
                     scheme="euler", energy="conservative", extra_pair=""):
    """A closed periodic 3D box of n^3 air particles with a random velocity field.

    The velocities are a deterministic function of the (randomly displaced)
    positions, so that the initial state does not depend on the number of ranks.
    """
    L = n * dx
    return f"""
units si
atom_style sph/riemann
atom_modify map array
newton {newton}
boundary p p p
region box block 0 {L} 0 {L} 0 {L} units box
create_box 1 box
lattice sc {dx} origin 0.5 0.5 0.5
create_atoms 1 box
displace_atoms all random {jitter * dx} {jitter * dx} {jitter * dx} {seed} units box
set type 1 sph/rho {AIR_RHO}
set type 1 sph/e {AIR_E}
set type 1 mass {AIR_RHO * dx ** 3}
variable vx atom {speed}*sin({1e3 / dx}*(12.9898*x+78.233*y+37.719*z))
variable vy atom {speed}*sin({1e3 / dx}*(39.346*x+11.135*y+83.155*z))
variable vz atom {speed}*sin({1e3 / dx}*(73.156*x+52.235*y+9.151*z))
velocity all set v_vx v_vy v_vz
pair_style sph/riemann {extra_pair}
pair_coeff * * parshikov-medin.materials gas-gamma1.4
neighbor {0.3 * dx} bin
neigh_modify every 1 delay 0 check yes
fix integrate all sph/riemann scheme {scheme} energy {energy}
"""


def liquid_box_commands(material="water-c20", **options):
    """The box of gas_box_commands filled with water of potentials/liquids.materials
    (rho0 = 1000 kg/m^3, e = 0) instead of air (speed: pass Mach 0.1 of C0 = 20 m/s, 2 m/s)."""
    dx = options.get("dx", 0.01)
    text = gas_box_commands(**options)
    for old, new in (("parshikov-medin.materials gas-gamma1.4", f"liquids.materials {material}"),
                     (f"sph/rho {AIR_RHO}\n", "sph/rho 1000\n"), (f"sph/e {AIR_E}\n", "sph/e 0\n"),
                     (f"mass {AIR_RHO * dx ** 3}\n", f"mass {1000 * dx ** 3}\n")):
        assert old in text, old
        text = text.replace(old, new)
    return text


# ----------------------------------------------------------------------------
# two air particles at rest with a pressure step (unittest/python/test_pair_contact.py,
# tools/validate section 3)

PAIR_DX = 1.0e-3
PAIR_GAMMA = 1.4


def two_particles(lmp, p_left, p_right, rho_left=1.2, rho_right=1.0):
    """Two particles PAIR_DX apart after `run 0`: the contact velocity U* of each, read back
    from LAMMPS's drho of eq. (14), d rho_i/dt = 2 m_j rho_i / (rho_j h) U* W'(r/h)."""
    e_left = p_left / ((PAIR_GAMMA - 1) * rho_left)
    e_right = p_right / ((PAIR_GAMMA - 1) * rho_right)
    commands(lmp, f"""
units si
atom_style sph/riemann
atom_modify map array
boundary f f f
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 2 box
create_atoms 1 single 0.0 0.0 0.0 units box
create_atoms 2 single {PAIR_DX} 0.0 0.0 units box
set type 1 sph/rho {rho_left}
set type 1 sph/e {e_left}
set type 1 mass {rho_left * PAIR_DX}
set type 2 sph/rho {rho_right}
set type 2 sph/e {e_right}
set type 2 mass {rho_right * PAIR_DX}
pair_style sph/riemann kernel 1d method paper
pair_coeff * * parshikov-medin.materials gas-gamma1.4 gas-gamma1.4
fix integrate all sph/riemann
run 0
""")
    drho = per_atom(lmp, "drho")
    rho = np.array([rho_left, rho_right])
    m = rho * PAIR_DX
    d = m / rho                               # 1D diameters
    h = 0.5 * (d[0] + d[1])
    phi = PAIR_DX / h
    dw = (-0.75 * (2 - phi) ** 2 if phi >= 1 else (-3 + 2.25 * phi) * phi) / (1.5 * h)
    u_star_i = drho[0] * rho[1] * h / (2 * m[1] * rho[0] * dw)          # along e_R = +x
    u_star_j = -drho[1] * rho[0] * h / (2 * m[0] * rho[1] * dw)         # j's axis is -x
    return u_star_i, u_star_j


def acoustic_u_star(p_left, p_right, rho_left=1.2, rho_right=1.0):
    """The acoustic contact velocity (10) of the pressure step."""
    zl = np.sqrt(PAIR_GAMMA * p_left * rho_left)
    zr = np.sqrt(PAIR_GAMMA * p_right * rho_right)
    return (p_left - p_right) / (zl + zr)
