"""Section 18: planar strong shocks on 2D and 3D lattices (examples/planar-shock): the summed
density in a planar shock's wake, held to x by fix setforce (LAMMPS's shock2d tube) or free,
against the density the particles' spacing gives there, with `spacing mean` and with
`spacing sparsest` (core/kernel_sampling.h, the 2D default); the analysis of
tools/planar_compression.py; what the option costs on LAMMPS's shock2d tube and does to the
Sedov blasts of section 16."""

import json
import os
import re

import exact_riemann
import planar_compression
import planar_report
from riemann_sph_tools import REPO, dumps, shock_tube
from validation import sedov
from validation.common import run_loops, save_figure

CASES = (("noh", "Noh: cold gas at u = +1 | -1, gamma 5/3, t = 30 (compression 4)"),
         ("toro3", "Toro's test 3 scaled: p 1 | 1e-5, rho 1 | 1, gamma 1.4, t = 60 "
                   "(compression 6)"))
LATTICES = ("sq", "hex", "sc", "fcc")
HOLDS = ("yes", "no")
VARIANTS = (("spacing mean", "spacing mean"), ("spacing sparsest", "spacing sparsest"))
ANALYSED = (0.25, 1.58, 3.0, 4.0, 6.0)    # 0.25: a 4x stretch along x


class KernelRule:
    """The constant of core/kernel_sampling.h's rule that the text quotes, read from it."""
    ratio_low = float(re.search(r"double ratio_low = ([0-9.]+);",
                                (REPO / "src/core/kernel_sampling.h").read_text()).group(1))


def run_case(tmp, case, lattice, hold, extra):
    """One run: (its report as a dict, or None with the error line, the dump path or the
    step it stopped at)."""
    out = tmp / ("planar_%s_%s_%s_%s" % (case, lattice, hold, extra.replace(" ", "_")))
    done, loop, steps = run_loops("planar-shock/in.planar", case=case, lattice=lattice,
                                  hold=hold, out=out, extra=extra)
    tag = "%s_%s_hold%s" % (case, lattice, hold)
    path = out / ("planar_%s.json" % tag)
    if done.returncode != 0 or not path.exists():
        error = next((l for l in done.stdout.splitlines() if l.startswith("ERROR")), "failed")
        at = re.search(r" at step (\d+)", error)
        return None, error, int(at.group(1)) if at else steps
    report = json.loads(path.read_text())
    report["loop"], report["steps"] = loop, steps
    return report, out / ("planar_%s.dump" % tag), steps


def plot(profiles):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for ax, case in zip(axes, ("noh", "toro3")):
        for (label, style) in (("spacing mean, held by setforce", "."),
                               ("spacing mean, free", "x"), ("spacing sparsest, held", "+")):
            path = profiles.get((case, label))
            if path is None:
                continue
            _, _, cols = dumps.read_last_snapshot(path)
            ax.plot(cols["x"], cols["c_state[1]"], style, ms=3, label="sq, " + label)
        left, right = planar_report.CASES[case]
        ax.axhline(exact_riemann.wave_pattern(left, right)["rho_star_r"], color="k", lw=0.8,
                   ls="--", label="exact shocked density")
        ax.set_xlabel("x")
        ax.set_ylabel("summed density")
        ax.set_title(case)
        ax.legend(fontsize=7)
    axes[0].set_xlim(-15, 15)
    axes[1].set_xlim(25, 55)
    return save_figure(fig, "planar_shock.png")


def span(results, case, lattices, hold, variant="spacing mean", key="plateau_summed"):
    """'a to b %' (or 'a %'): the range of (KEY - 1) in per cent over LATTICES' runs."""
    values = sorted(100.0 * (results[(case, l, hold, variant)][key] - 1.0) for l in lattices
                    if results.get((case, l, hold, variant)))
    if not values:
        return "-"
    lo, hi = values[0], values[-1]
    return "%+.0f %%" % lo if abs(hi - lo) < 0.5 else "%+.0f to %+.0f %%" % (lo, hi)


def kept_planes(results):
    """', and the 3D lattices keep their planes when free (free and held agree to 1e-3)' where
    they do, else ''."""
    same = [abs(results[(c, l, "no", "spacing mean")]["plateau_summed"]
                - results[(c, l, "yes", "spacing mean")]["plateau_summed"]) < 1.0e-3
            for c, _ in CASES for l in ("sc", "fcc")
            if results.get((c, l, "no", "spacing mean")) and results.get((c, l, "yes", "spacing mean"))]
    if same and all(same):
        return "; the 3D lattices keep their planes when free (free and held agree to 1e-3)"
    return ""


