"""Section 1: the paper's Fig. 3 Riemann problem in a perfect gas (examples/sod/in.sod):
L1 errors, convergence and plateaus of four variants, against the exact solution."""

import json
import os
import pathlib

import numpy as np

import convergence
import exact_riemann

from riemann_sph_tools import dumps, runner as lammps
from validation.common import FIGURES, run_example


SOD_LEFT = (1500.0, 0.0, 3.0e4, 3.0)
SOD_RIGHT = (1200.0, 0.0, 1.0e4, 3.0)


def run_sod(out, n, scheme="euler", continuity="contact"):
    transport = "contact" if continuity.endswith("-transport") else "particle"
    stdout = run_example("sod/in.sod", N=n, out=out, scheme=scheme, method="paper",
                         continuity=continuity.replace("-transport", ""), transport=transport)
    stem = out / f"sod_N{n}_{scheme}_{continuity}"
    errors = json.loads(stem.with_suffix(".json").read_text())
    loop = lammps.loops(stdout)[-1]
    errors.update(loop_time=float(loop[0]), steps=int(loop[2]), stem=str(stem))
    return errors


def sod_plateaus(stem, t):
    """Mean density and pressure on the plateaus left and right of the contact."""
    _, _, cols = dumps.read_last_snapshot(pathlib.Path(stem).with_suffix(".dump"))
    x, rho, e = cols["x"], cols["c_state[1]"], cols["c_state[2]"]
    wave = exact_riemann.wave_pattern(SOD_LEFT, SOD_RIGHT)
    x0 = 0.05
    contact = x0 + wave["u_star"] * t
    tail = x0 + wave["left"][2] * t
    shock = x0 + wave["right"][1] * t
    out = {}
    for side, (a, b) in {"left": (tail, contact), "right": (contact, shock)}.items():
        inside = (x > a + 0.1 * (b - a)) & (x < b - 0.1 * (b - a))
        out[side] = {"rho": float(rho[inside].mean()), "p": float((2.0 * rho * e)[inside].mean())}
    out["exact"] = {"rho_left": wave["rho_star_l"], "rho_right": wave["rho_star_r"],
                    "p": wave["p_star"]}
    return out


