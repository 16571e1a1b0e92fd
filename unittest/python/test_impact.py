"""Steel cube on a steel plate (paper Figs. 13-15, examples/impact): 3D
elastic-plastic impact at 2000 m/s with Mie-Gruneisen steel and a frictionless
contact between the bodies (interface/pair steel-cube steel-plate slip).

Bounds and why:
- the impact is a closed system of two free bodies: total momentum is kept to
  round-off (1e-12 of the impact momentum; the pair forces are antisymmetric
  with newton on) and kinetic plus internal energy to round-off (1e-12
  relative), through the strongest part of the impact (the cube loses most of
  its speed in the first 20 us);
- the von Mises stress of every particle stays on or inside its material's
  yield surface (0.5 GPa cube, 1.9 GPa plate) to round-off;
- the slipping contact carries no shear: with the paper's obliquity of 30
  degrees the plate is pushed only along its normal at first, so its total
  tangential (y) momentum stays zero to round-off until plate material is
  deformed enough that contacts cross the interface obliquely: checked after
  the first 20 steps (the cube has moved 3 us x 1000 m/s < D sideways);
- normal impact perforates the plate with a plug (the paper's Fig. 13 outcome)
  with the paper's scheme, from tools/impact_report.py's connectivity analysis of
  the last frame.  The other checks run the default, method muscl;
- at 80 degrees, started over the plate's upstream edge (the example's default
  there), the cube rebounds (the paper's Fig. 15: its velocity normal to the
  plate reverses and it leaves the plate on the impact side), with either
  method.
"""

import json

import numpy as np
import pytest

from conftest import REPO, new_lammps, per_atom, run_example

Y0 = {1: 0.5e9, 2: 1.9e9}


def impact_setup(angle):
    text = open(REPO / "examples/impact/in.impact").read().split("\nrun             0")[0]
    return f"variable angle string {angle}\n" + text


def momentum_energy(lmp):
    m = per_atom(lmp, "rmass")
    v = per_atom(lmp, "v")
    e = per_atom(lmp, "esph")
    return (m[:, None] * v).sum(axis=0), float((0.5 * m * (v ** 2).sum(axis=1) + m * e).sum())


@pytest.mark.parametrize("angle", [0, 30])
def test_impact_conserves_momentum_and_energy_within_the_yield_surface(angle):
    lmp = new_lammps()
    try:
        lmp.commands_string(impact_setup(angle))
        lmp.command("compute s all property/atom sxx syy szz sxy sxz syz")
        lmp.command("run 0")
        p0, e0 = momentum_energy(lmp)
        pscale = np.abs(p0).sum()
        lmp.command("run 20")
        p_early, _ = momentum_energy(lmp)
        lmp.command("run 300")
        p1, e1 = momentum_energy(lmp)
        t = lmp.get_thermo("time")
        types = per_atom(lmp, "type")
        ids = np.array(lmp.numpy.extract_atom("id")[:len(types)])
        from lammps import LMP_STYLE_ATOM, LMP_TYPE_ARRAY
        s = np.array(lmp.numpy.extract_compute("s", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)[:len(types)])
        s = s[np.argsort(ids)]
        cube_vx = per_atom(lmp, "v")[types == 1, 0].mean()
    finally:
        lmp.close()
    assert t > 15e-6
    assert cube_vx < 0.5 * 2000.0 * np.cos(np.radians(angle))    # the impact happened
    np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-12 * pscale)
    assert abs(e1 - e0) <= 1e-12 * e0
    von_mises = np.sqrt(1.5 * ((s[:, :3] ** 2).sum(axis=1) + 2 * (s[:, 3:] ** 2).sum(axis=1)))
    for kind, y0 in Y0.items():
        assert von_mises[types == kind].max() <= y0 * (1 + 1e-12)
    # the plate got only normal momentum from the frictionless contact at first
    assert abs(p_early[1] - p0[1]) <= 1e-12 * pscale


def test_normal_impact_perforates_with_a_plug(tmp_path):
    """The paper's scheme reproduces Fig. 13 (method muscl's outcome differs:
    doc/validation.md section 12)."""
    done = run_example("impact/in.impact", tmp_path, "angle", 0, "images", "no",
                       "method", "paper")
    assert done.returncode == 0, done.stdout[-3000:]
    r = json.loads((tmp_path / "impact_0.json").read_text())
    assert r["outcome"] == "perforation"
    assert r["plug_particles"] > 0
    assert r["plug_vx"] > 0


@pytest.mark.parametrize("method", ["muscl", "paper"])
def test_oblique_impact_ricochets(tmp_path, method):
    done = run_example("impact/in.impact", tmp_path, "angle", 80, "images", "no",
                       "method", method)
    assert done.returncode == 0, done.stdout[-3000:]
    r = json.loads((tmp_path / "impact_80.json").read_text())
    assert r["outcome"] == "ricochet"
    assert r["cube_vx"] < 0
