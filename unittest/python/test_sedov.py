"""Sedov-Taylor blasts (examples/sedov, gamma 5/3, E = 1 in a cold gas of rho0 = 1) with the
defaults against the similarity solution (tools/sedov.py), measured by tools/sedov_report.py:

- the blast front (where the shell-averaged density falls half-way from its peak to rho0)
  lies within 1.5 dx of the exact shock radius R: a captured shock is spread over 2-3
  particles, so its mid-height sits within about one spacing of the jump;
- the released energy stays in the gas: kinetic plus internal energy is constant to round-off
  over the run (closed system, newton on), while the particles' sizes change 10x;
- the front is round to within a lattice spacing (front radius along the lattice rows less
  that between them, |anisotropy| < dx / R);
- the shocked shell is denser than the gas ahead (peak > 2 rho0, exact 4 rho0) and the centre
  empties (innermost particle below rho0 / 10; exact 0).
2D at n = 101 (8000 particles on a hex lattice), 3D at n = 21 (4900 on fcc, coarse: only the
front and the energy are asserted there); and the 2D blast on 1 and 2 MPI ranks."""

import json

import numpy as np
import pytest

import sedov
from conftest import run_example
from riemann_sph_tools import dumps, runner

GAMMA = 5.0 / 3.0


def run(tmp_path, dim, n):
    done = run_example("sedov/in.sedov", tmp_path, "dim", dim, "n", n)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    lattice = "hex" if dim == 2 else "fcc"
    e = json.loads((tmp_path / ("sedov_%dd_n%d_%s_default.json" % (dim, n, lattice))).read_text())
    energies = runner.thermo_column(done.stdout, "v_etotal")
    return e, energies


@pytest.mark.parametrize("dim, n, t", [(2, 101, 0.08), (3, 21, 0.05)])
def test_blast_front_and_energy(tmp_path, dim, n, t):
    e, energies = run(tmp_path, dim, n)
    radius = sedov.shock_radius(GAMMA, dim, 1.0, 1.0, t)
    assert e["t"] == pytest.approx(t, rel=1e-9)
    assert e["R_exact"] == pytest.approx(radius)
    assert abs(e["shock_radius"] - 1.0) < 1.5 / n / radius, e
    assert len(energies) >= 4    # every 10 steps and the last
    # E = 1 plus the cold gas's 1e-6 J/kg
    assert max(energies) - min(energies) < 1e-10 * max(energies), (min(energies), max(energies))
    assert energies[0] == pytest.approx(1.0, rel=1e-5)
    if dim == 2:
        assert abs(e["anisotropy"]) < 1.0 / n / radius, e
        assert e["peak_density"] * 4.0 > 2.0, e
        assert e["centre_density"] < 0.1, e


def test_one_and_two_ranks_agree(tmp_path):
    """The 2D blast (n = 51, one run that enlarges the reach as the centre empties) on 1
    and 2 MPI ranks: the same particles in the same states to the dump's 12 digits (the ranks
    only reorder sums).  create_atoms numbers the particles by rank, so they are matched by
    their final positions."""
    states = []
    for nprocs in (1, 2):
        out = tmp_path / ("np%d" % nprocs)
        done = run_example("sedov/in.sedov", out, "n", 51, nprocs=nprocs)
        assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
        _, _, c = dumps.read_last_snapshot(out / "sedov_2d_n51_hex_default.dump")
        order = np.lexsort((np.round(c["y"], 6), np.round(c["x"], 6)))
        states.append({k: c[k][order] for k in ("x", "y", "vx", "vy", "c_state[1]")})
    one, two = states
    for k in one:
        scale = np.max(np.abs(one[k]))
        assert np.max(np.abs(one[k] - two[k])) <= 1e-9 * scale, k
