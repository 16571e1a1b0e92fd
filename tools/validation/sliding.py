"""Section 10: numerical viscosity of sliding half-spaces (paper Fig. 11,
examples/sliding/in.sliding)."""

import json
import os

from validation.common import FIGURES, run_example


def run(tmp, method, extra=""):
    out = tmp / ("sliding_" + method + ("_" + extra.split()[-1] if extra else ""))
    out.mkdir()
    run_example("sliding/in.sliding", out=out, method=method, **({"extra": extra} if extra else {}))
    return out, json.loads((out / "sliding.json").read_text())


def span(fits):
    return min(f["nu"] for f in fits), max(f["nu"] for f in fits)


def section(tmp):
    out, fits = run(tmp, "default")
    os.replace(out / "sliding.png", FIGURES / "sliding_default.png")
    out, fits_paper = run(tmp, "paper")
    os.replace(out / "sliding.png", FIGURES / "sliding.png")
    _, fits_limited = run(tmp, "paper", "dissipation limited")
    lines = ["## 10. Numerical viscosity: sliding half-spaces (paper Fig. 11)", "",
             "EOS (54) with rho0 = 2700 kg/m^3, C0 = 5200 m/s, no shear modulus (a liquid), 20 x 20 "
             "particles of 3.85 mm, the halves at -/+ 250 m/s along x (periodic in x, free "
             "surfaces above and below; examples/sliding/in.sliding). With no physical viscosity "
             "the velocity spreads like the first Stokes problem; the fit of U0 erf(y/(2 sqrt(nu "
             "t))) gives the numerical viscosity (tools/viscosity_fit.py). The paper reports 7 "
             "m^2/s. Target (issue \"Elastic solids that stay elastic\"): <= 0.5 m^2/s.", "",
             "Regenerate: `tools/validate --only sliding` (alone: `tools/lmp -in "
             "examples/sliding/in.sliding`, `-var method paper`, `-var extra \"dissipation "
             "limited\"`).", "",
             "| target | measured | met |", "|---|---|---|",
             "| Fig. 11 numerical viscosity <= 0.5 m^2/s with the defaults (a liquid: method "
             "muscl) | %.3g to %.3g m^2/s (the paper's scheme: %.3g to %.3g) | %s |" % (
                 *span(fits), *span(fits_paper), "yes" if span(fits)[1] <= 0.5 else "no"),
             "| Fig. 11 numerical viscosity <= 0.5 m^2/s with `dissipation limited` (method "
             "paper) | %.3g to %.3g m^2/s | %s |" % (
                 *span(fits_limited), "yes" if span(fits_limited)[1] <= 0.5 else "no"), "",
             "| t [us] | nu [m^2/s], default (method muscl) | rms misfit / U0 | "
             "nu [m^2/s], method paper | rms misfit / U0 | nu [m^2/s], dissipation limited | "
             "rms misfit / U0 |", "|---|---|---|---|---|---|---|"]
    for f, g, h in zip(fits, fits_paper, fits_limited):
        lines.append(f"| {f['t'] * 1e6:.0f} | {f['nu']:.3g} | {f['rms_residual']:.2%} | "
                     f"{g['nu']:.3g} | {g['rms_residual']:.2%} | {h['nu']:.3g} | "
                     f"{h['rms_residual']:.2%} |")
    worst = max(f["nu"] for f in fits)
    lines += ["", f"The paper's scheme gives {fits_paper[0]['nu']:.2g} m^2/s, about a third of the "
              "paper's figure. It is of the order of C0 D/8 = 5200 x 0.00385/8 = 2.5 m^2/s: the "
              "shear between the layers is carried only by the normal contact stresses of oblique "
              "pairs, whose acoustic solution damps every relative motion with the impedance rho "
              "C0, so one viscosity fits every frame. At 99 us the free surfaces of the 20-row "
              "slab bend the profile. The default, method muscl (its liquid form since "
              "2026-12-24: the density integrated by (14), the contact states reconstructed), "
              "carries each particle's velocity gradient to the contact point, so a linear shear "
              f"gives no jump there: at most {worst:.2g} m^2/s "
              f"({'within' if worst <= 0.5 else 'above'} the 0.5 target), falling with time as "
              "the layer widens over more particles (a limited second-order scheme damps what "
              "the linear profiles miss, less where the profile is better resolved; before, with "
              "the summed density, 0.52 to 0.66 m^2/s). `dissipation limited` (Zhang, Hu & Adams "
              "2017: the damping term of the paper's P* scaled by min(3 max(U_L - U_R, 0) / "
              "c_bar, 1)) keeps the paper's scheme and damps only pairs that close at a good "
              "fraction of C0, while the pairs of this shear close at 354 m/s at most: its "
              "numerical viscosity is %.0f to %.0f times lower than the paper's full contact "
              "(test_strength.py asserts below 0.2 of it, the bound 3 x 354 / 5200 of its "
              "factor), at the price of a column at rest that does not stay at rest (section 14)."
              % (min(g["nu"] / h["nu"] for g, h in zip(fits_paper, fits_limited)),
                 max(g["nu"] / h["nu"] for g, h in zip(fits_paper, fits_limited))), "",
              "Fig. 11 with the paper's scheme, then with the default:", "",
              "![sliding](figures/sliding.png)", "",
              "![sliding, default](figures/sliding_default.png)", ""]
    return lines
