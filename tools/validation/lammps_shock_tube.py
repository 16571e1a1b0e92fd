"""Section 2: LAMMPS's own SPH shock tube against pair sph/idealgas (the runs and the
measure of riemann_sph_tools.shock_tube), and why the 2D plateaus are off: the kernel's
gradient moment on a stretched lattice and the smoothing / transport / correction variants."""

import os

import numpy as np

from riemann_sph_tools import dumps, runner as lammps, shock_tube
from validation.common import FIGURES, run_example


def section(tmp):
    out = tmp / "shock2d"
    source = os.environ["LAMMPS_SOURCE_DIR"]
    ideal, ideal_profile = shock_tube.run_idealgas(out, source)
    riemann, riemann_profile = shock_tube.run_riemann(out, source, method="paper")
    shock_tube.plot_profiles(FIGURES / "shock2d.png", {"sph/idealgas": ideal_profile,
                                                      "sph/riemann": riemann_profile}, source)
    lines = ["## 2. LAMMPS's own SPH shock tube against pair sph/idealgas", "",
             "LAMMPS's examples/PACKAGES/sph/shock_tube/shock2d.lmp (run unchanged, pair sph/rhosum + "
             "sph/idealgas, h = 4 lattice spacings, fixed dt = 0.05) and examples/lammps-shock-tube/in.shock2d "
             "(the same 251 x 8 = 2008 particles and initial state with pair/fix sph/riemann, h = 1 spacing as in "
             "the paper, adaptive dt), same LAMMPS binary, both against that example's exact_solution.dat "
             "at t = 20. L1 density error normalised by the density jump 0.75 over -50 <= x <= 50. The "
             "file has the jump at x = 0, but the lattice puts it at x = 0.5 (the right state "
             "starts at the column x = 1): the second L1 column is against the exact solution "
             "(tools/exact_riemann.py) with the jump at 0.5, the fair reference (against the file "
             "even the exact solution scores 0.005).", "",
             "Regenerate: `tools/validate` (alone: `/usr/bin/python3 tools/shock_tube_compare.py`, after "
             "`source tools/env.sh`).", "",
             "| style | L1 rho vs exact_solution.dat | L1 rho, jump at 0.5 | steps | wall s | neighbours/atom |",
             "|---|---|---|---|---|---|"]
    for r in (ideal, riemann):
        lines.append(f"| {r['style']} | {r['l1_rho']:.3e} | {r['l1_rho_lattice']:.3e} | {r['steps']} | "
                     f"{r['loop_time']:.3f} | {r['neighbours_per_atom']:.1f} |")
    lines += ["", f"sph/riemann reaches t = 20 in {ideal['loop_time'] / riemann['loop_time']:.1f}x less "
              f"wall time; its L1 density error (jump at 0.5) is "
              f"{riemann['l1_rho_lattice'] / ideal['l1_rho_lattice']:.2f}x that of sph/idealgas. The "
              "plot shows why: on this 2D lattice the plateaus of eq. (14) are off by several per "
              "cent (post-shock density low, rarefaction-to-contact plateau high), more than in the "
              "1D case of section 1, and the error does not fall when the lattice is refined "
              "(doc/performance.md section 4 measures it down to a quarter of the spacing); the "
              "rarefaction is smeared as well. This is the main accuracy limitation of the paper's "
              "method found so far.", "",
              "![shock2d](figures/shock2d.png)", ""]
    lines += shock_tube_variants(tmp)
    return lines


def shock_tube_variants(tmp):
    """The star-state plateaus of in.shock2d (s = 1) for smoothing and transport variants, and
    the kernel's gradient moment on a stretched lattice (tools/kernel_moments.py)."""
    import kernel_moments
    dat = shock_tube.exact_solution_dat(os.environ["LAMMPS_SOURCE_DIR"])
    aspects = [0.625, 0.8, 1.0, 1.25, 1.67]
    lines = ["### Why the 2D plateaus are off: the kernel on a stretched lattice", "",
             "The flow is quasi-1D (`fix setforce NULL 0 0`): the rows keep their spacing d while "
             "the spacing along x becomes a d, with a = rho0/rho (a = 1.67 on the left plateau, "
             "0.625 on the right one). D = sqrt(m/rho) (B.1) is the geometric mean of the two "
             "spacings, so with the paper's h = D the kernel sees a stretched neighbourhood. The "
             "SPH gradient of a linear field on such a lattice is g times the exact one (g from "
             "kernel (47) by tools/kernel_moments.py; 1 = consistent):", "",
             "| smoothing | " + " | ".join(f"a = {a:g}" for a in aspects) + " |",
             "|---|" + "---|" * len(aspects)]
    for smoothing in (1.0, 1.5, 2.0):
        lines.append(f"| {smoothing:g} | " + " | ".join(
            f"{kernel_moments.gradient_moment(a, smoothing):.4f}" for a in aspects) + " |")
    lines += ["", "At h = D the expanded left plateau (a = 1.67) sees gradients ~15-20 % too small "
              "(its expansion rate, hence its density, lags), while with smoothing 1.5-2 the "
              "moment stays within 2 % of 1. The runs below (s = 1, growth 4, examples/"
              "lammps-shock-tube/in.shock2d with -var smoothing, -var transport, -var continuity) "
              "give the mean density error of the two star-state plateaus against the exact "
              "solution:", "",
              "| smoothing | continuity | transport | correction | wall s | L1 rho | left plateau "
              "| right plateau |",
              "|---|---|---|---|---|---|---|---|"]
    for smoothing in ("1.0", "1.5", "2.0"):
        for continuity, transport, correction in (
                ("contact", "particle", "none"), ("mean", "particle", "none"),
                ("contact", "contact", "none"), ("contact", "particle", "gradient"),
                ("contact", "contact", "gradient")):
            out = tmp / f"shock2d_{smoothing}_{continuity}_{transport}_{correction}"
            out.mkdir(parents=True)
            stdout = run_example("lammps-shock-tube/in.shock2d", growth=4, smoothing=smoothing,
                                 method="paper",
                                 continuity=continuity, transport=transport,
                                 correction=correction, out=out)
            _, _, c = dumps.read_last_snapshot(out / "riemann.dump")
            x, rho = np.asarray(c["x"]), np.asarray(c["c_state[1]"])
            l1, _, _ = shock_tube.l1(x, rho, 1.0, dat)
            left, right = shock_tube.plateaus(x, rho, 1.0)
            wall = float(lammps.loops(stdout)[-1][0])
            lines.append(f"| {smoothing} | {continuity} | {transport} | {correction} | "
                         f"{wall:.3f} | {l1:.4f} | "
                         f"{left:+.2%} | {right:+.2%} |")
    lines += ["", "Without the correction no h = D variant gets the left plateau right (the kernel moment); with "
              "smoothing 1.5, where the moment is near 1 at both plateaus' stretch, the consistent "
              "continuity (`mean`) gets both plateaus within about 1 %, and `transport contact` "
              "removes part of the (14) deficit. `correction gradient` (a per-particle "
              "renormalisation of the kernel gradient, symmetrised over the pair so that "
              "conservation holds; doc/theory.md section 14) makes h = D consistent on the "
              "stretched lattice at the cost of one more pass over the pairs; with `transport "
              "contact` it takes on both causes (the table).", ""]
    return lines
