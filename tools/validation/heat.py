"""Section 7: heat conduction (paper Figs. 5-7, examples/heat/in.heat): Table I pairs
against (42)-(43) and the insulated rod, convergence, china | gas, beta_heat stability."""

import json
import pathlib

import numpy as np

import convergence
import heat_report

from riemann_sph_tools import REPO, dumps, runner as lammps
from validation.common import FIGURES


FIG5 = [("aluminium", "2700", "2"), ("brass", "8700", "3"), ("lead", "11350", "4"),
        ("china", "2500", "10")]


def run_heat(out, *args):
    done = lammps.run_example("heat/in.heat", [("out", out)], check=False, args=args)
    loop = lammps.loops(done.stdout)
    ok = done.returncode == 0
    error = None if ok else lammps.error_line(done.stdout)
    return ok, (float(loop[-1][0]), int(loop[-1][2])) if loop and ok else None, error


def heat_case(out, left, rho_left, right, rho_right, tend, model, n=100, extra=()):
    args = ["-var", "left", left, "-var", "rho_left", rho_left, "-var", "right", right,
            "-var", "rho_right", rho_right, "-var", "tend", tend, "-var", "model", model,
            "-var", "N", str(n), *extra]
    ok, timing, error = run_heat(out, *args)
    stem = f"{out}/heat_{left}_{right}_{model}_N{n}"
    if not ok:
        return {"ok": False, "error": error}
    res = json.loads(pathlib.Path(stem + ".json").read_text())
    _, _, cols = dumps.read_last_snapshot(stem + ".dump")
    res.update(ok=True, loop_time=timing[0], steps=timing[1], x=cols["x"], T=cols["c_T"])
    return res


