"""The size-based neighbour list of pair sph/riemann (src/core/neighbour_reach.h).

Each particle is listed with the radius R = 1.1 eta D (its half-support and a 10 % allowance),
and a pair while r <= R_i + R_j + skin.  On a periodic lattice at rest every particle then has
exactly the lattice vectors within 2.2 eta dx + skin as neighbours, half of them in a half list,
whatever the reach of ghosts and bins (`growth`); the list that a fixed cutoff of that reach
would give holds several times more.  Where the particles grow (a rarefaction), the list is
rebuilt before any of them outgrows its radius: the run gives the state of a run whose skin
lists every pair within the whole reach, to round-off.  The one cutoff of the bins and the
ghost shell is enlarged within a run before the largest particle could outgrow it: one run
gives the state of runs in parts, each of which sizes it anew.
"""

import itertools
import re

import numpy as np
import pytest

from conftest import run_example, run_lmp
from riemann_sph_tools import dumps, runner

DX = 0.01
SKIN = 0.3    # of DX: the pair style's default skin
ALLOWANCE = 0.1


def lattice_input(dim, n, smoothing, growth):
    """A periodic square (2D) or cubic (3D) lattice of n^dim air particles at rest."""
    z = f"0 {n * DX}" if dim == 3 else f"{-0.5 * DX} {0.5 * DX}"
    lattice = "sq" if dim == 2 else "sc"
    mass = 1.2 * DX ** dim
    return f"""
units si
atom_style sph/riemann
dimension {dim}
boundary p p p
region box block 0 {n * DX} 0 {n * DX} {z} units box
create_box 1 box
lattice {lattice} {DX} origin 0.5 0.5 {0.5 if dim == 3 else 0.0}
create_atoms 1 box
set type 1 sph/rho 1.2
set type 1 sph/e 2e5
set type 1 mass {mass}
pair_style sph/riemann kernel {dim}d smoothing {smoothing} growth {growth}
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann
run 5
"""


def lattice_neighbours(dim, reach, margin=0.01):
    """Lattice vectors (in spacings) of length at most REACH, the origin excluded; no shell
    may lie within MARGIN of the reach (the summed density moves D by less than 1 %)."""
    m = int(np.ceil(reach))
    count = 0
    for v in itertools.product(range(-m, m + 1), repeat=dim):
        r = np.sqrt(sum(c * c for c in v))
        assert abs(r - reach) > margin * reach, f"a shell at {r} spacings"
        if 0 < r <= reach:
            count += 1
    return count


def ave_neighs(output):
    return float(re.findall(r"Ave neighs/atom = (\S+)", output)[-1])


@pytest.mark.parametrize("dim,smoothing", [(2, 1.25), (3, 1.4)])
def test_pairs_per_particle_follow_its_support_not_the_reach(dim, smoothing, tmp_path):
    listed = 2.0 * (1.0 + ALLOWANCE) * smoothing + SKIN    # in spacings
    expected = lattice_neighbours(dim, listed) / 2         # a half list
    n = 10 if dim == 2 else 8
    for growth in (1.25, 2.0):
        out = run_lmp(lattice_input(dim, n, smoothing, growth), tmp_path, name=f"in.{growth}")
        assert "attributes: half, newton on, size" in out
        assert ave_neighs(out) == expected, f"growth {growth}"
    # a fixed cutoff of the reach 2 eta growth D + skin would list this many
    fixed = lattice_neighbours(dim, 2.0 * smoothing * 2.0 + SKIN, margin=0.0) / 2
    assert fixed > 2.5 * expected


def sod_input(n, skin_line, out, across=0.5):
    """Sod (1978) on a periodic line of n particles in [0, 1] (two diaphragms, as examples/sod):
    the rarefaction grows the particles by 2.35x, the contact's summed density by 1.4x. The box
    reaches ACROSS spacings to either side of the line (fixed boundaries)."""
    dx = 1.0 / n
    w = across * dx
    return f"""
units si
atom_style sph/riemann
boundary p f f
atom_modify map array
region box block -0.5 1.5 {-w} {w} {-w} {w} units box
create_box 1 box
lattice sc {dx} origin 0.5 0.5 0.5
region line block -0.5 1.5 {-0.6 * dx} {-0.4 * dx} {-0.6 * dx} {-0.4 * dx} units box
create_atoms 1 region line
region high block -0.5 0.5 INF INF INF INF units box
region low block 0.5 1.5 INF INF INF INF units box
set region high sph/rho 1.0
set region high sph/e 2.5
set region high mass {dx}
set region low sph/rho 0.125
set region low sph/e 2.0
set region low mass {0.125 * dx}
pair_style sph/riemann kernel 1d growth 4
pair_coeff * * gas-dynamics.materials diatomic-gas
{skin_line}
neigh_modify every 1 delay 0 check yes
fix integrate all sph/riemann tstop 0.2
fix line all setforce NULL 0.0 0.0
variable t equal time
fix stop all halt 1 v_t >= {0.2 * (1.0 - 1.0e-12)} error continue
compute s all property/atom rho esph
run 100000
write_dump all custom {out} id xu vx c_s[1] c_s[2] modify sort id format float %.17g
"""


