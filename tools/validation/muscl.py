"""Section 0: method muscl, the default for ideal gases, against the paper's scheme (method
paper) on the shock problems of the issue "Shocks that converge": the planar Noh problem,
Sod's problems, the blast shell, LAMMPS's shock2d, and the cost on the 3D gas box."""

import json
import os
import shutil

import numpy as np

import exact_riemann
from riemann_sph_tools import dumps, profile_errors, runner as lammps, shock_tube
from validation.common import FIGURES, variant_label

NOH_NS = (100, 200, 400, 800)
SOD_NS = (100, 200, 400, 800)
BLAST_LEFT = (1.0, 0.0, 3.0e10, 1.3)
BLAST_RIGHT = (1.0, 0.0, 1.0e5, 1.4)


def _run(example, variables, check=False):
    done = lammps.run_example(example, variables, check=check)
    loops = lammps.loops(done.stdout)
    return done, (loops[-1].time if loops else None)


# Noh variants: the default, the default with the corrected pair direction that method
# muscl used in 1D before (doc/theory.md section 15), the default with the paper's energy
# shares (16) (work contact, method muscl before 2026-12-21), the entropy-weighted volumes
# (volume entropy, core/volume_weights.h), the paper's scheme
NOH_VARIANTS = [("muscl", ""), ("muscl", "correction gradient"), ("muscl", "work contact"),
                ("muscl", "volume entropy"), ("paper", "")]
# Sod's problems: the default, the paper's energy shares, the entropy-weighted volumes, the
# paper's scheme
SOD_VARIANTS = [("muscl", ""), ("muscl", "work contact"), ("muscl", "volume entropy"),
                ("paper", "")]


def noh(tmp):
    rows = []
    for method, extra in NOH_VARIANTS:
        label = variant_label(method, extra)
        for n in NOH_NS if method == "muscl" else (100, 400):
            out = tmp / ("noh_%s_%d" % (label.replace(" ", "_"), n))
            done, loop = _run("noh/in.noh", [("N", n), ("method", method), ("extra", extra),
                                             ("out", out)])
            if done.returncode != 0:
                rows.append({"method": label, "n": n, "error": lammps.error_line(done.stdout)})
                continue
            m = json.loads((out / ("noh_N%d_%s.json" % (n, method))).read_text())
            m.update(method=label, n=n, loop=loop)
            rows.append(m)
            if n in (100, 400) and not extra:
                shutil.copy(out / ("noh_N%d_%s.png" % (n, method)),
                            FIGURES / ("noh_N%d_%s.png" % (n, method)))
    return rows


def sod(tmp):
    rows = []
    for case in ("paper", "sod"):
        for method, extra in SOD_VARIANTS:
            label = variant_label(method, extra)
            for n in SOD_NS:
                out = tmp / ("sod_%s_%s_%d" % (case, label.replace(" ", "_"), n))
                done, loop = _run("sod/in.sod", [("N", n), ("method", method), ("case", case),
                                                 ("extra", extra), ("out", out)])
                row = {"case": case, "method": label, "n": n, "loop": loop}
                if done.returncode != 0:
                    row["error"] = lammps.error_line(done.stdout)
                else:
                    stem = ("sod1978" if case == "sod" else "sod") + "_N%d_default_%s" % (
                        n, "muscl" if method == "muscl" else "contact")
                    row.update(json.loads((out / (stem + ".json")).read_text()))
                rows.append(row)
    return rows


def order(l1, ns):
    return float(-np.polyfit(np.log(ns), np.log(l1), 1)[0])


def blast(tmp):
    rows = []
    wave = exact_riemann.wave_pattern(BLAST_LEFT, BLAST_RIGHT)
    for method, solver, extra in (("muscl", "twoshock", ""), ("muscl", "exact", ""),
                                  ("muscl", "twoshock", "work contact"),
                                  ("muscl", "twoshock", "volume entropy"), ("paper", "exact", "")):
        label = variant_label(method, extra)
        out = tmp / ("blast_%s_%s" % (label.replace(" ", "_"), solver))
        done, loop = _run("blast/in.blast", [("N", 400), ("method", method), ("solver", solver),
                                             ("extra", extra), ("out", out)])
        row = {"method": label, "solver": solver, "loop": loop}
        if done.returncode != 0:
            row["error"] = lammps.error_line(done.stdout)
        else:
            stem = str(out / ("blast_N400_%s_f2.0" % solver))
            errors = json.loads(open(stem + ".json").read())
            _, _, c = dumps.read_last_snapshot(stem + ".dump")
            t = errors["t"]
            x, rho = c["x"], c["c_state[1]"]
            shell = (x > 0.05 + wave["u_star"] * t) & (x < 0.05 + wave["right"][1] * t)
            row.update(l1_rho=errors["rho"], median=float(np.median(rho[shell])),
                       peak=float(rho[(x > 0.05) & (x < 0.1)].max()))
        rows.append(row)
    return rows, wave["rho_star_r"]