def section(tmp):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    mats = heat_report.read_materials(REPO / "potentials/parshikov-medin.materials")
    lines = ["## 7. Heat conduction (paper Figs. 5-7)", "",
             "Fig. 5: L = 0.1 m, 100 particles at rest (`mechanics no`), contact at x = 0.05 m, "
             "300 K | 1000 K, insulated ends, Table I materials (potentials/parshikov-medin.materials), "
             "against the exact solution (42)-(43) of the infinite medium, as in the paper, and against "
             "the insulated rod [0, L] that the test actually poses, solved by a converged "
             "finite-volume reference (tools/heat_report.py): by the paper's times the heat has "
             "reached the ends of the rod, and the two references differ by the last column. "
             "`cleary` is eq. (40), `contact` eq. (46), each at its default beta_heat (the paper's "
             "0.15 and 0.35). Errors in kelvin and as a fraction of the 700 K jump; T* is (43), "
             "beside the temperatures of the two particles next to the contact (exact values in "
             "brackets).", "",
             "Regenerate: `tools/validate` (one case: `tools/lmp -in examples/heat/in.heat -var right "
             "brass -var rho_right 8700 -var tend 3`).", "",
             "| pair | t [s] | model | steps | max error vs (42) [K] | max error vs rod [K] | L2 vs rod [K] | T* (43) [K] | particle left of contact [K] | particle right [K] | rod - (42) [K] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    for ax, (right, rho, tend) in zip(axes.flat, FIG5):
        for model in ("cleary", "contact"):
            out = tmp / f"heat_{right}_{model}"
            out.mkdir()
            r = heat_case(out, "aluminium", "2700", right, rho, tend, model)
            cl, cr = r["contact_left_particle"], r["contact_right_particle"]
            lines.append(f"| aluminium-{right} | {tend} | {model} | {r['steps']} | {r['max_K']:.3g} | "
                         f"{r['rod_max_K']:.3g} | {r['rod_l2_K']:.3g} | {r['contact_exact']:.1f} | "
                         f"{cl[1]:.1f} ({cl[2]:.1f}) | {cr[1]:.1f} ({cr[2]:.1f}) | "
                         f"{r['rod_vs_infinite_K']:.3g} |")
            ax.plot(r["x"], r["T"], "o" if model == "contact" else "+", ms=3, mfc="none",
                    label=f"SPH ({'46' if model == 'contact' else '40'})")
        left_side = heat_report.Side(300, 2700, mats["aluminium"])
        right_side = heat_report.Side(1000, rho, mats[right])
        grid = np.linspace(0, 0.1, 2001)
        ax.plot(grid, heat_report.exact_temperature(grid, float(tend), 0.05, left_side, right_side),
                "k-", lw=1, label="exact (42)-(43)")
        ax.set_title(f"aluminium | {right}, t = {tend} s")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("T [K]")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(FIGURES / "heat_fig5.png", dpi=110)
    plt.close(fig)
    lines += ["", "![Fig. 5](figures/heat_fig5.png)", ""]

    # convergence on the hardest pair
    lines += ["### Convergence against the insulated rod", "",
              "| pair | model | N | max error [K] | L2 error [K] |", "|---|---|---|---|---|"]
    for right, rho, tend in (FIG5[0], FIG5[3]):
        for model in ("cleary", "contact"):
            l2s, ns = [], [100, 200, 400]
            for n in ns:
                out = tmp / f"conv_{right}_{model}_{n}"
                out.mkdir()
                r = heat_case(out, "aluminium", "2700", right, rho, tend, model, n=n)
                l2s.append(r["rod_l2_K"])
                lines.append(f"| aluminium-{right} | {model} | {n} | {r['rod_max_K']:.3g} | "
                             f"{r['rod_l2_K']:.3g} |")
            lines.append(f"| aluminium-{right} | {model} | observed order of L2 | "
                         f"{convergence.fit_order(ns, l2s):.2f} | |")
    lines += ["", "For one material both models are the three-point heat equation and converge at "
              "second order. At a contact of unlike materials (40) keeps second order, while (46) "
              "converges at about first order and is far less accurate at the paper's 100 "
              "particles: for aluminium | china its contact conductance 2 l_i l_j (1 + s)/(l_i + "
              "l_j s) is ~5x that of (40), which is right when the skin depth of one step is below "
              "the particle size, but over 10 s the china skin layer spans several particles.", ""]

    # china | gas, Figs. 6-7
    lines += ["### china | gas (Figs. 6-7)", "",
              "L = 1e-4 m, 100 particles, contact at x/L = 0.1, t = 4e-9 s. The paper does not state "
              "which side is hot; its reported error (gas too cold near the contact with (40)) fits "
              "china at 1000 K and gas at 300 K, used here. With Table I the diffusivity ratio is "
              "{:.3g}, not the paper's 2e9 (NOTES.md).".format(
                  (mats["gas-table1"]["lambda"] / (3.75e-3 * mats["gas-table1"]["cv"])) /
                  (mats["china"]["lambda"] / (2500 * mats["china"]["cv"]))), "",
              "| model | steps | max error [K] | largest relative error (T - Ta)/Ta | T* (43) [K] | gas particle next to contact [K] |",
              "|---|---|---|---|---|---|"]
    fig, ax = plt.subplots(figsize=(7, 4))
    extra = ("-var", "L", "1e-4", "-var", "contact", "0.1", "-var", "T_left", "1000",
             "-var", "T_right", "300")
    china_gas = {}
    for model in ("cleary", "contact"):
        out = tmp / f"cg_{model}"
        out.mkdir()
        r = heat_case(out, "china", "2500", "gas-table1", "3.75e-3", "4e-9", model, extra=extra)
        china_gas[model] = r
        cr = r["contact_right_particle"]
        lines.append(f"| {model} | {r['steps']} | {r['max_K']:.3g} | {r['max_relative']:.3e} | "
                     f"{r['contact_exact']:.1f} | {cr[1]:.1f} ({cr[2]:.1f}) |")
        left_side = heat_report.Side(1000, 2500, mats["china"])
        right_side = heat_report.Side(300, 3.75e-3, mats["gas-table1"])
        exact = heat_report.exact_temperature(r["x"], 4e-9, 1e-5, left_side, right_side)
        ax.plot(r["x"], (r["T"] - exact) / exact, "+" if model == "cleary" else "o", ms=4,
                mfc="none", label=f"({'40' if model == 'cleary' else '46'})")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("(T - Ta)/Ta")
    ax.set_title("china | gas, t = 4e-9 s: relative error (Fig. 7)")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(FIGURES / "heat_china_gas_relative.png", dpi=110)
    plt.close(fig)
    lines += ["", "The paper reports a largest relative error of -0.35 for (40). With Table I data we "
              f"measure {china_gas['cleary']['max_relative']:.2g} for (40) and "
              f"{china_gas['contact']['max_relative']:.2g} for (46): (46) is better, as in the "
              "paper, but (40) is far from failing. The reason is in the pair conductances: with "
              "lambda 1.68 | 2.3 W/(m K) the two formulas give similar conductances; the paper's "
              "larger failure needs its (unstated) data with a diffusivity ratio of 2e9.", "",
              "![china-gas](figures/heat_china_gas_relative.png)", ""]

    # stability of beta_heat
    lines += ["### Stability of beta_heat (41)", "",
              "Aluminium | china, t = 10 s. For one material with h = D both models are the "
              "three-point heat equation, whose explicit-Euler limit is beta_heat = 1/2. The fix warns "
              "above 0.5 and stops with the atom and step when a temperature turns negative.", "",
              "| model | beta_heat | result |", "|---|---|---|"]
    for model in ("cleary", "contact"):
        for beta in ("0.15", "0.35", "0.5", "0.6"):
            out = tmp / f"beta_{model}_{beta}"
            out.mkdir()
            r = heat_case(out, "aluminium", "2700", "china", "2500", "10", model,
                          extra=("-var", "beta_heat", beta))
            result = (f"max error {r['max_K']:.3g} K in {r['steps']} steps" if r["ok"]
                      else "stopped: " + r["error"].split(" (src/")[0][:110])
            lines.append(f"| {model} | {beta} | {result} |")
    lines.append("")
    return lines
