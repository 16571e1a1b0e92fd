"""Section 5: the 3D elastic solid box (examples/solid-box/in.solidbox) and heat box
(examples/heat-box/in.heatbox), measured as the gas box of section 1."""

from riemann_sph_tools.markdown import md_table
from benchmarks.common import (GAS_MAX_STEPS, GAS_MIN_STEPS, RANKS, SCENES, box_table,
                               figure_footer, bench_box, fmt_rate, pair_note)


def bench_scenes(runner, mode, skipped):
    """The solid and heat boxes (section 5): scene key -> {(n, nprocs): Run}."""
    out = {}
    for key, title, path, work in SCENES[1:]:
        out[key] = bench_box(runner, skipped, path, key + "box", mode.scene_sizes,
                             getattr(mode, work), mode.scene_repeats, mode.retries, title)
    return out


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
    figure_footer(fig, prov)
    fig.savefig(path, dpi=120)
    plt.close(fig)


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
