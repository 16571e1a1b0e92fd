"""Results do not depend on the number of MPI ranks beyond round-off, and a
restarted run continues the uninterrupted one; write_data/read_data round-trips.

Tolerances: the runs differ only in the order of floating-point sums (ranks,
neighbour order after a restart), so they agree to a few ulps per step; over
200 steps of a dissipative flow we allow 1e-10 relative.
"""

import numpy as np
import pytest

from conftest import (commands, gas_box_commands, liquid_box_commands, new_lammps,
                      one_and_two_ranks, per_atom)

ROUNDOFF = 1e-10
FIELDS = ("x", "v", "rho", "esph")


def state(lmp):
    return {name: per_atom(lmp, name) for name in FIELDS}


def assert_same_state(a, b, rtol=ROUNDOFF):
    for name in FIELDS:
        scale = np.abs(a[name]).max()
        np.testing.assert_allclose(a[name], b[name], rtol=0, atol=rtol * scale, err_msg=name)


COLUMNS = ("x", "y", "z", "vx", "vy", "vz", "c_state[1]", "c_state[2]")


@pytest.mark.parametrize("scheme, transport", [("euler", "particle"), ("kdk", "particle"),
                                               ("euler", "contact")])
def test_one_and_two_ranks_agree(tmp_path, scheme, transport):
    """Also: the two-rank run did split the particles between its ranks (else the
    agreement would hold trivially), and the flow evolved: the 200 steps cover some
    60 acoustic times dx/C of a particle spacing, which rearrange the particle-scale
    random field (stored at the start by fix store/state): its rms change is of the
    order of its rms speed; we require half of that."""
    text = gas_box_commands(n=8, scheme=scheme, extra_pair=f"transport {transport}") + f"""
fix initial all store/state 0 vx vy vz
compute state all property/atom rho esph
run 200
write_dump all custom {{out}} id x y z vx vy vz c_state[1] c_state[2] f_initial[1] f_initial[2] f_initial[3] proc modify sort id format float %.17g
"""
    one, two = one_and_two_ranks(text, tmp_path, COLUMNS + ("f_initial[1]", "f_initial[2]",
                                                          "f_initial[3]", "proc"))
    n = len(COLUMNS)
    scale = np.abs(one[:n]).max(axis=1, keepdims=True)
    assert np.all(np.abs(one[:n] - two[:n]) <= ROUNDOFF * scale + 1e-300)
    assert set(one[-1]) == {0} and set(two[-1]) == {0, 1}
    velocity, initial = one[3:6], one[n:n + 3]
    speed = np.sqrt((initial ** 2).sum(axis=0).mean())
    assert np.sqrt(((velocity - initial) ** 2).sum(axis=0).mean()) > 0.5 * speed


def test_volume_entropy_one_and_two_ranks_agree(tmp_path):
    """The entropy-weighted volumes: each particle's entropy function travels with it (fix
    STORE/ATOM) and reaches the ghosts by the pair's communication."""
    text = gas_box_commands(n=8, scheme="kdk", extra_pair="volume entropy") + """
compute state all property/atom rho esph
run 200
write_dump all custom {out} id x y z vx vy vz c_state[1] c_state[2] proc modify sort id format float %.17g
"""
    one, two = one_and_two_ranks(text, tmp_path, COLUMNS + ("proc",))
    n = len(COLUMNS)
    scale = np.abs(one[:n]).max(axis=1, keepdims=True)
    assert np.all(np.abs(one[:n] - two[:n]) <= ROUNDOFF * scale + 1e-300)
    assert set(two[-1]) == {0, 1}


@pytest.mark.parametrize("extra", ["", "volume entropy"])
@pytest.mark.parametrize("scheme", ["euler", "kdk"])
def test_restart_continues_the_run(tmp_path, scheme, extra):
    """With volume entropy the restart file carries each particle's entropy function and
    its rate (the pair's fix STORE/ATOM), which the pair given again picks up."""
    assert_restart_continues(tmp_path, gas_box_commands(scheme=scheme, extra_pair=extra),
                             f"pair_style sph/riemann {extra}",
                             "pair_coeff * * parshikov-medin.materials gas-gamma1.4", scheme)


