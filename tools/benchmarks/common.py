"""What the sections of tools/bench share: the inputs, the targets, the modes, the runner
that repeats a case until it had the machine to itself, and the formats of the tables."""

import dataclasses
import re
import shlex
import time
from pathlib import Path

from riemann_sph_tools import REPO, runner as lammps
from riemann_sph_tools.provenance import (children_cpu_seconds, machine_cpu_seconds,
                                          mem_available_bytes)
from riemann_sph_tools.markdown import md_table
from riemann_sph_tools.runner import LammpsError, parse_output


DOC = REPO / "doc" / "performance.md"
FIGURES = REPO / "doc" / "figures"
GASBOX_INPUT = REPO / "examples" / "gas-box" / "in.gasbox"
SOLIDBOX_INPUT = REPO / "examples" / "solid-box" / "in.solidbox"
HEATBOX_INPUT = REPO / "examples" / "heat-box" / "in.heatbox"
RIEMANN_SHOCK_INPUT = REPO / "examples" / "lammps-shock-tube" / "in.shock2d"
PROFILE = ("Pair", "Neigh", "Comm", "Modify", "Other")
TARGET_IDEALGAS_RATIO = 1.5       # sph/riemann vs sph/idealgas particle-steps/s
TARGET_ERROR_RATIO = 2.0          # L1 error sph/idealgas / sph/riemann at equal wall time
TARGET_SPEEDUP = 1.8              # 2 ranks vs 1 rank on the gas box
SPEEDUP_PARTICLES = 1.0e5         # ... at (about) this many particles
RANKS = (1, 2)
GAS_MIN_STEPS = 20
# in.gasbox at N = 10 outgrows the reach of ghosts and bins it starts with after about 3500
# steps (the pair style then enlarges it within the run): stay well below
GAS_MAX_STEPS = 2000
BYTES_PER_PARTICLE_GUESS = 2500   # to skip gas boxes that would not fit in memory
BACKGROUND_LIMIT = 0.25           # other processes' load (cores) that marks a run as shared
TARGET_SPECIALISATION = 1.05      # full plugin / gas-only plugin loop time on gas scenes
# the scenes of the throughput tables (sections 1 and 5): (key, title, input, mode field of
# the particle-steps per run)
SCENES = (
    ("gas", "3D gas box", GASBOX_INPUT, "gas_work"),
    ("solid", "3D elastic solid box", SOLIDBOX_INPUT, "solid_work"),
    ("heat", "3D heat-conduction box", HEATBOX_INPUT, "heat_work"),
)


@dataclasses.dataclass(frozen=True)
class Mode:
    name: str
    gas_sizes: tuple     # N of the N^3 gas box
    gas_work: float      # particle-steps per gas-box run (sets the step count)
    sod_sizes: tuple     # particles in the paper's [0, L]
    repeats: int         # runs per gas-box / Sod case (the minimum loop time is kept)
    shock_repeats: int   # runs per shock-tube case
    retries: int         # extra runs of a case whose best run shared the machine
    pareto_spacings: tuple   # lattice spacings of the error-against-cost study
    pareto_repeats: int      # runs per (method, spacing)
    scene_sizes: tuple = (10, 22, 46)   # N of the N^3 solid and heat boxes
    solid_work: float = 2.0e6           # particle-steps per solid-box run
    heat_work: float = 4.0e6            # ... per heat-box run
    scene_repeats: int = 3
    variant_rounds: int = 5             # alternating full / gas-only rounds
    variant_work: float = 3.0e6         # particle-steps per gas-box run of the comparison
    bar_sizes: tuple = (50, 100, 200, 400)  # particles along the elastic bar
    bar_repeats: int = 3                    # also per liquid-wave case
    liquid_sizes: tuple = (32, 64, 128, 256)    # particles per wavelength of the liquid wave