def shock2d(tmp):
    source = os.environ["LAMMPS_SOURCE_DIR"]
    out = tmp / "shock2d_muscl"
    ideal, _ = shock_tube.run_idealgas(out, source)
    muscl, _ = shock_tube.run_riemann(out, source, method="muscl")
    contact, _ = shock_tube.run_riemann(tmp / "shock2d_work_contact", source, method="muscl",
                                        extra="work contact")
    entropy, _ = shock_tube.run_riemann(tmp / "shock2d_volume_entropy", source, method="muscl",
                                        extra="volume entropy")
    out2 = tmp / "shock2d_paper"
    paper, _ = shock_tube.run_riemann(out2, source, method="paper")
    return {"sph/idealgas": ideal, "method muscl": muscl, "method muscl work contact": contact,
            "method muscl volume entropy": entropy, "method paper": paper}


# LAMMPS's shock2d problem on a line stopped at these times (shock2d_line_in_time)
SHOCK2D_LINE_TIMES = (2.5, 5.0, 10.0, 20.0, 30.0)


def shock2d_line_in_time(tmp):
    """LAMMPS's shock2d problem on a line (examples/sod -var case shock2d, N = 100: spacing
    1, as shock2d at s = 1) stopped at SHOCK2D_LINE_TIMES: the integral over [0, 100] of
    |rho - rho_exact| (each particle weighted by its length along x), whole and by region
    of the exact solution. Up to t = 30 no wave of the periodic line's second jump enters
    [0, 100]."""
    left, right = shock_tube.LEFT, shock_tube.RIGHT
    waves = exact_riemann.wave_pattern(left, right)
    _, head, tail = waves["left"]
    _, shock, _ = waves["right"]
    rows = []
    for t_end in SHOCK2D_LINE_TIMES:
        out = tmp / ("shock2d_line_t%g" % t_end)
        _run("sod/in.sod", [("N", 100), ("case", "shock2d"), ("tend", t_end), ("out", out)],
             check=True)
        _, _, c = dumps.read_last_snapshot(out / "shock2d_N100_default_muscl.dump")
        x, rho = c["x"], c["c_state[1]"]
        weight = profile_errors.length_weights(x)
        inside = (x >= 0.0) & (x <= 100.0)
        error = np.abs(rho - exact_riemann.sample(x, t_end, 50.0, left, right)["rho"]) * weight
        edges = [50.0 + t_end * v for v in (head, tail, waves["u_star"], shock)]
        region = np.searchsorted(edges, x, side="right")
        rows.append({"t": t_end, "total": float(error[inside].sum()),
                     "parts": [float(error[inside & (region == k)].sum())
                               for k in range(len(shock_tube.REGIONS))]})
    return rows


def gasbox_cost(tmp):
    """Loop time of 100 steps of the 8000-particle gas box, each method, the same run."""
    rows = {}
    for method in ("muscl", "paper"):
        times = []
        for _ in range(3):
            done, loop = _run("gas-box/in.gasbox", [("n", 20), ("steps", 100), ("method", method)],
                              check=True)
            times.append(loop)
        rows[method] = min(times)
    return rows


def fmt(v, spec="%.4g"):
    return "-" if v is None else spec % v


