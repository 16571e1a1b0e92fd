"""tools/bench reads LAMMPS's own end-of-run output; the parser must keep
working with the pinned LAMMPS: run a small gas box and parse what it prints."""

import subprocess
import sys

from conftest import LMP, REPO, clean_environment

sys.path.insert(0, str(REPO / "tools"))
import bench  # noqa: E402


def test_parse_output_of_a_real_run(tmp_path):
    cmd = [LMP, "-in", "examples/gas-box/in.gasbox", "-var", "n", "4", "-var", "steps", "10",
           "-log", str(tmp_path / "log.lammps")]
    done = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=300,
                          env=clean_environment())
    assert done.returncode == 0, done.stdout[-2000:]
    log = (tmp_path / "log.lammps").read_text()
    run = bench.parse_output(done.stdout, " ".join(cmd), REPO, 1.0, log)
    assert run.atoms == 64 and run.steps == 10 and run.nprocs == 1
    assert run.loop_time > 0 and run.ave_neighs > 0
    # the timing breakdown is the whole loop: its %total column sums to 100 (rounded to 0.01)
    assert abs(sum(s["total"] for s in run.sections.values()) - 100.0) < 0.1
    assert any(line.startswith("pair_style sph/riemann") for line in run.pair_lines)
