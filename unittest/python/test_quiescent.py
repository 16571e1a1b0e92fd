"""Quiescent states with the default method muscl: a uniform gas at rest and a stationary
contact discontinuity (density 1.4 | 1 at equal pressure 1, one lattice, the masses carrying
the density step) stay at rest to round-off for 10^4 steps, in 1D, 2D and 3D (periodic
boxes, two contacts).  Both hold exactly in the continuum; in method muscl the summed
density of particles on one lattice keeps its step exactly, every pair sees the same
pressure on both sides (no gradient, no reconstruction, P* = P), and the forces cancel by
the lattice's symmetry, so only round-off remains: velocities below 1e-9 of the sound
speed, densities unchanged to 1e-12.  This needs the default kernel of each dimension
(kernel (47) at 1 and 1.2 in 1D and 2D, Wendland C2 at 1.4 in 3D): at others the uniform
lattice is unstable (round-off grows to 1e-4 of the
sound speed within 10^3 steps at eta = 1 in 2D and 3D, doc/pair_sph_riemann.md).  The paper's method fails the contact (its continuity
equation (14) moves the interface: density errors of tens of per cent, doc/validation.md).
"""

import numpy as np
import pytest

from conftest import new_lammps, per_atom

STEPS = 10000


def box(dim, n, contact):
    """n particles along x (4 across in 2D/3D) of spacing dx; the right half lighter when
    contact, so that its density is 1 against 1.4."""
    dx = 0.01
    mass = dx ** dim
    across = 4 if dim > 1 else 1
    hy = 0.5 * across * dx
    z = f"{-hy} {hy}" if dim == 3 else f"{-0.5 * dx} {0.5 * dx}"
    boundary = "p p p" if dim > 1 else "p f f"
    if dim == 2:
        boundary = "p p p"
    right = 1.0 if contact else 1.4
    return f"""
units si
atom_style sph/riemann
dimension {3 if dim != 2 else 2}
boundary {boundary}
atom_modify map array
region box block 0 {n * dx} {-hy if dim > 1 else -0.5 * dx} {hy if dim > 1 else 0.5 * dx} {z} units box
create_box 1 box
lattice {"sq" if dim == 2 else "sc"} {dx} origin 0.5 0.5 {0.0 if dim == 2 else 0.5}
create_atoms 1 box
region right block {0.5 * n * dx} INF INF INF INF INF units box
set group all sph/rho 1.4
set group all mass {1.4 * mass}
set region right sph/rho {right}
set region right mass {right * mass}
set group all sph/e {1.0 / (0.4 * 1.4)}
set region right sph/e {1.0 / (0.4 * right)}
pair_style sph/riemann kernel {dim}d
pair_coeff * * gas-dynamics.materials diatomic-gas
neighbor {0.3 * dx} bin
fix integrate all sph/riemann
{"fix line all setforce NULL 0 0" if dim == 1 else ""}
"""


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("contact", [False, True], ids=["uniform", "contact"])
def test_quiescent_state_stays_at_rest(dim, contact):
    lmp = new_lammps()
    try:
        lmp.commands_string(box(dim, 40 if dim == 1 else 16, contact))
        lmp.command("run 0")
        rho0 = per_atom(lmp, "rho").copy()
        lmp.command(f"run {STEPS}")
        v = per_atom(lmp, "v")
        rho = per_atom(lmp, "rho")
        c = np.sqrt(1.4 * 1.0 / rho.max())    # the smallest sound speed
        assert np.abs(v).max() < 1e-9 * c
        assert np.abs(rho - rho0).max() < 1e-12 * rho0.max()
        # the summed density is the given one times the lattice sum of kernel (47) at the
        # default smoothing (within 0.5 %); a contact keeps its ratio 1.4 exactly
        assert rho0.max() == pytest.approx(1.4, rel=5e-3)
        if contact:
            assert rho0.max() / rho0.min() == pytest.approx(1.4, rel=1e-12)
    finally:
        lmp.close()



def paper_box(dim, n, contact, beta=None, smoothing=None):
    text = box(dim, n, contact).replace(
        "pair_style sph/riemann kernel",
        "pair_style sph/riemann method paper%s kernel" % (
            "" if smoothing is None else f" smoothing {smoothing}"))
    if beta is not None:
        text = text.replace("fix integrate all sph/riemann", f"fix integrate all sph/riemann beta {beta}")
    return text


def rest_errors(text, steps, seed=0.0):
    """Largest |U| / C and |rho - rho0| / rho0 after STEPS; SEED: the amplitude (of C) of a
    zig-zag velocity u_i = SEED C (-1)^i along x given at the start."""
    lmp = new_lammps()
    try:
        lmp.commands_string(text)
        lmp.command("run 0")
        rho0 = per_atom(lmp, "rho").copy()
        c = np.sqrt(1.4 * 1.0 / rho0.max())
        if seed:
            lmp.command(f"variable zz atom {seed * c}*cos(PI*(x/0.01-0.5))")
            lmp.command("velocity all set v_zz NULL NULL")
        lmp.command(f"run {steps}")
        v, rho = per_atom(lmp, "v"), per_atom(lmp, "rho")
        return np.abs(v).max() / c, np.abs(rho - rho0).max() / rho0.max()
    finally:
        lmp.close()


