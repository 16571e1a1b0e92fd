"""Section 6: scene specialisation. The gas box and shock2d with the full plugin and a gas-only
build (cmake -D RIEMANN_SPH_PHYSICS=gas, built once into $RIEMANN_SPH_CACHE/plugin-gas-only-*,
shared with unittest/python/test_gas_only_build.py), alternating (target (d))."""

import dataclasses
import fcntl
import hashlib
import os
import shlex
import shutil
import subprocess
import time
from pathlib import Path

from riemann_sph_tools import REPO, runner as lammps
from riemann_sph_tools.markdown import md_table
from riemann_sph_tools.provenance import cmake_cache_value, main_build_dir
from riemann_sph_tools.runner import LammpsError, Run
from benchmarks.common import (GASBOX_INPUT, RIEMANN_SHOCK_INPUT, SOLIDBOX_INPUT,
                               TARGET_SPECIALISATION, gas_steps)


# scene specialisation (section 6): the gas-only plugin (cmake -D RIEMANN_SPH_PHYSICS=gas)
GAS_ONLY_DEFINE = "RIEMANN_SPH_PHYSICS=gas"
VARIANT_GAS_N = 22                # the gas box of the comparison
SHOCK_VARIANT_ROUNDS = 3          # shock2d gets this many times the gas box's rounds
EVAL_SYMBOLS = r"PairSPHRiemann::eval<"


def gas_only_build_dir():
    """The gas-only build's own folder, outside the checkout and one per checkout."""
    cache = Path(os.environ.get("RIEMANN_SPH_CACHE", Path.home() / ".cache" / "riemann-sph"))
    key = hashlib.sha1(str(REPO).encode()).hexdigest()[:10]
    return cache / ("plugin-gas-only-%s" % key)


@dataclasses.dataclass(frozen=True)
class VariantBuild:
    library: Path
    folder: Path
    seconds: float       # configure + build time of this call
    rebuilt: bool        # something was compiled (sources changed since the last build)
    configure: list      # the cmake configure command


