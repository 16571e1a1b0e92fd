"""LAMMPS's own SPH shock tube (examples/PACKAGES/sph/shock_tube/shock2d.lmp of the LAMMPS
source) and its measures, for tools/shock_tube_compare.py, tools/validate (section 2) and
tools/bench (sections 3, 4).

rho = 1, p = 1 | rho = 0.25, p = 0.25 for x >= 1 (the 'right' region of the inputs starts at
the column x = 1), gamma = 1.4, t = 20, quasi-1D on a square lattice of spacing s (1 in
shock2d.lmp). The lattice puts the jump midway between the last left and the first right
column (jump()), while the example's exact_solution.dat has it at x = 0: l1() measures
against both.
"""

import math
import re
from pathlib import Path

import numpy as np

import exact_riemann
from riemann_sph_tools import REPO, dumps, runner
from riemann_sph_tools.runner import LammpsError

LAMMPS_INPUT = Path("examples/PACKAGES/sph/shock_tube/shock2d.lmp")  # in LAMMPS_SOURCE_DIR
LAMMPS_EXACT = Path("examples/PACKAGES/sph/shock_tube/exact_solution.dat")  # ditto
TEND = 20.0
LEFT = (1.0, 0.0, 1.0, 1.4)       # rho, u, p, gamma (x < 1)
RIGHT = (0.25, 0.0, 0.25, 1.4)    # x >= 1
JUMP_X = 1.0                      # the 'right' region of the inputs starts here
DENSITY_JUMP = 0.75               # the L1 norm's scale
L1_WINDOW = (-50.0, 50.0)         # ... and the range of exact_solution.dat
REGIONS = ("undisturbed left", "rarefaction", "rarefaction tail to contact",
           "contact to shock", "undisturbed right")
PLATEAU_MARGIN = 4.0


def jump(spacing):
    """Where the lattice puts the jump: the inputs make every column at x >= 1 'right' (the
    columns are the multiples of s), so the jump, the boundary between the volumes of the last
    left and the first right particle, lies s/2 before the first column at x >= 1: 1 - s/2
    for s <= 1, 1 at s = 2, 2 at s = 4."""
    first_right = spacing * math.ceil(JUMP_X / spacing - 1e-9)
    return first_right - 0.5 * spacing


def exact_density(x, spacing):
    """Exact density at t = 20 with the jump where the lattice puts it."""
    return exact_riemann.sample(x, TEND, jump(spacing), LEFT, RIGHT)["rho"]


def exact_solution_dat(lammps_source):
    """(x, rho) of the example's exact_solution.dat (its jump at x = 0)."""
    data = np.loadtxt(Path(lammps_source) / LAMMPS_EXACT)
    return data[:, 0], data[:, 1]


def wave_edges(spacing):
    """Exact positions at t = 20 of the rarefaction head and tail, contact and shock, and the
    wave pattern (exact_riemann.wave_pattern)."""
    waves = exact_riemann.wave_pattern(LEFT, RIGHT)
    x0 = jump(spacing)
    _, head, tail = waves["left"]
    _, shock, _ = waves["right"]
    return [x0 + TEND * v for v in (head, tail, waves["u_star"], shock)], waves


def regions(x, spacing):
    """Index 0..4 of REGIONS for each x, from the exact wave positions at t = 20."""
    edges, _ = wave_edges(spacing)
    return np.searchsorted(edges, x, side="right")


def plateaus(x, rho, spacing):
    """Mean density / exact - 1 of the particles in the two star-state plateaus (more than
    PLATEAU_MARGIN from their ends); None where a plateau holds no particle."""
    edges, waves = wave_edges(spacing)
    result = []
    for lo, hi, exact in ((edges[1], edges[2], waves["rho_star_l"]),
                          (edges[2], edges[3], waves["rho_star_r"])):
        inside = (x > lo + PLATEAU_MARGIN) & (x < hi - PLATEAU_MARGIN)
        result.append(float(rho[inside].mean() / exact - 1.0) if inside.any() else None)
    return tuple(result)


