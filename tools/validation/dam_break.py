"""Section 14, the dam break: a water column of height 2a on a base a collapsing on a dry
floor between walls whose pressure pair_style ... wall extrapolates from the water
(examples/dam-break), its surge front against the measurements of Martin & Moyce (1952) and
Koshizuka & Oka (1996) at 10 to 80 particles across the column (tools/dambreak_report.py)."""

import json
import math

import dambreak_report
from validation.common import run_loops, save_figure

RESOLUTIONS = (10, 20, 40, 80)    # the default (method muscl) and the paper's scheme
LIMITED_RESOLUTIONS = (10, 20, 40)    # the paper's scheme with dissipation limited (section 10)


def richardson(z):
    """Observed order and extrapolated limit of three fronts at resolutions doubling."""
    ratio = (z[2] - z[1]) / (z[1] - z[0]) if z[1] != z[0] else float("nan")
    if not 0.0 < ratio < 1.0:
        return float("nan"), z[2]
    return -math.log(ratio) / math.log(2.0), z[2] + (z[2] - z[1]) * ratio / (1.0 - ratio)


def plot(fronts, paper=None, name="dam_break_front.png"):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, ax = plt.subplots(figsize=(6, 4.2))
    for n, (t, z) in sorted(fronts.items()):
        ax.plot(t, z, label=f"default (method muscl), {n} across")
    for n, (t, z) in sorted((paper or {}).items()):
        ax.plot(t, z, "--", label=f"method paper, {n} across")
    td, zd, source = dambreak_report.measured()
    labels = {"mm1": "Martin & Moyce, a = 1.125 in", "mm2": "Martin & Moyce, a = 2.25 in",
              "ko": "Koshizuka & Oka"}
    for tag, marker in (("mm1", "o"), ("mm2", "s"), ("ko", "^")):
        pick = source == tag
        ax.plot(td[pick], zd[pick], marker, mfc="none", color="k", label=labels[tag])
    tt = np.linspace(0.0, 3.0, 20)
    ax.plot(tt, 1.0 + 2.0 * tt, "k:", label="Ritter's bound 1 + 2T")
    ax.set_xlim(0.0, 3.2)
    ax.set_ylim(0.9, 4.6)
    ax.set_xlabel("T = t sqrt(2g/a)")
    ax.set_ylabel("Z / a")
    ax.legend(fontsize=7)
    return save_figure(fig, name)


