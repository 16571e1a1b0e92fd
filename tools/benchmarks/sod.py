"""Section 2: the quasi-1D Sod tube (examples/sod/in.sod): particle-steps/s."""

from riemann_sph_tools import REPO
from riemann_sph_tools.markdown import md_table
from benchmarks.common import LOAD_HEADER, PROFILE, fmt_rate, load_cells, pair_note


SOD_INPUT = REPO / "examples" / "sod" / "in.sod"


def bench_sod(runner, mode):
    results = {}   # n -> Run
    for n in mode.sod_sizes:
        out = runner.workdir / ("sod_%d" % n)
        out.mkdir(parents=True, exist_ok=True)
        args = ["-in", SOD_INPUT, "-var", "N", n, "-var", "out", out]
        cases = {n: ("sod_n%d" % n, 1, args, REPO)}
        results.update(runner.best_of(mode.repeats, mode.retries, cases))
    return results


def section(sod, stamp_md):
    """The lines of section 2."""
    out = []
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
    return out
