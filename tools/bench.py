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
   threads, whether a threaded sph/riemann would pay on this machine.

Run it through the wrapper, which sets up the environment (tools/env.sh):

    tools/bench            # default, about 6 minutes on 2 cores (under 8)
    tools/bench --quick    # about a minute, fewer steps and repeats, s = 2, 1 only
    tools/bench --full     # adds 1e6 particles, a larger Sod tube and s = 0.125
"""

import argparse
import dataclasses
import fcntl
import math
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
sys.path.insert(0, str(REPO / "tools"))
import convergence  # noqa: E402  (tools/ sibling modules)
import exact_riemann  # noqa: E402
import flops  # noqa: E402
import sod_report  # noqa: E402
DOC = REPO / "doc" / "performance.md"
FIGURES = REPO / "doc" / "figures"

GASBOX_INPUT = REPO / "examples" / "gas-box" / "in.gasbox"
SOLIDBOX_INPUT = REPO / "examples" / "solid-box" / "in.solidbox"
HEATBOX_INPUT = REPO / "examples" / "heat-box" / "in.heatbox"
BAR_INPUT = REPO / "examples" / "elastic-bar" / "in.bar"
BAR_ULSPH_INPUT = REPO / "examples" / "elastic-bar" / "in.bar.ulsph"
SOD_INPUT = REPO / "examples" / "sod" / "in.sod"
RIEMANN_SHOCK_INPUT = REPO / "examples" / "lammps-shock-tube" / "in.shock2d"
LAMMPS_SHOCK_INPUT = Path("examples/PACKAGES/sph/shock_tube/shock2d.lmp")  # in LAMMPS_SOURCE_DIR
IDEALGAS_SHOCK_INPUT = REPO / "examples" / "lammps-shock-tube" / "in.shock2d.idealgas"
LAMMPS_SHOCK_EXACT = Path("examples/PACKAGES/sph/shock_tube/exact_solution.dat")  # ditto

SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")
PROFILE = ("Pair", "Neigh", "Comm", "Modify", "Other")
MBYTE = 1024.0 * 1024.0           # LAMMPS's Mbytes
SHOCK_TEND = 20.0

TARGET_IDEALGAS_RATIO = 1.5       # sph/riemann vs sph/idealgas particle-steps/s
TARGET_ERROR_RATIO = 2.0          # L1 error sph/idealgas / sph/riemann at equal wall time
TARGET_SPEEDUP = 1.8              # 2 ranks vs 1 rank on the gas box
SPEEDUP_PARTICLES = 1.0e5         # ... at (about) this many particles
RANKS = (1, 2)
GAS_MIN_STEPS = 20
# in.gasbox at N = 10 stops after about 3500 steps ("atom ... has diameter ... more than the
# ... neighbour cutoff was sized for ... (growth 1.25)"): stay well below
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

# scene specialisation (section 6): the gas-only plugin (cmake -D RIEMANN_SPH_PHYSICS=gas)
GAS_ONLY_DEFINE = "RIEMANN_SPH_PHYSICS=gas"
VARIANT_GAS_N = 22                # the gas box of the comparison
SHOCK_VARIANT_ROUNDS = 3          # shock2d gets this many times the gas box's rounds
EVAL_SYMBOLS = r"PairSPHRiemann::eval<"

# flops per pair (section 7): callgrind on these small runs (no neighbour-list rebuild)
FLOP_CASES = (
    ("acoustic", "gas ACOUSTIC", GASBOX_INPUT, r"PairSPHRiemann::eval<3, 1, 0, 0, 0>\(\)",
     "PairSPHRiemann::eval<3, 1, 0, 0, 0>", "gas"),
    ("elastic", "solid ELASTIC", SOLIDBOX_INPUT, r"PairSPHRiemann::eval<3, 1, 0, 4, 0>\(\)",
     "PairSPHRiemann::eval<3, 1, 0, 4, 0>", "solid"),
)
FLOP_N = 8
FLOP_STEPS = 3

# the elastic bar against smd/ulsph (section 8), as examples/elastic-bar
BAR_L = 0.1
BAR_NY = 4
BAR_V = 1.0
BAR_RHO = 2700.0
BAR_K = 73e9
BAR_G = 23e9
BAR_CL = math.sqrt((BAR_K + 4.0 * BAR_G / 3.0) / BAR_RHO)
BAR_STRESS = -BAR_RHO * BAR_CL * BAR_V          # the plateau sigma_xx behind the fronts
BAR_STYLES = (("riemann", "sph/riemann", BAR_INPUT, "riemann_N%d.dump", "v_sigma"),
              ("ulsph", "smd/ulsph (LAMMPS)", BAR_ULSPH_INPUT, "ulsph_N%d.dump", "c_stress[1]"))

# error against cost (section 4): LAMMPS's shock tube at lattice spacing s
SHOCK_LEFT = (1.0, 0.0, 1.0, 1.4)       # rho, u, p, gamma (x < 1)
SHOCK_RIGHT = (0.25, 0.0, 0.25, 1.4)    # x >= 1
SHOCK_JUMP_X = 1.0                      # the 'right' region of the inputs starts here
SHOCK_DENSITY_JUMP = 0.75               # the L1 norm's scale, as tools/shock_tube_compare.py
SHOCK_L1_WINDOW = (-50.0, 50.0)         # ... and the range of exact_solution.dat
PARETO_ROWS = 8                         # periodic y extent [-4 s, 4 s]: 8 rows at every s
PARETO_GROWTH_STEP = 1.25               # growth raised by this after a growth-limit stop
PARETO_GROWTH_MAX = 8.0
GROWTH_ERROR = "the neighbour cutoff was sized for"


@dataclasses.dataclass(frozen=True)
class Method:
    key: str
    label: str
    riemann: bool
    variables: tuple     # -var NAME VALUE pairs of in.shock2d (riemann only)


METHODS = (
    Method("idealgas", "sph/idealgas (LAMMPS)", False, ()),
    Method("acoustic", "sph/riemann acoustic euler", True, ()),
    Method("exact", "sph/riemann exact euler", True, (("solver", "exact"),)),
    Method("kdk", "sph/riemann acoustic kdk", True, (("scheme", "kdk"),)),
    Method("mean", "sph/riemann acoustic euler, continuity mean", True,
           (("continuity", "mean"),)),
    Method("transport", "sph/riemann acoustic euler, transport contact", True,
           (("transport", "contact"),)),
    Method("transport15", "sph/riemann acoustic euler, transport contact, smoothing 1.5", True,
           (("transport", "contact"), ("smoothing", "1.5"))),
    Method("corrected", "sph/riemann acoustic euler, transport contact, correction gradient",
           True, (("transport", "contact"), ("correction", "gradient"))),
)
METHOD = {m.key: m for m in METHODS}


def pareto_growth(spacing):
    """Starting pair_style growth at spacing s: the input's 1.5 at s >= 1, 0.5 more per
    halving below. The free ends expand into vacuum and the end particles grow more the finer
    the lattice (measured when this was written: 1.5 stops at s = 0.5, 2 at s = 0.25); a run
    that still stops at the growth limit is repeated with growth x PARETO_GROWTH_STEP."""
    return 1.5 if spacing >= 1.0 else 1.5 + 0.5 * math.log2(1.0 / spacing)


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
    bar_repeats: int = 3


MODES = {
    "quick": Mode("quick", (10, 22, 46), 1.0e6, (200, 800, 3200), 1, 3, 1, (2.0, 1.0), 1,
                  scene_sizes=(22,), solid_work=0.5e6, heat_work=1.0e6, scene_repeats=1,
                  variant_rounds=2, variant_work=0.5e6, bar_sizes=(50, 100), bar_repeats=1),
    "default": Mode("default", (10, 22, 46), 6.0e6, (200, 800, 3200), 3, 3, 3,
                    (4.0, 2.0, 1.0, 0.5, 0.25), 3),
    "full": Mode("full", (10, 22, 46, 100), 6.0e6, (200, 800, 3200, 12800), 3, 3, 3,
                 (4.0, 2.0, 1.0, 0.5, 0.25, 0.125), 3, scene_sizes=(10, 22, 46, 100),
                 bar_sizes=(50, 100, 200, 400, 800)),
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
                raise BenchError("%s: repeats disagree on steps/atoms: %s"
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


def bench_gasbox(runner, mode, skipped):
    return bench_box(runner, skipped, GASBOX_INPUT, "gasbox", mode.gas_sizes, mode.gas_work,
                     mode.repeats, mode.retries, "gas box")


def bench_scenes(runner, mode, skipped):
    """The solid and heat boxes (section 5): scene key -> {(n, nprocs): Run}."""
    out = {}
    for key, title, path, work in SCENES[1:]:
        out[key] = bench_box(runner, skipped, path, key + "box", mode.scene_sizes,
                             getattr(mode, work), mode.scene_repeats, mode.retries, title)
    return out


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


@dataclasses.dataclass
class ParetoPoint:
    """One (method, spacing) case of the error-against-cost study."""
    method: str
    spacing: float
    run: Run             # the fastest repeat
    growth: float        # pair_style growth (sph/riemann), None for sph/idealgas
    l1: float            # L1 density error against the exact solution, lattice's jump
    l1_dat: float        # ... against LAMMPS's exact_solution.dat (jump at x = 0)
    final_time: float
    regions: dict        # region name -> its share of l1 (they add up to l1)
    plateaus: tuple      # mean density / exact - 1 between rarefaction and contact, contact
                         # and shock (PLATEAU_MARGIN clear of the waves); None where empty


REGIONS = ("undisturbed left", "rarefaction", "rarefaction tail to contact",
           "contact to shock", "undisturbed right")
PLATEAU_MARGIN = 4.0


def shock_wave_edges(spacing):
    """Exact positions at t = 20 of the rarefaction head and tail, contact and shock."""
    waves = exact_riemann.wave_pattern(SHOCK_LEFT, SHOCK_RIGHT)
    x0 = shock_jump(spacing)
    _, head, tail = waves["left"]
    _, shock, _ = waves["right"]
    return [x0 + SHOCK_TEND * v for v in (head, tail, waves["u_star"], shock)], waves


def shock_regions(x, spacing):
    """Index 0..4 of REGIONS for each x, from the exact wave positions at t = 20."""
    import numpy as np
    edges, _ = shock_wave_edges(spacing)
    return np.searchsorted(edges, x, side="right")


def shock_plateaus(x, rho, spacing):
    """Mean density / exact - 1 of the particles in the two star-state plateaus."""
    edges, waves = shock_wave_edges(spacing)
    result = []
    for lo, hi, exact in ((edges[1], edges[2], waves["rho_star_l"]),
                          (edges[2], edges[3], waves["rho_star_r"])):
        inside = (x > lo + PLATEAU_MARGIN) & (x < hi - PLATEAU_MARGIN)
        result.append(float(rho[inside].mean() / exact - 1.0) if inside.any() else None)
    return tuple(result)


def fmt_num(x):
    """A lattice spacing or growth as a LAMMPS -var value and in labels: 0.25, 2, 1.5."""
    return "%g" % x


def shock_jump(spacing):
    """Where the lattice puts the jump: the inputs make every column at x >= 1 'right' (the
    columns are the multiples of s), so the jump, the boundary between the volumes of the last
    left and the first right particle, lies s/2 before the first column at x >= 1: 1 - s/2
    for s <= 1, 1 at s = 2, 2 at s = 4."""
    first_right = spacing * math.ceil(SHOCK_JUMP_X / spacing - 1e-9)
    return first_right - 0.5 * spacing


def shock_exact_density(x, spacing):
    """Exact density at t = 20 with the jump where the lattice puts it."""
    return exact_riemann.sample(x, SHOCK_TEND, shock_jump(spacing), SHOCK_LEFT,
                                SHOCK_RIGHT)["rho"]


def shock_dat(lammps_source):
    import numpy as np
    data = np.loadtxt(Path(lammps_source) / LAMMPS_SHOCK_EXACT)
    return data[:, 0], data[:, 1]


def shock_l1(x, rho, spacing, dat):
    """tools/shock_tube_compare.py's l1_density (mean over the particles with -50 <= x <= 50
    of |rho - rho_exact(x)| / 0.75), against the exact solution with the lattice's jump
    (shock_jump) and against exact_solution.dat (linear interpolation, as there); and the
    shares of the first from each of REGIONS."""
    import numpy as np
    lo, hi = SHOCK_L1_WINDOW
    inside = (x >= lo) & (x <= hi)
    if not inside.any():
        raise BenchError("no particle in %g <= x <= %g" % (lo, hi))
    xs, rs = x[inside], rho[inside]
    exact = shock_exact_density(xs, spacing)
    err = np.abs(rs - exact) / SHOCK_DENSITY_JUMP
    l1 = float(np.mean(err))
    l1_dat = float(np.mean(np.abs(rs - np.interp(xs, dat[0], dat[1]))) / SHOCK_DENSITY_JUMP)
    region = shock_regions(xs, spacing)
    regions = {name: float(np.sum(err[region == k]) / len(err)) for k, name in enumerate(REGIONS)}
    return l1, l1_dat, regions


def reference_offset_floor(spacing, dat):
    """L1 between exact_solution.dat and the exact solution with the lattice's jump, averaged
    over x in the L1 window: what exact_solution.dat charges a perfect solution."""
    import numpy as np
    lo, hi = SHOCK_L1_WINDOW
    x = np.linspace(lo, hi, 200001)
    return float(np.mean(np.abs(shock_exact_density(x, spacing) - np.interp(x, dat[0], dat[1])))
                 / SHOCK_DENSITY_JUMP)


def pareto_case(runner, method, spacing, growth):
    """(label, nprocs, args, cwd) of one case, and the folder its dump goes to."""
    tag = "%s_s%s" % (method.key, fmt_num(spacing))
    out = runner.workdir / "pareto" / tag
    out.mkdir(parents=True, exist_ok=True)
    common = ["-var", "spacing", fmt_num(spacing),
              "-var", "yhalf", fmt_num(0.5 * PARETO_ROWS * spacing), "-var", "out", out]
    if method.riemann:
        args = ["-in", RIEMANN_SHOCK_INPUT] + common + ["-var", "growth", fmt_num(growth)]
        for name, value in method.variables:
            args += ["-var", name, value]
    else:
        args = ["-in", IDEALGAS_SHOCK_INPUT] + common
    return ("pareto_" + tag, 1, args, REPO), out


def bench_pareto(runner, mode, lammps_source):
    """Every method at every spacing, mode.pareto_repeats times (interleaved); the first
    round also finds the growth each sph/riemann case needs. Returns a list of ParetoPoint."""
    cases, outs, growth, first = {}, {}, {}, {}
    for spacing in mode.pareto_spacings:
        for method in METHODS:
            key = (method.key, spacing)
            growth[key] = pareto_growth(spacing) if method.riemann else None
            while True:
                cases[key], outs[key] = pareto_case(runner, method, spacing, growth[key])
                label, nprocs, args, cwd = cases[key]
                try:
                    first[key] = [runner.run(label + "_r0", nprocs, args, cwd)]
                except BenchError as err:
                    if (method.riemann and GROWTH_ERROR in str(err)
                            and growth[key] * PARETO_GROWTH_STEP <= PARETO_GROWTH_MAX):
                        growth[key] = round(growth[key] * PARETO_GROWTH_STEP, 2)
                        if runner.verbose:
                            print("  %s stopped at the growth limit: growth %s"
                                  % (label, fmt_num(growth[key])), flush=True)
                        continue
                    raise
                break
    best = runner.best_of(mode.pareto_repeats, mode.retries, cases, done=first)
    dat = shock_dat(lammps_source)
    points = []
    for (key, spacing), run in best.items():
        method = METHOD[key]
        if run.final_time is None or abs(run.final_time - SHOCK_TEND) > 1e-6 * SHOCK_TEND:
            raise BenchError("%s ended at t = %s, not %g" % (run.label, run.final_time, SHOCK_TEND))
        dump = outs[(key, spacing)] / ("riemann.dump" if method.riemann else "idealgas.dump")
        try:
            _, _, cols = sod_report.read_last_snapshot(dump)
        except (OSError, ValueError) as err:
            raise BenchError("%s: cannot read %s: %s" % (run.label, dump, err)) from None
        rho = cols["c_state[1]" if method.riemann else "c_rhoatom"]
        if len(rho) != run.atoms:
            raise BenchError("%s: %d particles in %s, LAMMPS ran %d"
                             % (run.label, len(rho), dump, run.atoms))
        l1, l1_dat, regions = shock_l1(cols["x"], rho, spacing, dat)
        points.append(ParetoPoint(key, spacing, run, growth[(key, spacing)], l1, l1_dat,
                                  run.final_time, regions, shock_plateaus(cols["x"], rho,
                                                                          spacing)))
    return points


def equal_time_ratios(points):
    """For each sph/riemann point inside sph/idealgas's measured loop-time range: the L1
    error of sph/idealgas at that loop time, interpolated linearly in log L1 against log T,
    and the ratio idealgas / riemann. Returns method -> list of (point, l1_idealgas, ratio);
    points outside the range are listed with None."""
    import numpy as np
    ideal = sorted((p for p in points if p.method == "idealgas"), key=lambda p: p.run.loop_time)
    out = {m.key: [] for m in METHODS if m.riemann}
    if len(ideal) < 2:
        for p in points:
            if METHOD[p.method].riemann:
                out[p.method].append((p, None, None))
        return out
    logt = np.log([p.run.loop_time for p in ideal])
    loge = np.log([p.l1 for p in ideal])
    for p in sorted(points, key=lambda p: -p.spacing):
        if not METHOD[p.method].riemann:
            continue
        t = math.log(p.run.loop_time)
        if logt[0] <= t <= logt[-1]:
            l1_ideal = float(np.exp(np.interp(t, logt, loge)))
            out[p.method].append((p, l1_ideal, l1_ideal / p.l1))
        else:
            out[p.method].append((p, None, None))
    return out


def orders(points, attr="l1"):
    """method -> (least-squares order in 1/s, pairwise orders), err ~ (1/s)^-p."""
    result = {}
    for method in METHODS:
        ps = sorted((p for p in points if p.method == method.key), key=lambda p: -p.spacing)
        if len(ps) < 2:
            continue
        ns = [1.0 / p.spacing for p in ps]
        errs = [getattr(p, attr) for p in ps]
        result[method.key] = (convergence.fit_order(ns, errs),
                              convergence.observed_orders(ns, errs))
    return result


# ----------------------------------------------------------------------------
# scene specialisation: the gas-only plugin (section 6)

def cmake_cache_value(build, name):
    """A variable of a CMake build folder's CMakeCache.txt, or None."""
    try:
        for line in (Path(build) / "CMakeCache.txt").read_text().splitlines():
            if line.startswith(name + ":"):
                return line.split("=", 1)[1]
    except OSError:
        pass
    return None