MODES = {
    "quick": Mode("quick", (10, 22, 46), 1.0e6, (200, 800, 3200), 1, 3, 1, (2.0, 1.0), 1,
                  scene_sizes=(22,), solid_work=0.5e6, heat_work=1.0e6, scene_repeats=1,
                  variant_rounds=2, variant_work=0.5e6, bar_sizes=(50, 100), bar_repeats=1,
                  liquid_sizes=(32, 64)),
    "default": Mode("default", (10, 22, 46), 6.0e6, (200, 800, 3200), 3, 3, 3,
                    (4.0, 2.0, 1.0, 0.5, 0.25), 3),
    "full": Mode("full", (10, 22, 46, 100), 6.0e6, (200, 800, 3200, 12800), 3, 3, 3,
                 (4.0, 2.0, 1.0, 0.5, 0.25, 0.125), 3, scene_sizes=(10, 22, 46, 100),
                 bar_sizes=(50, 100, 200, 400, 800), liquid_sizes=(32, 64, 128, 256, 512)),
}


@dataclasses.dataclass(frozen=True)
class Runner:
    """LAMMPS runs of the benchmark: always under mpirun, the plugin from PLUGIN_DIR (a copy
    of the build), a log and the screen output of each in WORKDIR/logs, and the CPU time
    other processes took meanwhile (Run.background)."""
    lmp: str
    mpirun: str
    workdir: Path
    plugin_dir: Path     # LAMMPS_PLUGIN_PATH of the runs
    verbose: bool

    def command(self, nprocs, args):
        return lammps.command(args, nprocs, lmp=self.lmp, mpirun=self.mpirun)

    def environment(self):
        return lammps.clean_environment(LAMMPS_PLUGIN_PATH=self.plugin_dir)

    def run(self, label, nprocs, args, cwd):
        """One LAMMPS run; raises LammpsError with the output tail if it fails."""
        logdir = self.workdir / "logs"
        logdir.mkdir(parents=True, exist_ok=True)
        stem = re.sub(r"[^A-Za-z0-9_.-]+", "_", label)
        log = logdir / ("%s.log" % stem)
        cmd = self.command(nprocs, list(args) + ["-log", log])
        start = time.monotonic()
        busy0, ours0 = machine_cpu_seconds(), children_cpu_seconds()
        proc = lammps.run(cmd, cwd=cwd, env=self.environment(), merge_stderr=True)
        busy1, ours1 = machine_cpu_seconds(), children_cpu_seconds()
        wall = time.monotonic() - start
        (logdir / ("%s.screen" % stem)).write_text(proc.stdout)
        if proc.returncode != 0 or re.search(r"^ERROR", proc.stdout, re.MULTILINE):
            raise LammpsError("%s failed (exit status %d) in %s:\n  %s\n"
                              "--- last output lines ---\n%s"
                              % (label, proc.returncode, cwd, shlex.join(cmd),
                                "\n".join(proc.stdout.splitlines()[-40:])))
        try:
            log_text = log.read_text(errors="replace") if log.is_file() else ""
            result = parse_output(proc.stdout, cmd, cwd, wall, log_text)
        except LammpsError as err:
            raise LammpsError("%s: %s\n  %s\n--- last output lines ---\n%s"
                              % (label, err, shlex.join(cmd),
                                "\n".join(proc.stdout.splitlines()[-40:]))) from None
        result.label = label
        if busy0 is not None and busy1 is not None and wall > 0:
            result.background = max(0.0, (busy1 - busy0) - (ours1 - ours0)) / wall
        if self.verbose:
            print("  %-26s %d rank(s) %6d steps %7d atoms  loop %8.4f s  wall %6.2f s  "
                  "CPU use %5.1f%%  other load %.2f cores"
                  % (label, nprocs, result.steps, result.atoms, result.loop_time, wall,
                     result.cpu_use, result.background), flush=True)
        return result

    def best_of(self, repeats, retries, cases, done=None):
        """Run each case `repeats` times, the cases interleaved within each round so that a
        passing disturbance hits them alike, then up to `retries` more times while the fastest
        run of a case shared the machine with other processes.
        cases: key -> (label, nprocs, args, cwd); done: key -> runs already made of a case,
        which count as its first repeats.
        Returns key -> the run with the smallest loop time, all loop times attached."""
        runs = {key: list((done or {}).get(key, [])) for key in cases}
        for k in range(repeats + retries):
            todo = [key for key in cases
                    if (k < repeats and len(runs[key]) <= k)
                    or (k >= repeats and min(runs[key], key=lambda r: r.loop_time).background
                        > BACKGROUND_LIMIT)]
            for key in todo:
                label, nprocs, args, cwd = cases[key]
                runs[key].append(self.run("%s_r%d" % (label, k), nprocs, args, cwd))
        best = {}
        for key, rs in runs.items():
            steps = {(r.steps, r.atoms) for r in rs}
            if len(steps) != 1:
                raise LammpsError("%s: repeats disagree on steps/atoms: %s"
                                  % (cases[key][0], sorted(steps)))
            best[key] = min(rs, key=lambda r: r.loop_time)
            best[key].loop_times = [r.loop_time for r in rs]
        return best


