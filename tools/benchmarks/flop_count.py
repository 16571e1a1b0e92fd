"""Section 7: flops per pair interaction, by hand and by callgrind (tools/flops.py), against
the machine's peak.

The eval<> instantiation of each case is found under callgrind, not named: the run collects
every function whose demangled name holds EVAL_PATTERN ('PairSPHRiemann::eval<'), and the
instantiation that executed the most instructions of its own is the scene's pair loop. So
the tool does not depend on the order or the values of the pair loop's template arguments."""

import dataclasses
import os
import re
import shlex
import shutil
import time

import flops

from riemann_sph_tools import REPO, runner as lammps
from riemann_sph_tools.markdown import md_table
from riemann_sph_tools.runner import LammpsError, Run, parse_output
from benchmarks.common import GASBOX_INPUT, SOLIDBOX_INPUT


# flops per pair (section 7): callgrind on these small runs (two lengths, differenced)
EVAL_PATTERN = "PairSPHRiemann::eval<"   # the pair loop, a function template
# (kind of flops.HAND_COUNTS, label, input, scene whose throughput table times the pairs)
FLOP_CASES = (
    ("acoustic", "gas ACOUSTIC", GASBOX_INPUT, "gas"),
    ("elastic", "solid ELASTIC", SOLIDBOX_INPUT, "solid"),
)
FLOP_N = 8
FLOP_STEPS = 2


@dataclasses.dataclass
class FlopCount:
    kind: str            # acoustic / elastic (flops.HAND_COUNTS)
    label: str
    scene: str           # gas / solid: whose throughput table gives the time per pair
    function: str        # the demangled eval<> instantiation
    run: Run             # LAMMPS's output of the run under callgrind
    calls: int           # eval<> calls
    listed_pairs: int    # neighbour-list pairs the calls went through
    inside_pairs: int    # ... inside the kernel support (executed square roots)
    machine: dict        # executed flops by class (flops.CLASSES)
    instructions: int    # executed instructions of eval<> itself
    simd: set            # the arithmetic forms in the compiled function
    command: list
    wall_s: float

    @property
    def machine_total(self):
        return sum(self.machine.values())

    @property
    def inside_fraction(self):
        return self.inside_pairs / self.listed_pairs

    def hand_per_listed(self):
        out_f, in_f = flops.hand_totals(self.kind)
        return self.inside_fraction * in_f + (1.0 - self.inside_fraction) * out_f


def _callgrind(runner, kind, path, steps):
    """One run of a FLOP_CASES scene under callgrind: LAMMPS's output and the callgrind
    file's text."""
    valgrind = shutil.which("valgrind")
    outfile = runner.workdir / ("callgrind_%s_%d.out" % (kind, steps))
    log = runner.workdir / "logs" / ("callgrind_%s_%d.log" % (kind, steps))
    log.parent.mkdir(parents=True, exist_ok=True)
    cmd = [valgrind, "--tool=callgrind", "--dump-instr=yes", "--collect-atstart=no",
           "--toggle-collect=*%s*" % EVAL_PATTERN, "--callgrind-out-file=%s" % outfile,
           runner.lmp, "-in", str(path), "-var", "n", str(FLOP_N), "-var", "steps",
           str(steps), "-var", "method", "paper", "-log", str(log)]
    t0 = time.monotonic()
    proc = lammps.run(cmd, cwd=REPO, env=runner.environment())
    wall = time.monotonic() - t0
    if proc.returncode != 0 or not outfile.is_file():
        raise LammpsError("callgrind run failed (exit status %d):\n  %s\n%s"
                          % (proc.returncode, shlex.join(cmd), proc.stderr[-3000:]))
    run = parse_output(proc.stdout, cmd, REPO, wall, log.read_text(errors="replace"))
    return run, outfile.read_text(errors="replace"), cmd, wall


