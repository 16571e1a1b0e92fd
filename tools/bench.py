#!/usr/bin/python3
"""Performance benchmark of pair/fix sph/riemann; writes doc/performance.md.

Runs LAMMPS jobs, parses LAMMPS's own end-of-run output (loop time, the MPI
task timing breakdown, neighbour and memory statistics) and regenerates
doc/performance.md with its figures doc/figures/perf_*.png:

1. the 3D periodic gas box (examples/gas-box/in.gasbox) at N^3 particles on
   1 and 2 MPI ranks: particle-steps/s, ns per listed pair, bytes per
   particle, the time breakdown and the 2-rank speed-up;
2. the quasi-1D Sod tube (examples/sod/in.sod): particle-steps/s;
3. LAMMPS's own SPH shock tube (pair sph/rhosum + sph/idealgas) against
   examples/lammps-shock-tube/in.shock2d in the same LAMMPS binary;
4. error against cost on that shock tube: L1 density error and loop time at
   lattice spacings s = 4, 2, 1, 0.5, 0.25 for sph/idealgas
   (examples/lammps-shock-tube/in.shock2d.idealgas) and seven sph/riemann
   variants (acoustic/exact solver, euler/kdk scheme, contact/mean continuity,
   transport contact with smoothing 1 and 1.5, and with correction gradient),
   a Pareto plot, the error ratio at equal wall time and the observed orders;
5. the 3D elastic solid box (examples/solid-box/in.solidbox) and heat box
   (examples/heat-box/in.heatbox), as the gas box;
6. scene specialisation: the gas box and shock2d with the full plugin and a
   gas-only build (cmake -D RIEMANN_SPH_PHYSICS=gas, built once into
   $RIEMANN_SPH_CACHE/plugin-gas-only-*), alternating;
7. flops per pair interaction (by hand and by callgrind, tools/flops.py) against
   the machine's peak;
8. an elastic bar (examples/elastic-bar) against LAMMPS's pair_style smd/ulsph:
   throughput, neighbours, and error against cost at several resolutions;
9. OPENMP: LAMMPS's lj/cut on 1 and 2 ranks against lj/cut/omp on 1 and 2
   threads, whether a threaded sph/riemann would pay on this machine;
10. a liquid: the standing sound wave of examples/liquid-wave against LAMMPS's
   pair_style sph/taitwater: throughput and error against cost.

Each section is a module of tools/benchmarks/ that runs, analyses, plots and writes its own
part of the document (gasbox, sod, shock, pareto, boxes, specialisation, flop_count, bar,
openmp, liquid; common: what they share; document: the summary, the setup, the targets and the
command lines); the LAMMPS runner and its output parser, the dump reader, the shock-tube
measure and the provenance are the library's (tools/riemann_sph_tools/). This file is the
entry point.

Run it through the wrapper, which sets up the environment (tools/env.sh):

    tools/bench            # default, about 6 minutes on 2 cores (under 8)
    tools/bench --quick    # about a minute, fewer steps and repeats, s = 2, 1 only
    tools/bench --full     # adds 1e6 particles, a larger Sod tube and s = 0.125
"""

import argparse
import dataclasses
import datetime
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import flops

from riemann_sph_tools import REPO
from riemann_sph_tools.provenance import (Provenance, compiler_description, cpu_model, git_state,
                                          mem_total_gb, snapshot_plugin)
from riemann_sph_tools.runner import LammpsError
from benchmarks.bar import bench_bar, plot_bar
from benchmarks.boxes import bench_scenes, plot_scenes
from benchmarks.common import DOC, FIGURES, MODES, Runner
from benchmarks.document import Extra, write_document
from benchmarks.flop_count import count_flops
from benchmarks.gasbox import bench_gasbox, plot_breakdown, plot_gasbox
from benchmarks.liquid import bench_liquid, plot_liquid
from benchmarks.openmp import bench_openmp
from benchmarks.pareto import bench_pareto, plot_pareto
from benchmarks.shock import bench_shock, plot_shock
from benchmarks.sod import bench_sod
from benchmarks.specialisation import (EVAL_SYMBOLS, bench_variants, build_gas_only,
                                       gas_only_refusal, snapshot_library)


def parse_args(argv):
    ap = argparse.ArgumentParser(
        prog="tools/bench",
        description="Benchmark sph/riemann and regenerate doc/performance.md and "
                    "doc/figures/perf_*.png.")
    group = ap.add_mutually_exclusive_group()
    group.add_argument("--quick", action="store_true",
                       help="about a minute: fewer steps, one repeat per gas-box/Sod case, "
                            "error against cost at s = 2, 1 only")
    group.add_argument("--full", action="store_true",
                       help="adds the 1e6-particle gas box, a 25600-particle Sod tube and "
                            "s = 0.125 in the error-against-cost study")
    ap.add_argument("--keep", metavar="DIR",
                    help="keep the LAMMPS logs and outputs in DIR instead of a temporary folder")
    ap.add_argument("--quiet", action="store_true", help="do not print each run")
    return ap.parse_args(argv)


