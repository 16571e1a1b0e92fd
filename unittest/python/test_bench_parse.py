"""tools/bench reads LAMMPS's own end-of-run output; the parser must keep
working with the pinned LAMMPS: run a small gas box and parse what it prints.
Also the parsers and measures of its sections 5-8: callgrind and objdump
output (tools/flops.py), the flop rule, the elastic bar's errors."""

import subprocess

import pytest

from conftest import LMP, REPO, clean_environment

import benchmarks as bench  # noqa: E402  (tools/benchmarks, on the path from conftest)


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


# ---------------------------------------------------------------------------
# the parsers and measures of sections 5-8 (tools/flops.py, the elastic bar)

import flops  # noqa: E402
import numpy as np  # noqa: E402

CALLGRIND = """# callgrind format
version: 1
positions: instr line
events: Ir

ob=(1) /x/riemannsphplugin.so
fl=(1) ???
fn=(10) void LAMMPS_NS::PairSPHRiemann::eval_dispatch<3>()
cfn=(12) void LAMMPS_NS::PairSPHRiemann::eval<3, 1, 0, 0, 0>()
calls=3 0x100 0
0x500 0 999

fn=(12)
0x100 0 3
+4 0 30
+4 0 30
cfn=(14) LAMMPS_NS::AtomVecSPHRiemann::instance(LAMMPS_NS::LAMMPS*)
calls=3 0x900 0
* 0 77
+5 0 20
-5 0 1
"""

OBJDUMP = """
0000000000000100 <_ZN9LAMMPS_NS14PairSPHRiemann4evalILi3ELi1ELi0ELi0ELi0EEEvv>:
     100:\tpush   %r15
     104:\tmulsd  %xmm1,%xmm0
     108:\tcall   200 <foo>
     10d:\tsqrtsd %xmm2,%xmm2
"""


def test_callgrind_parser_counts_self_cost_per_instruction():
    counts, calls = flops.parse_callgrind(CALLGRIND, "PairSPHRiemann::eval<3, 1, 0, 0, 0>")
    # the line after calls= is the call's inclusive cost, not the function's own
    assert calls == 3
    assert counts == {0x100: 3, 0x104: 30, 0x108: 31, 0x10d: 20}
    instructions = flops.parse_objdump(OBJDUMP)
    assert instructions[0x104][0] == "mulsd" and instructions[0x10d][0] == "sqrtsd"
    machine, executed, sqrts, unknown = flops.machine_count(counts, instructions)
    assert machine["mul"] == 30 and machine["sqrt"] == 20 and sqrts == 20
    assert executed == 84 and unknown == 0


def test_instruction_flop_rule():
    assert flops.instruction_flops("addsd", "%xmm1,%xmm0") == ("add", 1)
    assert flops.instruction_flops("subpd", "%xmm1,%xmm0") == ("add", 2)
    assert flops.instruction_flops("vmulpd", "%ymm1,%ymm2,%ymm0") == ("mul", 4)
    assert flops.instruction_flops("vfmadd231pd", "%zmm1,%zmm2,%zmm0") == ("fma", 16)
    assert flops.instruction_flops("vfnmadd213sd", "%xmm1,%xmm2,%xmm0") == ("fma", 2)
    assert flops.instruction_flops("divsd", "") == ("div", 1)
    for no_flop in ("movsd", "xorpd", "andpd", "comisd", "maxsd", "cvtsi2sd", "unpcklpd"):
        assert flops.instruction_flops(no_flop, "%xmm1,%xmm0") == (None, 0)


def test_hand_counts_add_up(monkeypatch):
    # the totals of a table whose sums are known: listed rows count in both totals,
    # inside rows only in the second; by kind: (adds, muls, divs, sqrts)
    toy = {"toy": [("a", 1, 2, 0, 0, "listed"), ("b", 3, 4, 1, 1, "inside"),
                   ("c", 10, 0, 2, 0, "inside")]}
    with monkeypatch.context() as patch:
        patch.setattr(flops, "HAND_COUNTS", toy)
        assert flops.hand_totals("toy") == (3, 24)
        assert flops.hand_by_kind("toy") == (14, 6, 3, 1)
    for kind in flops.HAND_COUNTS:
        listed, inside = flops.hand_totals(kind)
        assert 0 < listed < inside
    # the rejected pair: dx, dy, dz, rsq, h and the support test
    assert flops.hand_totals("acoustic")[0] == flops.hand_totals("elastic")[0] == 13


def test_peak_assumptions_for_known_flags():
    zen5 = {"vendor": "AuthenticAMD", "family": 26, "flags": {"avx512f", "avx2", "fma"}}
    assert flops.peak_flops_per_cycle(zen5)[:2] == (32, 4)
    zen4 = dict(zen5, family=25)
    assert flops.peak_flops_per_cycle(zen4)[:2] == (16, 4)
    intel = {"vendor": "GenuineIntel", "family": 6, "flags": {"avx2", "fma"}}
    assert flops.peak_flops_per_cycle(intel)[:2] == (16, 2)


def test_bar_measures_on_the_exact_profile():
    n, ny = 100, 4
    dx = bench.BAR_L / n
    t = 0.25 * bench.BAR_L / bench.BAR_CL
    i, j, k = np.meshgrid(np.arange(n), np.arange(ny), np.arange(ny), indexing="ij")
    x, y, z = ((a.ravel() + 0.5) * dx for a in (i, j, k))
    l1, plateau, front = bench.bar_errors(x, bench.bar_exact(x, t), t, dx)
    assert l1 == 0.0 and abs(plateau) < 1e-12 and abs(front) <= 0.5
    # a perfect lattice: 26 neighbours within 2 dx inside, 17 in the two end columns
    assert bench.kernel_neighbours(x, y, z, 2 * dx, ny * dx, ny * dx) == pytest.approx(
        (26 * (n - 2) + 17 * 2) / n)


def test_parse_output_of_smd_ulsph(tmp_path):
    """smd/ulsph prints its own banner among LAMMPS's output: the parser must still read
    LAMMPS's end-of-run statistics, and the input must end where the exact solution applies."""
    cmd = [LMP, "-in", "examples/elastic-bar/in.bar.ulsph", "-var", "N", "20", "-var", "out",
           str(tmp_path), "-log", str(tmp_path / "log.lammps")]
    done = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=300,
                          env=clean_environment())
    assert done.returncode == 0, done.stdout[-2000:]
    run = bench.parse_output(done.stdout, " ".join(cmd), REPO, 1.0,
                             (tmp_path / "log.lammps").read_text())
    assert run.atoms == 20 * 16 and run.steps > 0 and run.final_time is not None
    assert any(line.startswith("pair_style smd/ulsph") for line in run.pair_lines)
    assert run.final_time >= 0.25 * bench.BAR_L / bench.BAR_CL * (1 - 1e-9)