def main_build_dir():
    return Path(os.environ.get("RIEMANN_SPH_BUILD", REPO / "build"))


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
                raise BenchError("configuring the gas-only plugin failed:\n  %s\n%s"
                                 % (shlex.join(configure), done.stdout[-3000:]))
        done = subprocess.run(["cmake", "--build", str(folder), "--target", "riemannsphplugin"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if done.returncode != 0:
            raise BenchError("building the gas-only plugin in %s failed:\n%s"
                             % (folder, done.stdout[-3000:]))
    library = folder / "riemannsphplugin.so"
    if not library.is_file():
        raise BenchError("no %s after the gas-only build" % library)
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
                raise BenchError("variant %s: repeats disagree on steps/atoms" % key)
        if (runs["full"][0].steps, runs["full"][0].atoms) != (runs["gas"][0].steps,
                                                             runs["gas"][0].atoms):
            raise BenchError("variant %s: the full and the gas-only plugin ran different "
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
    env = dict(os.environ, LAMMPS_PLUGIN_PATH=str(gas_runner.plugin_dir))
    proc = subprocess.run(cmd, cwd=REPO, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, errors="replace")
    errors = [line for line in proc.stdout.splitlines() if line.startswith("ERROR")]
    if proc.returncode == 0 or not errors or "compiled out" not in errors[0]:
        raise BenchError("the gas-only plugin did not refuse the solid box:\n  %s\n%s"
                         % (shlex.join(cmd), "\n".join(proc.stdout.splitlines()[-20:])))
    return errors[0]


# ----------------------------------------------------------------------------
# flops per pair (section 7)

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


def count_flops(runner):
    """Each FLOP_CASES eval<> instantiation under callgrind on a small box (FLOP_N^3,
    FLOP_STEPS steps, one rank, no mpirun): its executed instructions, named by objdump.
    Returns (list of FlopCount, None) or ([], why not)."""
    valgrind = shutil.which("valgrind")
    if valgrind is None or shutil.which("objdump") is None or shutil.which("nm") is None:
        return [], "valgrind, objdump or nm is not installed"
    library = runner.plugin_dir / "riemannsphplugin.so"
    results = []
    for kind, label, path, symbol, name, scene in FLOP_CASES:
        start, size, demangled = flops.function_symbol(library, symbol)
        instructions = flops.disassemble(library, start, size)
        outfile = runner.workdir / ("callgrind_%s.out" % kind)
        log = runner.workdir / "logs" / ("callgrind_%s.log" % kind)
        log.parent.mkdir(parents=True, exist_ok=True)
        cmd = [valgrind, "--tool=callgrind", "--dump-instr=yes", "--collect-atstart=no",
               "--toggle-collect=*%s*" % name, "--callgrind-out-file=%s" % outfile,
               runner.lmp, "-in", str(path), "-var", "n", str(FLOP_N), "-var", "steps",
               str(FLOP_STEPS), "-log", str(log)]
        env = dict(os.environ, LAMMPS_PLUGIN_PATH=str(runner.plugin_dir))
        t0 = time.monotonic()
        proc = subprocess.run(cmd, cwd=REPO, env=env, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, errors="replace")
        wall = time.monotonic() - t0
        if proc.returncode != 0 or not outfile.is_file():
            raise BenchError("callgrind run failed (exit status %d):\n  %s\n%s"
                             % (proc.returncode, shlex.join(cmd), proc.stderr[-3000:]))
        run = parse_output(proc.stdout, cmd, REPO, wall, log.read_text(errors="replace"))
        counts, calls = flops.parse_callgrind(outfile.read_text(errors="replace"), name)
        machine, executed, sqrts, unknown = flops.machine_count(counts, instructions)
        if unknown or not calls or not sqrts:
            raise BenchError("callgrind of %s: %d calls, %d square roots, %d executions "
                             "outside the disassembled function" % (name, calls, sqrts, unknown))
        if run.neigh_builds != 0:
            raise BenchError("callgrind of %s: the neighbour list was rebuilt during the run "
                             "(%d builds), so the pairs per call are not known"
                             % (name, run.neigh_builds))
        listed = int(round(calls * run.atoms * run.ave_neighs))
        results.append(FlopCount(kind, label, scene, demangled, run, calls, listed, sqrts,
                                 machine, executed, flops.static_mix(instructions), cmd, wall))
        if runner.verbose:
            print("  callgrind %-18s %d calls, %d listed pairs, %d inside, %.1f flops/listed "
                  "pair (hand %.1f), wall %.1f s"
                  % (label, calls, listed, sqrts, sum(machine.values()) / listed,
                     results[-1].hand_per_listed(), wall), flush=True)
    return results, None


# ----------------------------------------------------------------------------
# the elastic bar: sph/riemann against smd/ulsph (section 8)

@dataclasses.dataclass
class BarPoint:
    style: str           # riemann / ulsph
    n: int               # particles along the bar
    run: Run
    final_time: float
    l1: float            # mean |sigma_xx - exact| / |plateau|
    plateau: float       # mean sigma_xx in the inner half of the plateau / exact - 1
    front: float         # mean distance of the two half-plateau crossings from the exact
                         # fronts, in lattice spacings (> 0: ahead)
    neighbours: float    # particles within 2 dx, per particle (both of a pair count)
    profile: tuple       # (x, sigma) sorted by x, for the figure

    @property
    def dx(self):
        return BAR_L / self.n

    @property
    def ns_per_neighbour_pair(self):
        """Pair time (all ranks) per step and kernel-neighbour pair."""
        pairs = self.run.steps * self.run.atoms * self.neighbours / 2.0
        return self.run.sections["Pair"]["avg"] * self.run.nprocs / pairs * 1e9


def bar_exact(x, t):
    """Exact sigma_xx of the colliding halves at time t: the plateau between the fronts."""
    import numpy as np
    return np.where(np.abs(x - 0.5 * BAR_L) < BAR_CL * t, BAR_STRESS, 0.0)


def kernel_neighbours(x, y, z, dx, ly, lz):
    """Mean number of other particles within 2 dx (periodic in y and z)."""
    import numpy as np
    from scipy.spatial import cKDTree
    base = np.column_stack([x, y, z])
    images = [base + [0.0, a * ly, b * lz] for a in (-1, 0, 1) for b in (-1, 0, 1)]
    tree = cKDTree(np.vstack(images))
    counts = tree.query_ball_point(base, r=2.0 * dx * (1.0 - 1e-9), return_length=True)
    return float(np.mean(counts) - 1.0)


def bar_errors(x, sigma, t, dx):
    """(L1, plateau error, front error in dx) of one bar profile against bar_exact."""
    import numpy as np
    l1 = float(np.mean(np.abs(sigma - bar_exact(x, t))) / abs(BAR_STRESS))
    reach = BAR_CL * t
    inner = np.abs(x - 0.5 * BAR_L) < 0.5 * reach
    plateau = float(sigma[inner].mean() / BAR_STRESS - 1.0)
    # the half-plateau crossings: columns (mean over the cross-section) along x
    order = np.argsort(x)
    xs, ss = x[order], sigma[order]
    cols = np.round(xs / dx).astype(int)
    keys, start = np.unique(cols, return_index=True)
    xc = np.add.reduceat(xs, start) / np.diff(np.append(start, len(xs)))
    sc = np.add.reduceat(ss, start) / np.diff(np.append(start, len(xs)))
    half = 0.5 * BAR_STRESS
    fronts = []
    for side in (-1, 1):
        sel = (xc - 0.5 * BAR_L) * side >= 0
        xs_, ss_ = xc[sel], sc[sel]
        if side < 0:
            xs_, ss_ = xs_[::-1], ss_[::-1]
        # walk from the middle outwards to the first column above half the plateau
        k = np.argmax(ss_ > half) if np.any(ss_ > half) else None
        if not k:
            return l1, plateau, float("nan")
        a, b = ss_[k - 1], ss_[k]
        xf = xs_[k - 1] + (half - a) / (b - a) * (xs_[k] - xs_[k - 1])
        fronts.append(abs(xf - 0.5 * BAR_L) - reach)
    return l1, plateau, float(np.mean(fronts) / dx)


def bench_bar(runner, mode):
    """examples/elastic-bar in.bar (sph/riemann) and in.bar.ulsph (smd/ulsph) at each of
    mode.bar_sizes, one rank, the cases interleaved. Returns a list of BarPoint."""
    cases, outs = {}, {}
    for n in mode.bar_sizes:
        for style, _, path, dump, _ in BAR_STYLES:
            out = runner.workdir / "bar" / ("%s_N%d" % (style, n))
            out.mkdir(parents=True, exist_ok=True)
            cases[(style, n)] = ("bar_%s_N%d" % (style, n), 1,
                                 ["-in", path, "-var", "N", n, "-var", "ny", BAR_NY,
                                  "-var", "out", out], REPO)
            outs[(style, n)] = out / (dump % n)
    best = runner.best_of(mode.bar_repeats, mode.retries, cases)
    points = []
    for (style, n), run in sorted(best.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        column = {s[0]: s[4] for s in BAR_STYLES}[style]
        try:
            _, _, cols = sod_report.read_last_snapshot(outs[(style, n)])
        except (OSError, ValueError) as err:
            raise BenchError("%s: cannot read %s: %s" % (run.label, outs[(style, n)], err))
        if run.final_time is None:
            raise BenchError("%s printed no final time" % run.label)
        if len(cols["x"]) != run.atoms:
            raise BenchError("%s: %d particles in the dump, LAMMPS ran %d"
                             % (run.label, len(cols["x"]), run.atoms))
        dx = BAR_L / n
        l1, plateau, front = bar_errors(cols["x"], cols[column], run.final_time, dx)
        order = cols["x"].argsort()
        points.append(BarPoint(style, n, run, run.final_time, l1, plateau, front,
                               kernel_neighbours(cols["x"], cols["y"], cols["z"], dx,
                                                 BAR_NY * dx, BAR_NY * dx),
                               (cols["x"][order], cols[column][order])))
    return points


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


def compiler_description():
    """The main build's compiler and its Release flags (CMakeCache.txt), e.g. 'g++ 12.2.0,
    -O3 -DNDEBUG (no -march: x86-64 baseline)'."""
    build = main_build_dir()
    cxx = cmake_cache_value(build, "CMAKE_CXX_COMPILER") or "c++"
    flags = " ".join(f for f in ((cmake_cache_value(build, "CMAKE_CXX_FLAGS") or ""),
                                 (cmake_cache_value(build, "CMAKE_CXX_FLAGS_RELEASE") or ""))
                     if f.strip())
    try:
        version = subprocess.run([cxx, "-dumpfullversion"], stdout=subprocess.PIPE,
                                 stderr=subprocess.DEVNULL, text=True).stdout.strip()
    except OSError:
        version = ""
    march = "" if "-march" in flags else " (no -march: the x86-64 baseline, SSE2)"
    return "%s %s, `%s`%s" % (Path(cxx).name, version, flags.strip(), march)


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


MARKERS = {"idealgas": ("k", "o", "-"), "acoustic": ("C0", "s", "-"), "exact": ("C1", "^", "-"),
           "kdk": ("C2", "D", "--"), "mean": ("C3", "v", ":"), "transport": ("C4", "P", "-"),
           "transport15": ("C5", "X", "-."), "corrected": ("C6", "*", "-")}


def pareto_front(points):
    """The points no other point beats in both loop time and L1 error, fastest first."""
    front, best = [], float("inf")
    for p in sorted(points, key=lambda p: (p.run.loop_time, p.l1)):
        if p.l1 < best:
            front.append(p)
            best = p.l1
    return front


def plot_pareto(points, prov, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import ticker

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 5.6), gridspec_kw={"width_ratios": [3, 2]})
    ideal = sorted((p for p in points if p.method == "idealgas"), key=lambda p: p.run.loop_time)
    if ideal:
        ax.plot([p.run.loop_time for p in ideal], [p.l1 / TARGET_ERROR_RATIO for p in ideal],
                color="k", ls="--", lw=0.9, alpha=0.6,
                label="target: sph/idealgas error / %.0f" % TARGET_ERROR_RATIO)
    for method in METHODS:
        ps = sorted((p for p in points if p.method == method.key), key=lambda p: -p.spacing)
        if not ps:
            continue
        color, marker, ls = MARKERS[method.key]
        lw = 2.2 if method.key == "idealgas" else 1.4
        ax.plot([p.run.loop_time for p in ps], [p.l1 for p in ps], color=color, marker=marker,
                ls=ls, lw=lw, ms=6, label=method.label)
        ax2.plot([p.spacing for p in ps], [p.l1 for p in ps], color=color, marker=marker,
                 ls=ls, lw=lw, ms=6, label=method.label)
        if method.key in ("idealgas", "acoustic"):
            for p in ps:
                ax.annotate("s=%s" % fmt_num(p.spacing), (p.run.loop_time, p.l1),
                            textcoords="offset points", xytext=(5, -11 if method.riemann else 5),
                            fontsize=7, color=color)
    front = pareto_front(points)
    ax.step([p.run.loop_time for p in front], [p.l1 for p in front], where="post",
            color="0.6", lw=4, alpha=0.35, zorder=0, label="Pareto front (all methods)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("loop time to t = %g, one rank (s)" % SHOCK_TEND)
    ax.set_ylabel("L1 density error / 0.75 (-50 <= x <= 50)")
    ax.set_title("error against cost (lower left is better)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8, frameon=False,
               bbox_to_anchor=(0.5, 0.035))
    ax2.set_xscale("log", base=2)
    ax2.set_yscale("log")
    for a in (ax, ax2):
        a.yaxis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 3.0, 5.0)))
        a.yaxis.set_major_formatter(ticker.FormatStrFormatter("%g"))
        a.yaxis.set_minor_formatter(ticker.NullFormatter())
    spacings = sorted({p.spacing for p in points})
    ax2.set_xticks(spacings)
    ax2.set_xticklabels([fmt_num(s) for s in spacings])
    ax2.xaxis.set_minor_locator(ticker.NullLocator())
    ax2.invert_xaxis()
    ax2.set_xlabel("lattice spacing s (finer to the right)")
    ax2.set_ylabel("L1 density error / 0.75")
    ax2.set_title("convergence", fontsize=10)
    ax2.grid(True, which="both", alpha=0.3)
    fig.suptitle("LAMMPS 2D shock tube (shock2d.lmp), %d rows, t = %g: sph/riemann variants "
                 "against sph/idealgas" % (PARETO_ROWS, SHOCK_TEND), fontsize=11)
    fig.tight_layout(rect=(0, 0.13, 1, 1))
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


def pareto_analysis(points):
    """The target: sph/idealgas's L1 / sph/riemann's L1 >= TARGET_ERROR_RATIO at equal loop
    time. A variant meets it when the ratio reaches the target at every one of its spacings
    inside sph/idealgas's time range; the target is met when one variant meets it.
    Returns (met or None when nothing was comparable, per-variant dict, text)."""
    ratios = equal_time_ratios(points)
    verdicts = {}
    for key, rows in ratios.items():
        inside = [(p, r) for p, _, r in rows if r is not None]
        if not inside:
            verdicts[key] = None
            continue
        worst = min(inside, key=lambda pr: pr[1])
        best = max(inside, key=lambda pr: pr[1])
        verdicts[key] = {"met": worst[1] >= TARGET_ERROR_RATIO, "worst": worst, "best": best,
                         "n": len(inside), "n_all": len(rows)}
    comparable = {k: v for k, v in verdicts.items() if v is not None}
    if not comparable:
        return None, verdicts, ("not measured: no sph/riemann run took a loop time inside "
                                "sph/idealgas's measured range.")
    met = any(v["met"] for v in comparable.values())
    parts = []
    for key, v in comparable.items():
        (pw, rw), (pb, rb) = v["worst"], v["best"]
        if v["n"] == 1:
            text = ("%s: ratio %.2f at s = %s (the one of its %d spacings inside the range)"
                    % (METHOD[key].label, rb, fmt_num(pb.spacing), v["n_all"]))
        else:
            text = ("%s: ratio %.2f (s = %s) to %.2f (s = %s) over %d of its %d spacings"
                    % (METHOD[key].label, rw, fmt_num(pw.spacing), rb, fmt_num(pb.spacing),
                       v["n"], v["n_all"]))
        if v["met"]:
            text += ", met"
        elif v["n"] == 1 or rb < TARGET_ERROR_RATIO:
            text += (", missed: to meet it its error would have to fall %.1fx%s"
                     % (TARGET_ERROR_RATIO / rw, "" if v["n"] == 1 else
                        " at s = %s and %.1fx at s = %s"
                        % (fmt_num(pw.spacing), TARGET_ERROR_RATIO / rb, fmt_num(pb.spacing))))
        else:
            text += (", missed: met at s = %s but not at s = %s, where its error would have "
                     "to fall %.1fx" % (fmt_num(pb.spacing), fmt_num(pw.spacing),
                                         TARGET_ERROR_RATIO / rw))
        parts.append(text)
    top = max(comparable, key=lambda k: comparable[k]["best"][1])
    pb, rb = comparable[top]["best"]
    summary = ("The best ratio of any variant is %.2f (%s at s = %s, %.3g s loop time, L1 %.3g "
               "against %.3g for sph/idealgas at that time)"
               % (rb, METHOD[top].label, fmt_num(pb.spacing), pb.run.loop_time, pb.l1,
                  pb.l1 * rb))
    if rb < 1.0:
        summary += ": at equal wall time sph/idealgas is the more accurate everywhere measured"
    return met, verdicts, "; ".join(parts) + ". " + summary + "."


def pareto_section(points, figure, stamp_md, lammps_source, mode):
    """The lines of section 4 and (met, text) for the targets."""
    by = {(p.method, p.spacing): p for p in points}
    spacings = sorted({p.spacing for p in points}, reverse=True)
    dat = shock_dat(lammps_source)
    finest = spacings[-1]
    out = ["## 4. Error against cost on LAMMPS's shock tube", ""]
    out.append(
        "The shock tube of section 3 (`$LAMMPS_SOURCE_DIR/%s`: x in [-100, 150], rho = 1, p = 1 "
        "| rho = 0.25, p = 0.25 for x >= 1, gamma = 1.4, t = %g, quasi-1D by `fix setforce`) at "
        "lattice spacings s = %s, for sph/idealgas and four variants of sph/riemann, each on "
        "one rank. The periodic y extent is [-4s, 4s], so every run has %d rows (of 250/s + 1 "
        "particles, s <= 2): the full [-4, 4] of LAMMPS's case would give 8/s rows, %d at "
        "s = %s, and loop times grow with the rows (one sph/idealgas run there about %.0f s, too "
        "long for repeats within this benchmark). The flow is one-dimensional (the rows are "
        "identical), so the rows set the cost, not the error, and they scale the cost of both "
        "styles alike. At s = 1 the cases are those of section 3."
        % (LAMMPS_SHOCK_INPUT, SHOCK_TEND, ", ".join(fmt_num(s) for s in spacings), PARETO_ROWS,
           round(8 / finest), fmt_num(finest),
           by[("idealgas", finest)].run.loop_time * 8 / finest / PARETO_ROWS
           if ("idealgas", finest) in by else float("nan")))
    out.append("")
    out.append(
        "- sph/idealgas: `examples/lammps-shock-tube/in.shock2d.idealgas -var spacing s -var "
        "yhalf 4s`, shock2d.lmp with mass = rho s^2, esph = 2.5 mass (an energy per particle), "
        "h = 4s for sph/rhosum and sph/idealgas, `neighbor 0.5s bin`, a fixed dt = 0.05s (the "
        "Courant number of shock2d.lmp) and 20/dt steps.")
    out.append(
        "- sph/riemann: `examples/lammps-shock-tube/in.shock2d -var spacing s -var yhalf 4s -var "
        "growth G`, mass = rho s^2, specific e = 2.5, `neighbor 0.3s bin`, cutoff and adaptive "
        "time step set by the styles. Variants: %s. Each must reach t = %g: the free ends "
        "expand into vacuum and their particles outgrow the neighbour cutoff sooner the finer "
        "the lattice, so G is 1.5 (the input's) at s >= 1 and 0.5 more per halving below, "
        "raised by %gx after a run stopped at the growth limit. G enlarges every particle's "
        "neighbour list (cutoff 2 G s + skin), a cost paid for the two end particles."
        % ("; ".join("%s (%s)" % (m.label, " ".join("`-var %s %s`" % v for v in m.variables)
                                   or "the defaults") for m in METHODS if m.riemann),
           SHOCK_TEND, PARETO_GROWTH_STEP))
    out.append(
        "- L1 error: tools/shock_tube_compare.py's measure, the mean over the particles with "
        "-50 <= x <= 50 of |rho - rho_exact(x)| / 0.75, with rho_exact the exact Riemann solution "
        "(tools/exact_riemann.py) with the jump x0 where the lattice puts it, midway between the "
        "last left and the first right column (the columns are the multiples of s, 'right' is "
        "x >= 1): x0 = %s. LAMMPS's exact_solution.dat is that solution with the jump at x = 0 "
        "(they agree to 1e-8 there), so it charges a perfect solution for the misplaced jump: "
        "%s (the mean over -50 <= x <= 50), a floor of the size of sph/idealgas's errors at fine "
        "s. Its numbers are the last L1 column, for comparison with [validation](validation.md) "
        "and tools/shock_tube_compare.py; the target and the orders use the first."
        % (", ".join("%s at s = %s" % (fmt_num(shock_jump(s)), fmt_num(s)) for s in spacings),
           ", ".join("%.4f at s = %s" % (reference_offset_floor(s, dat), fmt_num(s))
                     for s in spacings)))
    out.append(
        "- Loop time: LAMMPS's `Loop time`, the minimum of %d repeats (the cases interleaved), "
        "as in the other sections." % mode.pareto_repeats)
    out.append("")
    rows = []
    for method in METHODS:
        for s in spacings:
            p = by.get((method.key, s))
            if p is None:
                continue
            r = p.run
            rows.append([method.label, fmt_num(s), r.atoms, r.steps,
                         fmt_num(p.growth) if p.growth is not None else "-",
                         "%.3g" % r.cutoff, "%.1f" % r.pairs_per_atom,
                         " / ".join("%.4g" % x for x in r.loop_times), "%.4g" % r.loop_time,
                         fmt_rate(r.particle_steps_per_s), "%.4f" % p.l1, "%.4f" % p.l1_dat]
                        + load_cells(r))
    out.append(md_table(["method", "s", "particles", "steps", "growth", "list cutoff",
                         "pairs/atom", "loop times (s)", "min loop time (s)", "particle-steps/s",
                         "L1 rho", "L1 rho vs exact_solution.dat"] + LOAD_HEADER, rows))
    out.append("")
    out.append("![error against cost](figures/%s)" % figure.name)
    out.append("")
    out.append("*Figure: %s*" % stamp_md)
    out.append("")

    met, verdicts, text = pareto_analysis(points)
    ratios = equal_time_ratios(points)
    out.append("**At equal wall time.** For each sph/riemann run whose loop time lies inside "
               "sph/idealgas's measured range, sph/idealgas's L1 at that loop time is "
               "interpolated linearly in log L1 against log loop time between its two "
               "neighbouring resolutions; the ratio is that error over sph/riemann's (> 1: "
               "sph/riemann more accurate; the target is >= %.0fx). Runs faster than "
               "sph/idealgas's fastest (coarsest) run, or slower than its slowest, have nothing "
               "to compare with ('outside')."
               % TARGET_ERROR_RATIO)
    out.append("")
    rows = []
    for key, entries in ratios.items():
        for p, l1_ideal, ratio in entries:
            rows.append([METHOD[key].label, fmt_num(p.spacing), "%.4g" % p.run.loop_time,
                         "%.4f" % p.l1,
                         "%.4f" % l1_ideal if l1_ideal is not None else "outside",
                         "%.2f" % ratio if ratio is not None else "-",
                         ("yes" if ratio >= TARGET_ERROR_RATIO else "no")
                         if ratio is not None else "-"])
    out.append(md_table(["method", "s", "loop time (s)", "L1 rho", "sph/idealgas L1 at that time",
                         "ratio idealgas / riemann", ">= %.0fx" % TARGET_ERROR_RATIO], rows))
    out.append("")
    out.append("Target (c), at least %.0fx lower L1 density error than sph/idealgas at equal "
               "wall time: %s. %s"
               % (TARGET_ERROR_RATIO, verdict(met) if met is not None else "not measured", text))
    out.append("")

    ords = orders(points)
    ords_dat = orders(points, "l1_dat")
    out.append("**Observed order.** err ~ (1/s)^-p, p the least-squares slope of log L1 "
               "against log (1/s) over s = %s (tools/convergence.py fit_order) and pairwise "
               "between successive spacings; p > 0: the error falls as the lattice is refined."
               % ", ".join(fmt_num(s) for s in spacings))
    out.append("")
    rows = []
    for method in METHODS:
        if method.key not in ords:
            continue
        fit, pairwise = ords[method.key]
        rows.append([method.label, "%.2f" % fit, " / ".join("%.2f" % q for q in pairwise),
                     "%.2f" % ords_dat[method.key][0]])
    out.append(md_table(["method", "order p (fit)", "pairwise (%s)" % " / ".join(
        "%s-%s" % (fmt_num(a), fmt_num(b)) for a, b in zip(spacings, spacings[1:])),
        "order p vs exact_solution.dat"], rows))
    out.append("")
    flat = [METHOD[k].label for k, (fit, _) in ords.items() if fit < 0.1]
    if flat:
        out.append("%s: the error hardly falls as the lattice is refined (fitted order below "
                   "0.1), so more particles buy no accuracy on this case." % ", ".join(flat))
        out.append("")
    growing = [METHOD[k].label for k, (_, pw) in ords.items() if pw and pw[-1] < 0]
    if growing:
        out.append("The error grows from s = %s to s = %s (negative pairwise order) for %s."
                   % (fmt_num(spacings[-2]), fmt_num(spacings[-1]), ", ".join(growing)))
        out.append("")
    out.append("**Where the error is.** The L1 error at s = %s split by where the particle "
               "lies in the exact solution (wave positions of the exact solution at t = %g; "
               "the parts add up to the L1 error, and a smeared discontinuity shows up in "
               "the regions on both of its sides):" % (fmt_num(finest), SHOCK_TEND))
    out.append("")
    rows = []
    for method in METHODS:
        p = by.get((method.key, finest))
        if p is None:
            continue
        top = max(REGIONS, key=lambda name: p.regions[name])
        rows.append([method.label, "%.4f" % p.l1] + ["%.4f" % p.regions[name] for name in REGIONS]
                    + ["%s (%.0f%%)" % (top, 100.0 * p.regions[top] / p.l1)])
    out.append(md_table(["method", "L1 rho"] + list(REGIONS) + ["largest part"], rows))
    out.append("")
    edges, waves = shock_wave_edges(1.0)
    out.append("The density of the two plateaus (star states) against the exact rho*_L = %.4f "
               "(between the rarefaction tail and the contact) and rho*_R = %.4f (between the "
               "contact and the shock): the mean over the particles more than %g from either "
               "end, as the deviation from exact, left / right, in %%:"
               % (waves["rho_star_l"], waves["rho_star_r"], PLATEAU_MARGIN))
    out.append("")

    def pct(v):
        return "%+.1f" % (100.0 * v) if v is not None else "-"
    rows = []
    for method in METHODS:
        cells = []
        for s in spacings:
            p = by.get((method.key, s))
            cells.append("%s / %s" % (pct(p.plateaus[0]), pct(p.plateaus[1])) if p else "-")
        rows.append([method.label] + cells)
    out.append(md_table(["method"] + ["s = %s" % fmt_num(s) for s in spacings], rows))
    out.append("")
    import kernel_moments
    riemann_orders = {k: v[0] for k, v in ords.items() if METHOD[k].riemann}
    fastest = max(riemann_orders, key=riemann_orders.get) if riemann_orders else None
    out.append("**Why, and what would close the gap.** Two errors of the scheme, not of the "
               "resolution, hold the plateaus off and stop the error from falling: the density "
               "deficit of the continuity equation (14) behind the shock (doc/theory.md section "
               "5; `transport contact` removes most of it in 1D) and, on this quasi-1D flow, the "
               "kernel's inconsistency at h = D on a lattice the flow stretches along x only "
               "(its gradient moment is %.2f at the left plateau's stretch of 1.67 against "
               "%.3f with smoothing 1.5; doc/validation.md section 2, tools/kernel_moments.py). "
               "Smoothing 1.5 makes the kernel consistent at about twice the pairs; `correction "
               "gradient` (a per-particle renormalisation of the kernel gradient, doc/theory.md "
               "section 14) does so at h = D for one more pass over the pairs. The highest "
               "observed order of the sph/riemann variants here is %s's, %.2f. Where the "
               "target is still missed, what is left is the smearing of the waves over a few "
               "particles each (the regions table) and the cost of the large neighbour cutoff "
               "that the free ends, expanding into vacuum, force on every particle (growth)."
               % (kernel_moments.gradient_moment(1.67, 1.0),
                  kernel_moments.gradient_moment(1.67, 1.5),
                  METHOD[fastest].label if fastest else "-",
                  riemann_orders.get(fastest, float("nan"))))
    out.append("")
    out.append("*%s*" % stamp_md)
    out.append("")
    return out, met, text


# ----------------------------------------------------------------------------
# sections 5-8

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
        raise BenchError("no %s in the LAMMPS source" % src)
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


@dataclasses.dataclass
class Extra:
    """What sections 5-8 measured."""
    scenes: dict             # 'solid' / 'heat' -> {(n, nprocs): Run}
    variants: list           # VariantCase
    variant_build: VariantBuild
    variant_sha: str
    gas_only_refusal: str    # the error the gas-only plugin gives a solid scene
    instantiations: dict     # 'full' / 'gas' -> number of eval<> instantiations
    library_bytes: dict      # 'full' / 'gas' -> size of the library
    flop_counts: list        # FlopCount
    flop_skip: str           # why there is no machine count, or None
    cpu: dict                # flops.cpu_facts()
    compiler: str            # compiler and Release flags of the main build
    bar: list                # BarPoint
    openmp: dict = None      # section 9: key of OPENMP_CASES -> Run

    def runs(self):
        rs = [r for scene in self.scenes.values() for r in scene.values()]
        rs += list((self.openmp or {}).values())
        rs += [r for v in self.variants for r in (v.full, v.gas)]
        rs += [p.run for p in self.bar]
        return rs


def plot_scenes(gas, scenes, prov, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.4))
    data = [("gas", gas)] + [(k, scenes[k]) for k in ("solid", "heat") if k in scenes]
    titles = {k: t for k, t, _, _ in SCENES}
    for (key, runs), color in zip(data, ("C0", "C1", "C2")):
        for nprocs, marker, ls in zip(RANKS, "os", ("-", "--")):
            ns = sorted(n for n, p in runs if p == nprocs)
            if not ns:
                continue
            ax.plot([n ** 3 for n in ns], [runs[(n, nprocs)].particle_steps_per_s for n in ns],
                    marker=marker, ls=ls, color=color,
                    label="%s, %d rank%s" % (titles[key], nprocs, "" if nprocs == 1 else "s"))
            ax2.plot([n ** 3 for n in ns], [runs[(n, nprocs)].ns_per_pair for n in ns],
                     marker=marker, ls=ls, color=color)
    for a in (ax, ax2):
        a.set_xscale("log")
        a.set_ylim(bottom=0)
        a.set_xlabel("particles")
        a.grid(True, which="both", alpha=0.3)
    ax.set_ylabel("particle-steps / s")
    ax.set_title("throughput of the 3D scenes")
    ax.legend(fontsize=7)
    ax2.set_ylabel("ns of Pair time per listed pair")
    ax2.set_title("cost per neighbour pair")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    _footer(fig, prov)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_bar(points, prov, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.4))
    styles = {"riemann": ("C1", "s"), "ulsph": ("C0", "o")}
    for style, label, _, _, _ in BAR_STYLES:
        ps = sorted((p for p in points if p.style == style), key=lambda p: p.n)
        if not ps:
            continue
        color, marker = styles[style]
        ax.plot([p.run.loop_time for p in ps], [p.l1 for p in ps], color=color, marker=marker,
                label=label)
        for p in ps:
            ax.annotate("N=%d" % p.n, (p.run.loop_time, p.l1), textcoords="offset points",
                        xytext=(4, 4), fontsize=7, color=color)
        finest = ps[-1]
        x, s = finest.profile
        ax2.plot(x * 1e3, s / 1e6, ".", ms=2, color=color, label="%s, N = %d" % (label, finest.n))
    if points:
        finest = max(points, key=lambda p: p.n)
        xs = __import__("numpy").linspace(0.0, BAR_L, 2001)
        ax2.plot(xs * 1e3, bar_exact(xs, finest.final_time) / 1e6, "k-", lw=1, label="exact")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("loop time, one rank (s)")
    ax.set_ylabel("L1 of sigma_xx / |plateau|")
    ax.set_title("error against cost (lower left is better)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax2.set_xlabel("x (mm)")
    ax2.set_ylabel("sigma_xx (MPa)")
    ax2.set_title("profiles at the finest lattice", fontsize=10)
    ax2.legend(fontsize=7, loc="center")
    fig.suptitle("elastic aluminium bar, halves colliding at %g m/s, 3D periodic %dx%d "
                 "cross-section" % (BAR_V, BAR_NY, BAR_NY), fontsize=11)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    _footer(fig, prov)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def box_table(runs):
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


def largest_common(*runsets, nprocs=1):
    """The largest N run on nprocs in every one of the run sets."""
    common = set.intersection(*[{n for n, p in rs if p == nprocs} for rs in runsets])
    return max(common) if common else None


def scenes_section(gas, scenes, mode, figure, stamp_md):
    out = ["## 5. 3D solid and heat-conduction boxes", ""]
    out.append("The gas box of section 1 with the two other physics of the pair style, on the "
               "same jittered simple cubic lattice (spacing 0.01 m, periodic), on 1 and 2 MPI "
               "ranks, 1-rank and 2-rank runs alternating, S = max(%d, min(%d, W / N^3)) steps:"
               % (GAS_MIN_STEPS, GAS_MAX_STEPS))
    out.append("")
    out.append("- solid: `examples/solid-box/in.solidbox -var n N -var steps S`, elastic "
               "aluminium (material `aluminium-elastic`: EOS (50) with K = 73 GPa, G = 23 GPa, "
               "no yield; rho = 2700 kg/m^3) with the gas box's 20 m/s random velocity field, "
               "as solid_box() of unittest/python/test_strength.py: the strength path "
               "(ELASTIC) of the pair loop, the deviatoric stress and rotation rates, W = %s."
               % fmt_rate(mode.solid_work) + pair_note(scenes.get("solid", {})))
    out.append("- heat: `examples/heat-box/in.heatbox -var n N -var steps S`, heat conduction "
               "alone (`mechanics no heat contact`, eqs. (43), (46)) between aluminium "
               "(x < L/2, 300 K) and brass (1000 K), the Table-I materials, particles at rest "
               "(the neighbour list is built once), time step (41) with beta_heat 0.15, "
               "W = %s." % fmt_rate(mode.heat_work) + pair_note(scenes.get("heat", {})))
    out.append("")
    for key, title, _, _ in SCENES[1:]:
        if key not in scenes:
            continue
        out.append("**%s**" % title)
        out.append("")
        out.append(box_table(scenes[key]))
        out.append("")
    rows = []
    for key, title, _, _ in SCENES:
        runs = gas if key == "gas" else scenes.get(key, {})
        for n in sorted({n for n, _ in runs}):
            if (n, 1) in runs and (n, 2) in runs:
                s = runs[(n, 1)].loop_time / runs[(n, 2)].loop_time
                rows.append([title, n ** 3, "%.4g" % runs[(n, 1)].loop_time,
                             "%.4g" % runs[(n, 2)].loop_time, "%.2fx" % s, "%.0f%%" % (50 * s)])
    out.append(md_table(["scene", "particles", "loop time 1 rank (s)", "loop time 2 ranks (s)",
                         "speed-up", "parallel efficiency"], rows))
    out.append("")
    n = largest_common(gas, *scenes.values())
    if n is not None:
        g = gas[(n, 1)]
        rows = []
        for key, title, _, _ in SCENES:
            r = g if key == "gas" else scenes[key][(n, 1)]
            rows.append([title, fmt_rate(r.particle_steps_per_s),
                         "%.2f" % (r.particle_steps_per_s / g.particle_steps_per_s),
                         "%.1f" % r.ns_per_pair, "%.2f" % (r.ns_per_pair / g.ns_per_pair),
                         "%.0f" % r.bytes_per_particle,
                         "%.2f" % (r.bytes_per_particle / g.bytes_per_particle)])
        out.append("At %d particles on one rank, against the gas box of the same run:" % n ** 3)
        out.append("")
        out.append(md_table(["scene", "particle-steps/s", "ratio to gas", "ns/pair",
                             "ratio to gas", "bytes/particle", "ratio to gas"], rows))
        out.append("")
    out.append("Columns as in section 1 (ns/pair: Pair time summed over ranks per step and "
               "listed pair; bytes/particle: LAMMPS's average `Per MPI rank memory` over the "
               "atoms per rank, fixed per-rank overhead and ghosts included; it counts the atom "
               "style's arrays and what the pair and fix styles report of theirs, so its "
               "differences between the scenes are the per-particle arrays each scene "
               "allocates).")
    out.append("")
    out.append("![3D scenes](figures/%s)" % figure.name)
    out.append("")
    out.append("*Figure: %s*" % stamp_md)
    out.append("")
    return out, n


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
        "plugin without the ELASTIC solver and the HEAT_CLEARY / HEAT_CONTACT specialisations; "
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
        "`PairSPHRiemann::eval<>` (src/pair_sph_riemann.cpp) and the inline functions of "
        "src/core/ it calls (tools/flops.py HAND_COUNTS: source operations, as written), and "
        "by the machine: callgrind (valgrind) counts how often each instruction of the "
        "compiled instantiation ran (`--dump-instr=yes`, collection toggled on that "
        "function only) on a %d^3 box for %d steps (no neighbour-list rebuild, so the "
        "pairs per call are LAMMPS's `Ave neighs/atom` x atoms), objdump names the "
        "instructions, and the rule reads: %s. Square roots run once per pair inside the "
        "kernel support (r = sqrt(rsq)), so their count is the number of interacting pairs. "
        "The machine count is what the compiler made of the source (%s): common "
        "subexpressions shared, loop invariants hoisted; it also holds the per-particle work "
        "of the i loop, spread over its pairs."
        % (FLOP_N, FLOP_STEPS, flops.MACHINE_RULE, extra.compiler))
    out.append("")
    for kind, title in (("acoustic", "gas, ACOUSTIC solver (eval<3, 1, 0, ACOUSTIC, "
                         "HEAT_NONE>)"), ("elastic", "solid, ELASTIC (eval<3, 1, 0, ELASTIC, "
                                          "HEAT_NONE>)")):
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