def section(tmp, ns):
    variants = [("euler", "contact"), ("euler", "mean"), ("kdk", "contact"),
                ("euler", "contact-transport")]
    results = {v: [run_sod(tmp, n, *v) for n in ns] for v in variants}
    lines = ["## 1. Riemann problem in a perfect gas (paper Fig. 3)", "",
             "P1 = 3e4 Pa, rho1 = 1500 kg/m^3 | P2 = 1e4 Pa, rho2 = 1200 kg/m^3, U = 0, gamma = 3, "
             "L = 0.1 m, jump at x = 0.05 m, t = 0.004 s, N particles in [0, L] (a quasi-1D line with "
             "the 1D kernel, periodic over [-L/2, 3L/2], see examples/sod/in.sod). Reference: the exact "
             "solution of tools/exact_riemann.py (p* = {:.6g} Pa, u* = {:.6g} m/s). L1 errors are means "
             "over the particles in [0, L] of |q - q_exact|, divided by the initial jump of q (rho, p, e) "
             "or by u* (velocity). Wall time is LAMMPS's loop time on one core.".format(
                 *exact_riemann.star_state(1500, 0, 3e4, 3, 1200, 0, 1e4, 3)), "",
             "Regenerate: `tools/validate` (one case: `tools/lmp -in examples/sod/in.sod -var N 200`).", "",
             "![Sod N=200](figures/sod_N200.png)", ""]
    for (scheme, cont), rows in results.items():
        label = (f"scheme {scheme}, continuity {cont}".replace("contact-transport", "contact, "
                                                               "transport contact") +
                 (" (the paper's method)" if (scheme, cont) == ("euler", "contact") else ""))
        lines += [f"### {label}", "",
                  "| N | steps | wall s | L1 rho | L1 u | L1 p | L1 e |", "|---|---|---|---|---|---|---|"]
        for n, r in zip(ns, rows):
            lines.append(f"| {n} | {r['steps']} | {r['loop_time']:.3f} | {r['rho']:.3e} | {r['u']:.3e} | "
                         f"{r['p']:.3e} | {r['e']:.3e} |")
        orders = {q: convergence.fit_order(ns, [r[q] for r in rows]) for q in ("rho", "u", "p", "e")}
        lines += ["", "Observed order (least-squares fit of log L1 against log N): " +
                  ", ".join(f"{q} {o:.2f}" for q, o in orders.items()), ""]
    # plateau errors at the finest resolution
    lines += ["### Plateaus at N = {}".format(ns[-1]), "",
              "| variant | rho left of contact | rho right of contact | p left | p right |",
              "|---|---|---|---|---|"]
    exact = None
    for (scheme, cont), rows in results.items():
        pl = sod_plateaus(rows[-1]["stem"], rows[-1]["t"])
        exact = pl["exact"]
        lines.append(f"| {scheme}/{cont} | {pl['left']['rho']:.1f} | {pl['right']['rho']:.1f} | "
                     f"{pl['left']['p']:.0f} | {pl['right']['p']:.0f} |")
    lines.append(f"| exact | {exact['rho_left']:.1f} | {exact['rho_right']:.1f} | {exact['p']:.0f} | "
                 f"{exact['p']:.0f} |")
    lines += ["", "**Known limitation of the paper's continuity equation (14).** Behind the shock the "
              "density of (14) does not converge to the Rankine-Hugoniot value: it stays about 1 % low "
              "at every resolution (and the pressure with it), so the L1 errors of the paper's method "
              "level off at a floor instead of falling like N^-1. Equation (14) changes a particle's "
              "volume with the contact velocities U*, while the particle moves with its own velocity; "
              "through a non-weak shock the two differ by an amount that does not shrink with the "
              "particle size, so density and particle spacing part ways. `continuity mean` (the "
              "standard SPH equation (6), contact solution kept in momentum and energy) keeps them "
              "consistent and recovers the shocked state, at the price of small oscillations at the "
              "contact. The second-order kdk integrator does not lower the error: the spatial error "
              "dominates, and kdk needs beta <= 0.3 (section 5).", "",
              "**transport contact** keeps (14) and moves each particle with its velocity plus the "
              "kernel-weighted mean of the pair corrections U*^R - (U_i^R + U_j^R)/2 along each pair "
              "axis (doc/theory.md section 13). In 1D this keeps the spacing of two particles equal "
              "to the mean of their volumes, as in a Lagrangian Godunov scheme: the shocked plateau "
              "takes the Rankine-Hugoniot density (table above) and the L1 errors fall with N "
              "instead of levelling off.", ""]
    plot_convergence(FIGURES / "sod_convergence.png", ns, results)
    lines += ["![Sod convergence](figures/sod_convergence.png)", ""]
    first = results[("euler", "contact")][0]
    os.replace(pathlib.Path(first["stem"]).with_suffix(".png"), FIGURES / "sod_N200.png")
    return lines


def plot_convergence(path, ns, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for (scheme, cont), rows in results.items():
        axes[0].loglog(ns, [r["rho"] for r in rows], "o-", label=f"{scheme}/{cont}")
        axes[1].loglog([r["loop_time"] for r in rows], [r["rho"] for r in rows], "o-",
                       label=f"{scheme}/{cont}")
    n = np.array(ns, float)
    axes[0].loglog(n, results[("euler", "contact")][0]["rho"] * (n[0] / n), "k:", label="N^-1")
    axes[0].set_xlabel("particles in [0, L]")
    axes[1].set_xlabel("wall time per run [s]")
    for ax in axes:
        ax.set_ylabel("L1 density error / jump")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle("Sod (paper Fig. 3): error against resolution and cost")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
