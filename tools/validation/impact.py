"""Section 12: a steel cube on a steel plate (paper Figs. 13-15,
examples/impact/in.impact) at 0, 30 and 80 degrees."""

import json
import os
import re

from riemann_sph_tools import runner as lammps
from validation.common import FIGURES, run_example


IMPACT_PRINT = re.compile(r"IMPACT momentum change (\S+) (\S+) (\S+) of (\S+) kg m/s")
IMPACT_ENERGY = re.compile(r"IMPACT energy kinetic (\S+) internal (\S+) total .* relative change (\S+)")


def montage(pngs, titles, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(pngs), figsize=(2.4 * len(pngs), 2.3))
    for ax, png, label in zip(axes, pngs, titles):
        ax.imshow(plt.imread(png))
        ax.set_title(label, fontsize=8)
        ax.axis("off")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def section(tmp):
    lines = ["## 12. Steel cube on a steel plate (paper Figs. 13-15)", "",
             "Cube 0.01 m of 6 x 6 x 6 particles, plate 0.005 x 0.0667 x 0.0667 m of 3 x 40 x 40, "
             "both steel with K = 176 GPa, G = 83 GPa, rho0 = 7900 kg/m^3, Gamma = 2 and the "
             "Mie-Gruneisen Hugoniot of Marsh (Ca = 4570 m/s, Sa = 1.49; the paper gives none), "
             "Y0 = 0.5 GPa (cube) and 1.9 GPa (plate); 2000 m/s at 0, 30 and 80 degrees from the "
             "plate normal, front face parallel to the plate, frictionless contact (55) between "
             "the bodies (`interface/pair steel-cube steel-plate slip`); free bodies in an open "
             "box (examples/impact/in.impact). Frames are LAMMPS `write_dump image` at the paper's "
             "times (projectile black, target grey); the outcome is judged by "
             "tools/impact_report.py from the last frame (bodies = groups of particles within the "
             "kernel support of each other).", "",
             "Regenerate: `tools/validate` (one case: `tools/lmp -in examples/impact/in.impact "
             "-var angle 30`).", "",
             "| angle | frames [us] | steps | wall s | outcome (paper) | cube velocity (x, y) [m/s] "
             "| plug particles | momentum change / impact momentum | energy change (relative) "
             "| internal / total energy at the end |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    paper = {0: "perforation with a plug", 30: "severe deformation, more target material in "
             "the flow", 80: "ricochet"}
    for angle in (0, 30, 80):
        out = tmp / f"impact_{angle}"
        out.mkdir()
        stdout = run_example("impact/in.impact", angle=angle, out=out, method="paper")
        r = json.loads((out / f"impact_{angle}.json").read_text())
        loops = lammps.loops(stdout)
        budget = (out / f"impact_{angle}_budget.txt").read_text()
        dp = IMPACT_PRINT.findall(budget)[-1]
        ke, ei, de = IMPACT_ENERGY.findall(budget)[-1]
        dp_rel = max(abs(float(v)) for v in dp[:3]) / float(dp[3])
        times = r["frames_us"]
        lines.append(f"| {angle} | {', '.join(f'{t:g}' for t in times)} | "
                     f"{sum(int(l[2]) for l in loops)} | {sum(float(l[0]) for l in loops):.1f} | "
                     f"{r['outcome']} ({paper[angle]}) | ({r['cube_vx']:.0f}, {r['cube_vy']:.0f}) | "
                     f"{r['plug_particles']} | {dp_rel:.1e} | {float(de):.1e} | "
                     f"{float(ei) / (float(ke) + float(ei)):.3f} |")
        os.replace(out / f"impact_{angle}.png", FIGURES / f"impact_{angle}_sides.png")
        montage([out / f"impact_{angle}_t{t:g}us.png" for t in times],
                [f"{t:g} us" for t in times], FIGURES / f"impact_{angle}_frames.png",
                f"{angle} degrees: {r['outcome']} (LAMMPS write_dump image)")
    lines += ["", "Normal impact perforates the plate and drives out a plug, as in the paper's "
              "Fig. 13 (test_impact.py asserts the outcome); the tongues of plate material along "
              "the cube's faces are resolved by only 6 particles across. At 30 degrees the cube "
              "stays lodged in the bulging plate to 120 us and the free plate moves on with it "
              "(the paper states only that the projectile deforms more and more target material "
              "flows). At 80 degrees the "
              "cube starts over the plate's upstream edge (the example's default there: the "
              "paper gives no starting point) and bounces off, as in the paper's Fig. 15 "
              "(outcome 'ricochet'); started over the plate's centre it passes the far edge "
              "before its normal velocity has reversed and leaves still moving into the plate "
              "(outcome 'deflection', section 13). Momentum and energy are kept to round-off in every case (closed "
              "system of two free bodies, newton on).", ""]
    for angle in (0, 30, 80):
        lines += [f"![impact {angle}](figures/impact_{angle}_frames.png)", "",
                  f"![impact {angle} side views](figures/impact_{angle}_sides.png)", ""]
    return lines