def section(tmp):
    noh_rows = noh(tmp)
    sod_rows = sod(tmp)
    blast_rows, rho_shell = blast(tmp)
    s2d = shock2d(tmp)
    in_time = shock2d_line_in_time(tmp)
    cost = gasbox_cost(tmp)
    muscl_noh = [r for r in noh_rows if r["method"] == "muscl" and "l1_rho" in r]

    def sod_l1(case, label, n):
        return next((r["rho"] for r in sod_rows
                     if r["case"] == case and r["method"] == label and r["n"] == n
                     and "rho" in r), float("nan"))

    def blast_l1(label):
        return next((r["l1_rho"] for r in blast_rows
                     if r["method"] == label and r["solver"] == "twoshock" and "l1_rho" in r),
                    float("nan"))

    def noh_l1(label, n):
        return next((r["l1_rho"] for r in noh_rows
                     if r["method"] == label and r["n"] == n and "l1_rho" in r), float("nan"))
    lines = ["## 0. Method muscl (the default for ideal gases) against the paper's scheme", ""]
    # summary against the targets of the issue
    l1 = {r["n"]: r["l1_rho"] for r in muscl_noh}
    orders = {}
    for case in ("paper", "sod"):
        for method in [variant_label(m, e) for m, e in SOD_VARIANTS]:
            pts = [(r["n"], r["rho"]) for r in sod_rows
                   if r["case"] == case and r["method"] == method and "rho" in r]
            orders[(case, method)] = order([p[1] for p in pts], [p[0] for p in pts]) \
                if len(pts) >= 2 else None
    muscl_blast = next(r for r in blast_rows if r["method"] == "muscl" and "median" in r)
    s2d_l1 = s2d["method muscl"]["l1_rho_lattice"]
    lines += ["Targets (issue \"Shocks that converge\"), method muscl with the defaults:", "",
              "| target | measured | met |", "|---|---|---|",
              "| Noh L1 <= 0.035 at N = 100 | %s | %s |" % (fmt(l1.get(100)), "yes" if l1.get(100, 1) <= 0.035 else "no"),
              "| Noh L1 <= 0.013 at N = 400 | %s | %s |" % (fmt(l1.get(400)), "yes" if l1.get(400, 1) <= 0.013 else "no"),
              "| Noh order >= 0.7 (100 to 800) | %s | %s |" % (
                  fmt(order([l1[n] for n in sorted(l1)], sorted(l1)), "%.2f") if len(l1) > 1 else "-",
                  "yes" if len(l1) > 1 and order([l1[n] for n in sorted(l1)], sorted(l1)) >= 0.7 else "no"),
              "| Sod (Fig. 3) L1(rho) order >= 0.6 | %s | %s |" % (
                  fmt(orders[("paper", "muscl")], "%.2f"), "yes" if (orders[("paper", "muscl")] or 0) >= 0.6 else "no"),
              "| Sod (1978) L1(rho) order >= 0.6 | %s | %s |" % (
                  fmt(orders[("sod", "muscl")], "%.2f"), "yes" if (orders[("sod", "muscl")] or 0) >= 0.6 else "no"),
              "| blast shell within 10 %% of %.2f at 400 particles (median) | %.4f | %s |" % (
                  rho_shell, muscl_blast["median"], "yes" if abs(muscl_blast["median"] / rho_shell - 1) <= 0.1 else "no"),
              "| shock2d L1(rho)/0.75 <= 0.008 at s = 1 (against the exact solution with the "
              "lattice's jump, the issue's measure; against exact_solution.dat in brackets) "
              "| %.4f (%.4f) | %s |" % (s2d_l1, s2d["method muscl"]["l1_rho"],
                                      "yes" if s2d_l1 <= 0.008 else "no"),
              "", "Why the misses: on shock2d the two particles at the contact keep a density "
              "spike and dip of one particle each, of the same height at every s (about a fifth "
              "of the L1 at s = 1, theory section 15): the number-density sum of each takes in "
              "the other side's spacing, and the light one keeps the entropy the start-up gave "
              "it (theory section 15, where volumes weighted by pressure are tried); the "
              "contact, the shock and the rarefaction's ends are spread over a few particles "
              "each. The rows `muscl volume entropy` show the option that weights the summed "
              "density by each particle's entropy (core/volume_weights.h, theory section 15): "
              "shock2d %.5f (%.5f; target 0.008), Sod (1978) at N = 400 L1(rho) %.4g against "
              "%.4g, the blast %.4g against %.4g, but Noh %.4g against %.4g at N = 400; it is not "
              "the default: where the flow is smooth it turns each particle's entropy error into "
              "a density error at equal pressure (section 15's vacuum sphere, whose entropy is "
              "uniform at the start, tables it with and without), and weights gated to "
              "contacts only trade the gains for losses on the blast and the 2D Sedov blast "
              "(theory section 15 tables nine cases). "
              "The rows `muscl work contact` show "
              "method muscl with the paper's energy shares (16), its default before 2026-12-21: "
              "each particle's energy changes at the contact velocity while its summed volume "
              "follows its own, which moves energy across the contact discontinuity and widens "
              "its entropy error (theory section 15: shock2d %.4f against %.4f with the "
              "default). On Noh (equal masses: no contact) the paper's shares are the more "
              "accurate, L1 %.4g against %.4g at N = 400, with a shallower wall-heating dip. "
              "The Noh rows `muscl correction gradient` show the 1D scheme with the corrected "
              "pair direction (L_i + L_j) e / 2 that method muscl used before: with the paper's "
              "energy shares it grew entropy waves of 5-8 spacings at rest (theory section 15, "
              "test_quiescent.py), which amplified the uneven entropy the wall heating leaves at "
              "the centre until its L1 stopped falling with N; with work volume it converges "
              "(%.4g at N = 800, the plain gradient %.4g), and the 1D default keeps the plain "
              "kernel gradient." % (
                  s2d["method muscl volume entropy"]["l1_rho_lattice"],
                  s2d["method muscl volume entropy"]["l1_rho"],
                  sod_l1("sod", "muscl volume entropy", 400), sod_l1("sod", "muscl", 400),
                  blast_l1("muscl volume entropy"), blast_l1("muscl"),
                  noh_l1("muscl volume entropy", 400), noh_l1("muscl", 400),
                  s2d["method muscl work contact"]["l1_rho"], s2d_l1,
                  noh_l1("muscl work contact", 400), noh_l1("muscl", 400),
                  noh_l1("muscl correction gradient", 800), noh_l1("muscl", 800)), ""]
    lines += ["### Planar Noh (`examples/noh`, `tools/noh_report.py`)", "",
              "gamma 5/3, cold gas at u = +1 | -1, t = 0.6; L1 = integral over [0.5, 1.5] of "
              "|rho - rho_exact| dx (Spheral's measure: GSPH 0.0484, CRKSPH 0.0506, SPH 0.0538 at "
              "N = 100); plateau: the mean density of the shocked gas away from the centre and "
              "the shock (exact 4); dip: the lowest density at the centre (wall heating).", "",
              "| method | N | L1 rho | L1 u | plateau | largest deviation | dip | loop s |",
              "|---|---|---|---|---|---|---|---|"]
    for r in noh_rows:
        if "error" in r:
            lines.append("| %s | %d | stopped: %s | | | | | |" % (r["method"], r["n"], r["error"]))
        else:
            lines.append("| %s | %d | %.4g | %.3g | %.4f | %.3g | %.3f | %s |" % (
                r["method"], r["n"], r["l1_rho"], r["l1_u"], r["plateau_rho"],
                r["plateau_deviation"], r["dip_rho"], fmt(r["loop"], "%.3g")))
    paper_noh = [r for r in noh_rows if r["method"] == "paper" and "error" not in r]
    if paper_noh:
        lines += ["", "The paper's scheme forms no shocked plateau of 4 (its continuity (14) with "
                  "U*, theory section 5): " + ", ".join(
                      "at N = %d the plateau reads %.3g and the lowest density at the centre %.3g"
                      % (r["n"], r["plateau_rho"], r["dip_rho"]) for r in paper_noh)
                  + "."]
    lines += ["", "![Noh N=100 muscl](figures/noh_N100_muscl.png)",
              "![Noh N=400 muscl](figures/noh_N400_muscl.png)",
              "![Noh N=100 paper](figures/noh_N100_paper.png)", ""]
    lines += ["### Sod's problems (`examples/sod`: Fig. 3, and `-var case sod` for Sod 1978)", "",
              "L1 errors normalised by each field's range (`tools/sod_report.py`).", "",
              "| case | method | N | L1 rho | L1 u | L1 p | loop s |", "|---|---|---|---|---|---|---|"]
    for r in sod_rows:
        if "error" in r:
            lines.append("| %s | %s | %d | stopped: %s | | | |" % (r["case"], r["method"], r["n"], r["error"]))
        else:
            lines.append("| %s | %s | %d | %.4g | %.4g | %.4g | %s |" % (
                r["case"], r["method"], r["n"], r["rho"], r["u"], r["p"], fmt(r["loop"], "%.3g")))
    lines += ["", "Observed orders of L1(rho) in N: " + ", ".join(
        "%s %s %s" % (case, method, fmt(v, "%.2f")) for (case, method), v in orders.items()), ""]
    lines += ["### Blast wave at 400 particles (`examples/blast -var N 400`)", "",
              "| method | solver | L1 rho | shell median (exact %.3f) | peak | loop s |" % rho_shell,
              "|---|---|---|---|---|---|"]
    for r in blast_rows:
        if "error" in r:
            lines.append("| %s | %s | stopped: %s | | | |" % (r["method"], r["solver"], r["error"]))
        else:
            lines.append("| %s | %s | %.4g | %.4f | %.3f | %s |" % (
                r["method"], r["solver"], r["l1_rho"], r["median"], r["peak"], fmt(r["loop"], "%.3g")))
    lines += ["", "### LAMMPS's shock2d at s = 1", "",
              "L1 rho / 0.75 over -50 <= x <= 50 against the exact solution with the jump where "
              "the lattice puts it (x = 0.5; the issue's figures: sph/idealgas 0.0155) and "
              "against LAMMPS's exact_solution.dat (its jump at x = 0), as in "
              "[performance](performance.md) section 4.", "",
              "| style | L1 rho / 0.75 | against exact_solution.dat | steps | loop s | neighbours/atom |",
              "|---|---|---|---|---|---|"]
    for name, r in s2d.items():
        lines.append("| %s | %.4g | %.4g | %d | %.3g | %s |" % (
            name, r["l1_rho_lattice"], r["l1_rho"], r["steps"], r["loop_time"],
            fmt(r["neighbours_per_atom"], "%.1f")))
    lines += ["", "Where that error is and whether it grows: the same problem on a line "
              "(`examples/sod -var case shock2d -var N 100`, spacing 1 as at s = 1: L1(rho) / "
              "0.75 at t = 20 %.4f, the 2D case's %.4f) stopped at several times; the integral "
              "of |rho - rho_exact| over [0, 100], each particle weighted by its length along "
              "x, whole and by region of the exact solution (the integral / 75 is L1 / 0.75 "
              "over the window):" % (
                  next(r["total"] for r in in_time if r["t"] == 20.0) / 75.0, s2d_l1), "",
              "| t | integral | " + " | ".join(shock_tube.REGIONS) + " |",
              "|---|---|" + "---|" * len(shock_tube.REGIONS)]
    for r in in_time:
        lines.append("| %g | %.3f | %s |" % (r["t"], r["total"],
                                             " | ".join("%.3f" % v for v in r["parts"])))
    first, middle, last = in_time[0], in_time[len(in_time) // 2], in_time[-1]
    lines += ["", "From t = %g to %g (%gx the time) the integral grows %.2fx, from t = %g to %g "
              "%.2fx: the error is not accumulated by the flow but mostly set over the first "
              "steps, in the widths the initial jump's rarefaction corners, contact and shock "
              "take there, and carried with them; it falls with the spacing (the L1 order of "
              "section 4 of [performance](performance.md)), hardly with time." % (
                  first["t"], last["t"], last["t"] / first["t"], last["total"] / first["total"],
                  middle["t"], last["t"], last["total"] / middle["total"])]
    lines += ["", "### Cost on the 3D gas box (8000 particles, 100 steps, best of 3, one run)", "",
              "| method | loop s | particle-steps/s |", "|---|---|---|"]
    for method, t in cost.items():
        lines.append("| %s | %.3g | %.3g |" % (method, t, 8000 * 100 / t))
    lines += ["", "method muscl costs %.1fx the paper's scheme per step here (three neighbour "
              "passes more: two density sums and the gradients, and the Wendland C2 kernel at "
              "smoothing 1.4 in 3D: %s)."
              % (cost["muscl"] / cost["paper"], "more neighbours"), "",
              "Quiescent states (a uniform gas at rest and a stationary contact 1.4 | 1 on one "
              "lattice) stay at rest to round-off for 10^4 steps in 1D, 2D and 3D: "
              "`unittest/python/test_quiescent.py`.", "",
              "Regenerate: `tools/validate` (one case: `tools/lmp -in examples/noh/in.noh -var N 400`).", ""]
    return lines
