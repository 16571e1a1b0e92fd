"""Section 10: a liquid. The standing sound wave of examples/liquid-wave with sph/riemann's
default (method muscl for a liquid) against LAMMPS's pair_style sph/taitwater in the same
LAMMPS: throughput and error against cost at several resolutions."""

import dataclasses
import json

import convergence

from riemann_sph_tools import REPO
from riemann_sph_tools.markdown import md_table
from riemann_sph_tools.runner import LammpsError, Run
from benchmarks.common import (LOAD_HEADER, figure_footer, figure_lines, fmt_rate,
                               load_cells, style_points)

WAVE_INPUT = REPO / "examples" / "liquid-wave" / "in.wave"
TAIT_INPUT = REPO / "examples" / "liquid-wave" / "in.wave.taitwater"
# key, label, input, extra -var pairs, the stem of the input's JSON report
LIQUID_STYLES = (("riemann", "sph/riemann (default)", WAVE_INPUT, (), "default"),
                 ("tait1", "sph/taitwater alpha 1", TAIT_INPUT, (), "taitwater"),
                 ("tait01", "sph/taitwater alpha 0.1", TAIT_INPUT, (("alpha", 0.1),),
                  "taitwater"))
LABEL = {s[0]: s[1] for s in LIQUID_STYLES}


@dataclasses.dataclass
class LiquidPoint:
    style: str    # a key of LIQUID_STYLES
    n: int        # particles per wavelength
    run: Run
    l1: float     # mean |u - u_exact| / U at t = 2 L / C0


def bench_liquid(runner, mode):
    """examples/liquid-wave with sph/riemann and sph/taitwater at each of mode.liquid_sizes,
    one rank, the cases interleaved. Returns a list of LiquidPoint."""
    cases, reports = {}, {}
    for n in mode.liquid_sizes:
        for style, _, path, extra, stem in LIQUID_STYLES:
            out = runner.workdir / "liquid" / ("%s_n%d" % (style, n))
            out.mkdir(parents=True, exist_ok=True)
            args = ["-in", path, "-var", "n", n, "-var", "out", out]
            for name, value in extra:
                args += ["-var", name, value]
            cases[(style, n)] = ("liquid_%s_n%d" % (style, n), 1, args, REPO)
            reports[(style, n)] = out / ("wave_n%d_%s.json" % (n, stem))
    best = runner.best_of(mode.bar_repeats, mode.retries, cases)
    points = []
    for (style, n), run in sorted(best.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        try:
            report = json.loads(reports[(style, n)].read_text())
        except (OSError, ValueError) as err:
            raise LammpsError("%s: cannot read %s: %s" % (run.label, reports[(style, n)], err))
        points.append(LiquidPoint(style, n, run, report["l1"]))
    return points


def equal_time(points, style):
    """sph/riemann's points inside STYLE's loop-time range: STYLE's L1 at that loop time
    (log-log interpolation) over sph/riemann's, as [(point, ratio)]."""
    other = [p for p in points if p.style == style]
    costs, errors = [p.run.loop_time for p in other], [p.l1 for p in other]
    out = []
    for p in sorted((p for p in points if p.style == "riemann"), key=lambda p: p.n):
        l1 = convergence.error_at_cost(costs, errors, p.run.loop_time)
        if l1 is not None:
            out.append((p, l1 / p.l1))
    return out


def plot_liquid(points, prov, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4.4))
    for style, label, *_ in LIQUID_STYLES:
        ps = sorted((p for p in points if p.style == style), key=lambda p: p.n)
        if not ps:
            continue
        ax.plot([p.run.loop_time for p in ps], [p.l1 for p in ps], marker="o", label=label)
        for p in ps:
            ax.annotate("n=%d" % p.n, (p.run.loop_time, p.l1), textcoords="offset points",
                        xytext=(4, 4), fontsize=7)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("loop time, one rank (s)")
    ax.set_ylabel("L1 |u - u_exact| / U")
    ax.set_title("standing sound wave in water, two periods (lower left is better)",
                 fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    figure_footer(fig, prov)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def liquid_section(points, figure, stamp_md):
    out = ["## 10. A liquid: sph/riemann against LAMMPS's sph/taitwater", ""]
    if not points:
        return out + ["Not measured.", ""]
    by = {(p.style, p.n): p for p in points}
    ns = sorted({p.n for p in points})
    out += ["The standing sound wave of [validation](validation.md) section 17 "
            "(`examples/liquid-wave`): water at rest on a periodic 2D strip one wavelength "
            "L = 0.1 m long, n particles along it and 4 across, started with u = U "
            "sin(2 pi x / L), U / C0 = 1e-5, C0 = 20 m/s; L1 = the mean of |u - u_exact| / U "
            "at t = 2 L / C0 against linear acoustics. One rank, the same LAMMPS binary, n = "
            "%s." % ", ".join(str(n) for n in ns), "",
            "- sph/riemann: `examples/liquid-wave/in.wave -var n N -var out DIR`, water-c20 "
            "(P = (rho - rho0) C0^2), the defaults: method muscl for a liquid (the continuity "
            "(14) on limited reconstructed contact states, smoothing 1, kick-drift-kick, "
            "the adaptive step (B.17) at beta 0.3).",
            "- sph/taitwater: `examples/liquid-wave/in.wave.taitwater -var n N [-var alpha "
            "0.1] -var out DIR`, Tait's EOS with the same C0, Lucy's kernel of support h = 2.1 "
            "dx, `fix sph`, a fixed step 0.1 h / C0, Monaghan's artificial viscosity alpha = 1 "
            "(the value of LAMMPS's examples/PACKAGES/sph/water_collapse) and 0.1.", ""]
    rows = []
    for label, n, p in style_points(by, LIQUID_STYLES, ns):
        r = p.run
        rows.append([label, n, r.atoms, r.steps,
                     " / ".join("%.4g" % t for t in r.loop_times), "%.4g" % r.loop_time,
                     fmt_rate(r.particle_steps_per_s), "%.1f" % r.ave_neighs,
                     "%.3g" % p.l1] + load_cells(r))
    out.append(md_table(["style", "n", "particles", "steps", "loop times (s)",
                         "min loop time (s)", "particle-steps/s", "Ave neighs/atom", "L1"]
                        + LOAD_HEADER, rows))
    out.append("")
    orders = {}
    for style, *_ in LIQUID_STYLES:
        ps = sorted((p for p in points if p.style == style), key=lambda p: p.n)
        if len(ps) >= 2 and all(p.l1 > 0 for p in ps):
            orders[style] = convergence.observed_orders([p.n for p in ps], [p.l1 for p in ps])
    ratios = {style: equal_time(points, style) for style, *_ in LIQUID_STYLES[1:]}
    out.append("**At equal wall time**, the other style's L1 at each sph/riemann run's loop "
               "time (interpolated in log L1 against log loop time, inside its range) over "
               "sph/riemann's: %s. Observed orders of L1 from one n to the next: %s."
               % ("; ".join("%s: %s" % (LABEL[style], ", ".join(
                   "%.3g at n = %d" % (q, p.n) for p, q in rs) or "no run inside its range")
                            for style, rs in ratios.items()),
                  "; ".join("%s %s" % (LABEL[style], ", ".join("%.2f" % o for o in v))
                            for style, v in orders.items())))
    out.append("")
    out += figure_lines("liquid wave", figure, stamp_md)
    return out, ratios