def test_growing_particles_lose_no_pair(tmp_path):
    """The rebuilds the growth forces keep every interacting pair listed: against a run whose
    skin (20 spacings) lists every pair within the reach, the state agrees to round-off."""
    n = 200
    states = []
    for name, skin_line in (("own", ""), ("all", f"neighbor {20.0 / n} bin")):
        out = tmp_path / f"{name}.dump"
        text = run_lmp(sod_input(n, skin_line, out), tmp_path, name=f"in.{name}")
        assert "ERROR" not in text
        _, _, cols = dumps.read_last_snapshot(out)
        states.append(np.stack([np.asarray(cols[k]) for k in ("xu", "vx", "c_s[1]", "c_s[2]")]))
    own, everything = states
    assert own.shape == everything.shape
    scale = np.abs(everything).max(axis=1, keepdims=True)
    assert np.abs(own - everything).max(axis=1).max() <= 1e-9 * scale.max()
    assert (np.abs(own - everything) <= 1e-9 * scale).all()


def test_box_across_a_line_is_widened_to_the_reach(tmp_path):
    """A line of particles (kernel 1d) in a box half a spacing wide to either side: LAMMPS would
    bin it in bins that narrow, each particle's build visiting about (cutoff / width)^2 of them.
    Before the reach is sized the pair style widens the fixed boundaries across the line to
    the reach (the log says so), and the run gives the state of one whose box was wide from the
    start, to round-off (the lists' order may differ, not their pairs)."""
    n = 200
    states = []
    for name, across in (("narrow", 0.5), ("wide", 50.0)):
        out = tmp_path / f"{name}.dump"
        text = run_lmp(sod_input(n, "", out, across=across), tmp_path, name=f"in.{name}")
        assert "ERROR" not in text
        widened = re.findall(r"box widened across the line of the particles at step \d+ "
                             r"\(y (\S+) to (\S+), z (\S+) to (\S+)\)", text)
        if name == "narrow":
            assert widened, text[-3000:]
            cutoff = float(re.findall(r"cutoff (\S+)\n", text.split("box widened")[-1])[0])
            lo, hi = float(widened[-1][0]), float(widened[-1][1])
            assert hi - lo >= 2.0 * cutoff * (1.0 - 1e-9)
        else:
            assert not widened    # 100 spacings across: wider than twice any reach here
        _, _, cols = dumps.read_last_snapshot(out)
        states.append(np.stack([np.asarray(cols[k]) for k in ("xu", "vx", "c_s[1]", "c_s[2]")]))
    narrow, wide = states
    scale = np.abs(wide).max(axis=1, keepdims=True)
    assert (np.abs(narrow - wide) <= 1e-9 * scale).all()


def test_cutoff_enlarged_within_a_run_gives_the_runs_in_parts(tmp_path):
    """Toro's double rarefaction (examples/sod -var case toro123, N = 200: the particles between
    the fans grow 46x, past the room of the pair's growth 1.25 many times over): one run, which
    enlarges the cutoff as they grow (the log says when), gives the state of runs of 10 steps,
    each of which sizes the cutoff at its setup (and enlarges it within where it must), to the
    dump's 6 digits, on 1 and 2 ranks."""
    states = {}
    for label, chunk, nprocs in (("one", 0, 1), ("parts", 10, 1), ("one_np2", 0, 2)):
        out = tmp_path / label
        done = run_example("sod/in.sod", out, "case", "toro123", "N", 200, "chunk", chunk,
                           nprocs=nprocs)
        assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
        enlarged = re.findall(r"neighbour cutoff enlarged from (\S+) to (\S+) at step", done.stdout)
        # the room is given back each time: growth 1.25 on the foreseen largest diameter (runs
        # of 10 steps may need it within a run as well)
        if chunk == 0:
            assert len(enlarged) >= 5, done.stdout[-3000:]
        for before, after in enlarged:
            assert float(after) > 1.2 * float(before)
        _, _, cols = dumps.read_last_snapshot(out / "toro123_N200_default_muscl.dump")
        order = np.argsort(cols["id"])
        states[label] = np.stack([np.asarray(cols[k])[order] for k in ("x", "vx", "c_state[1]")])
    for label in ("parts", "one_np2"):
        scale = np.abs(states["one"]).max(axis=1, keepdims=True)
        assert (np.abs(states[label] - states["one"]) <= 1e-5 * scale).all(), label


