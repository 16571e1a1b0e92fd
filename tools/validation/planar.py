"""Section 18: planar strong shocks on 2D and 3D lattices (examples/planar-shock): the summed
density the default reads in a planar shock's wake, held to x by fix setforce (LAMMPS's
shock2d tube) or free, against the density the particles' spacing gives there, and the
analysis of tools/planar_compression.py."""

import json
import re

import exact_riemann
import planar_compression
import planar_report
from riemann_sph_tools import dumps
from validation.common import run_loops, save_figure

CASES = (("noh", "Noh: cold gas at u = +1 | -1, gamma 5/3, t = 30 (compression 4)"),
         ("toro3", "Toro's test 3 scaled: p 1 | 1e-5, rho 1 | 1, gamma 1.4, t = 60 "
                   "(compression 6)"))
LATTICES = ("sq", "hex", "sc", "fcc")
HOLDS = ("yes", "no")
ANALYSED = (1.58, 3.0, 4.0, 6.0)


def run_case(tmp, case, lattice, hold):
    """One run: (its report as a dict, or None with the error line, the dump path)."""
    out = tmp / ("planar_%s_%s_%s" % (case, lattice, hold))
    done, loop, steps = run_loops("planar-shock/in.planar", case=case, lattice=lattice,
                                  hold=hold, out=out)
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
        for hold, style in (("yes", "."), ("no", "x")):
            path = profiles.get((case, hold))
            if path is None:
                continue
            _, _, cols = dumps.read_last_snapshot(path)
            ax.plot(cols["x"], cols["c_state[1]"], style, ms=3,
                    label="sq, %s" % ("held by setforce" if hold == "yes" else "free"))
        left, right = planar_report.CASES[case]
        ax.axhline(exact_riemann.wave_pattern(left, right)["rho_star_r"], color="k", lw=0.8,
                   ls="--", label="exact shocked density")
        ax.set_xlabel("x")
        ax.set_ylabel("summed density")
        ax.set_title(case)
        ax.legend(fontsize=8)
    axes[0].set_xlim(-15, 15)
    axes[1].set_xlim(25, 55)
    return save_figure(fig, "planar_shock.png")


def span(results, case, lattices, hold, key="plateau_summed"):
    """'a-b %' (or 'a %'): the range of (KEY - 1) in per cent over LATTICES' runs."""
    values = sorted(100.0 * (results[(case, l, hold)][key] - 1.0) for l in lattices
                    if results.get((case, l, hold)))
    if not values:
        return "-"
    lo, hi = values[0], values[-1]
    return "%+.0f %%" % lo if abs(hi - lo) < 0.5 else "%+.0f to %+.0f %%" % (lo, hi)


def kept_planes(results):
    """', and the 3D lattices keep their planes when free (free and held agree to 1e-3)' where
    they do, else ''."""
    same = [abs(results[(c, l, "no")]["plateau_summed"] - results[(c, l, "yes")]["plateau_summed"])
            < 1.0e-3 for c, _ in CASES for l in ("sc", "fcc")
            if results.get((c, l, "no")) and results.get((c, l, "yes"))]
    if same and all(same):
        return "; the 3D lattices keep their planes when free (free and held agree to 1e-3)"
    return ""


