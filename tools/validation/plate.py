"""Section 11: thin plates, plane stress (examples/plate-wave/in.strip) and the rotating
disc (paper Fig. 12, examples/disc/in.disc)."""

import json
import os

import numpy as np

from riemann_sph_tools import dumps, runner as lammps
from validation.common import FIGURES, run_example


def section(tmp):
    k_mod, g_mod, rho, v, tend = 73e9, 23e9, 2700.0, 1.0, 5e-6
    nu = (3 * k_mod - 2 * g_mod) / (2 * (3 * k_mod + g_mod))
    lame = k_mod - 2 * g_mod / 3
    exact = {"stress": (np.sqrt(9 * k_mod * g_mod / (3 * k_mod + g_mod) / (rho * (1 - nu ** 2))), nu),
             "strain": (np.sqrt((k_mod + 4 * g_mod / 3) / rho), lame / (lame + 2 * g_mod))}
    lines = ["## 11. Thin plates: plane stress, and the rotating disc (paper Fig. 12)", "",
             "`pair_style sph/riemann plane stress` holds sigma^zz = 0 (P = S^zz, the plate thins "
             "at the rate that keeps it so; doc/theory.md section 12). A 2D aluminium strip "
             "(aluminium-elastic, N = 200 across 0.1 m, 4 rows, periodic across) whose halves "
             "collide at -/+ 1 m/s (examples/plate-wave/in.strip): the front speed (where u "
             "crosses -v/2), the plateau sigma_xx against -rho C v and the lateral stress ratio "
             "against nu (plane stress) or lambda/(lambda + 2G) (plane strain), at t = 5 us.", "",
             "Regenerate: `tools/validate` (one case: `tools/lmp -in examples/plate-wave/in.strip "
             "-var mode stress`).", "",
             "| plane | front speed [m/s] (exact) | sigma_xx plateau / (-rho C v) | sigma_yy/sigma_xx "
             "(exact) | max abs sigma_zz [Pa] |", "|---|---|---|---|---|"]
    for mode in ("stress", "strain"):
        out = tmp / f"strip_{mode}"
        out.mkdir()
        run_example("plate-wave/in.strip", mode=mode, out=out, method="paper")
        _, _, c = dumps.read_last_snapshot(out / f"strip_{mode}.dump")
        x, u = np.asarray(c["x"]), np.asarray(c["vx"])
        p = np.asarray(c["c_eos[1]"])
        sxx, syy, szz = (-p + np.asarray(c[f"c_s[{k}]"]) for k in (1, 2, 3))
        right = x > 0.05
        speed = (x[right][u[right] > -0.5 * v].max() - 0.05) / tend
        centre = np.abs(x - 0.05) < 0.01
        c_exact, lateral = exact[mode]
        lines.append(f"| {mode} | {speed:.0f} ({c_exact:.0f}) | "
                     f"{np.mean(sxx[centre]) / (-rho * c_exact * v):.5f} | "
                     f"{np.mean(syy[centre] / sxx[centre]):.4f} ({lateral:.4f}) | "
                     f"{np.abs(szz).max():.3g} |")
    lines += ["", "The front is located to one spacing over the run (0.5 mm / 5 us = 100 m/s).", ""]

    out = tmp / "disc"
    out.mkdir()
    stdout = run_example("disc/in.disc", out=out, method="paper")
    r = json.loads((out / "disc.json").read_text())
    os.replace(out / "disc.png", FIGURES / "disc.png")
    loops = lammps.loops(stdout)
    wall = sum(float(l[0]) for l in loops)
    steps = sum(int(l[2]) for l in loops)
    lines += ["Rotating disc (Fig. 12): radius 0.1 m, particles of 2.55 mm on a square lattice "
              f"({loops[-1][3]} particles), aluminium-elastic (Y0 = infinity), plane stress, "
              "Omega = 3e3 1/s (rim speed 300 m/s), initial stresses of the rotating-disc solution "
              f"(Timoshenko & Goodier; sigma_r at the centre {r['sigma_r_centre'] / 1e6:.0f} MPa, "
              f"nu = {r['nu']:.4f}) set with the fix's `stress` keyword (examples/disc/in.disc, "
              f"tools/disc_report.py). {steps} steps, {wall:.1f} s.", "",
              "Regenerate: `tools/validate` (alone: `tools/lmp -in examples/disc/in.disc`).", "",
              "| t [ms] | L_z/L0 | paper | mean turn of the outer half [rad] | paper |",
              "|---|---|---|---|---|"]
    for row in r["frames"][1:]:
        lines.append(f"| {row['t'] * 1e3:.2f} | {row['lz_ratio']:.3f} | {row['paper_lz_ratio']:.3g} | "
                     f"{row['angle']:.3f} | {row['paper_angle']:.3f} |")
    lines += ["", "At t = 0 the rotating-disc stresses balance the centripetal acceleration of the "
              "interior particles exactly up to the square-lattice sum of kernel (47), 1.0131 at h "
              "= D (test_plane_stress.py); the kernel's 2D normalisation N = 0.7 pi h^2 makes SPH "
              "gradients on this lattice 1.3 % too large, at every resolution.",
              "",
              ("Like the paper's, our disc loses its angular momentum within a few turns while it "
              "stays whole and circular: the finding of Fig. 12 is reproduced, with the same "
              "orders of magnitude ({} against 0.64/0.26/0.017). The cause is the "
              "tangential part of the contact solution (25)-(28): in rigid rotation neighbours "
              "move relative to each other at Omega x r_ij, tangential to the pair axis, and the "
              "acoustic solution answers that jump with a shear traction rho C^t |Omega r_ij|/2 "
              "that brakes the rotation (the force of a pair is not central, so the pair torques "
              "do not cancel). Energy is conserved: the kinetic energy becomes internal energy. "
              "A rotation-aware contact velocity (the jump less the rigid-rotation part) is the "
              "remedy to try in the low-dissipation variant; it is not implemented.").format(
                  "/".join(f"{row['lz_ratio']:.2g}" for row in r["frames"][1:])), "",
              "![disc](figures/disc.png)", ""]
    return lines