def shock2d_cost(tmp):
    """LAMMPS's shock2d tube at s = 1 with spacing mean and with spacing sparsest: (label,
    L1 rho / 0.75 with the lattice's jump, loop time) each."""
    source = os.environ["LAMMPS_SOURCE_DIR"]
    dat = shock_tube.exact_solution_dat(source)
    rows = []
    for label, extra in VARIANTS:
        out = tmp / ("shock2d_%s" % label.replace(" ", "_"))
        out.mkdir(parents=True, exist_ok=True)
        r, (x, rho) = shock_tube.run_riemann(out, source, extra=extra)
        rows.append((label, shock_tube.l1(x, rho, 1.0, dat)[0], r["loop_time"]))
    return rows


def sedov_rows(tmp):
    """The Sedov blasts of section 16 (2D hex n = 101, 3D fcc n = 31) with spacing mean and
    with spacing sparsest: table rows."""
    rows = []
    for dim, n, lattice in ((2, 101, "hex"), (3, 31, "fcc")):
        for label, extra in VARIANTS:
            r = sedov.run(tmp, dim, n, lattice, "default", extra)
            if "error" in r:
                rows.append("| %dD %s n = %d | %s | stopped: %s | | | | |"
                            % (dim, lattice, n, label, r["error"].replace("|", "/")[:120]))
                continue
            rows.append("| %dD %s n = %d | %s | %.3f | %.3f | %.4f / %.4f | %.3g |" % (
                dim, lattice, n, label, r["density_l1"], r["particle_peak_density"],
                r["row_shock_radius"], r["between_shock_radius"], r["loop"]))
    return rows


