"""Section 3: LAMMPS's own SPH shock tube (pair sph/rhosum + sph/idealgas) against
examples/lammps-shock-tube/in.shock2d in the same LAMMPS binary (target (a))."""

from pathlib import Path

from riemann_sph_tools import REPO, shock_tube as st
from riemann_sph_tools.markdown import md_table
from riemann_sph_tools.runner import LammpsError
from benchmarks.common import (LOAD_HEADER, PROFILE, RIEMANN_SHOCK_INPUT, TARGET_IDEALGAS_RATIO,
                               figure_footer, fmt_rate, load_cells, main_sections)


def bench_shock(runner, mode, lammps_source):
    lammps_input = Path(lammps_source) / st.LAMMPS_INPUT
    if not lammps_input.is_file():
        raise LammpsError("LAMMPS's shock-tube input %s is missing" % lammps_input)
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
        raise LammpsError("the shock tubes differ in atom count: %d (sph/idealgas) vs %d"
                          % (idealgas.atoms, riemann.atoms))
    return idealgas, riemann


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
        ("loop time to t = %g (s)" % st.TEND, [r.loop_time for r in runs], "%.3g s"),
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
                 % (idealgas.atoms, st.TEND))
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    figure_footer(fig, prov)
    fig.savefig(path, dpi=120)
    plt.close(fig)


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
                riemann.steps, st.TEND, idealgas.steps))
    return met, ratio, tts, text


def section(idealgas, riemann, figure, stamp_md):
    """The lines of section 3 (figure: the path of plot_shock)."""
    _, a_ratio, a_tts, _ = shock_analysis(idealgas, riemann)
    out = []
    out.append("## 3. LAMMPS's SPH shock tube: sph/idealgas against sph/riemann")
    out.append("")
    out.append("Both run in the same LAMMPS binary on one rank with the same %d particles "
               "(square lattice of spacing 1 on x in [-100, 150], 8 rows) and the same "
               "initial state, to t = %g. sph/idealgas is "
               "`$LAMMPS_SOURCE_DIR/%s` (pair sph/rhosum + sph/idealgas, fixed time step "
               "%g, %d steps), run in a scratch folder; sph/riemann is "
               "`examples/lammps-shock-tube/in.shock2d -var out DIR` (adaptive time step, "
               "lands on t = %g)."
               % (idealgas.atoms, st.TEND, st.LAMMPS_INPUT, idealgas.timestep,
                  idealgas.steps, riemann.final_time or st.TEND))
    out.append("")
    out.append("The two do not do the same work per step, so both per-step throughput and "
               "time to solution are given. They use different neighbour counts: LAMMPS's case "
               "uses a kernel of h = 4 lattice spacings (its h is the support radius), ours "
               "h = 1 spacing (the particle size, support 2h) as in the paper, with a "
               "size-based neighbour list (each pair within its own particles' supports) and "
               "a reach of ghosts and bins that leaves room for the particles to grow "
               "(`growth`). The list cutoff (that reach plus skin) and pairs per atom below are LAMMPS's "
               "numbers: %.1f pairs per atom for sph/idealgas against %.1f for sph/riemann. "
               "They also use different time steps: a fixed %g against an adaptive (CFL) one, "
               "%d steps against %d to t = %g. The pair commands as LAMMPS read them:"
               % (idealgas.pairs_per_atom, riemann.pairs_per_atom, idealgas.timestep,
                  idealgas.steps, riemann.steps, st.TEND))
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
        ["steps to t = %g" % st.TEND, "%d / %d" % (riemann.steps, idealgas.steps)],
        ["pairs per atom", "%.2f" % (riemann.pairs_per_atom / idealgas.pairs_per_atom)],
    ]))
    out.append("")
    out.append("`Ave neighs/atom` counts a full list (each pair twice) when one exists, as "
               "for sph/rhosum; pairs/atom counts each pair once.")
    out.append("")
    out.append("![shock tube comparison](figures/%s)" % figure.name)
    out.append("")
    out.append("*Figure: %s*" % stamp_md)
    out.append("")
    return out
