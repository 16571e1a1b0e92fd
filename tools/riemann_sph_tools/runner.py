"""Running LAMMPS, and reading what it prints at the end of a run.

One way to run the pinned LAMMPS with the plugin (the environment of tools/env.sh):
command() builds the command line (under mpirun for several ranks, or when an mpirun is
given), run() runs it without the variables an MPI-initialised parent got from Open MPI,
run_example() runs an input of examples/ from the repository root as a user would.

The parser reads LAMMPS's own end-of-run output: loops() the `Loop time of` lines,
parse_output() everything tools/bench reports of the last run of an input (Run).
"""

import dataclasses
import os
import re
import shutil
import subprocess
from collections import namedtuple
from pathlib import Path

from riemann_sph_tools import REPO

SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")
MBYTE = 1024.0 * 1024.0           # LAMMPS's Mbytes
MPI_PREFIXES = ("OMPI_", "PMIX_", "OPAL_", "PRTE_", "HYDRA_", "PMI_")
LINE_BUFFERED = shutil.which("stdbuf")    # coreutils: runs lmp with line-buffered stdout


class LammpsError(RuntimeError):
    """A LAMMPS run failed or printed something we could not parse."""


def lmp_binary():
    """The pinned LAMMPS binary, $LAMMPS_BINARY_DIR/lmp."""
    folder = os.environ.get("LAMMPS_BINARY_DIR")
    if not folder:
        raise LammpsError("LAMMPS_BINARY_DIR is not set: run through the tools/ wrappers "
                          "(or source tools/env.sh first)")
    return Path(folder) / "lmp"


def clean_environment(**overrides):
    """The environment for a child lmp or mpirun: without the variables that an
    MPI-initialised parent (a Python process that loaded liblammps) got from Open MPI,
    which would make a child mpirun fail; OVERRIDES set or replace variables."""
    env = {k: v for k, v in os.environ.items() if not k.startswith(MPI_PREFIXES)}
    env.update({k: str(v) for k, v in overrides.items()})
    return env


def command(args, nprocs=1, lmp=None, mpirun=None):
    """lmp ARGS as a list of strings; under `mpirun -np NPROCS` when NPROCS > 1 or when
    MPIRUN (the mpirun to use) is given. lmp runs under `stdbuf -oL` (coreutils) where it
    is there: LAMMPS's screen output is then written line by line, so what an input's
    `shell` command prints (the examples' reports) comes after the lines LAMMPS printed
    before it and never splits one (a pipe is block-buffered, and LAMMPS does not flush
    before `shell`)."""
    cmd = [str(lmp or lmp_binary())] + [str(a) for a in args]
    if LINE_BUFFERED:
        cmd = [LINE_BUFFERED, "-oL"] + cmd
    if nprocs > 1 or mpirun:
        cmd = [str(mpirun or "mpirun"), "--allow-run-as-root", "--oversubscribe", "-np",
               str(nprocs)] + cmd
    return cmd


def run(cmd, cwd=REPO, env=None, timeout=None, merge_stderr=False):
    """Runs a command of command() in CWD; returns the completed process (text output,
    stderr into stdout with MERGE_STDERR). ENV defaults to clean_environment()."""
    return subprocess.run(cmd, cwd=cwd, env=clean_environment() if env is None else env,
                          stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT if merge_stderr else subprocess.PIPE,
                          text=True, errors="replace", timeout=timeout)


def variable_args(variables):
    """-var NAME VALUE for each (name, value) of VARIABLES (a dict or pairs)."""
    items = variables.items() if isinstance(variables, dict) else variables
    args = []
    for name, value in items:
        args += ["-var", name, str(value)]
    return args


def run_example(example, variables=(), nprocs=1, timeout=1200, check=True, args=()):
    """Runs examples/EXAMPLE from the repository root (without a log file) with -var NAME
    VALUE for each of VARIABLES and extra lmp ARGS; returns the completed process, or
    raises LammpsError with the output's tail when CHECK and it fails."""
    cmd = command(["-in", "examples/%s" % example, "-log", "none", "-nocite", *args]
                  + variable_args(variables), nprocs=nprocs)
    done = run(cmd, timeout=timeout)
    if check and done.returncode != 0:
        raise LammpsError(done.stdout[-3000:])
    return done


def error_line(text):
    """The first ERROR line LAMMPS printed, or '' if none."""
    return next((line for line in text.splitlines() if line.startswith("ERROR")), "")