def l1(x, rho, spacing, dat):
    """The L1 density error: the mean over the particles with -50 <= x <= 50 of
    |rho - rho_exact(x)| / 0.75, against the exact solution with the lattice's jump (jump())
    and against exact_solution.dat DAT (linear interpolation); and the shares of the first
    from each of REGIONS. Returns (l1, l1_dat, regions)."""
    lo, hi = L1_WINDOW
    inside = (x >= lo) & (x <= hi)
    if not inside.any():
        raise LammpsError("no particle in %g <= x <= %g" % (lo, hi))
    xs, rs = x[inside], rho[inside]
    exact = exact_density(xs, spacing)
    err = np.abs(rs - exact) / DENSITY_JUMP
    l1_exact = float(np.mean(err))
    l1_dat = float(np.mean(np.abs(rs - np.interp(xs, dat[0], dat[1]))) / DENSITY_JUMP)
    region = regions(xs, spacing)
    shares = {name: float(np.sum(err[region == k]) / len(err)) for k, name in enumerate(REGIONS)}
    return l1_exact, l1_dat, shares


def reference_offset_floor(spacing, dat):
    """L1 between exact_solution.dat and the exact solution with the lattice's jump, averaged
    over x in the L1 window: what exact_solution.dat charges a perfect solution."""
    lo, hi = L1_WINDOW
    x = np.linspace(lo, hi, 200001)
    return float(np.mean(np.abs(exact_density(x, spacing) - np.interp(x, dat[0], dat[1])))
                 / DENSITY_JUMP)


# ----------------------------------------------------------------------------
# the two styles at s = 1: shock2d.lmp (sph/idealgas) and examples/lammps-shock-tube/in.shock2d

def _run(cmd, cwd):
    done = runner.run(cmd, cwd=cwd, timeout=1200)
    if done.returncode != 0:
        raise LammpsError(f"{' '.join(map(str, cmd))} failed:\n{done.stdout[-3000:]}"
                          f"{done.stderr[-2000:]}")
    return done.stdout


def _timing(output):
    loop = runner.loops(output)[-1]
    neighs = re.findall(r"Ave neighs/atom = (\S+)", output)
    return {"loop_time": loop.time, "steps": loop.steps, "atoms": loop.atoms,
            "procs": loop.nprocs,
            "neighbours_per_atom": float(neighs[-1]) if neighs else None}


def _measure(output, style, x, rho, lammps_source):
    dat = exact_solution_dat(lammps_source)
    l1_lattice, l1_dat, _ = l1(x, rho, 1.0, dat)
    result = _timing(output)
    result.update(style=style, l1_rho=l1_dat, l1_rho_lattice=l1_lattice)
    return result, (x, rho)


def run_idealgas(out, lammps_source):
    """shock2d.lmp, unchanged, in OUT/idealgas: (result dict, (x, rho) at t = 20)."""
    workdir = out / "idealgas"
    workdir.mkdir(parents=True, exist_ok=True)
    output = _run(runner.command(["-in", Path(lammps_source) / LAMMPS_INPUT, "-nocite"]),
                  workdir)
    _, _, cols = dumps.read_last_snapshot(workdir / "dump.2d")
    return _measure(output, "sph/rhosum + sph/idealgas", cols["x"], cols["c_rhoatom"],
                    lammps_source)


def run_riemann(out, lammps_source, method="muscl", extra=""):
    """examples/lammps-shock-tube/in.shock2d through tools/lmp (which builds the plugin first)
    with pair method METHOD (the default muscl, or paper) and the pair keywords EXTRA, its
    dump in OUT: (result dict, (x, rho) at t = 20)."""
    args = ["-in", "examples/lammps-shock-tube/in.shock2d", "-log", "none", "-nocite",
            "-var", "out", out, "-var", "method", method]
    if extra:
        args += ["-var", "extra", extra]
    output = _run(runner.command(args, lmp=REPO / "tools/lmp"), REPO)
    _, _, cols = dumps.read_last_snapshot(out / "riemann.dump")
    return _measure(output, "sph/riemann", cols["x"], cols["c_state[1]"], lammps_source)


def plot_profiles(path, profiles, lammps_source):
    """The density profiles {label: (x, rho)} at t = 20 against exact_solution.dat."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    xe, rhoe = exact_solution_dat(lammps_source)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for (label, (x, rho)), marker in zip(profiles.items(), ("o", "s")):
        ax.plot(x, rho, marker, ms=3, mfc="none", label=label)
    ax.plot(xe, rhoe, "k-", lw=1.5, label="exact (exact_solution.dat)")
    ax.set_xlim(-60, 60)
    ax.set_xlabel("x (LJ units)")
    ax.set_ylabel("density")
    ax.set_title("LAMMPS SPH shock tube (shock2d.lmp), t = 20")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
