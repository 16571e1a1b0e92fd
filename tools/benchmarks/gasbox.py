"""Section 1: the 3D periodic gas box (examples/gas-box/in.gasbox) at N^3 particles on 1 and 2
MPI ranks: particle-steps/s, ns per listed pair, bytes per particle, the time breakdown and
the 2-rank speed-up (target (b))."""

from riemann_sph_tools.markdown import md_table
from benchmarks.common import (BACKGROUND_LIMIT, GASBOX_INPUT, GAS_MAX_STEPS, GAS_MIN_STEPS,
                               PROFILE, RANKS, SPEEDUP_PARTICLES, TARGET_SPEEDUP,
                               bench_box, box_table, figure_footer, fmt_rate, main_sections,
                               pair_note)


def bench_gasbox(runner, mode, skipped):
    return bench_box(runner, skipped, GASBOX_INPUT, "gasbox", mode.gas_sizes, mode.gas_work,
                     mode.repeats, mode.retries, "gas box")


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
    figure_footer(fig, prov)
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
    figure_footer(fig, prov)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def speedup_case(gas):
    """The gas-box size closest to SPEEDUP_PARTICLES run on both 1 and 2 ranks."""
    both = [n for n in {n for n, _ in gas} if (n, 1) in gas and (n, 2) in gas]
    if not both:
        return None
    n = min(both, key=lambda m: abs(m ** 3 - SPEEDUP_PARTICLES) / SPEEDUP_PARTICLES)
    return n, gas[(n, 1)].loop_time / gas[(n, 2)].loop_time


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


def section(gas, skipped, figures, mode, stamp_md):
    """The lines of section 1 (figures: the paths of plot_gasbox and plot_breakdown)."""
    out = []
    out.append("## 1. 3D gas box")
    out.append("")
    out.append("`examples/gas-box/in.gasbox -var n N -var steps S`: a periodic box of air "
               "(N^3 particles on a jittered cubic lattice, 20 m/s random velocities), S = "
               "max(%d, min(%d, %s / N^3)) steps, on 1 and 2 MPI ranks, 1-rank and 2-rank runs "
               "alternating. The cap of %d steps keeps the runs short (and a run of the N = 10 box "
               "within the reach of ghosts and bins it starts with, which its particles outgrow "
               "after about 3500 steps: the pair style would enlarge it within the run, a setup "
               "the timings should not include)."
               % (GAS_MIN_STEPS, GAS_MAX_STEPS, fmt_rate(mode.gas_work), GAS_MAX_STEPS))
    out[-1] += pair_note(gas)
    out.append("")
    out.append(box_table(gas))
    out.append("")
    out.append("pairs/atom is LAMMPS's `Ave neighs/atom` of the half neighbour list (each pair "
               "once; size-based for sph/riemann: a pair within its particles' supports plus allowance "
               "and skin, inside the list cutoff %s = pair cutoff plus skin); ns/pair is the Pair time "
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
    return out
