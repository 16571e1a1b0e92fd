"""The gas-only build (cmake -D RIEMANN_SPH_PHYSICS=gas, the scene specialisation
that tools/bench measures): it runs a gas scene and refuses, with a clear error,
the scenes whose pair-loop paths it has compiled out (strength, heat).

The build goes to tools/bench's own folder for it ($RIEMANN_SPH_CACHE/plugin-gas-only-*,
outside the checkout), so it is recompiled only when the sources change (about 20 s
on 2 cores), and is shared with tools/bench."""

import os
import shutil
import subprocess

import numpy as np
import pytest

from conftest import LMP, REPO, clean_environment, gas_box_commands

import benchmarks as bench  # noqa: E402  (tools/benchmarks, on the path from conftest)

REFUSAL = ("this build has the strength/heat paths compiled out (RIEMANN_SPH_PHYSICS=gas)")


@pytest.fixture(scope="module")
def gas_only_plugin(tmp_path_factory):
    if shutil.which("ninja") is None or shutil.which("cmake") is None:
        pytest.fail("cmake and ninja are needed to build the gas-only plugin")
    main_build = os.environ["LAMMPS_PLUGIN_PATH"]
    build = bench.build_gas_only(bench.cmake_cache_value(main_build, "LAMMPS_SOURCE_DIR"))
    folder = tmp_path_factory.mktemp("gas-only-plugin")
    shutil.copy2(build.library, folder / build.library.name)
    return folder


def run(plugin, example, n=4, steps=2):
    env = dict(clean_environment(), LAMMPS_PLUGIN_PATH=str(plugin))
    return subprocess.run([LMP, "-in", "examples/" + example, "-var", "n", str(n), "-var",
                           "steps", str(steps), "-log", "none", "-nocite"], cwd=REPO,
                          capture_output=True, text=True, timeout=300, env=env)


@pytest.mark.parametrize("example,needs", [
    ("solid-box/in.solidbox", "a material with strength (G)"),
    ("heat-box/in.heatbox", "heat conduction"),
])
def test_gas_only_build_refuses_strength_and_heat(gas_only_plugin, example, needs):
    done = run(gas_only_plugin, example)
    assert done.returncode != 0
    errors = [line for line in done.stdout.splitlines() if line.startswith("ERROR")]
    assert errors and REFUSAL in errors[0] and needs in errors[0], done.stdout[-2000:]


def test_gas_only_build_runs_a_gas_scene_as_the_full_build(gas_only_plugin, tmp_path):
    """The gas-only build compiles out branches a gas scene never takes: the gas
    box (random velocities, strong pressure fluctuations) after 50 steps is the
    full build's, to round-off (the same operations; only the compiler's
    scheduling of the specialised loop may differ: a few ulps per step, as for
    the rank tests, 1e-10 relative)."""
    import sod_report
    columns = ("x", "y", "z", "vx", "vy", "vz", "c_state[1]", "c_state[2]")
    states = []
    for name, plugin in (("gas", gas_only_plugin), ("full", os.environ["LAMMPS_PLUGIN_PATH"])):
        out = tmp_path / f"{name}.dump"
        path = tmp_path / f"in.{name}"
        path.write_text(gas_box_commands(n=5) + f"""
compute state all property/atom rho esph
run 50
write_dump all custom {out} id x y z vx vy vz c_state[1] c_state[2] modify sort id format float %.17g
""")
        env = dict(clean_environment(), LAMMPS_PLUGIN_PATH=str(plugin))
        done = subprocess.run([LMP, "-in", str(path), "-log", "none", "-nocite"], cwd=REPO,
                              capture_output=True, text=True, timeout=300, env=env)
        assert done.returncode == 0, done.stdout[-2000:]
        _, _, cols = sod_report.read_last_snapshot(out)
        states.append(np.stack([np.asarray(cols[k]) for k in columns]))
    gas, full = states
    scale = np.abs(full).max(axis=1, keepdims=True)
    assert np.all(np.abs(gas - full) <= 1e-10 * scale)
