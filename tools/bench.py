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
   examples/lammps-shock-tube/in.shock2d in the same LAMMPS binary.

Run it through the wrapper, which sets up the environment (tools/env.sh):

    tools/bench            # default, about 1.5 minutes on 2 cores (under 6)
    tools/bench --quick    # under a minute, fewer steps and repeats
    tools/bench --full     # adds 1e6 particles and a larger Sod tube
"""

import argparse
import dataclasses
import datetime
import hashlib
import os
import platform
import re
import resource
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
DOC = REPO / "doc" / "performance.md"
FIGURES = REPO / "doc" / "figures"

GASBOX_INPUT = REPO / "examples" / "gas-box" / "in.gasbox"
SOD_INPUT = REPO / "examples" / "sod" / "in.sod"
RIEMANN_SHOCK_INPUT = REPO / "examples" / "lammps-shock-tube" / "in.shock2d"
LAMMPS_SHOCK_INPUT = Path("examples/PACKAGES/sph/shock_tube/shock2d.lmp")  # in LAMMPS_SOURCE_DIR

SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")
PROFILE = ("Pair", "Neigh", "Comm", "Modify", "Other")
MBYTE = 1024.0 * 1024.0           # LAMMPS's Mbytes
SHOCK_TEND = 20.0

TARGET_IDEALGAS_RATIO = 1.5       # sph/riemann vs sph/idealgas particle-steps/s
TARGET_SPEEDUP = 1.8              # 2 ranks vs 1 rank on the gas box
SPEEDUP_PARTICLES = 1.0e5         # ... at (about) this many particles
RANKS = (1, 2)
GAS_MIN_STEPS = 20
# in.gasbox at N = 10 stops after about 3500 steps ("atom ... has diameter ... more than the
# ... neighbour cutoff was sized for ... (growth 1.25)"): stay well below
GAS_MAX_STEPS = 2000
BYTES_PER_PARTICLE_GUESS = 2500   # to skip gas boxes that would not fit in memory
BACKGROUND_LIMIT = 0.25           # other processes' load (cores) that marks a run as shared


@dataclasses.dataclass(frozen=True)
class Mode:
    name: str
    gas_sizes: tuple     # N of the N^3 gas box
    gas_work: float      # particle-steps per gas-box run (sets the step count)
    sod_sizes: tuple     # particles in the paper's [0, L]
    repeats: int         # runs per gas-box / Sod case (the minimum loop time is kept)
    shock_repeats: int   # runs per shock-tube case
    retries: int         # extra runs of a case whose best run shared the machine


MODES = {
    "quick": Mode("quick", (10, 22, 46), 1.0e6, (200, 800, 3200), 1, 3, 1),
    "default": Mode("default", (10, 22, 46), 6.0e6, (200, 800, 3200), 3, 3, 3),
    "full": Mode("full", (10, 22, 46, 100), 6.0e6, (200, 800, 3200, 12800), 3, 3, 3),
}


class BenchError(RuntimeError):
    """A LAMMPS run failed or printed something we could not parse."""


@dataclasses.dataclass
class Run:
    """What one LAMMPS run printed at its end (the last run of the input)."""
    command: list
    cwd: str
    nprocs: int
    version: str
    loop_time: float
    steps: int
    atoms: int
    sections: dict       # name -> {"avg": seconds, "varavg": %, "total": %}
    ave_neighs: float    # "Ave neighs/atom" as LAMMPS prints it
    full_list: bool      # True when LAMMPS counted a full list (each pair twice)
    neigh_builds: int
    memory_mb: tuple     # per-rank (min, avg, max) Mbytes
    cutoff: float        # master list distance cutoff
    timestep: float      # the timestep at the start of the run
    final_time: float    # "final time X" if the input prints it, else None
    cpu_use: float       # LAMMPS's "X% CPU use": below 100 when the ranks had to wait
    pair_lines: list     # the pair_style / pair_coeff commands as LAMMPS echoed them
    wall_s: float
    background: float = 0.0  # CPU cores busy with other processes during the run
    label: str = ""
    loop_times: list = dataclasses.field(default_factory=list)  # all repeats

    @property
    def pairs_per_atom(self):
        """Neighbour pairs per atom, each pair counted once."""
        return self.ave_neighs / 2.0 if self.full_list else self.ave_neighs

    @property
    def particle_steps_per_s(self):
        return self.atoms * self.steps / self.loop_time

    def pct(self, section):
        return self.sections[section]["total"]

    @property
    def ns_per_pair(self):
        """CPU time in Pair per listed pair and step (all ranks together)."""
        pairs = self.steps * self.atoms * self.pairs_per_atom
        return self.sections["Pair"]["avg"] * self.nprocs / pairs * 1e9

    @property
    def bytes_per_particle(self):
        return self.memory_mb[1] * MBYTE / (self.atoms / self.nprocs)


# ----------------------------------------------------------------------------
# parsing LAMMPS output

def _float(pattern, text, what, default=BenchError):
    matches = re.findall(pattern, text, re.MULTILINE)
    if not matches:
        if default is BenchError:
            raise BenchError("no '%s' in the LAMMPS output" % what)
        return default
    return matches[-1]


def parse_sections(text):
    """The last 'MPI task timing breakdown' table: name -> avg time, %varavg, %total."""
    sections = {}
    for line in text.splitlines():
        fields = [f.strip() for f in line.split("|")]
        if len(fields) == 6 and fields[0] in SECTIONS:
            try:
                sections[fields[0]] = {
                    "avg": float(fields[2]),
                    "varavg": float(fields[4]) if fields[4] else 0.0,
                    "total": float(fields[5]),
                }
            except ValueError:
                continue
    missing = [s for s in SECTIONS if s not in sections]
    if missing:
        raise BenchError("timing breakdown lacks rows %s" % ", ".join(missing))
    return sections


def parse_pair_lines(log_text):
    """pair_style and pair_coeff commands from a LAMMPS log (which echoes the input)."""
    return [" ".join(line.split()) for line in log_text.splitlines()
            if re.match(r"^(pair_style|pair_coeff)\s", line) and "$" not in line]


def parse_output(text, command, cwd, wall_s, log_text=""):
    version = _float(r"^LAMMPS \((.+?)\)", text, "LAMMPS (version)")
    loop = re.findall(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                      text, re.MULTILINE)
    if not loop:
        raise BenchError("no 'Loop time of' line in the LAMMPS output")
    loop_time, nprocs, steps, atoms = loop[-1]
    memory = _float(r"^Per MPI rank memory allocation \(min/avg/max\) = "
                    r"(\S+) \| (\S+) \| (\S+) Mbytes", text, "Per MPI rank memory allocation")
    final_time = _float(r"^final time (\S+)", text, "final time", default=None)
    return Run(
        command=command, cwd=str(cwd), nprocs=int(nprocs), version=version,
        loop_time=float(loop_time), steps=int(steps), atoms=int(atoms),
        sections=parse_sections(text),
        ave_neighs=float(_float(r"^Ave neighs/atom = (\S+)", text, "Ave neighs/atom")),
        full_list=bool(re.search(r"^FullNghs:", text, re.MULTILINE)),
        neigh_builds=int(_float(r"^Neighbor list builds = (\d+)", text, "Neighbor list builds")),
        memory_mb=tuple(float(m) for m in memory),
        cutoff=float(_float(r"master list distance cutoff = (\S+)", text,
                            "master list distance cutoff")),
        timestep=float(_float(r"^\s*Time step\s*:\s*(\S+)", text, "Time step")),
        final_time=float(final_time) if final_time is not None else None,
        cpu_use=float(_float(r"^(\S+)% CPU use with", text, "% CPU use")),
        pair_lines=parse_pair_lines(log_text),
        wall_s=wall_s,
    )


# ----------------------------------------------------------------------------
# running LAMMPS

@dataclasses.dataclass(frozen=True)
class Runner:
    lmp: str
    mpirun: str
    workdir: Path
    plugin_dir: Path     # LAMMPS_PLUGIN_PATH of the runs
    verbose: bool

    def command(self, nprocs, args):
        return [self.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs),
                self.lmp] + [str(a) for a in args]

    def run(self, label, nprocs, args, cwd):
        """One LAMMPS run; raises BenchError with the output tail if it fails."""
        logdir = self.workdir / "logs"
        logdir.mkdir(parents=True, exist_ok=True)
        stem = re.sub(r"[^A-Za-z0-9_.-]+", "_", label)
        log = logdir / ("%s.log" % stem)
        cmd = self.command(nprocs, list(args) + ["-log", log])
        start = time.monotonic()
        busy0, ours0 = machine_cpu_seconds(), children_cpu_seconds()
        env = dict(os.environ, LAMMPS_PLUGIN_PATH=str(self.plugin_dir))
        proc = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, errors="replace")
        busy1, ours1 = machine_cpu_seconds(), children_cpu_seconds()
        wall = time.monotonic() - start
        (logdir / ("%s.screen" % stem)).write_text(proc.stdout)
        if proc.returncode != 0 or re.search(r"^ERROR", proc.stdout, re.MULTILINE):
            raise BenchError("%s failed (exit status %d) in %s:\n  %s\n"
                             "--- last output lines ---\n%s"
                             % (label, proc.returncode, cwd, shlex.join(cmd),
                                "\n".join(proc.stdout.splitlines()[-40:])))
        try:
            log_text = log.read_text(errors="replace") if log.is_file() else ""
            result = parse_output(proc.stdout, cmd, cwd, wall, log_text)
        except BenchError as err:
            raise BenchError("%s: %s\n  %s\n--- last output lines ---\n%s"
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

    def best_of(self, repeats, retries, cases):
        """Run each case `repeats` times, the cases interleaved within each round so that a
        passing disturbance hits them alike, then up to `retries` more times while the fastest
        run of a case shared the machine with other processes.
        cases: key -> (label, nprocs, args, cwd).
        Returns key -> the run with the smallest loop time, all loop times attached."""
        runs = {key: [] for key in cases}
        for k in range(repeats + retries):
            todo = [key for key in cases
                    if k < repeats or min(runs[key], key=lambda r: r.loop_time).background
                    > BACKGROUND_LIMIT]
            for key in todo:
                label, nprocs, args, cwd = cases[key]
                runs[key].append(self.run("%s_r%d" % (label, k), nprocs, args, cwd))
        best = {}
        for key, rs in runs.items():
            steps = {(r.steps, r.atoms) for r in rs}
            if len(steps) != 1:
                raise BenchError("%s: repeats disagree on steps/atoms: %s"
                                 % (cases[key][0], sorted(steps)))
            best[key] = min(rs, key=lambda r: r.loop_time)
            best[key].loop_times = [r.loop_time for r in rs]
        return best


def gas_steps(n, work):
    return min(GAS_MAX_STEPS, max(GAS_MIN_STEPS, int(round(work / n ** 3))))


def bench_gasbox(runner, mode, skipped):
    results = {}   # (n, nprocs) -> Run
    avail = mem_available_bytes()
    for n in mode.gas_sizes:
        need = n ** 3 * BYTES_PER_PARTICLE_GUESS
        if avail is not None and need > 0.5 * avail:
            skipped.append("gas box N = %d (%d particles): needs about %.1f GB, %.1f GB available"
                           % (n, n ** 3, need / 1e9, avail / 1e9))
            continue
        args = ["-in", GASBOX_INPUT, "-var", "n", n, "-var", "steps", gas_steps(n, mode.gas_work)]
        cases = {(n, p): ("gasbox_n%d_np%d" % (n, p), p, args, REPO) for p in RANKS}
        results.update(runner.best_of(mode.repeats, mode.retries, cases))
    return results


def bench_sod(runner, mode):
    results = {}   # n -> Run
    for n in mode.sod_sizes:
        out = runner.workdir / ("sod_%d" % n)
        out.mkdir(parents=True, exist_ok=True)
        args = ["-in", SOD_INPUT, "-var", "N", n, "-var", "out", out]
        cases = {n: ("sod_n%d" % n, 1, args, REPO)}
        results.update(runner.best_of(mode.repeats, mode.retries, cases))
    return results


def bench_shock(runner, mode, lammps_source):
    lammps_input = Path(lammps_source) / LAMMPS_SHOCK_INPUT
    if not lammps_input.is_file():
        raise BenchError("LAMMPS's shock-tube input %s is missing" % lammps_input)
    cwd = runner.workdir / "shock_idealgas"
    cwd.mkdir(parents=True, exist_ok=True)        # shock2d.lmp writes log.2d and dump.2d here
    out = runner.workdir / "shock_riemann"
    out.mkdir(parents=True, exist_ok=True)
    best = runner.best_of(mode.shock_repeats, mode.retries, {
        "idealgas": ("shock_idealgas", 1, ["-in", lammps_input.resolve()], cwd),
        "riemann": ("shock_riemann", 1, ["-in", RIEMANN_SHOCK_INPUT, "-var", "out", out], REPO),
    })
    idealgas, riemann = best["idealgas"], best["riemann"]
    if idealgas.atoms != riemann.atoms:
        raise BenchError("the shock tubes differ in atom count: %d (sph/idealgas) vs %d"
                         % (idealgas.atoms, riemann.atoms))
    return idealgas, riemann


# ----------------------------------------------------------------------------
# machine and provenance

def cpu_model():
    """'model name' of /proc/cpuinfo, with vendor family/model when the name is generic."""
    fields = {}
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            fields.setdefault(key.strip(), value.strip())
    except OSError:
        return platform.processor() or "unknown CPU"
    name = fields.get("model name", platform.processor() or "unknown CPU")
    extra = []
    if "cpu family" in fields and "model" in fields:
        extra.append("family %s model %s" % (fields["cpu family"], fields["model"]))
    if "hypervisor" in fields.get("flags", "").split():
        extra.append("virtual machine")
    return "%s (%s)" % (name, ", ".join(extra)) if extra else name


def machine_cpu_seconds():
    """CPU seconds the whole machine has spent busy (including steal), from /proc/stat."""
    try:
        fields = Path("/proc/stat").read_text().splitlines()[0].split()
        user, nice, system, _idle, _iowait, irq, softirq, steal = (int(f) for f in fields[1:9])
    except (OSError, ValueError, IndexError):
        return None
    return (user + nice + system + irq + softirq + steal) / os.sysconf("SC_CLK_TCK")


def children_cpu_seconds():
    """CPU seconds of this program's finished child processes (mpirun, lmp and theirs)."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def mem_available_bytes():
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return None


