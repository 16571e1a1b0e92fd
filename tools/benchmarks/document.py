"""doc/performance.md: the summary, the setup, the sections in order, the targets and the
LAMMPS command lines of the fastest runs."""

import dataclasses
import os
import shlex
from pathlib import Path

from riemann_sph_tools import REPO, shock_tube as st
from riemann_sph_tools.markdown import md_table
from benchmarks.bar import bar_section
from benchmarks.liquid import LABEL as LIQUID_LABEL, liquid_section
from benchmarks.boxes import scenes_section
from benchmarks.common import (BACKGROUND_LIMIT, SCENES, TARGET_ERROR_RATIO, TARGET_IDEALGAS_RATIO,
                               TARGET_SPECIALISATION, TARGET_SPEEDUP, fmt_num, fmt_rate, verdict)
from benchmarks.flop_count import flops_section
from benchmarks.gasbox import section as gasbox_section, speedup_analysis
from benchmarks.openmp import openmp_lines
from benchmarks.pareto import METHOD, METHODS, PARETO_ROWS, orders, pareto_analysis, pareto_section
from benchmarks.shock import section as shock_section, shock_analysis
from benchmarks.sod import section as sod_section
from benchmarks.specialisation import (GAS_ONLY_DEFINE, VariantBuild, variant_analysis,
                                       variant_section)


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
    liquid: list = dataclasses.field(default_factory=list)    # section 10: LiquidPoint

    def runs(self):
        rs = [r for scene in self.scenes.values() for r in scene.values()]
        rs += list((self.openmp or {}).values())
        rs += [r for v in self.variants for r in (v.full, v.gas)]
        rs += [p.run for p in self.bar]
        rs += [p.run for p in self.liquid]
        return rs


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


def write_document(prov, gas, sod, idealgas, riemann, points, skipped, figures, doc_path,
                   workdir, lammps_source, extra):
    """Writes DOC_PATH from the measurements of every section: the summary, the setup, the
    sections' own lines in order, the targets and the command lines of the fastest runs."""
    mode = prov.mode
    stamp_md = ("Machine: %s, %d cores, %.0f GB. LAMMPS %s. Measured %s. Regenerate: `%s`."
                % (prov.cpu, prov.cores, prov.mem_gb, prov.version, prov.date, prov.command))
    scene_lines, scene_n = scenes_section(gas, extra.scenes, mode, figures["scenes"], stamp_md)
    d_met, d_text = variant_analysis(extra.variants)
    variant_lines = variant_section(extra, mode, stamp_md)
    flop_lines, fractions = flops_section(extra, gas, extra.scenes, stamp_md)
    bar_lines, bar_result = bar_section(extra.bar, figures["bar"], stamp_md, mode)
    liquid_lines, liquid_ratios = liquid_section(extra.liquid, figures["liquid"], stamp_md)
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
                      "met" if a_met else "missed", st.TEND,
                      a_tts if a_tts >= 1 else 1 / a_tts, "less" if a_tts >= 1 else "more",
                      riemann.steps, idealgas.steps))
    c_verdicts = pareto_analysis(points)[1]
    c_best = [v["best"] for v in c_verdicts.values() if v is not None]
    c_default = c_verdicts.get("muscl")
    if c_best:
        pb, rb = max(c_best, key=lambda pr: pr[1])
        default_text = ("the default's lowest %.2f at s = %s, target >= %.0f: %s"
                        % (c_default["worst"][1], fmt_num(c_default["worst"][0].spacing),
                           TARGET_ERROR_RATIO, "met" if c_met else "missed")
                        if c_default else "the default not comparable")
        summary.append("Error against cost on that case (lattice spacing s = %s, %d rows): at "
                       "equal wall time the best ratio of sph/idealgas's L1 density error to "
                       "sph/riemann's is %.2f (%s at s = %s; %s)%s."
                       % (", ".join(fmt_num(s) for s in mode.pareto_spacings), PARETO_ROWS,
                          rb, METHOD[pb.method].label, fmt_num(pb.spacing), default_text,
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
            summary.append("On an elastic bar (%d particles, each style's default kernel: "
                           "sph/riemann's holds %.1fx smd/ulsph's neighbours) "
                           "sph/riemann runs at %.2fx the particle-steps/s of LAMMPS's "
                           "smd/ulsph, reaches the end time in %.2fx %s loop time, with %.2fx "
                           "the L1 stress error of smd/ulsph."
                           % (a.run.atoms, a.neighbours / b.neighbours,
                              a.run.particle_steps_per_s
                              / b.run.particle_steps_per_s,
                              max(b.run.loop_time / a.run.loop_time,
                                  a.run.loop_time / b.run.loop_time),
                              "less" if b.run.loop_time >= a.run.loop_time else "more",
                              a.l1 / b.l1))

    if liquid_ratios:
        def span(rs):
            lo, hi = min(r for _, r in rs), max(r for _, r in rs)
            return "%.3gx" % lo if "%.3g" % lo == "%.3g" % hi else "%.3g-%.3gx" % (lo, hi)

        parts = ["%s with %s" % (span(rs), LIQUID_LABEL[style].split(" ", 1)[1])
                 for style, rs in liquid_ratios.items() if rs]
        if parts:
            summary.append("On a standing sound wave in water (section 10), at equal wall "
                           "time LAMMPS's sph/taitwater's L1 error is %s of sph/riemann's "
                           "(below 1: sph/taitwater is the more accurate there)."
                           % " and ".join(parts))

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

    out.extend(gasbox_section(gas, skipped, figures, mode, stamp_md))
    out.extend(sod_section(sod, stamp_md))
    out.extend(shock_section(idealgas, riemann, figures["shock"], stamp_md))

    out.extend(pareto_lines)
    out.extend(scene_lines)
    out.extend(variant_lines)
    out.extend(flop_lines)
    out.extend(bar_lines)
    omp_lines, e_text, _ = openmp_lines(extra.openmp, gas, stamp_md)
    out.extend(omp_lines)
    out.extend(liquid_lines)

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
              + [p.run for p in sorted(extra.bar, key=lambda p: (p.n, p.style))]
              + [p.run for p in sorted(extra.liquid, key=lambda p: (p.n, p.style))])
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
