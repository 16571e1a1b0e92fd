"""Where the numbers come from: the machine (CPU, memory, load), the compiler and the
checkout of the main build, copies of the plugin libraries the runs load, for the headers
and footers of the generated documents."""

import dataclasses
import hashlib
import os
import platform
import resource
import shutil
import subprocess
from pathlib import Path

from riemann_sph_tools import REPO
from riemann_sph_tools.runner import LammpsError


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
    """The main build folder, $RIEMANN_SPH_BUILD (tools/env.sh)."""
    return Path(os.environ.get("RIEMANN_SPH_BUILD", REPO / "build"))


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
        raise LammpsError("no *plugin.so in %s after tools/build" % build)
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
    mode: object         # the benchmark's mode (tools/benchmarks/common.py Mode)
    load_before: tuple
    load_after: tuple
    wall_s: float
    plugin_sha: str

    def stamp(self):
        return ("%s, %d cores | LAMMPS %s | %s | %s"
                % (self.cpu, self.cores, self.version, self.date, self.command))
