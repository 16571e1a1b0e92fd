"""Section 4: error against cost on LAMMPS's shock tube: L1 density error and loop time at
lattice spacings s = 4, 2, 1, 0.5, 0.25 for sph/idealgas
(examples/lammps-shock-tube/in.shock2d.idealgas) and the sph/riemann variants of METHODS, a
Pareto plot, the error ratio at equal wall time (target (c)) and the observed orders.
The measure is riemann_sph_tools.shock_tube's."""

import dataclasses
import statistics

import convergence

from riemann_sph_tools import REPO, dumps, shock_tube as st
from riemann_sph_tools.markdown import md_table
from riemann_sph_tools.runner import LammpsError, Run
from benchmarks.common import (LOAD_HEADER, RIEMANN_SHOCK_INPUT, TARGET_ERROR_RATIO, figure_footer,
                               fmt_num, fmt_rate, load_cells, verdict)


IDEALGAS_SHOCK_INPUT = REPO / "examples" / "lammps-shock-tube" / "in.shock2d.idealgas"
PARETO_ROWS = 8                         # periodic y extent [-4 s, 4 s]: 8 rows at every s
# in.shock2d's pair_style growth, the pair's default: the room the reach of ghosts and bins
# leaves before it is enlarged
PARETO_GROWTH = 1.25


@dataclasses.dataclass(frozen=True)
class Method:
    key: str
    label: str
    riemann: bool
    variables: tuple     # -var NAME VALUE pairs of in.shock2d (riemann only)


PAPER = (("method", "paper"),)
METHODS = (
    Method("idealgas", "sph/idealgas (LAMMPS)", False, ()),
    Method("muscl", "sph/riemann default (method muscl, kdk)", True, (("method", "muscl"),)),
    Method("entropy", "sph/riemann method muscl, volume entropy", True,
           (("method", "muscl"), ("extra", "volume entropy"))),
    Method("acoustic", "sph/riemann paper, acoustic euler", True, PAPER),
    Method("exact", "sph/riemann paper, exact euler", True, PAPER + (("solver", "exact"),)),
    Method("kdk", "sph/riemann paper, acoustic kdk", True, PAPER + (("scheme", "kdk"),)),
    Method("mean", "sph/riemann paper, acoustic euler, continuity mean", True,
           PAPER + (("continuity", "mean"),)),
    Method("transport", "sph/riemann paper, acoustic euler, transport contact", True,
           PAPER + (("transport", "contact"),)),
    Method("transport15", "sph/riemann paper, acoustic euler, transport contact, smoothing 1.5",
           True, PAPER + (("transport", "contact"), ("smoothing", "1.5"))),
    Method("corrected",
           "sph/riemann paper, acoustic euler, transport contact, correction gradient", True,
           PAPER + (("transport", "contact"), ("correction", "gradient"))),
)
METHOD = {m.key: m for m in METHODS}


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


def pareto_case(runner, method, spacing):
    """(label, nprocs, args, cwd) of one case, and the folder its dump goes to."""
    tag = "%s_s%s" % (method.key, fmt_num(spacing))
    out = runner.workdir / "pareto" / tag
    out.mkdir(parents=True, exist_ok=True)
    common = ["-var", "spacing", fmt_num(spacing),
              "-var", "yhalf", fmt_num(0.5 * PARETO_ROWS * spacing), "-var", "out", out]
    if method.riemann:
        args = ["-in", RIEMANN_SHOCK_INPUT] + common + ["-var", "growth", fmt_num(PARETO_GROWTH)]
        for name, value in method.variables:
            args += ["-var", name, value]
    else:
        args = ["-in", IDEALGAS_SHOCK_INPUT] + common
    return ("pareto_" + tag, 1, args, REPO), out


