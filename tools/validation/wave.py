"""Section 17: sound in a liquid. A standing acoustic wave in water-c20 (examples/liquid-wave)
against linear acoustics, with the default (method muscl), the paper's scheme and LAMMPS's
sph/taitwater (the SPH package's weakly compressible SPH) in the same LAMMPS."""

import json

import convergence
from validation.common import run_loops, save_figure

RESOLUTIONS = (16, 32, 64, 128, 256)
# (row label, example, variables): LAMMPS's sph/taitwater at the alpha of its own examples
# (water_collapse: 1.0) and at a tenth of it
VARIANTS = [("default (method muscl)", "liquid-wave/in.wave", {}, "default"),
            ("method paper", "liquid-wave/in.wave", {"method": "paper"}, "paper"),
            ("sph/taitwater alpha 1", "liquid-wave/in.wave.taitwater", {}, "taitwater"),
            ("sph/taitwater alpha 0.1", "liquid-wave/in.wave.taitwater", {"alpha": 0.1},
             "taitwater")]
TARGET_ORDER = 1.5    # a second-order scheme in smooth flow, less the pre-asymptotic range


def at_equal_time(rows, label, other):
    """OTHER's L1 at each of LABEL's loop times (log-log interpolation inside OTHER's range)
    over LABEL's L1, as {n: ratio}."""
    theirs = rows[other].values()
    costs, errors = [r["loop"] for r in theirs], [r["l1"] for r in theirs]
    ratios = {}
    for n, r in rows[label].items():
        l1 = convergence.error_at_cost(costs, errors, r["loop"])
        if l1 is not None:
            ratios[n] = l1 / r["l1"]
    return ratios