# ----------------------------------------------------------------------------
# parsing LAMMPS output

Loop = namedtuple("Loop", "time nprocs steps atoms")
LOOP = re.compile(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                  re.MULTILINE)


def loops(text):
    """Every `Loop time of T on P procs for S steps with N atoms` line, as Loop tuples."""
    return [Loop(float(t), int(p), int(s), int(n)) for t, p, s, n in LOOP.findall(text)]


def thermo_column(text, name):
    """The values of thermo column NAME (as its header names it, e.g. 'v_etotal') in every
    thermo block of a LAMMPS output (the lines between a header that starts with 'Step' and
    the block's 'Loop time' line), in order."""
    values = []
    column = None
    for line in text.splitlines():
        fields = line.split()
        if fields and fields[0] == "Step":
            column = fields.index(name) if name in fields else None
            width = len(fields)
        elif line.startswith("Loop time"):
            column = None
        elif column is not None and len(fields) == width:
            try:
                values.append(float(fields[column]))
            except ValueError:
                column = None
    return values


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
    reach_cutoff: float  # sph/riemann's pair cutoff at the end (its last resize), else None
    ghosts: float        # "Nghost:" average per rank at the end, else None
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
    def ghosts_per_atom(self):
        """LAMMPS's Nghost (per rank) over the atoms per rank; NaN where it was not printed."""
        return self.ghosts / (self.atoms / self.nprocs) if self.ghosts is not None else float("nan")

    @property
    def bytes_per_particle(self):
        return self.memory_mb[1] * MBYTE / (self.atoms / self.nprocs)


def _last(pattern, text, what, default=LammpsError):
    matches = re.findall(pattern, text, re.MULTILINE)
    if not matches:
        if default is LammpsError:
            raise LammpsError("no '%s' in the LAMMPS output" % what)
        return default
    return matches[-1]


def _float_or_none(value):
    return float(value) if value is not None else None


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
        raise LammpsError("timing breakdown lacks rows %s" % ", ".join(missing))
    return sections


def parse_pair_lines(log_text):
    """pair_style and pair_coeff commands from a LAMMPS log (which echoes the input)."""
    return [" ".join(line.split()) for line in log_text.splitlines()
            if re.match(r"^(pair_style|pair_coeff)\s", line) and "$" not in line]


def parse_output(text, command, cwd, wall_s, log_text=""):
    """The Run of LAMMPS's screen output TEXT (the last run of the input); LOG_TEXT, the log
    file, gives the pair commands."""
    version = _last(r"^LAMMPS \((.+?)\)", text, "LAMMPS (version)")
    found = loops(text)
    if not found:
        raise LammpsError("no 'Loop time of' line in the LAMMPS output")
    loop = found[-1]
    memory = _last(r"^Per MPI rank memory allocation \(min/avg/max\) = "
                   r"(\S+) \| (\S+) \| (\S+) Mbytes", text, "Per MPI rank memory allocation")
    final_time = _last(r"^final time (\S+)", text, "final time", default=None)
    return Run(
        command=command, cwd=str(cwd), nprocs=loop.nprocs, version=version,
        loop_time=loop.time, steps=loop.steps, atoms=loop.atoms,
        sections=parse_sections(text),
        ave_neighs=float(_last(r"^Ave neighs/atom = (\S+)", text, "Ave neighs/atom")),
        full_list=bool(re.search(r"^FullNghs:", text, re.MULTILINE)),
        neigh_builds=int(_last(r"^Neighbor list builds = (\d+)", text, "Neighbor list builds")),
        memory_mb=tuple(float(m) for m in memory),
        cutoff=float(_last(r"master list distance cutoff = (\S+)", text,
                           "master list distance cutoff")),
        reach_cutoff=_float_or_none(_last(r"^Pair sph/riemann: neighbour cutoff \S+(?: for the "
                                          r"setup's densities)? from \S+ to (\S+) at step", text,
                                          "neighbour cutoff", default=None)),
        ghosts=_float_or_none(_last(r"^Nghost:\s+(\S+) ave", text, "Nghost", default=None)),
        timestep=float(_last(r"^\s*Time step\s*:\s*(\S+)", text, "Time step")),
        final_time=float(final_time) if final_time is not None else None,
        cpu_use=float(_last(r"^(\S+)% CPU use with", text, "% CPU use")),
        pair_lines=parse_pair_lines(log_text),
        wall_s=wall_s,
    )