def bench_pareto(runner, mode, lammps_source):
    """Every method at every spacing, mode.pareto_repeats times (interleaved). Returns a list
    of ParetoPoint."""
    cases, outs = {}, {}
    for spacing in mode.pareto_spacings:
        for method in METHODS:
            key = (method.key, spacing)
            cases[key], outs[key] = pareto_case(runner, method, spacing)
    best = runner.best_of(mode.pareto_repeats, mode.retries, cases)
    dat = st.exact_solution_dat(lammps_source)
    points = []
    for (key, spacing), run in best.items():
        method = METHOD[key]
        if run.final_time is None or abs(run.final_time - st.TEND) > 1e-6 * st.TEND:
            raise LammpsError("%s ended at t = %s, not %g" % (run.label, run.final_time, st.TEND))
        dump = outs[(key, spacing)] / ("riemann.dump" if method.riemann else "idealgas.dump")
        try:
            _, _, cols = dumps.read_last_snapshot(dump)
        except (OSError, ValueError) as err:
            raise LammpsError("%s: cannot read %s: %s" % (run.label, dump, err)) from None
        rho = cols["c_state[1]" if method.riemann else "c_rhoatom"]
        if len(rho) != run.atoms:
            raise LammpsError("%s: %d particles in %s, LAMMPS ran %d"
                              % (run.label, len(rho), dump, run.atoms))
        l1, l1_dat, regions = st.l1(cols["x"], rho, spacing, dat)
        growth = PARETO_GROWTH if method.riemann else None
        points.append(ParetoPoint(key, spacing, run, growth, l1, l1_dat, run.final_time, regions,
                                  st.plateaus(cols["x"], rho, spacing)))
    return points


def equal_time_ratios(points):
    """For each sph/riemann point inside sph/idealgas's measured loop-time range: the L1
    error of sph/idealgas at that loop time, interpolated linearly in log L1 against log T,
    and the ratio idealgas / riemann. Returns method -> list of (point, l1_idealgas, ratio);
    points outside the range are listed with None."""
    ideal = [p for p in points if p.method == "idealgas"]
    costs, errors = [p.run.loop_time for p in ideal], [p.l1 for p in ideal]
    out = {m.key: [] for m in METHODS if m.riemann}
    for p in sorted(points, key=lambda p: -p.spacing):
        if not METHOD[p.method].riemann:
            continue
        l1_ideal = convergence.error_at_cost(costs, errors, p.run.loop_time)
        out[p.method].append((p, l1_ideal, l1_ideal / p.l1 if l1_ideal is not None else None))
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


MARKERS = {"idealgas": ("k", "o", "-"), "acoustic": ("C0", "s", "-"), "exact": ("C1", "^", "-"),
           "kdk": ("C2", "D", "--"), "muscl": ("C5", "*", "-"), "mean": ("C3", "v", ":"), "transport": ("C4", "P", "-"),
           "transport15": ("C5", "X", "-."), "corrected": ("C6", "*", "-"),
           "entropy": ("C8", "h", "--")}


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
    ax.set_xlabel("loop time to t = %g, one rank (s)" % st.TEND)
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
                 "against sph/idealgas" % (PARETO_ROWS, st.TEND), fontsize=11)
    fig.tight_layout(rect=(0, 0.13, 1, 1))
    figure_footer(fig, prov)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def reach_cost_text(points):
    """Where the reach that the free ends' particles grow costs the default its throughput:
    its slowest spacing in particle-steps/s against its others, with what the reach did."""
    default = sorted((p for p in points if p.method == "muscl"), key=lambda p: p.spacing)
    if len(default) < 2:
        return ""
    slow = min(default, key=lambda p: p.run.particle_steps_per_s)
    others = [p.run.particle_steps_per_s for p in default if p is not slow]
    typical = statistics.median(others)
    if slow.run.particle_steps_per_s >= 0.8 * typical:
        return ("The default's particle-steps/s stays within 20 %% of its median %s at every "
                "spacing." % fmt_rate(typical))
    text = ("The default runs at %s particle-steps/s at s = %s against a median of %s at its "
            "other spacings: the particles at the free ends grow as they expand into vacuum, "
            "the reach of ghosts and bins follows the largest (list cutoff %.3g at the start, "
            "skin included; pair cutoff %s at the end), the run holds %.1f ghosts per atom and "
            "spends %.0f %% of its loop time in list builds (LAMMPS bins and scans every "
            "particle's neighbours within the one cutoff)"
            % (fmt_rate(slow.run.particle_steps_per_s), fmt_num(slow.spacing), fmt_rate(typical),
               slow.run.cutoff,
               "%.3g" % slow.run.reach_cutoff if slow.run.reach_cutoff else "-",
               slow.run.ghosts_per_atom, slow.run.pct("Neigh")))
    twins = [p for p in points if p.spacing == slow.spacing and p.method != "muscl"
             and METHOD[p.method].riemann and p.run.reach_cutoff]
    if twins:
        text += "; at the same spacing " + ", ".join(
            "%s ends at a pair cutoff of %.3g with %.1f ghosts per atom and %.0f %% in list builds"
            % (METHOD[p.method].label, p.run.reach_cutoff, p.run.ghosts_per_atom,
               p.run.pct("Neigh")) for p in twins)
    return text + "."