def plot(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for label, runs in rows.items():
        ns = sorted(runs)
        axes[0].loglog(ns, [runs[n]["l1"] for n in ns], "o-", label=label)
        axes[1].loglog([runs[n]["loop"] for n in ns], [runs[n]["l1"] for n in ns], "o-",
                       label=label)
    axes[0].set_xlabel("particles per wavelength n")
    axes[1].set_xlabel("loop time (s)")
    for ax in axes:
        ax.set_ylabel("L1 |u - u_exact| / U at t = 2 L / C0")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    return save_figure(fig, "liquid_wave.png")


def section(tmp):
    rows = {}
    failed = []
    for label, example, variables, stem in VARIANTS:
        rows[label] = {}
        for n in RESOLUTIONS:
            out = tmp / ("wave_%s_%d" % (label.replace(" ", "_").replace("/", "_"), n))
            done, loop, steps = run_loops(example, n=n, out=out, **variables)
            path = out / ("wave_n%d_%s.json" % (n, stem))
            if done.returncode != 0 or not path.exists():
                failed.append("%s at n = %d" % (label, n))
                continue
            r = json.loads(path.read_text())
            r["loop"] = loop
            rows[label][n] = r
    default, paper = rows[VARIANTS[0][0]], rows[VARIANTS[1][0]]
    ns = [n for n in RESOLUTIONS if n in default]
    l1 = [default[n]["l1"] for n in ns]
    orders = convergence.observed_orders(ns, l1)
    lines = ["## 17. Sound in a liquid: a standing acoustic wave (`examples/liquid-wave`)", "",
             "water-c20 (rho0 = 1000 kg/m^3, C0 = 20 m/s, P = (rho - rho0) C0^2) at rest on a "
             "periodic 2D strip one wavelength L = 0.1 m long (n particles along it, 4 rows "
             "across), started with u = U sin(2 pi x / L), U = 2e-4 m/s; exact (linear "
             "acoustics): u = U sin(2 pi x / L) cos(2 pi C0 t / L), compared at t = 2 L / C0 "
             "(two periods) by L1 = the mean of |u - u_exact| / U over the particles. A case "
             "no default was chosen on: smooth, linear, and what a scheme's dissipation and "
             "dispersion do to sound. LAMMPS's sph/taitwater (SPH package, in the same LAMMPS: "
             "Tait's EOS with the same linear sound speed, Lucy's kernel with support h = 2.1 "
             "dx, Monaghan's artificial viscosity alpha, a fixed step 0.1 h / C0: the settings "
             "of its water_collapse example, alpha = 1) and at alpha = 0.1.", "",
             "Regenerate: `tools/validate --only wave` (one run: `tools/lmp -in "
             "examples/liquid-wave/in.wave -var n 64`, `-var method paper`; `tools/lmp -in "
             "examples/liquid-wave/in.wave.taitwater -var n 64 -var alpha 0.1`).", "",
             "No issue sets a target here; test_liquid_wave.py asserts the default's order "
             "of at least %.1f from n = 32 to 64 (a second-order scheme in smooth flow, with "
             "room for the pre-asymptotic range): measured %.2f from n = %d to %d." % (
                 TARGET_ORDER, orders[1], ns[1], ns[2]), "",
             "| scheme | n | L1 | order | steps | loop s |", "|---|---|---|---|---|---|"]
    for label, runs in rows.items():
        keys = sorted(runs)
        steps = convergence.observed_orders(keys, [runs[m]["l1"] for m in keys]) \
            if len(keys) > 1 else []
        for k, n in enumerate(keys):
            o = steps[k - 1] if k > 0 else None
            lines.append("| %s | %d | %.3g | %s | %d | %.3g |" % (
                label, n, runs[n]["l1"], "%.2f" % o if o is not None else "-", runs[n]["steps"],
                runs[n]["loop"]))
    if failed:
        lines += ["", "Stopped: " + ", ".join(failed) + "."]
    lines += ["", "![liquid wave](figures/%s)" % plot(rows).name, ""]
    tait1, tait01 = rows[VARIANTS[2][0]], rows[VARIANTS[3][0]]
    eq1 = at_equal_time(rows, VARIANTS[0][0], VARIANTS[2][0])
    eq01 = at_equal_time(rows, VARIANTS[0][0], VARIANTS[3][0])
    eqp = at_equal_time(rows, VARIANTS[0][0], VARIANTS[1][0])
    def ratios(d):
        return ", ".join("%.3g at n = %d" % (v, n) for n, v in sorted(d.items())) or "none"

    def last_order(runs):
        keys = sorted(runs)[-2:]
        return convergence.observed_orders(keys, [runs[n]["l1"] for n in keys])[0]

    best01 = min(tait01, key=lambda n: tait01[n]["l1"])
    lines += ["The default's L1 falls at orders %s from n = %d on: the limited reconstruction "
              "leaves a smooth wave's contacts without jumps, so its contact solutions add "
              "almost no dissipation, and what is left is the scheme's dispersion. The "
              "paper's first-order contact damps the wave: L1 %.3g at n = %d, order %.2f. "
              "LAMMPS's sph/taitwater with alpha = 1 damps it too (L1 %.3g at n = %d, order "
              "%.2f); with alpha = 0.1 its lowest L1 is %.3g at n = %d, and at n = %d it is "
              "%.3g: with less artificial viscosity the lattice's particle noise at h = 2.1 dx "
              "is not damped (at alpha = 0.01 the n = 128 run's L1 was 5, measured). At equal "
              "wall time (the other scheme's L1, interpolated in log L1 against log loop "
              "time, over the default's): sph/taitwater alpha 1: %s; alpha 0.1: %s; the "
              "paper's scheme: %s." % (
                  ", ".join("%.2f" % o for o in orders), ns[0], paper[max(paper)]["l1"],
                  max(paper), last_order(paper), tait1[max(tait1)]["l1"], max(tait1),
                  last_order(tait1), tait01[best01]["l1"], best01, max(tait01),
                  tait01[max(tait01)]["l1"], ratios(eq1), ratios(eq01), ratios(eqp)), ""]
    return lines