def count_flops(runner):
    """The pair loop of each FLOP_CASES scene under callgrind on a small box (FLOP_N^3, one
    rank, no mpirun): the eval<> instantiation that ran the most instructions of its own
    (flops.hottest_instance), its executed instructions, named by objdump. Two runs, of
    FLOP_STEPS and 2 FLOP_STEPS steps, are differenced: the size-based neighbour list is
    built at the setup (a reach of twice the spacing) and again at the first step, and the
    difference holds only calls of the list LAMMPS reports at the end (`Ave neighs/atom`), so
    the pairs per call are known. Returns (list of FlopCount, None) or ([], why not)."""
    if shutil.which("valgrind") is None or shutil.which("objdump") is None \
            or shutil.which("nm") is None:
        return [], "valgrind, objdump or nm is not installed"
    library = runner.plugin_dir / "riemannsphplugin.so"
    results = []
    for kind, label, path, scene in FLOP_CASES:
        short, short_text, _, short_wall = _callgrind(runner, kind, path, FLOP_STEPS)
        run, text, cmd, wall = _callgrind(runner, kind, path, 2 * FLOP_STEPS)
        name = flops.hottest_instance(text, EVAL_PATTERN)
        if name is None:
            raise LammpsError("callgrind of %s: no %s...> function ran:\n  %s"
                              % (label, EVAL_PATTERN, shlex.join(cmd)))
        if run.neigh_builds != short.neigh_builds or run.ave_neighs != short.ave_neighs:
            raise LammpsError("callgrind of %s: the neighbour list was rebuilt in the last %d "
                              "steps (%d builds against %d), so the pairs per call are not "
                              "known" % (name, FLOP_STEPS, run.neigh_builds, short.neigh_builds))
        start, size, demangled = flops.function_symbol(library, re.escape(name) + r"\(")
        instructions = flops.disassemble(library, start, size)
        long_counts, long_calls = flops.parse_callgrind(text, name)
        short_counts, short_calls = flops.parse_callgrind(short_text, name)
        counts = {a: n - short_counts.get(a, 0) for a, n in long_counts.items()}
        calls = long_calls - short_calls
        machine, executed, sqrts, unknown = flops.machine_count(counts, instructions)
        if unknown or calls != FLOP_STEPS or not sqrts or min(counts.values()) < 0:
            raise LammpsError("callgrind of %s: %d calls, %d square roots, %d executions "
                              "outside the disassembled function" % (name, calls, sqrts, unknown))
        listed = int(round(calls * run.atoms * run.ave_neighs))
        results.append(FlopCount(kind, label, scene, demangled, run, calls, listed, sqrts,
                                 machine, executed, flops.static_mix(instructions), cmd,
                                 wall + short_wall))
        if runner.verbose:
            print("  callgrind %-18s %d calls, %d listed pairs, %d inside, %.1f flops/listed "
                  "pair (hand %.1f), wall %.1f s"
                  % (label, calls, listed, sqrts, sum(machine.values()) / listed,
                     results[-1].hand_per_listed(), wall), flush=True)
    return results, None


def flop_rate_source(fc, gas, scenes):
    """The 1- and 2-rank runs whose ns/pair time the flop count: the largest box."""
    runs = gas if fc.scene == "gas" else scenes.get(fc.scene, {})
    n = max((n for n, p in runs if p == 1), default=None)
    if n is None:
        return None, None, None
    return n, runs.get((n, 1)), runs.get((n, 2))