def gas_steps(n, work):
    return min(GAS_MAX_STEPS, max(GAS_MIN_STEPS, int(round(work / n ** 3))))


def bench_box(runner, skipped, input_path, prefix, sizes, work, repeats, retries, title):
    """N^3 boxes of an examples/*-box input on 1 and 2 ranks: (n, nprocs) -> Run."""
    results = {}
    avail = mem_available_bytes()
    for n in sizes:
        need = n ** 3 * BYTES_PER_PARTICLE_GUESS
        if avail is not None and need > 0.5 * avail:
            skipped.append("%s N = %d (%d particles): needs about %.1f GB, %.1f GB available"
                           % (title, n, n ** 3, need / 1e9, avail / 1e9))
            continue
        args = ["-in", input_path, "-var", "n", n, "-var", "steps", gas_steps(n, work)]
        cases = {(n, p): ("%s_n%d_np%d" % (prefix, n, p), p, args, REPO) for p in RANKS}
        results.update(runner.best_of(repeats, retries, cases))
    return results


def fmt_num(x):
    """A lattice spacing or growth as a LAMMPS -var value and in labels: 0.25, 2, 1.5."""
    return "%g" % x


def fmt_rate(x):
    """3 significant digits, exponent without padding: 1.23e6."""
    mantissa, _, exponent = ("%.2e" % x).partition("e")
    return "%se%d" % (mantissa, int(exponent))


LOAD_HEADER = ["runs", "spread %", "CPU use %", "other load (cores)"]


def load_cells(run):
    """Number of repeats, spread of their loop times (max/min - 1), and the load of the
    reported (fastest) run."""
    times = run.loop_times or [run.loop_time]
    spread = 100.0 * (max(times) / min(times) - 1.0)
    return [len(times), "%.0f" % spread, "%.1f" % run.cpu_use, "%.2f" % run.background]


def pair_note(runs):
    """' Pair commands: `...`.' from the first run of a set that logged them."""
    for key in sorted(runs):
        if runs[key].pair_lines:
            return " Pair commands: %s." % "; ".join("`%s`" % l for l in runs[key].pair_lines)
    return ""


def main_sections(run):
    """The profile sections of a run, largest first, as 'Name x%'."""
    ordered = sorted(PROFILE, key=lambda s: -run.pct(s))
    return ", ".join("%s %.1f%%" % (s, run.pct(s)) for s in ordered)


def verdict(met):
    return "**met**" if met else "**missed**"


def figure_footer(fig, prov):
    fig.text(0.01, 0.005, prov.stamp(), fontsize=6.5, color="0.35", ha="left", va="bottom")


def figure_lines(alt, figure, stamp_md):
    """The document's lines of a section's figure: the image and its stamp."""
    return ["![%s](figures/%s)" % (alt, figure.name), "", "*Figure: %s*" % stamp_md, ""]


def style_points(by, styles, ns):
    """(label, n, point) of BY[(style, n)] for each style (key, label, ...) of STYLES and each
    n of NS, in that order, skipping the cases not measured."""
    for style, label, *_ in styles:
        for n in ns:
            if (style, n) in by:
                yield label, n, by[(style, n)]


def box_table(runs):
    """The throughput table of a box scene: a row per (N, ranks) run."""
    rows = []
    for (n, p) in sorted(runs):
        r = runs[(n, p)]
        rows.append([n ** 3, p, r.steps, "%.4g" % r.loop_time, fmt_rate(r.particle_steps_per_s),
                     "%.1f" % r.pairs_per_atom, "%.1f" % r.ns_per_pair,
                     "%.0f" % r.bytes_per_particle]
                    + ["%.1f" % r.pct(s) for s in PROFILE] + load_cells(r))
    return md_table(["particles", "ranks", "steps", "loop time (s)", "particle-steps/s",
                     "pairs/atom", "ns/pair", "bytes/particle"]
                    + ["%% %s" % s for s in PROFILE] + LOAD_HEADER, rows)