def mem_total_gb():
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) * 1024 / 1e9
    except (OSError, ValueError, IndexError):
        pass
    return float("nan")


def snapshot_plugin(dest):
    """Copy the freshly built plugin libraries to dest, so that a rebuild by someone else
    during the benchmark does not change what the runs load; the SHA-256 of the copies."""
    build = Path(os.environ.get("RIEMANN_SPH_BUILD", REPO / "build"))
    libraries = sorted(build.glob("*plugin.so"))
    if not libraries:
        raise BenchError("no *plugin.so in %s after tools/build" % build)
    dest.mkdir(parents=True, exist_ok=True)
    digest = hashlib.sha256()
    for lib in libraries:
        shutil.copy2(lib, dest / lib.name)
        digest.update((dest / lib.name).read_bytes())
    return digest.hexdigest()


def git_state():
    """Commit of the checkout and whether the plugin sources differ from it (read-only git)."""
    def git(*args):
        proc = subprocess.run(["git", "--no-optional-locks", "-C", str(REPO)] + list(args),
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        return proc.stdout.strip() if proc.returncode == 0 else None
    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--", "src", "CMakeLists.txt")
    return commit, bool(dirty)


@dataclasses.dataclass(frozen=True)
class Provenance:
    cpu: str
    cores: int
    mem_gb: float
    version: str
    date: str
    command: str
    commit: str
    dirty: bool
    mode: Mode
    load_before: tuple
    load_after: tuple
    wall_s: float
    plugin_sha: str

    def stamp(self):
        return ("%s, %d cores | LAMMPS %s | %s | %s"
                % (self.cpu, self.cores, self.version, self.date, self.command))


# ----------------------------------------------------------------------------
# figures

def _footer(fig, prov):
    fig.text(0.01, 0.005, prov.stamp(), fontsize=6.5, color="0.35", ha="left", va="bottom")


def plot_gasbox(gas, prov, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sizes = sorted({n for n, _ in gas})
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4.2))
    for nprocs, marker in zip(RANKS, "os"):
        ns = [n for n in sizes if (n, nprocs) in gas]
        ax.plot([n ** 3 for n in ns], [gas[(n, nprocs)].particle_steps_per_s for n in ns],
                marker=marker, label="%d MPI rank%s" % (nprocs, "" if nprocs == 1 else "s"))
    ax.set_xscale("log")
    ax.set_ylim(bottom=0)
    ax.set_xlabel("particles")
    ax.set_ylabel("particle-steps / s")
    ax.set_title("3D gas box throughput (in.gasbox)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()

    ns = [n for n in sizes if (n, 1) in gas and (n, 2) in gas]
    speedups = [gas[(n, 1)].loop_time / gas[(n, 2)].loop_time for n in ns]
    ax2.plot([n ** 3 for n in ns], speedups, marker="o", label="measured")
    ax2.axhline(TARGET_SPEEDUP, color="C3", ls="--", label="target %.1fx" % TARGET_SPEEDUP)
    ax2.axhline(2.0, color="0.5", ls=":", label="ideal 2x")
    ax2.set_xscale("log")
    ax2.set_ylim(0, 2.2)
    ax2.set_xlabel("particles")
    ax2.set_ylabel("loop time 1 rank / loop time 2 ranks")
    ax2.set_title("2-rank speed-up")
    ax2.grid(True, which="both", alpha=0.3)
    ax2.legend(loc="lower right")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    _footer(fig, prov)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_breakdown(gas, prov, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = sorted(gas, key=lambda k: (k[0], k[1]))
    labels = ["%d\n%d rank%s" % (n ** 3, p, "" if p == 1 else "s") for n, p in keys]
    fig, ax = plt.subplots(figsize=(10, 4.2))
    bottom = [0.0] * len(keys)
    for section in PROFILE:
        values = [gas[k].pct(section) for k in keys]
        ax.bar(range(len(keys)), values, bottom=bottom, label=section)
        bottom = [b + v for b, v in zip(bottom, values)]
    ax.set_xticks(range(len(keys)))
    ax.set_xticklabels(labels, fontsize=8)
    ax.set_ylabel("% of loop time")
    ax.set_ylim(0, 100)
    ax.set_title("3D gas box: LAMMPS timing breakdown")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    _footer(fig, prov)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_shock(idealgas, riemann, prov, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = ["sph/idealgas\n(LAMMPS)", "sph/riemann\n(this plugin)"]
    runs = [idealgas, riemann]
    colors = ["C0", "C1"]
    fig, axes = plt.subplots(1, 3, figsize=(11, 4.2))
    panels = [
        ("particle-steps / s", [r.particle_steps_per_s for r in runs], "%.3g"),
        ("loop time to t = %g (s)" % SHOCK_TEND, [r.loop_time for r in runs], "%.3g s"),
    ]
    for ax, (title, values, fmt) in zip(axes[:2], panels):
        bars = ax.bar(names, values, color=colors)
        for bar, value in zip(bars, values):
            ax.annotate(fmt % value, (bar.get_x() + bar.get_width() / 2, bar.get_height()),
                        ha="center", va="bottom", fontsize=8)
        ax.set_title(title, fontsize=10)
        ax.set_ylim(0, 1.15 * max(values))
    ax = axes[2]
    bottom = [0.0, 0.0]
    for section in PROFILE:
        values = [r.pct(section) for r in runs]
        ax.bar(names, values, bottom=bottom, label=section)
        bottom = [b + v for b, v in zip(bottom, values)]
    ax.set_ylim(0, 100)
    ax.set_title("% of loop time", fontsize=10)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.suptitle("LAMMPS 2D shock tube (%d particles) to t = %g, one rank"
                 % (idealgas.atoms, SHOCK_TEND))
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    _footer(fig, prov)
    fig.savefig(path, dpi=120)
    plt.close(fig)


# ----------------------------------------------------------------------------
# the document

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


def md_table(header, rows):
    lines = ["| " + " | ".join(header) + " |",
             "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def speedup_case(gas):
    """The gas-box size closest to SPEEDUP_PARTICLES run on both 1 and 2 ranks."""
    both = [n for n in {n for n, _ in gas} if (n, 1) in gas and (n, 2) in gas]
    if not both:
        return None
    n = min(both, key=lambda m: abs(m ** 3 - SPEEDUP_PARTICLES) / SPEEDUP_PARTICLES)
    return n, gas[(n, 1)].loop_time / gas[(n, 2)].loop_time


def main_sections(run):
    """The profile sections of a run, largest first, as 'Name x%'."""
    ordered = sorted(PROFILE, key=lambda s: -run.pct(s))
    return ", ".join("%s %.1f%%" % (s, run.pct(s)) for s in ordered)


def contention_note(runs):
    """A sentence on other processes that shared the CPUs during the reported runs."""
    busy = [r for r in runs if r.background > BACKGROUND_LIMIT]
    text = (" The 'other load' columns give the CPU cores that processes other than the "
            "benchmark kept busy during each reported run (from /proc/stat, steal time "
            "included), and 'CPU use' is LAMMPS's own figure (below 100%% when a rank waited); "
            "'runs' is the number of repeats and 'spread' how much slower the slowest was than "
            "the fastest. A case whose fastest run had other load above %.2f cores is run up "
            "to %s more times." % (BACKGROUND_LIMIT, "{retries}"))
    if busy:
        text += (" %d of the %d reported runs still shared the machine (%s), so %s on the "
                 "pessimistic side."
                 % (len(busy), len(runs), ", ".join("`%s`" % r.label for r in busy),
                    "its numbers are" if len(busy) == 1 else "their numbers are"))
    else:
        text += " No reported run shared the machine noticeably."
    spreads = [max(r.loop_times) / min(r.loop_times) - 1.0 for r in runs if r.loop_times]
    if spreads and max(spreads) > 0.1:
        text += (" Repeats of one case differed by up to %.0f%% (median %.0f%%), also where no "
                 "other load was visible (this is a virtual machine), so take differences "
                 "smaller than the spread as noise."
                 % (100.0 * max(spreads), 100.0 * sorted(spreads)[len(spreads) // 2]))
    return text


def pair_note(runs):
    """' Pair commands: `...`.' from the first run of a set that logged them."""
    for key in sorted(runs):
        if runs[key].pair_lines:
            return " Pair commands: %s." % "; ".join("`%s`" % l for l in runs[key].pair_lines)
    return ""


def display_command(run, workdir):
    """A run's command line with the machine-specific paths spelled as in tools/env.sh."""
    subs = [(str(workdir), "$SCRATCH"),
            (os.environ.get("LAMMPS_BINARY_DIR", "\0"), "$LAMMPS_BINARY_DIR"),
            (os.environ.get("LAMMPS_SOURCE_DIR", "\0"), "$LAMMPS_SOURCE_DIR"),
            (str(REPO) + "/", "")]
    words = []
    command = [str(w) for w in run.command[1:]]      # drop mpirun's absolute path
    if "-log" in command:                             # the scratch log file
        k = command.index("-log")
        del command[k:k + 2]
    for word in command:
        for old, new in subs:
            word = word.replace(old, new)
        words.append(word)
    cwd = run.cwd.replace(str(workdir), "$SCRATCH")
    where = "" if Path(run.cwd) == REPO else "(cd %s && " % cwd
    return "%smpirun %s%s" % (where, " ".join(words), ")" if where else "")


def verdict(met):
    return "**met**" if met else "**missed**"


def shock_analysis(idealgas, riemann):
    ratio = riemann.particle_steps_per_s / idealgas.particle_steps_per_s
    tts = idealgas.loop_time / riemann.loop_time
    met = ratio >= TARGET_IDEALGAS_RATIO
    text = ("sph/riemann runs at %s particle-steps/s against %s for sph/idealgas."
            % (fmt_rate(riemann.particle_steps_per_s), fmt_rate(idealgas.particle_steps_per_s)))
    if not met:
        text += (" It falls short by a factor %.2f (per-step throughput must rise %.0f%% to "
                 "meet it)."
                 % (TARGET_IDEALGAS_RATIO / ratio, 100.0 * (TARGET_IDEALGAS_RATIO / ratio - 1.0)))
        text += (" Profile of sph/riemann: %s; of sph/idealgas: %s."
                 % (main_sections(riemann), main_sections(idealgas)))
        text += (" Its neighbour list has a cutoff of %.3g (%.3g for sph/idealgas) and holds "
                 "%.1f pairs per atom (%.1f), rebuilt %d times in %d steps (%d in %d)."
                 % (riemann.cutoff, idealgas.cutoff, riemann.pairs_per_atom,
                    idealgas.pairs_per_atom, riemann.neigh_builds, riemann.steps,
                    idealgas.neigh_builds, idealgas.steps))
    text += (" Per unit of simulated time it is %.2fx %s: it needs %d steps to t = %g where "
             "sph/idealgas takes %d."
             % (tts if tts >= 1 else 1.0 / tts, "faster" if tts >= 1 else "slower",
                riemann.steps, SHOCK_TEND, idealgas.steps))
    return met, ratio, tts, text


def speedup_analysis(gas):
    case = speedup_case(gas)
    if case is None:
        return None, None, None, "not measured (no gas-box size ran on both 1 and 2 ranks)."
    n, s = case
    one, two = gas[(n, 1)], gas[(n, 2)]
    met = s >= TARGET_SPEEDUP
    text = ("%d particles (N = %d): loop time %.4g s on 1 rank, %.4g s on 2 (parallel "
            "efficiency %.0f%%)." % (n ** 3, n, one.loop_time, two.loop_time, 50.0 * s))
    if not met:
        pair = two.sections["Pair"]
        text += (" It falls short by %.2f (%.0f%%). Profile on 1 rank: %s; on 2 ranks: %s. "
                 "On 2 ranks Comm takes %.1f%% of the loop (%.1f%% on 1 rank) and Pair varies "
                 "by %.1f%% between ranks (%%varavg)."
                 % (TARGET_SPEEDUP - s, 100.0 * (1.0 - s / TARGET_SPEEDUP), main_sections(one),
                    main_sections(two), two.pct("Comm"), one.pct("Comm"), pair["varavg"]))
        ideal = {sec: one.sections[sec]["avg"] / 2.0 for sec in PROFILE}
        lost = {sec: two.sections[sec]["avg"] - ideal[sec] for sec in PROFILE}
        worst = max(lost, key=lost.get)
        text += (" Against a perfect halving of each section, the 2-rank run loses most in %s "
                 "(%.3g s of %.3g s lost in total)."
                 % (worst, lost[worst], two.loop_time - one.loop_time / 2.0))
        for ranks, run in ((1, one), (2, two)):
            if run.background > BACKGROUND_LIMIT:
                text += (" The %d-rank run shared the machine (other load %.2f cores), which "
                         "distorts the ratio." % (ranks, run.background))
    return met, n, s, text


def write_document(prov, gas, sod, idealgas, riemann, skipped, figures, doc_path, workdir):
    mode = prov.mode
    stamp_md = ("Machine: %s, %d cores, %.0f GB. LAMMPS %s. Measured %s. Regenerate: `%s`."
                % (prov.cpu, prov.cores, prov.mem_gb, prov.version, prov.date, prov.command))
    a_met, a_ratio, a_tts, a_text = shock_analysis(idealgas, riemann)
    b_met, b_n, b_s, b_text = speedup_analysis(gas)

    # headline numbers
    ones = sorted(n for n, p in gas if p == 1)
    head_n = b_n if b_n is not None else (ones[-1] if ones else None)
    largest_sod = max(sod)
    summary = []
    if head_n is not None:
        r = gas[(head_n, 1)]
        summary.append("On %s with %d cores and LAMMPS %s, the 3D gas box of %d particles runs at "
                       "%s particle-steps/s on one MPI rank (%.1f ns of Pair time per listed "
                       "neighbour pair, %.0f bytes per particle)"
                       % (prov.cpu, prov.cores, prov.version, head_n ** 3,
                          fmt_rate(r.particle_steps_per_s), r.ns_per_pair, r.bytes_per_particle))
        if b_s is not None:
            summary[-1] += (" and %s particle-steps/s on two, a speed-up of %.2fx "
                            "(target %.1fx: %s)"
                            % (fmt_rate(gas[(head_n, 2)].particle_steps_per_s), b_s,
                               TARGET_SPEEDUP, "met" if b_met else "missed"))
        summary[-1] += "."
    summary.append("The quasi-1D Sod tube runs at %s particle-steps/s with %d particles."
                   % (fmt_rate(sod[largest_sod].particle_steps_per_s), sod[largest_sod].atoms))
    summary.append("On LAMMPS's own 2D shock-tube case sph/riemann reaches %.2fx the "
                   "particle-steps/s of sph/idealgas (%s against %s; target %.1fx: %s), "
                   "and reaches t = %g in %.2fx %s loop time because it takes %d adaptive "
                   "steps instead of %d fixed ones."
                   % (a_ratio, fmt_rate(riemann.particle_steps_per_s),
                      fmt_rate(idealgas.particle_steps_per_s), TARGET_IDEALGAS_RATIO,
                      "met" if a_met else "missed", SHOCK_TEND,
                      a_tts if a_tts >= 1 else 1 / a_tts, "less" if a_tts >= 1 else "more",
                      riemann.steps, idealgas.steps))

    out = []
    out.append("# Performance of sph/riemann")
    out.append("")
    out.append("<!-- Generated by tools/bench (%s); do not edit by hand. -->" % prov.command)
    out.append("")
    out.append(" ".join(summary))
    out.append("")
    out.append("## Setup")
    out.append("")
    load_note = contention_note(list(gas.values()) + list(sod.values()) + [idealgas, riemann])
    load_note = load_note.replace("{retries}", str(mode.retries))
    out.append(md_table(["item", "value"], [
        ["machine", "%s, %d cores, %.0f GB memory" % (prov.cpu, prov.cores, prov.mem_gb)],
        ["LAMMPS", "%s (`$LAMMPS_BINARY_DIR/lmp`: MPI, OPENMP, SPH, MACHDYN)" % prov.version],
        ["plugin source", "commit %s%s%s" % (
            prov.commit, ", with uncommitted changes in src/" if prov.dirty else "",
            "; the runs load a copy of the library (SHA-256 %s...) taken right after "
            "`tools/build`, so a rebuild during the benchmark does not reach them"
            % prov.plugin_sha[:12])],
        ["date", prov.date],
        ["command", "`%s` (mode %s)" % (prov.command, mode.name)],
        ["MPI", "`mpirun -np P` (Open MPI), 1 OpenMP thread per rank"],
        ["repeats", "%d per gas-box and Sod case, %d per shock-tube case (up to %d more "
                    "while the fastest shared the machine); the minimum loop time is reported"
                    % (mode.repeats, mode.shock_repeats, mode.retries)],
        ["load average (1 min) before / after", "%.2f / %.2f" % (prov.load_before[0],
                                                                prov.load_after[0])],
        ["benchmark wall time (all runs)", "%.0f s" % prov.wall_s],
    ]))
    out.append("")
    out.append("All numbers come from LAMMPS's own end-of-run output: `Loop time of T on P procs "
               "for S steps with N atoms`, the `MPI task timing breakdown` table, `Ave "
               "neighs/atom` and `Per MPI rank memory allocation`. Particle-steps/s is "
               "N S / T.%s" % load_note)
    out.append("")

    # --- gas box
    out.append("## 1. 3D gas box")
    out.append("")
    out.append("`examples/gas-box/in.gasbox -var n N -var steps S`: a periodic box of air "
               "(N^3 particles on a jittered cubic lattice, 20 m/s random velocities), S = "
               "max(%d, min(%d, %s / N^3)) steps, on 1 and 2 MPI ranks, 1-rank and 2-rank runs "
               "alternating. The cap of %d steps keeps the runs short and clear of the "
               "particle-growth limit that stopped a 6000-step run of the N = 10 box when this "
               "tool was written (`atom ... has diameter ... more than the ... neighbour cutoff "
               "was sized for ... (growth 1.25)` after about 3500 steps)."
               % (GAS_MIN_STEPS, GAS_MAX_STEPS, fmt_rate(mode.gas_work), GAS_MAX_STEPS))
    out[-1] += pair_note(gas)
    out.append("")
    rows = []
    for (n, p) in sorted(gas):
        r = gas[(n, p)]
        rows.append([n ** 3, p, r.steps, "%.4g" % r.loop_time, fmt_rate(r.particle_steps_per_s),
                     "%.1f" % r.pairs_per_atom, "%.1f" % r.ns_per_pair,
                     "%.0f" % r.bytes_per_particle]
                    + ["%.1f" % r.pct(s) for s in PROFILE] + load_cells(r))
    out.append(md_table(["particles", "ranks", "steps", "loop time (s)", "particle-steps/s",
                         "pairs/atom", "ns/pair", "bytes/particle"]
                        + ["%% %s" % s for s in PROFILE] + LOAD_HEADER, rows))
    out.append("")
    out.append("pairs/atom is LAMMPS's `Ave neighs/atom` of the half neighbour list (each pair "
               "once, list cutoff %s = pair cutoff plus skin); ns/pair is the Pair time "
               "summed over ranks divided by steps x atoms x pairs/atom; bytes/particle is "
               "the average per-rank memory over the atoms per rank, so it includes fixed "
               "per-rank overhead and ghost atoms, which dominate at the small sizes."
               % ("%.3g m" % gas[min(gas)].cutoff if gas else "n/a"))
    out.append("")
    rows = []
    for n in sorted({n for n, _ in gas}):
        if (n, 1) in gas and (n, 2) in gas:
            s = gas[(n, 1)].loop_time / gas[(n, 2)].loop_time
            rows.append([n ** 3, "%.4g" % gas[(n, 1)].loop_time, "%.4g" % gas[(n, 2)].loop_time,
                         "%.2fx" % s, "%.0f%%" % (50.0 * s)])
    out.append(md_table(["particles", "loop time 1 rank (s)", "loop time 2 ranks (s)",
                         "speed-up", "parallel efficiency"], rows))
    out.append("")
    for line in skipped:
        out.append("Skipped: %s." % line)
        out.append("")
    out.append("![gas box throughput](figures/%s)" % figures["gasbox"].name)
    out.append("")
    out.append("![gas box breakdown](figures/%s)" % figures["breakdown"].name)
    out.append("")
    out.append("*Figures: %s*" % stamp_md)
    out.append("")

    # --- Sod
    out.append("## 2. Sod shock tube (quasi-1D)")
    out.append("")
    out.append("`examples/sod/in.sod -var N n -var out DIR`, one rank, to t = 0.004 s with the "
               "adaptive time step. The line is periodic over twice the paper's domain, so a "
               "run has 2n particles (the atom count below is LAMMPS's). The loop time excludes "
               "the input's closing analysis (`shell ... sod_report.py`).")
    out[-1] += pair_note(sod)
    out.append("")
    rows = []
    for n in sorted(sod):
        r = sod[n]
        rows.append([n, r.atoms, r.steps, "%.4g" % r.loop_time, fmt_rate(r.particle_steps_per_s),
                     "%.2f" % r.pairs_per_atom, r.neigh_builds]
                    + ["%.1f" % r.pct(s) for s in PROFILE] + load_cells(r))
    out.append(md_table(["n", "particles", "steps", "loop time (s)", "particle-steps/s",
                         "pairs/atom", "list builds"] + ["%% %s" % s for s in PROFILE]
                        + LOAD_HEADER, rows))
    out.append("")
    out.append("*%s*" % stamp_md)
    out.append("")

    # --- shock tube comparison
    out.append("## 3. LAMMPS's SPH shock tube: sph/idealgas against sph/riemann")
    out.append("")
    out.append("Both run in the same LAMMPS binary on one rank with the same %d particles "
               "(square lattice of spacing 1 on x in [-100, 150], 8 rows) and the same "
               "initial state, to t = %g. sph/idealgas is "
               "`$LAMMPS_SOURCE_DIR/%s` (pair sph/rhosum + sph/idealgas, fixed time step "
               "%g, %d steps), run in a scratch folder; sph/riemann is "
               "`examples/lammps-shock-tube/in.shock2d -var out DIR` (adaptive time step, "
               "lands on t = %g)."
               % (idealgas.atoms, SHOCK_TEND, LAMMPS_SHOCK_INPUT, idealgas.timestep,
                  idealgas.steps, riemann.final_time or SHOCK_TEND))
    out.append("")
    out.append("The two do not do the same work per step, so both per-step throughput and "
               "time to solution are given. They use different neighbour counts: LAMMPS's case "
               "uses a kernel of h = 4 lattice spacings (its h is the support radius), ours "
               "h = 1 spacing (the particle size, support 2h) as in the paper, with a "
               "neighbour cutoff that leaves room for the particles to grow (`growth`). The "
               "list cutoff (pair cutoff plus skin) and pairs per atom below are LAMMPS's "
               "numbers: %.1f pairs per atom for sph/idealgas against %.1f for sph/riemann. "
               "They also use different time steps: a fixed %g against an adaptive (CFL) one, "
               "%d steps against %d to t = %g. The pair commands as LAMMPS read them:"
               % (idealgas.pairs_per_atom, riemann.pairs_per_atom, idealgas.timestep,
                  idealgas.steps, riemann.steps, SHOCK_TEND))
    out.append("")
    out.append("```")
    for name, r in (("sph/idealgas", idealgas), ("sph/riemann", riemann)):
        out.append("# %s" % name)
        out.extend(r.pair_lines or ["(not found in the log)"])
    out.append("```")
    out.append("")
    rows = []
    for name, r in (("sph/idealgas", idealgas), ("sph/riemann", riemann)):
        t_end = r.final_time if r.final_time is not None else r.steps * r.timestep
        rows.append([name, r.steps, "%.4g" % t_end,
                     " / ".join("%.4g" % t for t in r.loop_times), "%.4g" % r.loop_time,
                     fmt_rate(r.particle_steps_per_s), "%.3g" % r.cutoff,
                     "%.1f%s" % (r.ave_neighs, " (full)" if r.full_list else ""),
                     "%.1f" % r.pairs_per_atom, r.neigh_builds]
                    + ["%.1f" % r.pct(s) for s in PROFILE] + load_cells(r))
    out.append(md_table(["pair style", "steps", "t reached", "loop times (s)", "min loop time (s)",
                         "particle-steps/s", "list cutoff", "Ave neighs/atom", "pairs/atom",
                         "list builds"] + ["%% %s" % s for s in PROFILE] + LOAD_HEADER, rows))
    out.append("")
    out.append(md_table(["ratio riemann / idealgas", "value"], [
        ["particle-steps/s (per-step throughput)", "%.2fx" % a_ratio],
        ["time to solution, T_idealgas / T_riemann (> 1: riemann faster)", "%.2fx" % a_tts],
        ["steps to t = %g" % SHOCK_TEND, "%d / %d" % (riemann.steps, idealgas.steps)],
        ["pairs per atom", "%.2f" % (riemann.pairs_per_atom / idealgas.pairs_per_atom)],
    ]))
    out.append("")
    out.append("`Ave neighs/atom` counts a full list (each pair twice) when one exists, as "
               "for sph/rhosum; pairs/atom counts each pair once.")
    out.append("")
    out.append("![shock tube comparison](figures/%s)" % figures["shock"].name)
    out.append("")
    out.append("*Figure: %s*" % stamp_md)
    out.append("")

    # --- targets
    out.append("## Targets")
    out.append("")
    out.append("- (a) sph/riemann >= %.1fx the particle-steps/s of sph/idealgas on LAMMPS's "
               "shock-tube case: %s, measured %.2fx. %s"
               % (TARGET_IDEALGAS_RATIO, verdict(a_met), a_ratio, a_text))
    if b_s is None:
        out.append("- (b) 2 ranks >= %.1fx faster than 1 rank at 1e5 particles: %s"
                   % (TARGET_SPEEDUP, b_text))
    else:
        out.append("- (b) 2 ranks >= %.1fx faster than 1 rank at 1e5 particles: %s, measured "
                   "%.2fx. %s" % (TARGET_SPEEDUP, verdict(b_met), b_s, b_text))
    out.append("")
    out.append("*%s*" % stamp_md)
    out.append("")

    # --- the LAMMPS command lines
    out.append("## LAMMPS command lines")
    out.append("")
    out.append("The fastest run of each case, as tools/bench ran it from the repository root "
               "(`$SCRATCH` is its scratch folder; the variables are those of `tools/env.sh`, "
               "with `LAMMPS_PLUGIN_PATH` pointing at the copy of the plugin):")
    out.append("")
    out.append("```")
    cases = ([gas[k] for k in sorted(gas)] + [sod[k] for k in sorted(sod)]
             + [idealgas, riemann])
    out.extend(display_command(r, workdir) for r in cases)
    out.append("```")
    out.append("")

    doc_path.parent.mkdir(parents=True, exist_ok=True)
    doc_path.write_text("\n".join(out))


# ----------------------------------------------------------------------------

def parse_args(argv):
    ap = argparse.ArgumentParser(
        prog="tools/bench",
        description="Benchmark sph/riemann and regenerate doc/performance.md and "
                    "doc/figures/perf_*.png.")
    group = ap.add_mutually_exclusive_group()
    group.add_argument("--quick", action="store_true",
                       help="about a minute: fewer steps, one repeat per gas-box/Sod case")
    group.add_argument("--full", action="store_true",
                       help="adds the 1e6-particle gas box and a 25600-particle Sod tube")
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
        except BenchError as err:
            print("tools/bench: a LAMMPS run failed; %s is left unchanged.\n%s"
                  % (DOC.relative_to(REPO), err), file=sys.stderr)
            return 1
    versions = {r.version for r in list(gas.values()) + list(sod.values()) + [idealgas, riemann]}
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
               "shock": FIGURES / "perf_shocktube.png"}
    plot_gasbox(gas, prov, figures["gasbox"])
    plot_breakdown(gas, prov, figures["breakdown"])
    plot_shock(idealgas, riemann, prov, figures["shock"])
    write_document(prov, gas, sod, idealgas, riemann, skipped, figures, DOC, workdir)
    if not args.quiet:
        print("tools/bench: wrote %s and %s (%.0f s)"
              % (DOC.relative_to(REPO), ", ".join(str(p.relative_to(REPO))
                                                   for p in figures.values()),
                 time.monotonic() - start))
    return 0


if __name__ == "__main__":
    sys.exit(main())