def pareto_analysis(points):
    """The target: sph/idealgas's L1 / sph/riemann's L1 >= TARGET_ERROR_RATIO at equal loop
    time. A variant meets it when the ratio reaches the target at every one of its spacings
    inside sph/idealgas's time range; the target is met when the default (method muscl)
    meets it, the other variants are reported beside it.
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
    # the target is the default's (the issue: "tools/bench ... run the new default"); the
    # other variants are reported beside it
    met = comparable["muscl"]["met"] if "muscl" in comparable else None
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
    dat = st.exact_solution_dat(lammps_source)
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
        % (st.LAMMPS_INPUT, st.TEND, ", ".join(fmt_num(s) for s in spacings), PARETO_ROWS,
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
        "growth %s`, mass = rho s^2, specific e = 2.5, `neighbor 0.3s bin`, cutoff and adaptive "
        "time step set by the styles. Variants: %s. Each must reach t = %g: the free ends "
        "expand into vacuum and their particles grow (more the finer the lattice); the pair "
        "style enlarges the reach of LAMMPS's ghosts and neighbour bins within the run "
        "whenever the largest particle may outgrow it, to G times its diameter (the list "
        "cutoff below is the first, 2 eta G s + skin). The reach adds no pairs: the list is "
        "size-based, each pair listed by its own particles' supports."
        % (fmt_num(PARETO_GROWTH),
           "; ".join("%s (%s)" % (m.label, " ".join("`-var %s %s`" % v for v in m.variables)
                                   or "the defaults") for m in METHODS if m.riemann),
           st.TEND))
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
        % (", ".join("%s at s = %s" % (fmt_num(st.jump(s)), fmt_num(s)) for s in spacings),
           ", ".join("%.4f at s = %s" % (st.reference_offset_floor(s, dat), fmt_num(s))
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
                         "%.3g" % r.cutoff,
                         "%.3g" % r.reach_cutoff if r.reach_cutoff is not None else "-",
                         "%.2f" % r.ghosts_per_atom, "%.1f" % r.pct("Neigh"),
                         "%.1f" % r.pairs_per_atom,
                         " / ".join("%.4g" % x for x in r.loop_times), "%.4g" % r.loop_time,
                         fmt_rate(r.particle_steps_per_s), "%.4f" % p.l1, "%.4f" % p.l1_dat]
                        + load_cells(r))
    out.append(md_table(["method", "s", "particles", "steps", "growth", "list cutoff",
                         "final pair cutoff", "ghosts/atom", "% Neigh", "pairs/atom",
                         "loop times (s)", "min loop time (s)", "particle-steps/s", "L1 rho",
                         "L1 rho vs exact_solution.dat"] + LOAD_HEADER, rows))
    out.append("")
    out.append("'final pair cutoff' is the pair cutoff after the last resize of the reach within "
               "the run (the pair style's log line; '-': none), 'ghosts/atom' LAMMPS's `Nghost` "
               "over the atoms at the end, '% Neigh' the share of the loop time in neighbour "
               "list builds. " + reach_cost_text(points))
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
               "the regions on both of its sides):" % (fmt_num(finest), st.TEND))
    out.append("")
    rows = []
    for method in METHODS:
        p = by.get((method.key, finest))
        if p is None:
            continue
        top = max(st.REGIONS, key=lambda name: p.regions[name])
        rows.append([method.label, "%.4f" % p.l1]
                    + ["%.4f" % p.regions[name] for name in st.REGIONS]
                    + ["%s (%.0f%%)" % (top, 100.0 * p.regions[top] / p.l1)])
    out.append(md_table(["method", "L1 rho"] + list(st.REGIONS) + ["largest part"], rows))
    out.append("")
    edges, waves = st.wave_edges(1.0)
    out.append("The density of the two plateaus (star states) against the exact rho*_L = %.4f "
               "(between the rarefaction tail and the contact) and rho*_R = %.4f (between the "
               "contact and the shock): the mean over the particles more than %g from either "
               "end, as the deviation from exact, left / right, in %%:"
               % (waves["rho_star_l"], waves["rho_star_r"], st.PLATEAU_MARGIN))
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
               "particles each (the regions table) and the cost of the large neighbour reach "
               "(bins and ghosts) that the free ends, expanding into vacuum, force on every "
               "particle as they grow."
               % (kernel_moments.gradient_moment(1.67, 1.0),
                  kernel_moments.gradient_moment(1.67, 1.5),
                  METHOD[fastest].label if fastest else "-",
                  riemann_orders.get(fastest, float("nan"))))
    out.append("")
    out.append("*%s*" % stamp_md)
    out.append("")
    return out, met, text