def test_gas_block_with_corners_starts_and_expands(tmp_path):
    """A 2D block of hot air with free surfaces (boundary s s p) expanding into vacuum, with the
    defaults: the setup's summed density makes its corner particles up to 2x larger in
    diameter (a quarter of a bulk particle's neighbours), which the setup's cutoff has room for
    (it stopped at step 0 before); the first step's build sizes the cutoff for them and later
    builds enlarge it as the edges fly apart, while kinetic plus internal energy stays exact."""
    dx = 0.01
    text = run_lmp(f"""
units si
atom_style sph/riemann
dimension 2
boundary s s p
atom_modify map array
lattice hex {dx}
region box block 0 20 0 12 -0.5 0.5
create_box 1 box
create_atoms 1 box
set type 1 sph/rho 1.2
set type 1 sph/e 2e5
set type 1 mass {1.2 * dx * dx * np.sqrt(3.0) / 2.0}
pair_style sph/riemann
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann
fix 2d all enforce2d
compute s all property/atom esph
compute e all reduce sum c_s
variable etotal equal ke+{1.2 * dx * dx * np.sqrt(3.0) / 2.0}*c_e
thermo_style custom step time ke v_etotal
thermo_modify format float %.15g
thermo 10
run 60
""", tmp_path)
    resized = re.findall(r"neighbour cutoff (enlarged|sized for the setup's densities) from "
                         r"\S+ to \S+ at step (\d+)", text)
    assert int(resized[0][1]) == 1, text[-3000:]    # the first step's build
    assert sum(1 for how, _ in resized if how == "enlarged") >= 2, text[-3000:]
    energies = runner.thermo_column(text, "v_etotal")
    assert len(energies) == 7
    assert max(energies) - min(energies) < 1e-10 * max(energies)


# a block of 7^3 air particles at rest with free surfaces, and its corner particle moved 3
# spacings out of it (picked by position: create_atoms numbers the particles by rank)
AIR_BLOCK = """
units si
atom_style sph/riemann
boundary s s s
atom_modify map array
lattice sc 0.01
region box block 0 6 0 6 0 6
create_box 1 box
create_atoms 1 box
set type 1 sph/rho 1.2
set type 1 sph/e 2e5
set type 1 mass 1.2e-6
pair_style sph/riemann
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann
"""
CORNER_MOVED_OUT = """
region corner block INF 0.005 INF 0.005 INF 0.005 units box
group one region corner
displace_atoms one move -0.03 -0.03 -0.03 units box
"""


def test_particle_moved_out_of_its_neighbourhood_is_held_to_its_list(tmp_path):
    """A corner particle of a block of air moved 3 spacings out of it between two runs
    (displace_atoms): the second run keeps the densities of the first (no setup sums), so at its
    first step the particle's summed density falls with its own kernel, past the list that
    was built for it (the run stopped there before: 'more than the ... the neighbour cutoff has
    room for').  Its kernel is held to the reach of its list within that step and grows on
    after the rebuilds it asks for; the log counts the holds, and kinetic plus internal
    energy stays exact through them."""
    text = run_lmp(AIR_BLOCK + """
compute s all property/atom esph
compute e all reduce sum c_s
variable etotal equal ke+1.2e-6*c_e
thermo_style custom step time ke v_etotal
thermo_modify format float %.15g
thermo 1
run 3
""" + CORNER_MOVED_OUT + """
run 10
""", tmp_path)
    held = re.findall(r"Pair sph/riemann: (\d+) times a particle's kernel was held", text)
    assert len(held) == 1 and int(held[0]) >= 1, text[-3000:]
    energies = runner.thermo_column(text, "v_etotal")[4:]    # the second run's
    assert len(energies) == 11
    assert max(energies) - min(energies) <= 1e-12 * max(energies)


def test_held_kernels_agree_on_one_and_two_ranks(tmp_path):
    """The hold of the test above on 1 and 2 ranks: the ghosts' kernels are held as their
    owners' (the same listed radius from the build's borders and the same displacement since),
    so the runs agree to round-off (1e-10 relative, test_parallel_restart.py) and the run did
    split the particles."""
    from conftest import one_and_two_ranks
    text = AIR_BLOCK + """
fix initial all store/state 0 x y z
compute s all property/atom rho esph
run 3
""" + CORNER_MOVED_OUT + """
run 10
write_dump all custom {out} x y z vx c_s[1] c_s[2] proc f_initial[1] f_initial[2] f_initial[3] modify sort id format float %.17g
"""
    columns = ("x", "y", "z", "vx", "c_s[1]", "c_s[2]", "proc")
    one, two = one_and_two_ranks(
        text, tmp_path, columns + ("f_initial[1]", "f_initial[2]", "f_initial[3]"),
        order=lambda c: np.lexsort(tuple(np.round(c[k], 8) for k in
                                         ("f_initial[3]", "f_initial[2]", "f_initial[1]"))))
    scale = np.abs(one[:6]).max(axis=1, keepdims=True)
    assert np.all(np.abs(one[:6] - two[:6]) <= 1e-10 * scale + 1e-300)
    assert set(two[6]) == {0, 1}