def flops_section(extra, gas, scenes, stamp_md):
    out = ["## 7. Flops per pair interaction against the machine's peak", ""]
    cpu = extra.cpu
    vector, scalar, why = flops.peak_flops_per_cycle(cpu)
    cores = cpu["cores"] or os.cpu_count() or 1
    ghz = cpu["ghz"]
    out.append(
        "**Counting rule**: an add, subtract, multiply, divide or square root of doubles is 1 "
        "flop; negations, comparisons, abs, min/max, copies and conversions are 0, constants "
        "the compiler folds (2/3) are 0. Counted two ways: by hand from the source of "
        "`PairSPHRiemann::eval<>` (src/pair_sph_riemann_eval.cpp) and the inline functions of "
        "src/core/ it calls (tools/flops.py HAND_COUNTS: source operations, as written), and "
        "by the machine: callgrind (valgrind) counts how often each instruction of the "
        "compiled instantiation ran (`--dump-instr=yes`, collection toggled on that "
        "function only) on a %d^3 box, the last %d steps of a run twice as long less a run "
        "of those steps (so the setup and the first step, where the size-based neighbour "
        "list is built, drop out and the pairs per call are LAMMPS's `Ave neighs/atom` x "
        "atoms), objdump names the "
        "instructions, and the rule reads: %s. Square roots run once per pair inside the "
        "kernel support (r = sqrt(rsq)), so their count is the number of interacting pairs. "
        "The machine count is what the compiler made of the source (%s): common "
        "subexpressions shared, loop invariants hoisted; it also holds the per-particle work "
        "of the i loop, spread over its pairs."
        % (FLOP_N, FLOP_STEPS, flops.MACHINE_RULE, extra.compiler))
    out.append("")
    for kind, title in (("acoustic", "gas, ACOUSTIC solver (eval<3, 1, 0, ACOUSTIC, "
                         "HeatModel::NONE>)"), ("elastic", "solid, ELASTIC (eval<3, 1, 0, ELASTIC, "
                                          "HeatModel::NONE>)")):
        rows = [[what, "every listed pair" if where == "listed" else "inside the support",
                 a, m, d, s, a + m + d + s] for what, a, m, d, s, where in flops.HAND_COUNTS[kind]]
        ta, tm, td, ts = flops.hand_by_kind(kind)
        listed, inside = flops.hand_totals(kind)
        rows.append(["**total, a pair inside the support**", "", ta, tm, td, ts, inside])
        rows.append(["**total, a listed pair outside it**", "", "", "", "", "", listed])
        out.append("Hand count, %s, per pair:" % title)
        out.append("")
        out.append(md_table(["operation", "done for", "add/sub", "mul", "div", "sqrt", "flops"],
                            rows))
        out.append("")
    if extra.flop_skip:
        out.append("Machine count: not made (%s)." % extra.flop_skip)
        out.append("")
    rows = []
    for fc in extra.flop_counts:
        per_in = {c: fc.machine[c] / fc.inside_pairs for c in flops.CLASSES}
        rows.append([fc.label, "`%s`" % fc.function.replace("LAMMPS_NS::", ""), fc.calls,
                     fc.listed_pairs, fc.inside_pairs, "%.3f" % fc.inside_fraction,
                     " / ".join("%.1f" % per_in[c] for c in flops.CLASSES),
                     "%.1f" % (fc.machine_total / fc.inside_pairs),
                     "%.1f" % (fc.machine_total / fc.listed_pairs),
                     "%.1f" % fc.hand_per_listed(),
                     "%.1f" % (fc.instructions / fc.listed_pairs),
                     ", ".join(sorted(fc.simd))])
    if rows:
        out.append("Machine count (callgrind):")
        out.append("")
        out.append(md_table(["case", "function", "calls", "listed pairs", "pairs inside the "
                             "support", "fraction inside", "flops per inside pair: add / mul / "
                             "div / sqrt / fma", "all flops per inside pair",
                             "flops per listed pair (machine)", "flops per listed pair (hand)",
                             "instructions per listed pair", "arithmetic forms"], rows))
        out.append("")
        out.append("The hand count per listed pair is f x (inside) + (1 - f) x (outside) with "
                   "the measured fraction f inside the support.")
        out.append("")
    # the peak
    out.append("**Peak** (an assumption from the CPU model, the machine cannot be asked): "
               "%s, %d cores, clock %s from %s (a virtual machine may run faster or slower "
               "than it reports). Double-precision flops per cycle and core: %d with the "
               "widest SIMD (%s), %d for scalar code without FMA (arithmetic forms in the "
               "measured functions as compiled: %s; packed: 2-lane SSE2)."
               % (cpu["model"] + (" (family %s)" % cpu["family"] if cpu["family"] else ""),
                  cores, "%.3f GHz" % ghz if ghz else "unknown", cpu["clock_source"], vector,
                  why.split("; scalar code: ")[0], scalar,
                  ", ".join(sorted({k for fc in extra.flop_counts for k in fc.simd}))
                  or "not measured"))
    out.append("")
    rows = []
    fractions = {}
    for fc in extra.flop_counts:
        n, one, two = flop_rate_source(fc, gas, scenes)
        if one is None or not ghz:
            continue
        per_listed = fc.machine_total / fc.listed_pairs
        for ranks, r in ((1, one), (2, two)):
            if r is None:
                continue
            gflops = per_listed / r.ns_per_pair         # per core (ns/pair is per core)
            total = gflops * r.nprocs
            fv = gflops / (ghz * vector)
            fs = gflops / (ghz * scalar)
            fractions[(fc.kind, ranks)] = (gflops, fv, fs)
            rows.append([fc.label, "%s box, %d particles" % (fc.scene, n ** 3), ranks,
                         "%.1f" % r.ns_per_pair, "%.1f" % per_listed, "%.2f" % gflops,
                         "%.2f" % total, "%.2f" % (ghz * vector), "%.1f%%" % (100 * fv),
                         "%.2f" % (ghz * scalar), "%.1f%%" % (100 * fs),
                         "%.2f" % (fc.instructions / fc.listed_pairs / (r.ns_per_pair * ghz))])
    if rows:
        out.append(md_table(["case", "timed on", "ranks", "ns Pair time per listed pair",
                             "flops per listed pair", "GFLOP/s per core",
                             "GFLOP/s all ranks", "peak per core, SIMD (GFLOP/s)",
                             "fraction of SIMD peak", "peak per core, scalar (GFLOP/s)",
                             "fraction of scalar peak", "instructions per cycle"], rows))
        out.append("")
        ipc = max(fc.instructions / fc.listed_pairs / (r.ns_per_pair * ghz)
                  for fc in extra.flop_counts
                  for r in [flop_rate_source(fc, gas, scenes)[1]] if r is not None)
        out.append("GFLOP/s per core = machine flops per listed pair / ns of Pair time per "
                   "listed pair (section 1 and 5 tables, the largest box; the Pair time also "
                   "holds the per-particle equation of state and diameters, a few percent). "
                   "Instructions per cycle: eval<>'s executed instructions per listed pair "
                   "(callgrind) over the cycles per listed pair at the clock above.%s The pair "
                   "loop is scalar code with %s per interacting pair (machine count) and "
                   "gathers of neighbour data; the SIMD peak needs 8-lane FMAs every cycle, "
                   "out of its reach without vectorising over pairs."
                   % (" The highest, %.1f, is more than a core sustains at that clock in "
                      "code this heavy in loads and divisions, which suggests that this "
                      "virtual machine's cores run faster than the %.2f GHz it reports (a "
                      "turbo clock): the fractions of peak above are then upper bounds."
                      % (ipc, ghz) if ipc > 4.0 else "",
                      " and ".join("%.1f divisions (%s)" % (fc.machine["div"] / fc.inside_pairs,
                                                            fc.label)
                                   for fc in extra.flop_counts)))
        out.append("")
    out.append("*%s*" % stamp_md)
    out.append("")
    return out, fractions
