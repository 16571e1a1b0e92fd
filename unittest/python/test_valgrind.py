"""Memory errors: a second atom_style command and clear (with the plugin
auto-loaded through LAMMPS_PLUGIN_PATH) run clean under valgrind memcheck, through the
passes of both methods (the default muscl first, then the paper's with the correction
gradient: arrays of other widths).

Open MPI's own start-up is silenced by its shipped suppression file; any
invalid read or write, or use of uninitialised memory, fails the test."""

import subprocess

from conftest import LMP, REPO, SMALL_AIR_BOX, clean_environment

INPUT = "atom_style sph/riemann\n" + SMALL_AIR_BOX + """
velocity all set 1 0 0
pair_style sph/riemann
pair_coeff * * parshikov-medin.materials gas-gamma1.4
neighbor 0.003 bin
fix integrate all sph/riemann
run 5
write_restart {restart}
clear
read_restart {restart}
pair_style sph/riemann method paper correction gradient
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann
run 5
clear
atom_style sph/riemann
"""


def test_atom_style_twice_clear_and_restart_under_valgrind(tmp_path):
    script = tmp_path / "in.valgrind"
    script.write_text(INPUT.format(restart=tmp_path / "state.restart"))
    done = subprocess.run(
        ["valgrind", "--error-exitcode=3",
         "--suppressions=/usr/share/openmpi/openmpi-valgrind.supp",
         LMP, "-in", str(script), "-log", "none", "-nocite"],
        cwd=REPO, capture_output=True, text=True, timeout=600, env=clean_environment())
    summary = [line for line in done.stderr.splitlines() if "ERROR SUMMARY" in line]
    assert done.returncode == 0, done.stderr[-4000:]
    assert summary and " 0 errors" in summary[-1], done.stderr[-4000:]