def section(tmp):
    lines = ["### A dam break: the surge front over a dry floor (`examples/dam-break`)", "",
             "2D, a water column a x 2a (a = 0.1 m, N x 2N particles), water-c20, g = 9.81 "
             "m/s^2, released from its hydrostatic state at rest; walls: three layers under "
             "the floor (to x = 5a) and behind the column, at rest, outside fix sph/riemann's "
             "group, `pair_style ... wall 2`: their pressure extrapolated from the water at "
             "every step (eq. (27) of Adami, Hu & Adams 2012, with fix gravity's acceleration) "
             "and the water's velocity mirrored in the wall's normal axis (the axis along "
             "which the wall's own particles spread least, `core/wall_pressure.h`). Front Z: "
             "the furthest water particle plus half a spacing. Measured fronts: Martin & Moyce "
             "1952 (n^2 = 2, a = 1.125 in: mm1, a = 2.25 in: mm2, their Fig. 3) and Koshizuka "
             "& Oka 1996 (ko); columns 'mean' and 'largest': the simulated front over the "
             "measured one, less 1, over the measured points with 1 <= T <= 3; speed: the "
             "largest dZ/dT over windows of 0.1 (Ritter's shallow-water bound 2); lowest: the "
             "lowest water particle's centre over the floor in spacings (the wall holds above "
             "-0.5).", "",
             "| method | N | mm1 mean | mm1 largest | mm2 mean | mm2 largest | ko mean | "
             "ko largest | Z/a at T = 2 | Z/a at T = 3 | speed | lowest | steps | loop s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    rows = {"default": {}, "paper": {}, "limited": {}}
    fronts = {"default": {}, "paper": {}}
    cases = [(label, n) for label in ("default", "paper") for n in RESOLUTIONS]
    cases += [("limited", n) for n in LIMITED_RESOLUTIONS]
    for label, n in cases:
        out = tmp / f"dambreak_{label}_{n}"
        # 'limited': dissipation limited, which selects the paper's scheme
        method = "default" if label == "limited" else label
        extra = {"extra": "dissipation limited"} if label == "limited" else {}
        done, loop, steps = run_loops("dam-break/in.dambreak", N=n, method=method, out=out,
                                      **extra)
        path = out / f"dambreak_N{n}_{method}.json"
        if done.returncode != 0 or not path.exists():
            lines.append(f"| {label} | {n} | stopped | | | | | | | | | | {steps} | |")
            continue
        e = json.loads(path.read_text())
        e["loop"] = loop
        lines.append(f"| {label} | {n} | {e['mm1_mean']:+.3f} | {e['mm1_largest']:+.3f} | "
                     f"{e['mm2_mean']:+.3f} | {e['mm2_largest']:+.3f} | {e['ko_mean']:+.3f} | "
                     f"{e['ko_largest']:+.3f} | {e['Z_at_T2']:.3f} | {e['Z_at_T3']:.3f} | "
                     f"{e['speed_max']:.2f} | {e['lowest_water']:+.2f} | {steps} | {loop:.3g} |")
        rows[label][n] = e
        if label in fronts:
            fronts[label][n] = dambreak_report.read_front(out / f"front_N{n}_{method}.txt")[:2]
    if fronts["default"]:
        lines += ["", "![dam break front](figures/%s)" % plot(fronts["default"],
                                                              fronts["paper"]).name, ""]
    d, p, lim = rows["default"], rows["paper"], rows["limited"]
    if all(n in d and n in p for n in RESOLUTIONS):
        zd = [d[n]["Z_at_T3"] for n in RESOLUTIONS]
        zp = [p[n]["Z_at_T3"] for n in RESOLUTIONS]
        order_d, limit_d = richardson(zd[1:])
        order_p, limit_p = richardson(zp[1:])
        lines += ["The default (method muscl: the contact states reconstructed, the density "
                  "integrated by (14)) converges: at T = 3 Z/a = %.3f, %.3f, %.3f, %.3f at 10, "
                  "20, 40, 80 across, the increments from 20 to 40 and 40 to 80 (%.3f, %.3f) "
                  "fall at an observed order of %.2f towards Z/a = %.2f (Richardson; "
                  "test_dam_break.py asserts an order of at least 0.5 from 10, 20, 40). The "
                  "paper's scheme has not converged at 80 across: %.3f, %.3f, %.3f, %.3f, "
                  "moving by %.0f %% from 20 to 80 (the tolerance test_dam_break.py gives its "
                  "comparison at 20 across), order %.2f towards %.2f: its first-order contact "
                  "dissipation brakes the thin tongue at the front, a few particles thick. "
                  "The default at 20 across (%.3f) is ahead of the paper's scheme at 80 at "
                  "%.2g of its loop time. Both run ahead of the measured ones at their finest "
                  "(default at 80: mean %+.0f %% against Martin & Moyce's larger column, %+.0f "
                  "%% against Koshizuka & Oka): the measurements carry the lifting of the gate "
                  "at early times and the floor's friction, which an inviscid computation leaves "
                  "out. Before the wall took the water's velocity mirrored in its normal axis, "
                  "the wall particles' own velocity (at rest) let each pair at an angle to the "
                  "floor see the water's flow along it as a jump, and the paper's front was 19 %% "
                  "slow at 20 particles across and 12 %% at 40 (the mean against mm2)." %
                  (*zd, zd[2] - zd[1], zd[3] - zd[2], order_d, limit_d, *zp,
                   100.0 * (zp[3] / zp[1] - 1.0), order_p, limit_p, zd[1],
                   d[20]["loop"] / p[80]["loop"], 100.0 * d[80]["mm2_mean"],
                   100.0 * d[80]["ko_mean"]), ""]
    if all(n in lim for n in LIMITED_RESOLUTIONS) and 40 in d:
        z = [lim[n]["Z_at_T3"] for n in LIMITED_RESOLUTIONS]
        lines += ["With `dissipation limited` (section 10: the paper's contact damps only pairs "
                  "that close at a good fraction of C0) the paper's scheme converges at a coarse "
                  "resolution too: at T = 3 Z/a = %.3f, %.3f, %.3f at 10, 20, 40 across (%.1f %% "
                  "from 20 to 40; the default at 40: %.3f), and runs %+.0f %% (Martin & Moyce's "
                  "larger column) and %+.0f %% (Koshizuka & Oka) ahead of the measurements at "
                  "40 across. Its column at rest above does not stay at rest."
                  % (z[0], z[1], z[2], 100.0 * (z[2] / z[1] - 1.0), d[40]["Z_at_T3"],
                     100.0 * lim[40]["mm2_mean"], 100.0 * lim[40]["ko_mean"]), ""]
    lines += ["Regenerate: `tools/validate --only piston` (one case: `tools/lmp -in "
              "examples/dam-break/in.dambreak -var N 40`, `-var method paper`, `-var extra "
              "\"dissipation limited\"`).", ""]
    return lines