def section(tmp):
    rows, profiles, results, stops = [], {}, {}, []
    for case, _ in CASES:
        for lattice in LATTICES:
            for hold in HOLDS:
                report, where, steps = run_case(tmp, case, lattice, hold)
                results[(case, lattice, hold)] = report
                if report is None:
                    stops.append("%s on %s (hold %s) at step %d" % (case, lattice, hold, steps))
                    rows.append("| %s | %s | %s | stopped at step %d: %s | | | | |"
                                % (case, lattice, hold, steps, where.replace("|", "/")[:160]))
                    continue
                if lattice == "sq":
                    profiles[(case, hold)] = where
                rows.append("| %s | %s | %s | %.4f | %.4f | %.4f | %+.2f | %.3g |" % (
                    case, lattice, hold, report["plateau_summed"], report["plateau_scatter"],
                    report["plateau_spacing"], report["shock_offset"], report["loop"]))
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
    scatter_free = sorted(r["plateau_scatter"] for (c, l, h), r in results.items()
                          if r and h == "no" and l in ("sq", "hex"))
    lines = ["## 18. Planar strong shocks on 2D and 3D lattices (`examples/planar-shock`)", "",
             "A planar shock of compression c leaves a lattice squeezed along x only: spacing "
             "1/c along the flow, the rows (2D) or planes (3D) across it where they were. The "
             "summed density (method muscl, the defaults) uses h = eta D with D = (m/rho)^(1/d) "
             "(B.1), which shrinks as c^(-1/d), while the rows across do not come closer: past "
             "c ~ 3 on the 2D lattices the support 2h stops reaching the next row, and the sum "
             "reads the particle's own row as if it filled the plane, whose fixed point with "
             "the diameter lies far above c (doc/theory.md section 15, 'Planar compression'). "
             "The cases: " + "; ".join("`%s`: %s" % c for c in CASES) + ", on the lattices sq, "
             "hex (2D, kernel (47) at eta 1.2) and sc, fcc (3D, Wendland C2 at eta 1.4), "
             "periodic 4 cells across, density 1 (spacing ~1), each held to x by `fix setforce "
             "NULL 0 0` (hold yes: LAMMPS's shock2d tube) or free (hold no). Measured by "
             "`tools/planar_report.py` on the shocked plateau more than 2 from its ends: the "
             "mean summed density over the exact one and its scatter (both over the exact "
             "density), the density the particles' spacing gives there (their count per unit "
             "length and cross section, times m) over the exact one, and the shock's position "
             "against the exact one in initial column spacings.", "",
             "| case | lattice | hold | summed / exact | scatter | spacing / exact | shock offset "
             "(columns) | loop s |",
             "|---|---|---|---|---|---|---|---|"] + rows + ["",
             "![planar shocks](%s)" % ("figures/" + figure.name), "",
             "The particles' spacing carries the exact compression (the spacing column: within "
             "%.1f %% of it in every run, the shock within %.2f columns of its place): SPH moves "
             "the mass with the particles, and the Rankine-Hugoniot jump comes out right. What "
             "is off is the sum that reads it. Held in rows, the 2D lattices read %s at "
             "compression 4 (noh) and %s at 6 (toro3), the 3D ones %s and %s. Free 2D "
             "particles leave their squeezed rows in the wake, and the mean comes to %s (noh) "
             "and %s (toro3), with a scatter of %.0f-%.0f %%%s. The wake's pressure is that of the summed density, so the "
             "bias is a pressure error too." % (
                 100.0 * spacing[-1], offsets[-1],
                 span(results, "noh", ("sq", "hex"), "yes"),
                 span(results, "toro3", ("sq", "hex"), "yes"),
                 span(results, "noh", ("sc", "fcc"), "yes"),
                 span(results, "toro3", ("sc", "fcc"), "yes"),
                 span(results, "noh", ("sq", "hex"), "no"),
                 span(results, "toro3", ("sq", "hex"), "no"),
                 100.0 * scatter_free[0], 100.0 * scatter_free[-1], kept_planes(results))]
    if stops:
        lines += ["", "Stopped (the error in the table): %s." % "; ".join(stops)]
    lines += ["",
              "The fixed point of the sum on the lattice alone (`tools/planar_compression.py`: "
              "the summed density over the true one; in brackets the eigenvalue ratio of the "
              "kernel-weighted second moment of the neighbours' offsets, 1 for a support that "
              "samples every direction alike, and the factor on h that brings the sum within "
              "1 %) matches the runs held in rows:", "",
              "| lattice | kernel, eta | " + " | ".join("c = %g" % c for c in ANALYSED) + " |",
              "|---|---|" + "---|" * len(ANALYSED)] + analysis + ["",
              "What would remove it: a smoothing length that follows the sparsest spacing, not "
              "the mean one (h larger by the factor in brackets where the moment ratio falls), "
              "i.e. a per-particle state (as ASPH's smoothing tensors: Owen et al., ApJS 116 "
              "(1998) 155) carried with the particle through exchange, restart and data files. "
              "Not built yet; with the defaults, run quasi-1D tubes of strong shocks as one row "
              "with `kernel 1d` (examples/sod, examples/noh), where there are no rows across.",
              "",
              "Regenerate: `tools/validate --only planar` (one case: `tools/lmp -in "
              "examples/planar-shock/in.planar -var case noh -var lattice sq`).", ""]
    return lines