def bar_orders(points, attr):
    out = {}
    for style, *_ in BAR_STYLES:
        ps = sorted((p for p in points if p.style == style), key=lambda p: p.n)
        if len(ps) >= 2 and all(getattr(p, attr) > 0 for p in ps):
            out[style] = convergence.fit_order([p.n for p in ps], [getattr(p, attr) for p in ps])
    return out


def bar_equal_time(points):
    """sph/riemann points inside smd/ulsph's loop-time range: ulsph's L1 at that loop time
    (log-log interpolation) / riemann's. Returns [(point, l1_ulsph or None, ratio or None)]."""
    import numpy as np
    ul = sorted((p for p in points if p.style == "ulsph"), key=lambda p: p.run.loop_time)
    out = []
    for p in sorted((p for p in points if p.style == "riemann"), key=lambda p: p.n):
        t = math.log(p.run.loop_time)
        if len(ul) >= 2 and math.log(ul[0].run.loop_time) <= t <= math.log(ul[-1].run.loop_time):
            l1 = float(np.exp(np.interp(t, [math.log(q.run.loop_time) for q in ul],
                                        [math.log(q.l1) for q in ul])))
            out.append((p, l1, l1 / p.l1))
        else:
            out.append((p, None, None))
    return out


def bar_section(points, figure, stamp_md, mode):
    out = ["## 8. Elastic solid: sph/riemann against LAMMPS's smd/ulsph", ""]
    if not points:
        out += ["Not measured.", ""]
        return out, None
    by = {(p.style, p.n): p for p in points}
    ns = sorted({p.n for p in points})
    out.append(
        "Two halves of an elastic aluminium bar (L = %g m, rho = %g kg/m^3, K = %g GPa, "
        "G = %g GPa, no yield) collide at -/+ %g m/s; 3D, periodic in y and z over %d x %d "
        "particles (uniaxial strain), free ends. From the contact two elastic fronts run out "
        "at C^l = sqrt((K + 4G/3)/rho) = %.0f m/s and leave the exact plateau sigma_xx = "
        "-rho C^l v = %.2f MPa at rest between them; both runs stop when the fronts have run "
        "L/4 (t = %.4g us), before they reach the free ends. Both styles run in the same "
        "LAMMPS binary on one rank with the same particles (simple cubic lattice of spacing "
        "dx = L/N, N = %s along x) and the same kernel support 2 dx, so the same neighbours "
        "within the kernel (the 'kernel neighbours' column, counted from the final positions "
        "by tools/bench: other particles within 2 dx)."
        % (BAR_L, BAR_RHO, BAR_K / 1e9, BAR_G / 1e9, BAR_V, BAR_NY, BAR_NY, BAR_CL,
           BAR_STRESS / 1e6, 0.25 * BAR_L / BAR_CL * 1e6, ", ".join(str(n) for n in ns)))
    out.append("")
    out.append(
        "- sph/riemann: `examples/elastic-bar/in.bar -var N N -var ny %d -var out DIR`, "
        "material aluminium-elastic, the contact-Riemann strength path, time step (B.17) with "
        "beta 0.3, `neighbor 0.3dx`, newton on (half list), the pair cutoff leaves room for "
        "the particles to grow (growth 1.25)." % BAR_NY)
    out.append(
        "- smd/ulsph: `examples/elastic-bar/in.bar.ulsph -var N N -var ny %d -var out DIR`, "
        "`atom_style smd`, `pair_style smd/ulsph *DENSITY_CONTINUITY *VELOCITY_GRADIENT "
        "*NO_GRADIENT_CORRECTION` with `*COMMON rho0 c0 Q1 Cp hg` = %g, sqrt(K/rho0) = "
        "%.0f m/s (so that its K = c0^2 rho0 = %g GPa), Q1 = 1 (its artificial viscosity, "
        "the value of LAMMPS's MACHDYN examples; without it the front rings and its L1 "
        "doubles, measured when this section was written), Cp = 1, hg = 0, `*EOS_LINEAR "
        "*STRENGTH_LINEAR 23e9` (P = K (rho/rho0 - 1), deviatoric stress rate 2 G dev(D), "
        "Jaumann), kernel radius dx (`set diameter 2dx`: support r_i + r_j = 2 dx), `fix "
        "smd/integrate_ulsph`, `fix smd/adjust_dt 0.1` (the examples' safety factor: dt = "
        "0.1 x 2 r / C^l = 0.2 dx / C^l), `neighbor 0.3dx`, newton off (smd/ulsph adds "
        "forces to owned atoms only), so LAMMPS's `Ave neighs/atom` counts a pair across "
        "the periodic y, z boundaries twice."
        % (BAR_NY, BAR_RHO, math.sqrt(BAR_K / BAR_RHO), BAR_K / 1e9))
    out.append(
        "- Errors against the exact solution at the time each run stopped: L1 = mean over "
        "the particles of |sigma_xx - exact| / |plateau| (smearing of the two fronts), the "
        "plateau = mean sigma_xx of the particles within half the front distance of the "
        "contact / exact - 1, and the front = where the cross-section mean of sigma_xx "
        "crosses half the plateau, against C^l t, in lattice spacings (> 0: ahead), mean of "
        "both fronts. sigma_xx is -P + S_xx (`compute sph/riemann/atom`, `compute "
        "property/atom sxx`) and the xx entry of `compute smd/ulsph/stress`.")
    out.append("")
    for style, label, *_ in BAR_STYLES:
        lines = next((p.run.pair_lines for p in points if p.style == style and p.run.pair_lines),
                     [])
        out.append("```")
        out.append("# %s" % label)
        out.extend(lines or ["(not found in the log)"])
        out.append("```")
        out.append("")
    rows = []
    for style, label, *_ in BAR_STYLES:
        for n in ns:
            p = by.get((style, n))
            if p is None:
                continue
            r = p.run
            rows.append([label, n, r.atoms, r.steps, "%.4g" % (p.final_time * 1e6),
                         " / ".join("%.4g" % t for t in r.loop_times), "%.4g" % r.loop_time,
                         fmt_rate(r.particle_steps_per_s), "%.3g" % (r.cutoff / p.dx),
                         "%.1f" % r.ave_neighs, "%.2f" % p.neighbours,
                         "%.1f" % p.ns_per_neighbour_pair, "%.4f" % p.l1,
                         "%+.3f" % (100 * p.plateau), "%+.2f" % p.front,
                         "%+.2f" % (p.front * p.dx * 1e3)]
                        + load_cells(r))
    out.append(md_table(["style", "N", "particles", "steps", "t (us)", "loop times (s)",
                         "min loop time (s)", "particle-steps/s", "list cutoff / dx",
                         "Ave neighs/atom", "kernel neighbours", "ns Pair per kernel pair",
                         "L1 sigma_xx", "plateau error %", "front error (dx)",
                         "front error (mm)"] + LOAD_HEADER, rows))
    fronts = {style: [p.front * p.dx * 1e3 for p in sorted(points, key=lambda p: p.n)
                      if p.style == style and not math.isnan(p.front)]
              for style, *_ in BAR_STYLES}
    out.append("")
    finest = {style: by.get((style, ns[-1])) for style, *_ in BAR_STYLES}
    out.append("Plateau error at N = %d: %s. "
               "The fronts are not where C^l t puts them: %s, over a front travel of %.0f mm; "
               "an offset that does not shrink with dx is an error of the wave's timing (its "
               "start from the initial velocity jump, or its speed on this lattice), not of "
               "the resolution."
               % (ns[-1], ", ".join("%s %+.3f%%" % ({b[0]: b[1] for b in BAR_STYLES}[k],
                                                     100 * q.plateau)
                                    for k, q in finest.items() if q is not None),
                  "; ".join("%s from %+.2f mm (N = %d) to %+.2f mm (N = %d)"
                            % ({s[0]: s[1] for s in BAR_STYLES}[style], f[0], ns[0], f[-1],
                               ns[-1]) for style, f in fronts.items() if len(f) == len(ns)),
                  0.25 * BAR_L * 1e3))
    out.append("")
    rows = []
    for n in ns:
        a, b = by.get(("riemann", n)), by.get(("ulsph", n))
        if a is None or b is None:
            continue
        rows.append([n, "%.2f" % (a.run.particle_steps_per_s / b.run.particle_steps_per_s),
                     "%.2f" % (b.run.loop_time / a.run.loop_time),
                     "%d / %d" % (a.run.steps, b.run.steps),
                     "%.2f" % (a.ns_per_neighbour_pair / b.ns_per_neighbour_pair),
                     "%.2f" % (b.l1 / a.l1), "%.2f" % (a.neighbours / b.neighbours)])
    out.append(md_table(["N", "particle-steps/s riemann / ulsph", "time to solution "
                         "T_ulsph / T_riemann (> 1: riemann faster)", "steps riemann / ulsph",
                         "ns per kernel pair riemann / ulsph", "L1 ulsph / riemann (> 1: "
                         "riemann more accurate)", "kernel neighbours riemann / ulsph"], rows))
    out.append("")
    eq = bar_equal_time(points)
    inside = [(p, l1, r) for p, l1, r in eq if r is not None]
    ords = bar_orders(points, "l1")
    text = ("**At equal wall time**: for each sph/riemann run inside smd/ulsph's loop-time "
            "range, smd/ulsph's L1 at that time (interpolated in log L1 against log loop "
            "time) over sph/riemann's: %s."
            % ("; ".join("N = %d: %.2f" % (p.n, r) for p, _, r in inside) if inside
               else "no sph/riemann run lies inside that range"))
    if ords:
        text += (" Observed order of L1 in N (err ~ N^-p): %s."
                 % ", ".join("%s %.2f" % ({s[0]: s[1] for s in BAR_STYLES}[k], v)
                             for k, v in ords.items()))
    out.append(text)
    out.append("")
    out.append("![elastic bar](figures/%s)" % figure.name)
    out.append("")
    out.append("*Figure: %s*" % stamp_md)
    out.append("")
    return out, (inside, ords)


