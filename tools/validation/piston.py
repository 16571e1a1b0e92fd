"""Section 14: boundaries. A piston driving a shock into gas at rest (examples/piston), the
piston moved by another fix (fix setforce on particles of the fix group, or fix move outside
it), against the exact piston solution (tools/piston_report.py); a water column at rest under
gravity between walls of boundary particles (examples/hydrostatic) against the exact
hydrostatic state (tools/hydrostatic_report.py); the dam break (tools/validation/dam_break.py)."""

import json

from riemann_sph_tools import runner as lammps
from validation import dam_break, solid_wall


def section(tmp):
    lines = ["## 14. Boundaries: a piston driven by another fix, walls of boundary particles", "",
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
    stopped = any("stopped" in line for line in lines[-4:])
    lines += ["", "Method muscl holds the exact plateau to 0.2 % with either piston "
              "(test_piston.py asserts 1 %). The paper's scheme does not get there: where it "
              "runs (at its default Courant factor, 0.85 of the 1D limit gamma/2: section 5), "
              "its continuity equation (14) leaves the post-shock density "
              "low and the shock ahead (section 1's deficit)" +
              ("; where it stops, the particles next to the piston or the wall have outgrown "
               "the neighbour cutoff." if stopped else "."), ""]
    lines += hydrostatic(tmp)
    lines += dam_break.section(tmp)
    lines += solid_wall.section(tmp)
    return lines


def hydrostatic(tmp):
    lines = ["### Walls of boundary particles: a water column at rest (`examples/hydrostatic`)", "",
             "2D, 10 x 20 particles of 1 cm, water-c20 (rho0 = 1000 kg/m^3, C0 = 20 m/s), "
             "g = 9.81 m/s^2, 10^4 steps; walls: three layers of particles below and beside "
             "the column outside fix sph/riemann's group (at rest); walls `set`: the hydrostatic "
             "density and mass set in them once; walls `extrapolate`: set at rho0, their "
             "pressure extrapolated from the water at every step (`pair_style ... wall 2`, eq. "
             "(27) of Adami, Hu & Adams 2012, with the water's velocity mirrored in the wall). "
             "Errors against rho = rho0 (1 + g (H - y)"
             " / C0^2): speed / sqrt(2 g H); density L1 and largest over the bulk (all but the "
             "two top rows) / the hydrostatic range rho0 g H / C0^2 (4.9 kg/m^3); the top row's "
             "mean error / that range; the slope d rho/dy through the bulk / (-rho0 g / C0^2); "
             "the drift of the centre of mass in spacings (fix wall/reflect: -4, a 20 % "
             "compaction). test_hydrostatic.py asserts speed < 1 %, |drift| < 0.25, slope "
             "within 5 %.", "",
             "method default is method muscl (for a liquid: the density integrated by (14), "
             "the contact states reconstructed; the default since 2026-12-24); `paper`: the "
             "paper's scheme (the default for liquids before); `limited`: the paper's scheme "
             "with `dissipation limited` (the low-dissipation contact of Zhang, Hu & Adams "
             "2017, section 10), also run for 2 x 10^4 steps.", "",
             "| method | walls | speed max | rho L1 | rho max | top row | slope | centre drift "
             "| steps | wall s |", "|---|---|---|---|---|---|---|---|---|---|"]
    res = {}
    cases = [(method, walls, 10000) for walls in ("set", "extrapolate")
             for method in ("default", "paper", "limited")]
    cases += [("limited", walls, 20000) for walls in ("set", "extrapolate")]
    for method, walls, steps in cases:
        res[(method, walls, steps)] = e = hydrostatic_case(tmp, method, walls, steps)
        if "stopped" in e:
            lines.append(f"| {method} | {walls} | stopped: {e['stopped'][:110]} | | | | | "
                         f"| {steps} | |")
            continue
        lines.append(f"| {method} | {walls} | {e['speed_max']:.2g} | {e['rho_l1']:.3f} | "
                     f"{e['rho_max']:.3f} | {e['rho_top']:+.3f} | {e['slope']:.4f} | "
                     f"{e['centre_drift']:+.3f} | {e['steps']} | {e['loop']:.2f} |")
    limited = [r for (m, w, n), r in res.items() if m == "limited" and n == 10000]
    paper = [r for (m, w, n), r in res.items() if m == "paper"]
    if all("stopped" not in r for r in limited + paper):
        lines += ["", "With `dissipation limited` the column keeps its density (bulk L1 %.4f to "
                  "%.4f of the range against %.4f to %.4f) but not its rest: the start's "
                  "imbalance sets the particle columns next to the side walls sliding up and down "
                  "along them, which no pair damps any more, "
                  "%.1f to %.1f %% of sqrt(2 g H) after 10^4 steps (test_hydrostatic.py asks "
                  "below 1 %%), where the paper's full contact damps the column to %.1f to "
                  "%.1f %%; %s."
                  % (min(r["rho_l1"] for r in limited), max(r["rho_l1"] for r in limited),
                     min(r["rho_l1"] for r in paper), max(r["rho_l1"] for r in paper),
                     100 * min(r["speed_max"] for r in limited),
                     100 * max(r["speed_max"] for r in limited),
                     100 * min(r["speed_max"] for r in paper),
                     100 * max(r["speed_max"] for r in paper), long_run_text(res)), ""]
    res = {(m, w): r for (m, w, n), r in res.items() if n == 10000 and "stopped" not in r}
    if all((m, w) in res for m in ("default", "paper") for w in ("set", "extrapolate")):
        d, p = res["default", "set"], res["paper", "set"]
        de, pe = res["default", "extrapolate"], res["paper", "extrapolate"]
        lines += ["", "The default damps only the part of a contact's jump that the particles' "
                  "linear profiles do not carry, yet the column stays at rest: %.2g %% of sqrt(2 "
                  "g H) with walls `set` (the paper's scheme %.2g %%), %.2g %% with walls "
                  "`extrapolate` (%.2g %%). The start's imbalance is a smooth field, which "
                  "neither damps, while the lattice-scale sliding of the particle columns along "
                  "the walls that `dissipation limited` lets grow is a jump between neighbours, "
                  "which the limiter hands back to the full contact. Its density stays within "
                  "L1 %.4f of the range (paper %.4f) with walls `set` and %.4f (%.4f) with "
                  "`extrapolate` (its wall pairs take the water's pressure gradient on both "
                  "sides, theory section 18), %.3f of the range off at most there (%.3f); the "
                  "top row sits %+.3f of the "
                  "range off (%+.3f) and the centre moves by %+.3f spacings (%+.3f)."
                  % (100 * d["speed_max"], 100 * p["speed_max"], 100 * de["speed_max"],
                     100 * pe["speed_max"], d["rho_l1"], p["rho_l1"], de["rho_l1"],
                     pe["rho_l1"], de["rho_max"], pe["rho_max"], d["rho_top"], p["rho_top"],
                     d["centre_drift"], p["centre_drift"]), ""]
    lines += ["Regenerate: `tools/validate --only piston` (one case: `tools/lmp -in "
              "examples/hydrostatic/in.hydrostatic -var method paper -var walls extrapolate`).",
              ""]
    return lines


def long_run_text(res):
    """What the 2 x 10^4-step runs of dissipation limited show, from their rows."""
    parts = []
    for (m, walls, n), r in res.items():
        if m != "limited" or n != 20000:
            continue
        if "stopped" in r:
            parts.append(f"with walls `{walls}` the run of 2 x 10^4 steps stops ("
                         f"{r['stopped'].split(':', 1)[-1].split('(')[0].strip()}): a particle "
                         "leaves the box, over a side wall whose top is level with the water's "
                         "surface")
        else:
            parts.append(f"with walls `{walls}` it is {100 * r['speed_max']:.1f} % after "
                         "2 x 10^4 steps")
    return "; ".join(parts)


def hydrostatic_case(tmp, method, walls, steps=10000):
    """The errors of one water column (tools/hydrostatic_report.py) with its steps and loop
    time, or {'stopped': the error line}; method 'limited': dissipation limited, which
    selects the paper's scheme when no method is given."""
    out = tmp / f"hydrostatic_{method}_{walls}_{steps}"
    variables = {"method": method, "walls": walls, "out": out, "steps": steps}
    if method == "limited":
        variables.update(method="default", extra="dissipation limited")
    done = lammps.run_example("hydrostatic/in.hydrostatic", variables, check=False)
    loops = lammps.loops(done.stdout)
    path = out / f"hydrostatic_{variables['method']}_{walls}.json"
    if done.returncode != 0 or not path.exists():
        return {"stopped": lammps.error_line(done.stdout)}
    e = json.loads(path.read_text())
    e["steps"] = sum(l.steps for l in loops)
    e["loop"] = sum(l.time for l in loops)
    return e
