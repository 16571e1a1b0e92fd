"""The deviator and the pair force are per-atom arrays of Python's extract_atom (d2_sdev,
d2_fsph) and of set."""

import numpy as np

from conftest import SMALL_AIR_BOX, commands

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