def section(tmp):
    rows, profiles, results, stops = [], {}, {}, []
    for case, _ in CASES:
        for lattice in LATTICES:
            for hold in HOLDS:
                for variant, extra in VARIANTS:
                    report, where, steps = run_case(tmp, case, lattice, hold, extra)
                    results[(case, lattice, hold, variant)] = report
                    label = (case, lattice, hold, variant)
                    if report is None:
                        stops.append("%s on %s (hold %s, %s) at step %d" % (label + (steps,)))
                        rows.append("| %s | %s | %s | %s | stopped at step %d: %s | | | | |"
                                    % (label + (steps, where.replace("|", "/")[:160])))
                        continue
                    if lattice == "sq" and (variant == "spacing mean" or hold == "yes"):
                        profiles[(case, "%s, %s" % (variant, "held by setforce"
                                                    if variant == "spacing mean" and hold == "yes"
                                                    else "held" if hold == "yes" else "free"))
                                 ] = where
                    rows.append("| %s | %s | %s | %s | %.4f | %.4f | %.4f | %+.2f | %.3g |" % (
                        label + (report["plateau_summed"], report["plateau_scatter"],
                                 report["plateau_spacing"], report["shock_offset"],
                                 report["loop"])))
    figure = plot(profiles)
    analysis = []
    for lattice in LATTICES:
        shape, eta = planar_compression.DEFAULTS[planar_compression.LATTICES[lattice]]
        cells = []
        for c in ANALYSED:
            bias, ratio = planar_compression.summed_density(lattice, c)
            cells.append("%.4f (%.2f; %.2f)" % (bias, ratio,
                                                planar_compression.needed_factor(lattice, c)))
        analysis.append("| %s | %s %g | %s |" % (lattice, shape, eta, " | ".join(cells)))
    done = [r for r in results.values() if r]
    spacing = sorted(abs(r["plateau_spacing"] - 1.0) for r in done)
    offsets = sorted(abs(r["shock_offset"]) for r in done)
    scatter_free = sorted(r["plateau_scatter"] for (c, l, h, v), r in results.items()
                          if r and h == "no" and l in ("sq", "hex") and v == "spacing mean")
    cost = shock2d_cost(tmp)
    blasts = sedov_rows(tmp)
    lines = ["## 18. Planar strong shocks on 2D and 3D lattices (`examples/planar-shock`)", "",
             "A planar shock of compression c leaves a lattice squeezed along x only: spacing "
             "1/c along the flow, the rows (2D) or planes (3D) across it where they were. The "
             "summed density (method muscl) with `spacing mean` uses h = eta D with D = (m/rho)^(1/d) "
             "(B.1), which shrinks as c^(-1/d), while the rows across do not come closer: past "
             "c ~ 3 on the 2D lattices the support 2h stops reaching the next row, and the sum "
             "reads the particle's own row as if it filled the plane, whose fixed point with "
             "the diameter lies far above c (doc/theory.md section 15, 'Planar compression'). "
             "The cases: " + "; ".join("`%s`: %s" % c for c in CASES) + ", on the lattices sq, "
             "hex (2D, kernel (47) at eta 1.2) and sc, fcc (3D, Wendland C2 at eta 1.4), "
             "periodic 4 cells across, density 1 (spacing ~1), each held to x by `fix setforce "
             "NULL 0 0` (hold yes: LAMMPS's shock2d tube) or free (hold no), with `spacing mean` "
             "and with `spacing sparsest` (core/kernel_sampling.h: each particle's kernel "
             "diameter a D grows where the eigenvalue ratio of its neighbours' second moment "
             "falls below 0.7, away from free surfaces). Measured by `tools/planar_report.py` "
             "on the shocked plateau more than 2 from its ends: the mean summed density over "
             "the exact one and its scatter (over the exact density), the density the "
             "particles' spacing gives there (their count per unit length and cross section, "
             "times m) over the exact one, and the shock's position against the exact one in "
             "initial column spacings.", "",
             "| case | lattice | hold | pair keywords | summed / exact | scatter | spacing / "
             "exact | shock offset (columns) | loop s |",
             "|---|---|---|---|---|---|---|---|---|"] + rows + ["",
             "![planar shocks](%s)" % ("figures/" + figure.name), "",
             "The particles' spacing carries the exact compression (the spacing column: within "
             "%.1f %% of it in every run, the shock within %.2f columns of its place): SPH moves "
             "the mass with the particles, and the Rankine-Hugoniot jump comes out right. What "
             "is off with `spacing mean` is the sum that reads it. Held in rows, the 2D lattices "
             "read %s at compression 4 (noh) and %s at 6 (toro3), the 3D ones %s and %s. Free "
             "2D particles leave their squeezed rows in the wake, and the mean comes to %s "
             "(noh) and %s (toro3), with a scatter of %.0f-%.0f %%%s. The wake's pressure is "
             "that of the summed density, so the bias is a pressure error too." % (
                 100.0 * spacing[-1], offsets[-1],
                 span(results, "noh", ("sq", "hex"), "yes"),
                 span(results, "toro3", ("sq", "hex"), "yes"),
                 span(results, "noh", ("sc", "fcc"), "yes"),
                 span(results, "toro3", ("sc", "fcc"), "yes"),
                 span(results, "noh", ("sq", "hex"), "no"),
                 span(results, "toro3", ("sq", "hex"), "no"),
                 100.0 * scatter_free[0], 100.0 * scatter_free[-1], kept_planes(results)), "",
             "With `spacing sparsest` the 2D lattices read %s (noh) and %s (toro3), held or "
             "free, and the 3D ones %s and %s: the simple cubic lattice's moment ratio at "
             "compression 4 is %.2f, above the rule's %.1f, so it keeps %s there."
             % (span(results, "noh", ("sq", "hex"), "yes", "spacing sparsest"),
                span(results, "toro3", ("sq", "hex"), "yes", "spacing sparsest"),
                span(results, "noh", ("sc", "fcc"), "yes", "spacing sparsest"),
                span(results, "toro3", ("sc", "fcc"), "yes", "spacing sparsest"),
                planar_compression.summed_density("sc", 4.0)[1], KernelRule.ratio_low,
                span(results, "noh", ("sc",), "yes", "spacing sparsest"))]
    if stops:
        lines += ["", "Stopped (the error in the table): %s." % "; ".join(stops)]
    lines += ["",
              "The default: `spacing sparsest` with the 2D kernel, `spacing mean` with the 3D "
              "one. No kernel passes the largest "
              "particle's D: on LAMMPS's shock2d tube (s = 1, in.shock2d) the free ends "
              "expanding into vacuum stretch the rows along x, which reads the bias of a "
              "compression across (c = 0.25 and 4 in the lattice table below), and the one "
              "reach of bins and ghosts, which follows the largest kernel, would cost every "
              "particle. L1(rho)/0.75 and loop time:", "",
              "| pair keywords | L1 rho / 0.75 | loop s |", "|---|---|---|"] + [
              "| %s | %.5f | %.3f |" % row for row in cost] + ["",
              "And on the Sedov blasts of section 16 (`examples/sedov`, the measures of "
              "`tools/sedov_report.py`: the density L1 inside 1.1 R, the densest particle "
              "over the exact peak 4, the front radius along the lattice's rows and between "
              "them over R): in 2D the option takes away the spikes of the rows through the "
              "origin, whose particles a radial compression squeezes as a planar one does; in "
              "3D, where the fcc lattice's bias is small, it widens the kernels of the few "
              "particles across the shell instead:", "",
              "| blast | pair keywords | L1 rho | densest / 4 | front (rows / between) / R | "
              "loop s |", "|---|---|---|---|---|---|"] + blasts + ["",
              "The fixed point of the sum on the lattice alone (`tools/planar_compression.py`: "
              "the summed density over the true one; in brackets the eigenvalue ratio of the "
              "kernel-weighted second moment of the neighbours' offsets, 1 for a support that "
              "samples every direction alike, and the factor on h that brings the sum within "
              "1 %; c < 1 a stretch along x) matches the runs held in rows with `spacing mean`:", "",
              "| lattice | kernel, eta | " + " | ".join("c = %g" % c for c in ANALYSED) + " |",
              "|---|---|" + "---|" * len(ANALYSED)] + analysis + ["",
              "Regenerate: `tools/validate --only planar` (one case: `tools/lmp -in "
              "examples/planar-shock/in.planar -var case noh -var lattice sq -var extra "
              "\"spacing sparsest\"`).", ""]
    return lines