def build_gas_only(lammps_src=None):
    """Configure (the first time) and build the gas-only plugin (cmake -D
    RIEMANN_SPH_PHYSICS=gas) in gas_only_build_dir(); ninja recompiles only what changed
    since the last call. LAMMPS_SOURCE_DIR is that of the main build (its CMakeCache.txt),
    so both plugins are built against the same LAMMPS. A lock file serialises concurrent
    calls (tools/bench and the test suite)."""
    lammps_src = (lammps_src or cmake_cache_value(main_build_dir(), "LAMMPS_SOURCE_DIR")
                  or str(Path(os.environ.get("LAMMPS_SOURCE_DIR", "")) / "src"))
    folder = gas_only_build_dir()
    folder.mkdir(parents=True, exist_ok=True)
    configure = ["cmake", "-S", str(REPO), "-B", str(folder), "-G", "Ninja",
                 "-D", "CMAKE_BUILD_TYPE=Release", "-D", "LAMMPS_SOURCE_DIR=%s" % lammps_src,
                 "-D", "RIEMANN_SPH_TESTS=OFF", "-D", GAS_ONLY_DEFINE]
    start = time.monotonic()
    with open(folder / ".bench.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (folder / "build.ninja").is_file():
            done = subprocess.run(configure, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  text=True)
            if done.returncode != 0:
                raise LammpsError("configuring the gas-only plugin failed:\n  %s\n%s"
                                  % (shlex.join(configure), done.stdout[-3000:]))
        done = subprocess.run(["cmake", "--build", str(folder), "--target", "riemannsphplugin"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if done.returncode != 0:
            raise LammpsError("building the gas-only plugin in %s failed:\n%s"
                              % (folder, done.stdout[-3000:]))
    library = folder / "riemannsphplugin.so"
    if not library.is_file():
        raise LammpsError("no %s after the gas-only build" % library)
    return VariantBuild(library, folder, time.monotonic() - start,
                        "Linking" in done.stdout, configure)


def snapshot_library(library, dest):
    """Copy one plugin library to dest (its own LAMMPS_PLUGIN_PATH folder); its SHA-256."""
    dest.mkdir(parents=True, exist_ok=True)
    shutil.copy2(library, dest / library.name)
    return hashlib.sha256((dest / library.name).read_bytes()).hexdigest()


@dataclasses.dataclass
class VariantCase:
    """One gas scene run alternately with the full and the gas-only plugin."""
    key: str
    title: str
    full: Run            # fastest run of each, all loop times attached
    gas: Run
    pair_ratios: list    # full / gas-only loop time, round by round
    order: list          # which ran first in each round

    @property
    def ratio(self):
        return self.full.loop_time / self.gas.loop_time

    @property
    def pair_time_ratio(self):
        return self.full.sections["Pair"]["avg"] / self.gas.sections["Pair"]["avg"]

    @property
    def median_ratio(self):
        r = sorted(self.pair_ratios)
        return r[len(r) // 2] if len(r) % 2 else 0.5 * (r[len(r) // 2 - 1] + r[len(r) // 2])


def bench_variants(runner, gas_runner, mode):
    """The gas box (N = VARIANT_GAS_N) and LAMMPS's shock2d case (in.shock2d) with the full
    plugin and the gas-only one, alternating: round k runs full then gas-only when k is
    even, the other way round when it is odd, so that a slow drift of the machine hits
    both alike. One rank. Returns a list of VariantCase."""
    out = runner.workdir / "variant_shock"
    out.mkdir(parents=True, exist_ok=True)
    n = VARIANT_GAS_N
    # (key, title, args, rounds): shock2d runs for well under 0.1 s, so it gets more rounds
    cases = [
        ("gasbox", "3D gas box, %d particles" % n ** 3,
         ["-in", GASBOX_INPUT, "-var", "n", n, "-var", "steps", gas_steps(n, mode.variant_work)],
         mode.variant_rounds),
        ("shock2d", "LAMMPS's shock2d case (in.shock2d), 2008 particles",
         ["-in", RIEMANN_SHOCK_INPUT, "-var", "out", out],
         SHOCK_VARIANT_ROUNDS * mode.variant_rounds),
    ]
    results = []
    for key, title, args, rounds in cases:
        runs = {"full": [], "gas": []}
        order = []
        for k in range(rounds):
            first = ("full", "gas") if k % 2 == 0 else ("gas", "full")
            order.append(first[0])
            for which in first:
                r = (runner if which == "full" else gas_runner).run(
                    "variant_%s_%s_r%d" % (key, which, k), 1, args, REPO)
                runs[which].append(r)
        for which in runs:
            if len({(r.steps, r.atoms) for r in runs[which]}) != 1:
                raise LammpsError("variant %s: repeats disagree on steps/atoms" % key)
        if (runs["full"][0].steps, runs["full"][0].atoms) != (runs["gas"][0].steps,
                                                             runs["gas"][0].atoms):
            raise LammpsError("variant %s: the full and the gas-only plugin ran different "
                              "steps/atoms" % key)
        best = {}
        for which, rs in runs.items():
            best[which] = min(rs, key=lambda r: r.loop_time)
            best[which].loop_times = [r.loop_time for r in rs]
        results.append(VariantCase(key, title, best["full"], best["gas"],
                                   [f.loop_time / g.loop_time
                                    for f, g in zip(runs["full"], runs["gas"])], order))
    return results


def gas_only_refusal(gas_runner):
    """The error the gas-only plugin gives the solid box (it must refuse it)."""
    cmd = gas_runner.command(1, ["-in", SOLIDBOX_INPUT, "-var", "n", 4, "-var", "steps", 1,
                                 "-log", "none"])
    proc = lammps.run(cmd, cwd=REPO, env=gas_runner.environment(), merge_stderr=True)
    errors = [line for line in proc.stdout.splitlines() if line.startswith("ERROR")]
    if proc.returncode == 0 or not errors or "compiled out" not in errors[0]:
        raise LammpsError("the gas-only plugin did not refuse the solid box:\n  %s\n%s"
                          % (shlex.join(cmd), "\n".join(proc.stdout.splitlines()[-20:])))
    return errors[0]


def variant_analysis(variants):
    if not variants:
        return None, "not measured."
    worst = max(variants, key=lambda v: v.ratio)
    met = all(v.ratio <= TARGET_SPECIALISATION for v in variants)
    parts = ["%s: full / gas-only loop time %.3f (%+.1f%%), median of the rounds %.3f, Pair "
             "time %.3f" % (v.title, v.ratio, 100 * (v.ratio - 1), v.median_ratio,
                            v.pair_time_ratio) for v in variants]
    text = "; ".join(parts) + "."
    spread = max(max(r.loop_times) / min(r.loop_times) - 1 for v in variants
                 for r in (v.full, v.gas))
    text += (" The repeats of one build and case spread by up to %.1f%%%s."
             % (100 * spread, ", so differences of that size are noise" if spread > 0.01
                else ""))
    if not met:
        text += (" The worst case, %s, is %.1f%% over the %.0f%% allowed (%.1f%% slower than "
                 "the gas-only build)."
                 % (worst.title, 100 * (worst.ratio - TARGET_SPECIALISATION),
                    100 * (TARGET_SPECIALISATION - 1), 100 * (worst.ratio - 1)))
        spreads = [max(r.loop_times) / min(r.loop_times) - 1 for v in variants
                   for r in (v.full, v.gas)]
        if max(spreads) > worst.ratio - 1:
            text += (" The repeats of one build spread by up to %.0f%%, more than the "
                     "difference, so the miss is within the noise of this machine."
                     % (100 * max(spreads)))
    return met, text


def variant_section(extra, mode, stamp_md):
    b = extra.variant_build
    out = ["## 6. Scene specialisation: the full plugin against a gas-only build", ""]
    cache = os.environ.get("RIEMANN_SPH_CACHE", str(Path.home() / ".cache" / "riemann-sph"))
    folder = str(b.folder).replace(cache, "$RIEMANN_SPH_CACHE")
    out.append(
        "The pair loop is a template specialised at compile time on what the scene uses "
        "(kernel dimension, newton, continuity form, solver, heat model; "
        "`PairSPHRiemann::eval_dispatch`). `cmake -D %s` (macro RIEMANN_SPH_GAS_ONLY) builds a "
        "plugin without the ELASTIC solver and the HeatModel::CLEARY / CONTACT specialisations; "
        "pair sph/riemann then stops on a scene that needs them. tools/bench builds it into "
        "`%s` (outside the checkout, configured once, recompiled by ninja only when the "
        "sources change; in this run: %s, %.0f s) with the main build's LAMMPS and Release "
        "flags, copies the library next to the full one (SHA-256 %s...) and runs the same "
        "gas scenes with both, one rank, alternating in %d rounds (%d for the short shock2d "
        "case; full first in even rounds, gas-only first in odd ones). The full plugin has %d "
        "`eval<>` instantiations (%.0f kB "
        "library), the gas-only one %d (%.0f kB)."
        % (GAS_ONLY_DEFINE, folder, "recompiled" if b.rebuilt else "up to date", b.seconds,
           extra.variant_sha[:12], mode.variant_rounds,
           SHOCK_VARIANT_ROUNDS * mode.variant_rounds, extra.instantiations["full"],
           extra.library_bytes["full"] / 1024, extra.instantiations["gas"],
           extra.library_bytes["gas"] / 1024))
    out.append("")
    out.append("With the gas-only plugin the solid box (`examples/solid-box/in.solidbox -var n "
               "4 -var steps 1`) stops with:")
    out.append("")
    out.append("```")
    out.append(extra.gas_only_refusal)
    out.append("```")
    out.append("")
    rows = []
    for v in extra.variants:
        rows.append([v.title, v.full.steps, v.full.atoms,
                     " / ".join("%.4g" % t for t in v.full.loop_times),
                     " / ".join("%.4g" % t for t in v.gas.loop_times),
                     "%.4g" % v.full.loop_time, "%.4g" % v.gas.loop_time, "%.3f" % v.ratio,
                     "%.3f" % v.median_ratio, "%.3f" % v.pair_time_ratio,
                     "yes" if v.ratio <= TARGET_SPECIALISATION else "no",
                     "%.2f / %.2f" % (v.full.background, v.gas.background)])
    out.append(md_table(["case", "steps", "particles", "loop times full (s)",
                         "loop times gas-only (s)", "min full (s)", "min gas-only (s)",
                         "ratio of minima", "median ratio of the rounds", "Pair time ratio",
                         "within %.0f%%" % (100 * (TARGET_SPECIALISATION - 1)),
                         "other load full / gas-only (cores)"], rows))
    out.append("")
    out.append("Cases: `examples/gas-box/in.gasbox -var n %d -var steps %d` and "
               "`examples/lammps-shock-tube/in.shock2d -var out DIR`. The ratio of minima "
               "(full / gas-only, > 1: the full build is slower) is the figure of merit, as "
               "elsewhere the minimum loop time; the median of the round-by-round ratios and "
               "the ratio of the fastest runs' Pair times are there to show how much of it is "
               "noise."
               % (VARIANT_GAS_N, gas_steps(VARIANT_GAS_N, mode.variant_work)))
    out.append("")
    out.append("*%s*" % stamp_md)
    out.append("")
    return out