@pytest.mark.parametrize("dim,smoothing", [(1, None), (2, 1.25)])
@pytest.mark.parametrize("contact", [False, True], ids=["uniform", "contact"])
def test_paper_scheme_at_its_default_beta_stays_at_rest(dim, smoothing, contact):
    """The paper's scheme (euler) at fix sph/riemann's default Courant factor: with the 1D
    kernel 0.85 of the von Neumann limit gamma / 2 = 0.7 (doc/theory.md section 17; the
    paper's 0.8 lets a zig-zag grow from round-off), 0.3 with the 2D/3D kernels.  In 2D and
    3D the paper's h = D is unstable at any beta (a lattice mode grows at about 0.2 C/D per
    unit time, doc/validation.md section 5); in 2D at method muscl's smoothing window 1.25 the
    lattice keeps round-off (in 3D at 1.3 it does not quite: 2e-8 of C in 10^4 steps)."""
    u, drho = rest_errors(paper_box(dim, 40 if dim == 1 else 16, contact, smoothing=smoothing),
                          STEPS)
    assert u < 1e-9 and drho < 1e-12


@pytest.mark.parametrize("contact", [False, True], ids=["uniform", "contact"])
def test_paper_scheme_1d_limit_is_the_von_neumann_one(contact):
    """A zig-zag of 1e-10 C given to a 1D lattice at rest: at 0.95 of the limit gamma / 2
    (air: 0.7) it does not grow in 500 steps; at 1.05 of it, where the analysis gives
    |G| = 1.036 per step, it grows by more than 1e6 (or the run stops; later the grown mode
    saturates and heats the gas)."""
    u, _ = rest_errors(paper_box(1, 40, contact, beta=0.665), 500, seed=1e-10)
    assert u < 2e-10
    try:
        u, _ = rest_errors(paper_box(1, 40, contact, beta=0.735), 500, seed=1e-10)
    except Exception:    # the growing mode stopped the run (a particle outgrew the cutoff)
        u = np.inf
    assert u > 1e-4


def entropy_wave(period, amplitude=0.01, n=160):
    """A 1D gas at rest at equal pressure (rho 4, P 4/3, gamma 5/3, the planar Noh plateau
    at N = 400) whose entropy varies with the wavelength PERIOD spacings: the spacing of
    particle k is dx (1 + amplitude cos(2 pi k / period)), its energy in proportion."""
    length = 0.1
    dx = length / n
    pattern = np.cos(2.0 * np.pi * np.arange(n) / period)
    spacing = dx * (1.0 + amplitude * pattern)
    spacing *= length / spacing.sum()
    x = np.cumsum(spacing) - 0.5 * spacing
    e = 0.5 * spacing / dx
    sets = "\n".join(f"set atom {k + 1} x {x[k]:.17g} sph/e {e[k]:.17g}" for k in range(n))
    return f"""
units si
atom_style sph/riemann
dimension 3
boundary p f f
atom_modify map array
region box block 0 {length} {-4 * dx} {4 * dx} {-4 * dx} {4 * dx} units box
create_box 1 box
region line block 0 {length} {-0.5 * dx} {0.5 * dx} {-0.5 * dx} {0.5 * dx} units box
lattice sc {dx} origin 0.5 0.0 0.0
create_atoms 1 region line
set group all sph/rho 4.0
set group all mass {4.0 * dx}
{sets}
pair_style sph/riemann kernel 1d
pair_coeff * * gas-dynamics.materials monatomic-gas
neigh_modify every 1 delay 0 check yes
fix integrate all sph/riemann tstop 0.6
fix line all setforce NULL 0.0 0.0
variable t equal time
fix stop all halt 1 v_t >= $(0.6 * (1.0 - 1.0e-12)) error continue
"""


@pytest.mark.parametrize("period", [5, 6, 8])
def test_entropy_wave_at_rest_does_not_grow_in_1d(period):
    """An entropy wave at equal pressure is a steady state of the Euler equations: its
    amplitude must not grow.  With the corrected pair direction (L_i + L_j) e / 2 in 1D the
    waves of 5-8 spacings grew (to 36 % from 1 % by t = 0.6 at 5 spacings: the instability
    behind the planar Noh error, doc/theory.md section 15); the default (correction none
    with the 1D kernel) keeps them."""
    lmp = new_lammps()
    try:
        lmp.commands_string(entropy_wave(period))
        lmp.command("run 0")

        def log_entropy():
            rho, e = per_atom(lmp, "rho"), per_atom(lmp, "esph")
            a = np.log(2.0 / 3.0 * rho * e / rho ** (5.0 / 3.0))
            return a - a.mean()

        before = np.abs(log_entropy()).max()
        lmp.command("run 100000")
        assert lmp.get_thermo("time") == pytest.approx(0.6, rel=1e-9)
        assert np.abs(log_entropy()).max() <= before
        assert np.abs(per_atom(lmp, "v")).max() < 1e-2 * np.sqrt(5.0 / 3.0 * (4.0 / 3.0) / 4.0)
    finally:
        lmp.close()
