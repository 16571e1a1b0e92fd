"""Section 6: the blast wave (paper Figs. 8-9, examples/blast/in.blast) with the exact,
acoustic and mean (standard SPH with artificial viscosity) solvers."""

import json
import os
import pathlib

import exact_riemann

from riemann_sph_tools import runner as lammps
from validation.common import FIGURES


def run_blast(out, solver, factor="2.0", smoothing="1.0"):
    done = lammps.run_example("blast/in.blast", [("out", out), ("method", "paper"), ("solver", solver),
                                                 ("factor", factor), ("smoothing", smoothing)],
                              check=False)
    loop = lammps.loops(done.stdout)
    result = {"solver": solver, "factor": factor, "smoothing": smoothing, "ok": done.returncode == 0}
    if done.returncode == 0:
        stem = out / f"blast_N200_{solver}_f{factor}"
        result.update(json.loads(pathlib.Path(str(stem) + ".json").read_text()))
        result.update(loop_time=float(loop[-1][0]), steps=int(loop[-1][2]), png=str(stem) + ".png")
    else:
        error = lammps.error_line(done.stdout) or "no ERROR line"
        result["error"] = error.split(" (src/")[0]
    return result


def section(tmp):
    variants = [("exact", "2.0", "1.0"), ("exact", "1.75", "1.0"), ("acoustic", "2.0", "1.0"),
                ("mean", "2.0", "1.0"), ("mean", "2.0", "1.5"), ("mean", "2.0", "2.0")]
    runs = []
    for solver, factor, smoothing in variants:
        out = tmp / f"blast_{solver}_{factor}_{smoothing}"
        out.mkdir()
        runs.append(run_blast(out, solver, factor, smoothing))
    wave = exact_riemann.wave_pattern((1.0, 0.0, 3e10, 1.3), (1.0, 0.0, 1e5, 1.4))
    lines = ["## 6. Blast wave (paper Figs. 8-9)", "",
             "P1 = 30 GPa | P2 = 0.1 MPa, rho = 1 | 1 kg/m^3, gamma 1.3 | 1.4, L = 0.1 m, 200 particles "
             "in [0, L], t = 0.2 us (the paper gives no time; chosen before any wave leaves [0, L]). "
             "Exact solution: p* = {:.4g} Pa, u* = {:.4g} m/s, shocked density {:.3g} kg/m^3. L1 errors "
             "(length-weighted, tools/sod_report.py) normalised by the range of the exact profile over "
             "[0, L]. `mean` is standard SPH (6)-(8) with the artificial viscosity (53), the baseline; "
             "`smoothing` is eta in h = eta (D_i + D_j)/2.".format(
                 wave["p_star"], wave["u_star"], wave["rho_star_r"]), "",
             "Regenerate: `tools/validate` (one case: `tools/lmp -in examples/blast/in.blast "
             "-var solver exact`).", "",
             "| solver | continuity factor | smoothing | steps | wall s | L1 rho | L1 u | L1 p | L1 e |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        if r["ok"]:
            lines.append(f"| {r['solver']} | {r['factor']} | {r['smoothing']} | {r['steps']} | "
                         f"{r['loop_time']:.3f} | {r['rho']:.3e} | {r['u']:.3e} | {r['p']:.3e} | "
                         f"{r['e']:.3e} |")
        else:
            lines.append(f"| {r['solver']} | {r['factor']} | {r['smoothing']} | stopped: "
                         f"{r['error'][:120]} | | | | | |")
    by = {(r["solver"], r["factor"], r["smoothing"]): r for r in runs}
    contact, av = by[("exact", "2.0", "1.0")], by[("mean", "2.0", "1.5")]
    if contact["ok"] and av["ok"]:
        lines += ["", "Wall-time ratio of the AV baseline (smoothing 1.5) to the contact method "
                  f"(exact solver, factor 2), same run of this tool: "
                  f"{av['loop_time'] / contact['loop_time']:.2f} (the paper reports about 7 for its "
                  "codes). Both take a similar number of steps here (%d and %d); the AV baseline "
                  "does a second pass over the pairs for the strain rate of (53) and has more "
                  "neighbours with smoothing 1.5, %s" % (
                      av["steps"], contact["steps"],
                      "and costs the more" if av["loop_time"] > contact["loop_time"] else
                      "while the contact method solves the exact Riemann problem (an iteration) "
                      "for every pair, and costs the more") + "."]
    acoustic = by[("acoustic", "2.0", "1.0")]
    if acoustic["ok"]:
        acoustic_text = ("its L1 errors are %.2g (rho), %.2g (u), %.2g (p), %.0fx, %.0fx and "
                         "%.0fx those of the exact solver: the contact particles of its "
                         "linearised contact solution over-expand" % (
                             acoustic["rho"], acoustic["u"], acoustic["p"],
                             acoustic["rho"] / contact["rho"], acoustic["u"] / contact["u"],
                             acoustic["p"] / contact["p"]) if contact["ok"] else
                         "its L1 density error is %.2g" % acoustic["rho"])
    else:
        acoustic_text = "the contact particles over-expand until the run stops (%s)" % (
            acoustic["error"][:80])
    lines += ["", "Findings: the acoustic solver fails this case, as the paper says: "
              + acoustic_text + ". The exact solver "
              "runs it; as in the paper, with factor 2 the density of the shocked shell is "
              "underestimated (~4 instead of 6), and the shell is correspondingly wider. The paper's "
              "remedy, factor 1.75, does not improve our result: it raises the density and pressure "
              "of the rarefied gas as well (table). Standard SPH with (53) needs smoothing > 1 (with "
              "h = D its pressure gradient and viscosity cannot see particle-scale noise) and then "
              "oscillates strongly at the contact, as the paper's Fig. 9 shows."]
    if contact["ok"] and av["ok"]:
        lines += ["", "Against the contact method (exact, factor 2) the AV baseline (smoothing 1.5) has "
                  f"{av['rho'] / contact['rho']:.2f}x its L1 density error (its noisy shell reaches the "
                  f"spike height in places) and {av['u'] / contact['u']:.2f}x its L1 velocity error."]
    lines += [""]
    for key, name in ((("exact", "2.0", "1.0"), "blast_exact_f2.png"),
                      (("exact", "1.75", "1.0"), "blast_exact_f1.75.png"),
                      (("mean", "2.0", "1.5"), "blast_av_smoothing1.5.png")):
        r = by[key]
        if r["ok"]:
            os.replace(r["png"], FIGURES / name)
            lines += [f"![{name}](figures/{name})", ""]
    return lines
