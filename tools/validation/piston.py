"""Section 14: a piston driving a shock into gas at rest (examples/piston), the piston
moved by another fix (fix setforce on particles of the fix group, or fix move outside
it), against the exact piston solution (tools/piston_report.py)."""

import json

from riemann_sph_tools import runner as lammps


def section(tmp):
    lines = ["## 14. A piston driven by another fix (boundaries that move)", "",
             "Ideal gas gamma = 1.4, rho0 = 1, P0 = 1 at rest on [0, 1] (400 particles, 1D "
             "kernel), a piston of 8 particles at up = 1 from t = 0, a wall of 8 particles held "
             "at rest at the far end, t = 0.5 (examples/piston/in.piston). `setforce`: the piston "
             "particles are in fix sph/riemann's group and fix setforce holds their velocity; "
             "`move`: fix move carries them outside the group at a fixed step (fix move cannot "
             "follow an adaptive one; fix sph/riemann says so and what to do). Particles "
             "outside the group enter the pair with the velocity their fix gave them. "
             "Reference: the exact piston solution; plateau from 5 spacings ahead of the piston "
             "to 5 behind the exact shock.", "",
             "Regenerate: `tools/validate` (one case: `tools/lmp -in examples/piston/in.piston "
             "-var piston move`).", "",
             "| piston | method | rho plateau / exact | P plateau / exact | U plateau | shock - W t "
             "[spacings] | steps | wall s |", "|---|---|---|---|---|---|---|---|"]
    for piston in ("setforce", "move"):
        for method in ("muscl", "paper"):
            out = tmp / f"piston_{piston}_{method}"
            done = lammps.run_example("piston/in.piston", {"piston": piston, "method": method,
                                                           "out": out}, check=False)
            loops = lammps.loops(done.stdout)
            steps = sum(l.steps for l in loops)
            wall = sum(l.time for l in loops)
            path = out / f"piston_N400_{piston}_{method}.json"
            if done.returncode != 0 or not path.exists():
                lines.append(f"| {piston} | {method} | stopped: "
                             f"{lammps.error_line(done.stdout)[:110]} | | | | {steps} | "
                             f"{wall:.2f} |")
                continue
            r = json.loads(path.read_text())
            lines.append(f"| {piston} | {method} | {r['rho_plateau'] / r['rho1']:.5f} | "
                         f"{r['P_plateau'] / r['P1']:.5f} | {r['u_plateau']:.5f} | "
                         f"{r['shock_offset_spacings']:+.2f} | {steps} | {wall:.2f} |")
    lines += ["", "Method muscl holds the exact plateau to 0.2 % with either piston "
              "(test_piston.py asserts 1 %). The paper's scheme does not get there: at its default "
              "Courant factor 0.8 (euler, 1D kernel) its particles next to the piston or the "
              "wall grow past the neighbour cutoff (the instability of that factor, issue "
              "\"Vacuum, walls\" section 3); with a lower factor its continuity equation (14) "
              "leaves the post-shock density low (section 1's deficit).", ""]
    return lines