def assert_restart_continues(tmp_path, text, pair_style, pair_coeff, scheme):
    """TEXT run 100, write_restart, run 100 is the same state as read_restart, PAIR_STYLE and
    PAIR_COEFF given again, run 100."""
    restart = tmp_path / "state.restart"
    a = new_lammps()
    commands(a, text)
    a.command("run 100")
    a.command(f"write_restart {restart}")
    a.command("run 100")
    uninterrupted = state(a)
    a.close()

    b = new_lammps()
    b.command(f"read_restart {restart}")
    b.command(pair_style)
    b.command(pair_coeff)
    b.command(f"neighbor {0.003} bin")
    b.command("neigh_modify every 1 delay 0 check yes")
    b.command(f"fix integrate all sph/riemann scheme {scheme}")
    b.command("run 100")
    continued = state(b)
    b.close()
    assert_same_state(uninterrupted, continued)


def test_liquid_restart_continues_the_run(tmp_path):
    """Method muscl for a liquid (the density integrated by (14), kick-drift-kick, the default)
    restarts exactly: the restart file carries the integrated density and the step."""
    assert_restart_continues(tmp_path, liquid_box_commands(speed=2.0, scheme="kdk"),
                             "pair_style sph/riemann", "pair_coeff * * liquids.materials water-c20",
                             "kdk")


@pytest.mark.parametrize("extra", ["", "volume entropy"])
@pytest.mark.parametrize("scheme", ["euler", "kdk"])
def test_runs_in_parts_continue_one_run(scheme, extra):
    """run 100 then run 100 is run 200 (method muscl, the summed density): the second run's
    setup keeps the densities summed at the last step (the setup of a simulation's start,
    at timestep 0, iterates them to their fixed point instead), so chunked runs, the remedy
    that sizes the neighbour reach anew, do not perturb the flow."""
    whole = new_lammps()
    commands(whole, gas_box_commands(scheme=scheme, extra_pair=extra))
    whole.command("run 200")
    parts = new_lammps()
    commands(parts, gas_box_commands(scheme=scheme, extra_pair=extra))
    parts.command("run 100")
    parts.command("run 100")
    assert_same_state(state(whole), state(parts))
    whole.close()
    parts.close()


def test_write_data_read_data_round_trip(tmp_path):
    data = tmp_path / "state.data"
    a = new_lammps()
    commands(a, gas_box_commands())
    a.command("run 20")
    a.command(f"write_data {data}")
    before = {name: per_atom(a, name) for name in ("x", "v", "rho", "esph", "rmass", "type")}
    a.close()

    b = new_lammps()
    b.command("units si")
    b.command("atom_style sph/riemann")
    b.command("atom_modify map array")
    b.command(f"read_data {data}")
    after = {name: per_atom(b, name) for name in before}
    b.close()
    for name in before:
        np.testing.assert_array_equal(before[name], after[name], err_msg=name)


def test_second_atom_style_and_clear(lmp):
    """A second atom_style command and clear leave a working instance: after
    clear, the same run gives what a fresh instance gives, bit for bit."""
    lmp.command("atom_style sph/riemann")
    lmp.command("atom_style sph/riemann")
    commands(lmp, gas_box_commands(n=4))
    lmp.command("run 5")
    lmp.command("clear")
    commands(lmp, gas_box_commands(n=4))
    lmp.command("run 5")
    fresh = new_lammps()
    try:
        commands(fresh, gas_box_commands(n=4))
        fresh.command("run 5")
        for name in FIELDS:
            np.testing.assert_array_equal(per_atom(lmp, name), per_atom(fresh, name),
                                          err_msg=name)
    finally:
        fresh.close()


def test_two_instances_in_one_process():
    """LAMMPS's plugin loader registers a plugin's styles for the first instance
    of a process only; the plugin adds them to every instance (Python users
    often hold several)."""
    first, second = new_lammps(), new_lammps()
    try:
        for lmp in (first, second):
            commands(lmp, gas_box_commands(n=4))
            lmp.command("run 10")
        np.testing.assert_array_equal(state(first)["x"], state(second)["x"])
    finally:
        first.close()
        second.close()