def write_document(prov, gas, sod, idealgas, riemann, points, skipped, figures, doc_path,
                   workdir, lammps_source, extra):
    mode = prov.mode
    stamp_md = ("Machine: %s, %d cores, %.0f GB. LAMMPS %s. Measured %s. Regenerate: `%s`."
                % (prov.cpu, prov.cores, prov.mem_gb, prov.version, prov.date, prov.command))
    scene_lines, scene_n = scenes_section(gas, extra.scenes, mode, figures["scenes"], stamp_md)
    d_met, d_text = variant_analysis(extra.variants)
    variant_lines = variant_section(extra, mode, stamp_md)
    flop_lines, fractions = flops_section(extra, gas, extra.scenes, stamp_md)
    bar_lines, bar_result = bar_section(extra.bar, figures["bar"], stamp_md, mode)
    a_met, a_ratio, a_tts, a_text = shock_analysis(idealgas, riemann)
    b_met, b_n, b_s, b_text = speedup_analysis(gas)
    pareto_lines, c_met, c_text = pareto_section(points, figures["pareto"], stamp_md,
                                                 lammps_source, mode)
    c_orders = orders(points)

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
    c_best = pareto_analysis(points)[1]
    c_best = [v["best"] for v in c_best.values() if v is not None]
    if c_best:
        pb, rb = max(c_best, key=lambda pr: pr[1])
        summary.append("Error against cost on that case (lattice spacing s = %s, %d rows): at "
                       "equal wall time the best ratio of sph/idealgas's L1 density error to "
                       "sph/riemann's is %.2f (%s at s = %s; target >= %.0f: %s)%s."
                       % (", ".join(fmt_num(s) for s in mode.pareto_spacings), PARETO_ROWS,
                          rb, METHOD[pb.method].label, fmt_num(pb.spacing), TARGET_ERROR_RATIO,
                          "met" if c_met else "missed",
                          "; observed orders p (L1 ~ s^p): %s" % ", ".join(
                              "%s %.2f" % (METHOD[k].key if k != "idealgas" else "sph/idealgas",
                                           v[0]) for k, v in c_orders.items())
                          if c_orders else ""))
    else:
        summary.append("The error-against-cost study had no sph/riemann run inside "
                       "sph/idealgas's time range (target %.0fx not measured)."
                       % TARGET_ERROR_RATIO)

    if scene_n is not None:
        g = gas[(scene_n, 1)]
        parts = []
        for key, title, _, _ in SCENES[1:]:
            r = extra.scenes[key][(scene_n, 1)]
            parts.append("the %s at %s particle-steps/s (%.2fx the gas box of the same run; "
                         "%.1f ns/pair)"
                         % (title.replace("3D ", ""), fmt_rate(r.particle_steps_per_s),
                            r.particle_steps_per_s / g.particle_steps_per_s, r.ns_per_pair))
        summary.append("At %d particles on one rank %s." % (
            scene_n ** 3, ", ".join(parts).replace(" at ", " runs at ", 1)))
    if extra.variants:
        summary.append("The full plugin runs gas scenes %s the gas-only build (ELASTIC and heat "
                       "specialisations compiled out): loop-time ratio %s (target <= %.2f: "
                       "%s)." % ("within %.1f%% of" % (100 * (max(v.ratio for v in
                                                               extra.variants) - 1))
                                 if max(v.ratio for v in extra.variants) > 1.0005
                                 else "as fast as",
                                 ", ".join("%.3f (%s)" % (v.ratio, v.key)
                                           for v in extra.variants),
                                 TARGET_SPECIALISATION, "met" if d_met else "missed"))
    if fractions:
        summary.append("The pair interaction does %s, %s of the scalar peak and %s of the "
                       "SIMD peak of a core." % (
                           " and ".join("%.0f flops per listed pair (%s)" % (
                               fc.machine_total / fc.listed_pairs, fc.kind)
                               for fc in extra.flop_counts),
                           " / ".join("%.0f%%" % (100 * fractions[(fc.kind, 1)][2])
                                      for fc in extra.flop_counts if (fc.kind, 1) in fractions),
                           " / ".join("%.1f%%" % (100 * fractions[(fc.kind, 1)][1])
                                      for fc in extra.flop_counts if (fc.kind, 1) in fractions)))
    if extra.bar:
        finest = max(p.n for p in extra.bar)
        a = next((p for p in extra.bar if p.style == "riemann" and p.n == finest), None)
        b = next((p for p in extra.bar if p.style == "ulsph" and p.n == finest), None)
        if a and b:
            summary.append("On an elastic bar (%d particles, the same kernel neighbours) "
                           "sph/riemann runs at %.2fx the particle-steps/s of LAMMPS's "
                           "smd/ulsph, reaches the end time in %.2fx %s loop time, with %.2fx "
                           "the L1 stress error of smd/ulsph."
                           % (a.run.atoms, a.run.particle_steps_per_s
                              / b.run.particle_steps_per_s,
                              max(b.run.loop_time / a.run.loop_time,
                                  a.run.loop_time / b.run.loop_time),
                              "less" if b.run.loop_time >= a.run.loop_time else "more",
                              a.l1 / b.l1))

    out = []
    out.append("# Performance of sph/riemann")
    out.append("")
    out.append("<!-- Generated by tools/bench (%s); do not edit by hand. -->" % prov.command)
    out.append("")
    out.append(" ".join(summary))
    out.append("")
    out.append("## Setup")
    out.append("")
    load_note = contention_note(list(gas.values()) + list(sod.values()) + [idealgas, riemann]
                                + [p.run for p in points] + extra.runs())
    load_note = load_note.replace("{retries}", str(mode.retries))
    out.append(md_table(["item", "value"], [
        ["machine", "%s, %d cores, %.0f GB memory" % (prov.cpu, prov.cores, prov.mem_gb)],
        ["LAMMPS", "%s (`$LAMMPS_BINARY_DIR/lmp`: MPI, OPENMP, SPH, MACHDYN)" % prov.version],
        ["plugin source", "commit %s%s%s" % (
            prov.commit, ", with uncommitted changes in src/" if prov.dirty else "",
            "; the runs load a copy of the library (SHA-256 %s...) taken right after "
            "`tools/build`, so a rebuild during the benchmark does not reach them"
            % prov.plugin_sha[:12])],
        ["gas-only plugin", "`cmake -D %s` of the same sources in its own folder "
                            "(section 6), copied likewise (SHA-256 %s...)"
                            % (GAS_ONLY_DEFINE, extra.variant_sha[:12])],
        ["compiler", extra.compiler],
        ["date", prov.date],
        ["command", "`%s` (mode %s)" % (prov.command, mode.name)],
        ["MPI", "`mpirun -np P` (Open MPI), 1 OpenMP thread per rank"],
        ["repeats", "%d per gas-box and Sod case, %d per shock-tube case, %d per "
                    "error-against-cost case, %d per solid/heat-box case, %d per elastic-bar "
                    "case (up to %d more while the fastest shared the machine), %d alternating "
                    "rounds of the full / gas-only comparison; the minimum loop time is "
                    "reported"
                    % (mode.repeats, mode.shock_repeats, mode.pareto_repeats,
                       mode.scene_repeats, mode.bar_repeats, mode.retries,
                       mode.variant_rounds)],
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

    out.extend(pareto_lines)
    out.extend(scene_lines)
    out.extend(variant_lines)
    out.extend(flop_lines)
    out.extend(bar_lines)
    omp_lines, e_text, _ = openmp_lines(extra.openmp, gas, stamp_md)
    out.extend(omp_lines)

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
    out.append("- (c) sph/riemann >= %.0fx lower L1 density error than sph/idealgas at equal "
               "wall time on LAMMPS's shock tube (section 4): %s. %s"
               % (TARGET_ERROR_RATIO, verdict(c_met) if c_met is not None else "not measured",
                  c_text))
    out.append("- (d) the full plugin within %.0f%% of the gas-only build on gas scenes "
               "(section 6): %s. %s"
               % (100 * (TARGET_SPECIALISATION - 1),
                  verdict(d_met) if d_met is not None else "not measured", d_text))
    out.append("- (e) an OPENMP variant if the measurements show it pays (section 9): %s."
               % e_text)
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
             + [idealgas, riemann]
             + [p.run for p in sorted(points, key=lambda p: (-p.spacing,
                                                            [m.key for m in METHODS]
                                                            .index(p.method)))])
    cases += ([extra.scenes[k][n] for k in ("solid", "heat") if k in extra.scenes
               for n in sorted(extra.scenes[k])]
              + [r for v in extra.variants for r in (v.full, v.gas)]
              + [p.run for p in sorted(extra.bar, key=lambda p: (p.n, p.style))])
    out.extend(display_command(r, workdir) for r in cases)
    out.append("```")
    out.append("")
    out.append("The gas-only runs (`variant_*_gas`) are the same commands with "
               "`LAMMPS_PLUGIN_PATH` at the copy of the gas-only plugin. The callgrind runs of "
               "section 7, without mpirun:")
    out.append("")
    out.append("```")
    for fc in extra.flop_counts:
        words = [str(w) for w in fc.command]
        words = [w.replace(str(workdir), "$SCRATCH").replace(
            os.environ.get("LAMMPS_BINARY_DIR", "\0"), "$LAMMPS_BINARY_DIR").replace(
            str(REPO) + "/", "") for w in words]
        words[0] = "valgrind"
        k = words.index("-log")
        del words[k:k + 2]
        out.append(shlex.join(words))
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
                compiler=compiler_description(), bar=bar, openmp=openmp)
        except BenchError as err:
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
               "bar": FIGURES / "perf_elastic_bar.png"}
    plot_gasbox(gas, prov, figures["gasbox"])
    plot_breakdown(gas, prov, figures["breakdown"])
    plot_shock(idealgas, riemann, prov, figures["shock"])
    plot_pareto(points, prov, figures["pareto"])
    plot_scenes(gas, extra.scenes, prov, figures["scenes"])
    plot_bar(extra.bar, prov, figures["bar"])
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
