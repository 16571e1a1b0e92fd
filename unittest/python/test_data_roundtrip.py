"""write_data -> read_data brings back the whole particle state bit for bit, including the
temperature and the deviatoric stress (the '# sph/riemann' tail of the Atoms lines), and the
entropy function of pair_style sph/riemann volume entropy, on one and two ranks; data files without the tail (the format of earlier versions) still read; the
deviator and the pair force are per-atom arrays of Python's extract_atom (d2_sdev, d2_fsph)
and of set."""

import subprocess

import numpy as np
import pytest

from conftest import (LMP, REPO, SMALL_AIR_BOX, clean_environment, commands, gas_box_commands,
                      new_lammps, per_atom, run_lmp)

FIELDS = ("x", "v", "rho", "esph", "rmass", "type", "temperature", "d2_sdev")

# a deterministic state per atom ID (independent of the number of ranks)
STATE = SMALL_AIR_BOX + """
variable t atom 300+id/7
set group all temperature v_t
""" + "\n".join(f"variable s{k} atom 1e5*sin({k + 1}.37*id)\nset group all d2_sdev[{k + 1}] v_s{k}"
                for k in range(6)) + """
variable vx atom 3*cos(1.1*id)
velocity all set v_vx 0 0
"""


def read_commands(path):
    return f"""
units si
atom_style sph/riemann
atom_modify map array
read_data {path}
"""


def read_back(path):
    lmp = new_lammps()
    try:
        commands(lmp, read_commands(path))
        return {name: per_atom(lmp, name) for name in FIELDS}
    finally:
        lmp.close()


def test_round_trip_with_temperature_and_stress(tmp_path):
    path = tmp_path / "state.data"
    lmp = new_lammps()
    try:
        commands(lmp, STATE)
        lmp.command(f"write_data {path}")
        before = {name: per_atom(lmp, name) for name in FIELDS}
    finally:
        lmp.close()
    assert np.all(before["temperature"] > 300) and np.all(before["d2_sdev"] != 0)
    after = read_back(path)
    for name in FIELDS:
        np.testing.assert_array_equal(before[name], after[name], err_msg=name)
    # the tail is what carries them
    line = next(l for l in path.read_text().splitlines() if l.startswith("1 1 "))
    assert " # sph/riemann " in line and len(line.split("#")[1].split()) == 8


def test_round_trip_on_two_ranks(tmp_path):
    """Written on 2 ranks (the tails are gathered on rank 0), read on 1."""
    one, two = tmp_path / "one.data", tmp_path / "two.data"
    run_lmp(STATE + f"write_data {one}\n", tmp_path, name="in.one")
    run_lmp(STATE + f"write_data {two}\n", tmp_path, nprocs=2, name="in.two")
    a, b = read_back(one), read_back(two)
    for name in FIELDS:
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)
    assert np.all(b["d2_sdev"] != 0)


def test_fluid_files_keep_the_old_format(tmp_path):
    """Without temperature and deviator the Atoms lines have no tail."""
    path = tmp_path / "gas.data"
    run_lmp(SMALL_AIR_BOX + f"write_data {path}\n", tmp_path)
    assert "#" not in path.read_text().split("Atoms # sph/riemann")[1]


def write(tmp_path, atoms):
    path = tmp_path / "hand.data"
    path.write_text("""hand-written

3 atoms
1 atom types

0 0.03 xlo xhi
0 0.01 ylo yhi
0 0.01 zlo zhi

Atoms # sph/riemann

""" + atoms)
    return path


def test_old_format_and_mixed_tails(tmp_path):
    """Lines without image flags or tail (earlier versions), a plain comment, and a tail
    on a later line only."""
    state = read_back(write(tmp_path, """1 1 1.2 2e5 1.2e-6 0.005 0.005 0.005
2 1 1.2 2e5 1.2e-6 0.015 0.005 0.005 # just a comment
3 1 1.2 2e5 1.2e-6 0.025 0.005 0.005 # sph/riemann 310.5 1 2 -3 4 5 6
"""))
    np.testing.assert_array_equal(state["temperature"], [0, 0, 310.5])
    np.testing.assert_array_equal(state["d2_sdev"], [[0] * 6, [0] * 6, [1, 2, -3, 4, 5, 6]])
    np.testing.assert_array_equal(state["rho"], [1.2] * 3)


@pytest.mark.parametrize("tail,message", [
    ("# sph/riemann 300 1 2 3", "must be followed by 7 values (temperature sxx syy szz sxy sxz "
                                "syz), 8 (and the entropy function A) or 9 (and the kernel "
                                "factor a), not 4"),
    ("# sph/riemann 300 1 2 3 4 5 6 -2", "has entropy function A -2"),
    ("# sph/riemann 300 1 2 3 4 5 6 0", "has entropy function A 0"),
    ("# sph/riemann 300 1 2 3 4 5 6 0 0.5", "has kernel factor a (at least 1) 0.5"),
    ("# sph/riemann 300 1 2 3 4 5 six", "'six' after '# sph/riemann' is not a number"),
])
def test_malformed_tail(tmp_path, tail, message):
    path = write(tmp_path, f"""1 1 1.2 2e5 1.2e-6 0.005 0.005 0.005
2 1 1.2 2e5 1.2e-6 0.015 0.005 0.005 {tail}
3 1 1.2 2e5 1.2e-6 0.025 0.005 0.005
""")
    done = subprocess.run([LMP, "-log", "none", "-nocite"],
                          input=f"units si\natom_style sph/riemann\nread_data {path}\n",
                          cwd=REPO, capture_output=True, text=True, timeout=120,
                          env=clean_environment())
    errors = [line for line in (done.stdout + done.stderr).splitlines()
              if line.startswith("ERROR")]
    assert done.returncode == 1 and errors, done.stdout[-2000:]
    assert "Atoms section of data file: atom 2" in errors[0] and message in errors[0], errors[0]