def bench_command(argv):
    return " ".join(["tools/bench"] + [shlex.quote(a) for a in argv])


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    mode = MODES["quick" if args.quick else "full" if args.full else "default"]
    start = time.monotonic()

    lmp_dir = os.environ.get("LAMMPS_BINARY_DIR")
    lammps_source = os.environ.get("LAMMPS_SOURCE_DIR")
    if not lmp_dir or not lammps_source:
        sys.exit("tools/bench.py: LAMMPS_BINARY_DIR/LAMMPS_SOURCE_DIR unset; run it as tools/bench")
    lmp = str(Path(lmp_dir) / "lmp")
    mpirun = shutil.which("mpirun")
    if mpirun is None:
        sys.exit("tools/bench.py: mpirun not found on PATH")

    build = subprocess.run([str(REPO / "tools" / "build")], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
    if build.returncode != 0:
        sys.exit("tools/bench.py: tools/build failed:\n" + build.stdout[-4000:])

    commit, dirty = git_state()
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="riemann-bench-") as tmp:
        workdir = Path(args.keep).resolve() if args.keep else Path(tmp)
        workdir.mkdir(parents=True, exist_ok=True)
        skipped = []
        try:
            plugin_sha = snapshot_plugin(workdir / "plugin")
            runner = Runner(lmp=lmp, mpirun=mpirun, workdir=workdir,
                            plugin_dir=workdir / "plugin", verbose=not args.quiet)
            if not args.quiet:
                print("tools/bench: mode %s, scratch %s" % (mode.name, workdir), flush=True)
            gas = bench_gasbox(runner, mode, skipped)
            sod = bench_sod(runner, mode)
            idealgas, riemann = bench_shock(runner, mode, lammps_source)
            points = bench_pareto(runner, mode, lammps_source)
            scenes = bench_scenes(runner, mode, skipped)
            variant_build = build_gas_only()
            variant_sha = snapshot_library(variant_build.library, workdir / "plugin-gas")
            gas_runner = dataclasses.replace(runner, plugin_dir=workdir / "plugin-gas")
            refusal = gas_only_refusal(gas_runner)
            variants = bench_variants(runner, gas_runner, mode)
            flop_counts, flop_skip = count_flops(runner)
            bar = bench_bar(runner, mode)
            openmp = bench_openmp(runner, mode, lammps_source)
            liquid = bench_liquid(runner, mode)
            extra = Extra(
                scenes=scenes, variants=variants, variant_build=variant_build,
                variant_sha=variant_sha, gas_only_refusal=refusal,
                instantiations={k: flops.count_symbols(d / "riemannsphplugin.so", EVAL_SYMBOLS)
                                for k, d in (("full", runner.plugin_dir),
                                             ("gas", gas_runner.plugin_dir))},
                library_bytes={k: (d / "riemannsphplugin.so").stat().st_size
                               for k, d in (("full", runner.plugin_dir),
                                            ("gas", gas_runner.plugin_dir))},
                flop_counts=flop_counts, flop_skip=flop_skip, cpu=flops.cpu_facts(),
                compiler=compiler_description(), bar=bar, openmp=openmp, liquid=liquid)
        except LammpsError as err:
            print("tools/bench: a LAMMPS run failed; %s is left unchanged.\n%s"
                  % (DOC.relative_to(REPO), err), file=sys.stderr)
            return 1
    versions = {r.version for r in list(gas.values()) + list(sod.values()) + [idealgas, riemann]
                + [p.run for p in points] + extra.runs()}
    if len(versions) != 1:
        print("tools/bench: runs report different LAMMPS versions %s" % sorted(versions),
              file=sys.stderr)
        return 1

    prov = Provenance(
        cpu=cpu_model(), cores=os.cpu_count() or 1, mem_gb=mem_total_gb(),
        version=versions.pop(),
        date=datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"),
        command=bench_command(argv), commit=commit, dirty=dirty, mode=mode,
        load_before=load_before, load_after=os.getloadavg(),
        wall_s=time.monotonic() - start, plugin_sha=plugin_sha)
    FIGURES.mkdir(parents=True, exist_ok=True)
    figures = {"gasbox": FIGURES / "perf_gasbox_throughput.png",
               "breakdown": FIGURES / "perf_gasbox_breakdown.png",
               "shock": FIGURES / "perf_shocktube.png",
               "pareto": FIGURES / "perf_pareto.png",
               "scenes": FIGURES / "perf_scenes.png",
               "bar": FIGURES / "perf_elastic_bar.png",
               "liquid": FIGURES / "perf_liquid_wave.png"}
    plot_gasbox(gas, prov, figures["gasbox"])
    plot_breakdown(gas, prov, figures["breakdown"])
    plot_shock(idealgas, riemann, prov, figures["shock"])
    plot_pareto(points, prov, figures["pareto"])
    plot_scenes(gas, extra.scenes, prov, figures["scenes"])
    plot_bar(extra.bar, prov, figures["bar"])
    plot_liquid(extra.liquid, prov, figures["liquid"])
    write_document(prov, gas, sod, idealgas, riemann, points, skipped, figures, DOC, workdir,
                   lammps_source, extra)
    if not args.quiet:
        print("tools/bench: wrote %s and %s (%.0f s)"
              % (DOC.relative_to(REPO), ", ".join(str(p.relative_to(REPO))
                                                   for p in figures.values()),
                 time.monotonic() - start))
    return 0


if __name__ == "__main__":
    sys.exit(main())
