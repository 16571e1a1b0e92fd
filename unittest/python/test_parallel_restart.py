"""Results do not depend on the number of MPI ranks beyond round-off, and a
restarted run continues the uninterrupted one; write_data/read_data round-trips.

Tolerances: the runs differ only in the order of floating-point sums (ranks,
neighbour order after a restart), so they agree to a few ulps per step; over
200 steps of a dissipative flow we allow 1e-10 relative.
"""

import numpy as np
import pytest

from conftest import (commands, gas_box_commands, new_lammps, per_atom, run_lmp)

ROUNDOFF = 1e-10
FIELDS = ("x", "v", "rho", "esph")


def state(lmp):
    return {name: per_atom(lmp, name) for name in FIELDS}


def assert_same_state(a, b, rtol=ROUNDOFF):
    for name in FIELDS:
        scale = np.abs(a[name]).max()
        np.testing.assert_allclose(a[name], b[name], rtol=0, atol=rtol * scale, err_msg=name)


def read_dump(path):
    lines = path.read_text().splitlines()
    start = lines.index(next(line for line in lines if line.startswith("ITEM: ATOMS"))) + 1
    data = np.array([[float(w) for w in line.split()] for line in lines[start:]])
    return data[np.argsort(data[:, 0])]


@pytest.mark.parametrize("scheme, transport", [("euler", "particle"), ("kdk", "particle"),
                                               ("euler", "contact")])
def test_one_and_two_ranks_agree(tmp_path, scheme, transport):
    text = gas_box_commands(n=8, scheme=scheme, extra_pair=f"transport {transport}") + f"""
compute state all property/atom rho esph
run 200
write_dump all custom {{out}} id x y z vx vy vz c_state[1] c_state[2] modify format float %.17g
"""
    dumps = []
    for nprocs in (1, 2):
        out = tmp_path / f"final_{nprocs}.dump"
        run_lmp(text.replace("{out}", str(out)), tmp_path, nprocs=nprocs,
                name=f"in.{nprocs}")
        dumps.append(read_dump(out))
    one, two = dumps
    assert one.shape == two.shape == (512, 9)
    scale = np.abs(one).max(axis=0)
    assert np.all(np.abs(one - two) <= ROUNDOFF * scale + 1e-300)
    # and the flow did evolve: velocities changed from the initial field
    assert np.abs(one[:, 4:7]).max() > 0


def test_two_ranks_split_the_work(tmp_path):
    out = run_lmp(gas_box_commands(n=8) + "run 10\n", tmp_path, nprocs=2)
    assert "2 by 1 by 1 MPI processor grid" in out or "1 by 2 by 1" in out or "1 by 1 by 2" in out


@pytest.mark.parametrize("scheme", ["euler", "kdk"])
def test_restart_continues_the_run(tmp_path, scheme):
    restart = tmp_path / "state.restart"
    a = new_lammps()
    commands(a, gas_box_commands(scheme=scheme))
    a.command("run 100")
    a.command(f"write_restart {restart}")
    a.command("run 100")
    uninterrupted = state(a)
    a.close()

    b = new_lammps()
    b.command(f"read_restart {restart}")
    b.command("pair_style sph/riemann")
    b.command("pair_coeff * * parshikov-medin.materials gas-gamma1.4")
    b.command(f"neighbor {0.003} bin")
    b.command("neigh_modify every 1 delay 0 check yes")
    b.command(f"fix integrate all sph/riemann scheme {scheme}")
    b.command("run 100")
    continued = state(b)
    b.close()
    assert_same_state(uninterrupted, continued)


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
    """A second atom_style command and clear leave a working instance."""
    lmp.command("atom_style sph/riemann")
    lmp.command("atom_style sph/riemann")
    commands(lmp, gas_box_commands(n=4))
    lmp.command("run 5")
    lmp.command("clear")
    commands(lmp, gas_box_commands(n=4))
    lmp.command("run 5")
    assert lmp.get_natoms() == 64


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