def test_deviator_from_python(lmp):
    """extract_atom('d2_sdev') is the deviator itself: writing it from Python is seen by the
    compute property/atom columns sxx ... syz, set d2_sdev[k] writes it too."""
    commands(lmp, SMALL_AIR_BOX)
    nlocal = lmp.extract_global("nlocal")
    sdev = lmp.numpy.extract_atom("d2_sdev")
    assert sdev.shape[1] == 6
    sdev[:nlocal] = np.arange(6 * nlocal, dtype=float).reshape(nlocal, 6)
    lmp.command("set atom 2 d2_sdev[3] -7.5")
    lmp.command("compute s all property/atom sxx syy szz sxy sxz syz")
    lmp.command("run 0 post no")
    seen = lmp.numpy.extract_compute("s", 1, 2)[:nlocal]
    expected = np.arange(6 * nlocal, dtype=float).reshape(nlocal, 6)
    ids = lmp.numpy.extract_atom("id")[:nlocal]
    expected[ids == 2, 2] = -7.5
    np.testing.assert_array_equal(seen, expected)
    assert lmp.numpy.extract_atom("d2_fsph").shape[1] == 3


def test_pair_force_from_python(lmp):
    """d2_fsph holds the pair force of the last force call (f minus other forces)."""
    commands(lmp, SMALL_AIR_BOX + """
velocity all set 1 0 0
displace_atoms all random 0.001 0.001 0.001 4928 units box
pair_style sph/riemann
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann
run 0 post no""")
    nlocal = lmp.extract_global("nlocal")
    fsph = lmp.numpy.extract_atom("d2_fsph")[:nlocal]
    f = lmp.numpy.extract_atom("f")[:nlocal]
    np.testing.assert_array_equal(fsph, f)
    assert np.abs(fsph).max() > 0


def volume_entropy_data(tmp_path, nprocs):
    """A gas box with volume entropy after 100 steps, written to a data file."""
    path = tmp_path / f"entropy{nprocs}.data"
    run_lmp(gas_box_commands(scheme="kdk", extra_pair="volume entropy") +
            f"run 100\nwrite_data {path}\n", tmp_path, nprocs=nprocs, name=f"in.e{nprocs}")
    return path


def entropy_column(path):
    """{atom ID: A} of the Atoms lines' tails."""
    atoms = path.read_text().split("Atoms # sph/riemann")[1].split("Velocities")[0]
    return {int(l.split()[0]): float(l.split("#")[1].split()[8])
            for l in atoms.splitlines() if "# sph/riemann" in l}


def test_round_trip_with_entropy_function(tmp_path):
    """The entropy function A of each particle (the pair's fix STORE/ATOM; it carries the
    dissipation of the run, so it is not the A of the particle's e and rho) is the 8th value
    of the tail: written on 1 and 2 ranks alike, read back and written again bit for bit
    (before any run: read_data keeps it for the pair), and taken by the pair: after run 0
    the file has the same A."""
    one, two = volume_entropy_data(tmp_path, 1), volume_entropy_data(tmp_path, 2)
    a = entropy_column(one)
    natoms = int(next(l for l in one.read_text().splitlines() if l.endswith(" atoms")).split()[0])
    assert len(a) == natoms and all(v > 0 for v in a.values())
    assert entropy_column(two) == pytest.approx(a, rel=1e-12)
    # the history: A differs from (gamma - 1) e / rho^(gamma - 1) of the written state
    atoms = [l.split() for l in one.read_text().split("Atoms # sph/riemann")[1]
             .split("Velocities")[0].splitlines() if "#" in l]
    state = np.array([0.4 * float(w[3]) / float(w[2]) ** 0.4 for w in atoms])
    written = np.array([a[int(w[0])] for w in atoms])
    assert np.abs(written / state - 1).max() > 1e-6
    again, ran = tmp_path / "again.data", tmp_path / "ran.data"
    lmp = new_lammps()
    try:
        commands(lmp, read_commands(one) + f"""
write_data {again}
pair_style sph/riemann volume entropy
pair_coeff * * parshikov-medin.materials gas-gamma1.4
neighbor 0.003 bin
fix integrate all sph/riemann scheme kdk
run 0
write_data {ran}""")
    finally:
        lmp.close()
    assert again.read_text().split("Atoms")[1] == one.read_text().split("Atoms")[1]
    assert entropy_column(ran) == a
