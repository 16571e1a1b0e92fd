"""Section 14, last part: a rigid wall for solids, an elastic bar hitting it
(examples/solid-wall/in.wall) against the exact one-dimensional solution."""

import json

from validation.common import run_loops

CASES = [(25, "muscl"), (50, "muscl"), (100, "muscl"), (50, "paper")]


def section(tmp):
    lines = ["### A rigid wall for solids: an elastic bar hitting it (`examples/solid-wall`)", "",
             "3D, an aluminium bar (aluminium-elastic, C^l = 6196 m/s) of L = 0.05 m, N "
             "particles along x and 4 x 4 periodic across (uniaxial strain), starts touching "
             "three layers of wall particles (`pair_style sph/riemann wall 2`, outside fix "
             "sph/riemann's group, at rest) and moving onto them at 1 m/s. With solids each wall "
             "particle is, in each of its pairs, the mirror image of the body particle (its "
             "stress, its impedances and its velocity reflected about the wall's along the "
             "pair; core/solid_pair_terms.h): a rigid frictionless wall. Exact: a front runs "
             "from the wall at C^l and leaves the bar at rest under sigma_xx = -rho C^l v; "
             "the bar's mean velocity changes sign at t = L / C^l and the bar leaves the wall "
             "at +v at 2 L / C^l. Measures (tools/solid_wall_report.py): at L / (2 C^l) the "
             "plateau (the mean sigma_xx between 2 spacings from the wall and half the front "
             "distance) over -rho C^l v, less 1, the largest |v_x| there over v, the L1 of "
             "sigma_xx over the bar over rho C^l v; when the mean velocity changes sign, over "
             "L / C^l; at 3 L / C^l the bar's velocity over v (the restitution) and its "
             "kinetic energy over the initial one; the drift of kinetic plus internal energy "
             "(a wall at rest does no work).", "",
             "Regenerate: `tools/validate` (one case: `tools/lmp -in "
             "examples/solid-wall/in.wall -var N 50`).", "",
             "| method | N | plateau error | largest velocity behind the front / v | L1 sigma | "
             "reversal / (L / C^l) | rebound / v | kinetic energy after / before | energy "
             "drift | steps | wall s |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    rows = {}
    for n, method in CASES:
        out = tmp / f"solid_wall_{method}_{n}"
        done, wall, steps = run_loops("solid-wall/in.wall", N=n, method=method, out=out)
        r = json.loads((out / "wall.json").read_text())
        rows[(method, n)] = r
        lines.append(f"| {method} | {n} | {r['plateau']:+.4f} | {r['rest']:.3f} | "
                     f"{r['l1']:.4f} | {r['reversal']:.4f} | {r['rebound']:.3f} | "
                     f"{r['kinetic_fraction']:.3f} | {r['energy_drift']:.1e} | {steps} | "
                     f"{wall:.2f} |")
    fine = rows[("muscl", max(n for n, m in CASES if m == "muscl"))]
    lines += ["", "The wall holds the exact plateau (to %.2f %% at the finest N) and returns "
              "the bar at %.3f of its impact speed; what is lost went into the ringing behind "
              "the fronts (method muscl's central gradient spreads the initial velocity step, "
              "section 13's elastic fronts), and kinetic plus internal energy stays at "
              "round-off. test_solid_wall.py asserts the plateau within 1 %%, the rebound "
              "above 0.9 and the energy to 1e-12; test_strength.py that two bar halves "
              "colliding head on across a slipping contact (the wall's plane of symmetry) "
              "hold the same plateau." %
              (100 * abs(fine["plateau"]), fine["rebound"]), ""]
    return lines
