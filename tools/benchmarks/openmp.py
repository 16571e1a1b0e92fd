"""Section 9: OPENMP. LAMMPS's lj/cut on 1 and 2 ranks against lj/cut/omp on 1 and 2
threads: whether a threaded sph/riemann would pay on this machine (target (e))."""

import os
import shutil
from pathlib import Path

from riemann_sph_tools.markdown import md_table
from riemann_sph_tools.runner import LammpsError
from benchmarks.common import LOAD_HEADER, load_cells
from benchmarks.gasbox import speedup_case


# OPENMP (section 9): does a threaded variant pay on this machine? LAMMPS's own lj/cut and its
# /omp variant (bench/in.lj of the LAMMPS source, 32000 atoms), as MPI ranks against threads
OPENMP_LJ_INPUT = "bench/in.lj"
OPENMP_CASES = (("1x1", "lj/cut, 1 rank", 1, ()),
                ("2x1", "lj/cut, 2 MPI ranks", 2, ()),
                ("1x1omp", "lj/cut/omp, 1 rank x 1 thread", 1, ("-sf", "omp", "-pk", "omp", "1")),
                ("1x2omp", "lj/cut/omp, 1 rank x 2 threads", 1, ("-sf", "omp", "-pk", "omp", "2")))


def bench_openmp(runner, mode, lammps_source):
    """LAMMPS's lj/cut benchmark on 1 and 2 ranks and as lj/cut/omp on 1 and 2 threads, the
    cases interleaved; returns key -> Run."""
    src = Path(lammps_source) / OPENMP_LJ_INPUT
    if not src.is_file():
        raise LammpsError("no %s in the LAMMPS source" % src)
    folder = runner.workdir / "openmp"
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy2(src, folder / "in.lj")
    cases = {key: ("openmp_" + key, nprocs, ["-in", "in.lj"] + list(extra), folder)
             for key, _, nprocs, extra in OPENMP_CASES}
    return runner.best_of(mode.scene_repeats, mode.retries, cases)


def openmp_lines(omp, gas, stamp_md):
    """Section 9 and the sentence of target (e)."""
    t = {key: omp[key].loop_time for key in omp}
    mpi = t["1x1"] / t["2x1"]
    threads = t["1x1"] / t["1x2omp"]
    thread_cost = t["1x1omp"] / t["1x1"]
    sp = speedup_case(gas)
    out = ["## 9. OPENMP: does a threaded variant pay here?", "",
           "An OPENMP variant of the pair style (LAMMPS's `/omp` suffix) would split the pair "
           "loop of one rank over threads. Whether that pays is measured on LAMMPS's own, "
           "well-tuned threaded style in the same binary: `%s` of the LAMMPS source (lj/cut, "
           "32000 atoms, 100 steps) on 1 and 2 MPI ranks, and with `-sf omp -pk omp T` "
           "(lj/cut/omp) on 1 rank with T = 1 and 2 threads, interleaved, the minimum of the "
           "repeats." % OPENMP_LJ_INPUT, ""]
    rows = []
    for key, label, nprocs, extra in OPENMP_CASES:
        r = omp[key]
        rows.append([label, "%.4g" % r.loop_time, "%.2fx" % (t["1x1"] / r.loop_time),
                     "%.1f" % r.pct("Pair"), "%.1f" % r.pct("Comm")] + load_cells(r))
    out.append(md_table(["case", "loop time (s)", "speed-up over 1 rank", "% Pair", "% Comm"]
                        + LOAD_HEADER, rows))
    out.append("")
    verdict_text = ("two threads give %.2fx, two MPI ranks %.2fx" % (threads, mpi))
    if sp is not None:
        verdict_text += ("; sph/riemann's own 2-rank speed-up on the gas box is %.2fx (section 1, "
                         "%d particles)" % (sp[1], sp[0] ** 3))
    pays = threads > mpi * 1.02
    both = sorted(n for n, p in gas if p == 1 and (n, 2) in gas)
    small = ("; the smallest gas box, %d particles, reaches %.0f%% on 2 ranks (section 1)"
             % (both[0] ** 3, 50 * gas[(both[0], 1)].loop_time / gas[(both[0], 2)].loop_time)
             if both else "")
    out.append("On this %d-core machine %s. Threads %s MPI ranks here (lj/cut/omp on one "
               "thread takes %.2fx the loop time of plain lj/cut), and with MPI already at "
               "%.0f%% parallel efficiency for sph/riemann there is at most %.0f%% left for "
               "threads to win on these cores, so an sph/riemann/omp is %s. Threads could pay "
               "where one rank drives many cores and halo communication dominates (small "
               "subdomains%s); that needs a many-core machine to measure, which this one is not."
               % (os.cpu_count() or 1, verdict_text,
                  "beat" if pays else "do not beat", thread_cost,
                  50 * (sp[1] if sp else mpi), 100 * (1 - 0.5 * (sp[1] if sp else mpi)),
                  "worth building" if pays else "not built", small))
    out.append("")
    out.append("*%s*" % stamp_md)
    out.append("")
    target = ("%s: %s; %s" % ("pays" if pays else "does not pay on this machine", verdict_text,
                              "an sph/riemann/omp is worth building" if pays else
                              "no sph/riemann/omp is built (section 9)"))
    return out, target, omp
