"""Section 8: an elastic bar (examples/elastic-bar) against LAMMPS's pair_style smd/ulsph:
throughput, neighbours, and error against cost at several resolutions."""

import dataclasses
import math

import convergence

from riemann_sph_tools import REPO, dumps
from riemann_sph_tools.markdown import md_table
from riemann_sph_tools.runner import LammpsError, Run
from benchmarks.common import LOAD_HEADER, figure_footer, fmt_rate, load_cells, style_points


# the elastic bar against smd/ulsph (section 8), as examples/elastic-bar
BAR_INPUT = REPO / "examples" / "elastic-bar" / "in.bar"
BAR_ULSPH_INPUT = REPO / "examples" / "elastic-bar" / "in.bar.ulsph"
BAR_L = 0.1
BAR_NY = 4
BAR_V = 1.0
BAR_RHO = 2700.0
BAR_K = 73e9
BAR_G = 23e9
BAR_CL = math.sqrt((BAR_K + 4.0 * BAR_G / 3.0) / BAR_RHO)
BAR_STRESS = -BAR_RHO * BAR_CL * BAR_V          # the plateau sigma_xx behind the fronts
BAR_STYLES = (("riemann", "sph/riemann", BAR_INPUT, "riemann_N%d.dump", "v_sigma"),
              ("ulsph", "smd/ulsph (LAMMPS)", BAR_ULSPH_INPUT, "ulsph_N%d.dump", "c_stress[1]"))
# each style's kernel support in lattice spacings: sph/riemann 2 eta D with method muscl's
# 3D smoothing for solids eta = 1.5 (SOLID_MUSCL_SMOOTHING of src/pair_sph_riemann_settings.cpp,
# doc/pair_sph_riemann.md), D = dx on this lattice; smd/ulsph r_i + r_j = 2 dx
BAR_SUPPORT = {"riemann": 3.0, "ulsph": 2.0}


@dataclasses.dataclass
class BarPoint:
    style: str           # riemann / ulsph
    n: int               # particles along the bar
    run: Run
    final_time: float
    l1: float            # mean |sigma_xx - exact| / |plateau|
    plateau: float       # mean sigma_xx in the inner half of the plateau / exact - 1
    front: float         # mean distance of the two half-plateau crossings from the exact
                         # fronts, in lattice spacings (> 0: ahead)
    neighbours: float    # particles within the style's kernel support (BAR_SUPPORT), per
                         # particle (both of a pair count)
    profile: tuple       # (x, sigma) sorted by x, for the figure

    @property
    def dx(self):
        return BAR_L / self.n

    @property
    def ns_per_neighbour_pair(self):
        """Pair time (all ranks) per step and kernel-neighbour pair."""
        pairs = self.run.steps * self.run.atoms * self.neighbours / 2.0
        return self.run.sections["Pair"]["avg"] * self.run.nprocs / pairs * 1e9


def bar_exact(x, t):
    """Exact sigma_xx of the colliding halves at time t: the plateau between the fronts."""
    import numpy as np
    return np.where(np.abs(x - 0.5 * BAR_L) < BAR_CL * t, BAR_STRESS, 0.0)


def kernel_neighbours(x, y, z, support, ly, lz):
    """Mean number of other particles within the distance SUPPORT (periodic in y and z)."""
    import numpy as np
    from scipy.spatial import cKDTree
    base = np.column_stack([x, y, z])
    images = [base + [0.0, a * ly, b * lz] for a in (-1, 0, 1) for b in (-1, 0, 1)]
    tree = cKDTree(np.vstack(images))
    counts = tree.query_ball_point(base, r=support * (1.0 - 1e-9), return_length=True)
    return float(np.mean(counts) - 1.0)


def bar_errors(x, sigma, t, dx):
    """(L1, plateau error, front error in dx) of one bar profile against bar_exact."""
    import numpy as np
    l1 = float(np.mean(np.abs(sigma - bar_exact(x, t))) / abs(BAR_STRESS))
    reach = BAR_CL * t
    inner = np.abs(x - 0.5 * BAR_L) < 0.5 * reach
    plateau = float(sigma[inner].mean() / BAR_STRESS - 1.0)
    # the half-plateau crossings: columns (mean over the cross-section) along x
    order = np.argsort(x)
    xs, ss = x[order], sigma[order]
    cols = np.round(xs / dx).astype(int)
    keys, start = np.unique(cols, return_index=True)
    xc = np.add.reduceat(xs, start) / np.diff(np.append(start, len(xs)))
    sc = np.add.reduceat(ss, start) / np.diff(np.append(start, len(xs)))
    half = 0.5 * BAR_STRESS
    fronts = []
    for side in (-1, 1):
        sel = (xc - 0.5 * BAR_L) * side >= 0
        xs_, ss_ = xc[sel], sc[sel]
        if side < 0:
            xs_, ss_ = xs_[::-1], ss_[::-1]
        # walk from the middle outwards to the first column above half the plateau
        k = np.argmax(ss_ > half) if np.any(ss_ > half) else None
        if not k:
            return l1, plateau, float("nan")
        a, b = ss_[k - 1], ss_[k]
        xf = xs_[k - 1] + (half - a) / (b - a) * (xs_[k] - xs_[k - 1])
        fronts.append(abs(xf - 0.5 * BAR_L) - reach)
    return l1, plateau, float(np.mean(fronts) / dx)


def bench_bar(runner, mode):
    """examples/elastic-bar in.bar (sph/riemann) and in.bar.ulsph (smd/ulsph) at each of
    mode.bar_sizes, one rank, the cases interleaved. Returns a list of BarPoint."""
    cases, outs = {}, {}
    for n in mode.bar_sizes:
        for style, _, path, dump, _ in BAR_STYLES:
            out = runner.workdir / "bar" / ("%s_N%d" % (style, n))
            out.mkdir(parents=True, exist_ok=True)
            cases[(style, n)] = ("bar_%s_N%d" % (style, n), 1,
                                 ["-in", path, "-var", "N", n, "-var", "ny", BAR_NY,
                                  "-var", "out", out], REPO)
            outs[(style, n)] = out / (dump % n)
    best = runner.best_of(mode.bar_repeats, mode.retries, cases)
    points = []
    for (style, n), run in sorted(best.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        column = {s[0]: s[4] for s in BAR_STYLES}[style]
        try:
            _, _, cols = dumps.read_last_snapshot(outs[(style, n)])
        except (OSError, ValueError) as err:
            raise LammpsError("%s: cannot read %s: %s" % (run.label, outs[(style, n)], err))
        if run.final_time is None:
            raise LammpsError("%s printed no final time" % run.label)
        if len(cols["x"]) != run.atoms:
            raise LammpsError("%s: %d particles in the dump, LAMMPS ran %d"
                              % (run.label, len(cols["x"]), run.atoms))
        dx = BAR_L / n
        l1, plateau, front = bar_errors(cols["x"], cols[column], run.final_time, dx)
        order = cols["x"].argsort()
        points.append(BarPoint(style, n, run, run.final_time, l1, plateau, front,
                               kernel_neighbours(cols["x"], cols["y"], cols["z"],
                                                 BAR_SUPPORT[style] * dx, BAR_NY * dx,
                                                 BAR_NY * dx),
                               (cols["x"][order], cols[column][order])))
    return points


def plot_bar(points, prov, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.4))
    styles = {"riemann": ("C1", "s"), "ulsph": ("C0", "o")}
    for style, label, _, _, _ in BAR_STYLES:
        ps = sorted((p for p in points if p.style == style), key=lambda p: p.n)
        if not ps:
            continue
        color, marker = styles[style]
        ax.plot([p.run.loop_time for p in ps], [p.l1 for p in ps], color=color, marker=marker,
                label=label)
        for p in ps:
            ax.annotate("N=%d" % p.n, (p.run.loop_time, p.l1), textcoords="offset points",
                        xytext=(4, 4), fontsize=7, color=color)
        finest = ps[-1]
        x, s = finest.profile
        ax2.plot(x * 1e3, s / 1e6, ".", ms=2, color=color, label="%s, N = %d" % (label, finest.n))
    if points:
        finest = max(points, key=lambda p: p.n)
        xs = __import__("numpy").linspace(0.0, BAR_L, 2001)
        ax2.plot(xs * 1e3, bar_exact(xs, finest.final_time) / 1e6, "k-", lw=1, label="exact")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("loop time, one rank (s)")
    ax.set_ylabel("L1 of sigma_xx / |plateau|")
    ax.set_title("error against cost (lower left is better)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax2.set_xlabel("x (mm)")
    ax2.set_ylabel("sigma_xx (MPa)")
    ax2.set_title("profiles at the finest lattice", fontsize=10)
    ax2.legend(fontsize=7, loc="center")
    fig.suptitle("elastic aluminium bar, halves colliding at %g m/s, 3D periodic %dx%d "
                 "cross-section" % (BAR_V, BAR_NY, BAR_NY), fontsize=11)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    figure_footer(fig, prov)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def bar_orders(points, attr):
    out = {}
    for style, *_ in BAR_STYLES:
        ps = sorted((p for p in points if p.style == style), key=lambda p: p.n)
        if len(ps) >= 2 and all(getattr(p, attr) > 0 for p in ps):
            out[style] = convergence.fit_order([p.n for p in ps], [getattr(p, attr) for p in ps])
    return out


def bar_equal_time(points):
    """sph/riemann points inside smd/ulsph's loop-time range: ulsph's L1 at that loop time
    (log-log interpolation) / riemann's. Returns [(point, l1_ulsph or None, ratio or None)]."""
    ul = [p for p in points if p.style == "ulsph"]
    costs, errors = [p.run.loop_time for p in ul], [p.l1 for p in ul]
    out = []
    for p in sorted((p for p in points if p.style == "riemann"), key=lambda p: p.n):
        l1 = convergence.error_at_cost(costs, errors, p.run.loop_time)
        out.append((p, l1, l1 / p.l1 if l1 is not None else None))
    return out


def bar_section(points, figure, stamp_md, mode):
    out = ["## 8. Elastic solid: sph/riemann against LAMMPS's smd/ulsph", ""]
    if not points:
        out += ["Not measured.", ""]
        return out, None
    by = {(p.style, p.n): p for p in points}
    ns = sorted({p.n for p in points})
    out.append(
        "Two halves of an elastic aluminium bar (L = %g m, rho = %g kg/m^3, K = %g GPa, "
        "G = %g GPa, no yield) collide at -/+ %g m/s; 3D, periodic in y and z over %d x %d "
        "particles (uniaxial strain), free ends. From the contact two elastic fronts run out "
        "at C^l = sqrt((K + 4G/3)/rho) = %.0f m/s and leave the exact plateau sigma_xx = "
        "-rho C^l v = %.2f MPa at rest between them; both runs stop when the fronts have run "
        "L/4 (t = %.4g us), before they reach the free ends. Both styles run in the same "
        "LAMMPS binary on one rank with the same particles (simple cubic lattice of spacing "
        "dx = L/N, N = %s along x), each with its default kernel: sph/riemann's support is "
        "2 eta D = %g dx (method muscl's 3D smoothing eta = 1.5 for solids), smd/ulsph's "
        "r_i + r_j = %g dx, so sph/riemann's kernel holds (%g/%g)^3 = %.1fx the neighbours "
        "(the 'kernel neighbours' column, counted from the final positions by tools/bench: "
        "other particles within the style's support)."
        % (BAR_L, BAR_RHO, BAR_K / 1e9, BAR_G / 1e9, BAR_V, BAR_NY, BAR_NY, BAR_CL,
           BAR_STRESS / 1e6, 0.25 * BAR_L / BAR_CL * 1e6, ", ".join(str(n) for n in ns),
           BAR_SUPPORT["riemann"], BAR_SUPPORT["ulsph"], BAR_SUPPORT["riemann"],
           BAR_SUPPORT["ulsph"], (BAR_SUPPORT["riemann"] / BAR_SUPPORT["ulsph"]) ** 3))
    out.append("")
    out.append(
        "- sph/riemann: `examples/elastic-bar/in.bar -var N N -var ny %d -var out DIR`, "
        "material aluminium-elastic, the default method muscl for solids, time step (B.17) with "
        "fix sph/riemann's default beta (0.7 for solids with the 3D kernel, each particle's sound "
        "speed times sqrt(lambda_max(L)): 0.495 D/C at the bar's end faces; scheme kdk), "
        "`neighbor 0.3dx`, newton on (half list), the pair cutoff leaves room for "
        "the particles to grow (growth 1.25)." % BAR_NY)
    out.append(
        "- smd/ulsph: `examples/elastic-bar/in.bar.ulsph -var N N -var ny %d -var out DIR`, "
        "`atom_style smd`, `pair_style smd/ulsph *DENSITY_CONTINUITY *VELOCITY_GRADIENT "
        "*NO_GRADIENT_CORRECTION` with `*COMMON rho0 c0 Q1 Cp hg` = %g, sqrt(K/rho0) = "
        "%.0f m/s (so that its K = c0^2 rho0 = %g GPa), Q1 = 1 (its artificial viscosity, "
        "the value of LAMMPS's MACHDYN examples; without it the front rings and its L1 "
        "doubles, measured when this section was written), Cp = 1, hg = 0, `*EOS_LINEAR "
        "*STRENGTH_LINEAR 23e9` (P = K (rho/rho0 - 1), deviatoric stress rate 2 G dev(D), "
        "Jaumann), kernel radius dx (`set diameter 2dx`: support r_i + r_j = 2 dx), `fix "
        "smd/integrate_ulsph`, `fix smd/adjust_dt 0.1` (the examples' safety factor: dt = "
        "0.1 x 2 r / C^l = 0.2 dx / C^l), `neighbor 0.3dx`, newton off (smd/ulsph adds "
        "forces to owned atoms only), so LAMMPS's `Ave neighs/atom` counts a pair across "
        "the periodic y, z boundaries twice."
        % (BAR_NY, BAR_RHO, math.sqrt(BAR_K / BAR_RHO), BAR_K / 1e9))
    out.append(
        "- Errors against the exact solution at the time each run stopped: L1 = mean over "
        "the particles of |sigma_xx - exact| / |plateau| (smearing of the two fronts), the "
        "plateau = mean sigma_xx of the particles within half the front distance of the "
        "contact / exact - 1, and the front = where the cross-section mean of sigma_xx "
        "crosses half the plateau, against C^l t, in lattice spacings (> 0: ahead), mean of "
        "both fronts. sigma_xx is -P + S_xx (`compute sph/riemann/atom`, `compute "
        "property/atom sxx`) and the xx entry of `compute smd/ulsph/stress`.")
    out.append("")
    for style, label, *_ in BAR_STYLES:
        lines = next((p.run.pair_lines for p in points if p.style == style and p.run.pair_lines),
                     [])
        out.append("```")
        out.append("# %s" % label)
        out.extend(lines or ["(not found in the log)"])
        out.append("```")
        out.append("")
    rows = []
    for label, n, p in style_points(by, BAR_STYLES, ns):
        r = p.run
        rows.append([label, n, r.atoms, r.steps, "%.4g" % (p.final_time * 1e6),
                     " / ".join("%.4g" % t for t in r.loop_times), "%.4g" % r.loop_time,
                     fmt_rate(r.particle_steps_per_s), "%.3g" % (r.cutoff / p.dx),
                     "%.1f" % r.ave_neighs, "%.2f" % p.neighbours,
                     "%.1f" % p.ns_per_neighbour_pair, "%.4f" % p.l1,
                     "%+.3f" % (100 * p.plateau), "%+.2f" % p.front,
                     "%+.2f" % (p.front * p.dx * 1e3)]
                    + load_cells(r))
    out.append(md_table(["style", "N", "particles", "steps", "t (us)", "loop times (s)",
                         "min loop time (s)", "particle-steps/s", "list cutoff / dx",
                         "Ave neighs/atom", "kernel neighbours", "ns Pair per kernel pair",
                         "L1 sigma_xx", "plateau error %", "front error (dx)",
                         "front error (mm)"] + LOAD_HEADER, rows))
    fronts = {style: [p.front * p.dx * 1e3 for p in sorted(points, key=lambda p: p.n)
                      if p.style == style and not math.isnan(p.front)]
              for style, *_ in BAR_STYLES}
    out.append("")
    finest = {style: by.get((style, ns[-1])) for style, *_ in BAR_STYLES}
    out.append("Plateau error at N = %d: %s. "
               "The fronts are not where C^l t puts them: %s, over a front travel of %.0f mm; "
               "an offset that does not shrink with dx is an error of the wave's timing (its "
               "start from the initial velocity jump, or its speed on this lattice), not of "
               "the resolution."
               % (ns[-1], ", ".join("%s %+.3f%%" % ({b[0]: b[1] for b in BAR_STYLES}[k],
                                                     100 * q.plateau)
                                    for k, q in finest.items() if q is not None),
                  "; ".join("%s from %+.2f mm (N = %d) to %+.2f mm (N = %d)"
                            % ({s[0]: s[1] for s in BAR_STYLES}[style], f[0], ns[0], f[-1],
                               ns[-1]) for style, f in fronts.items() if len(f) == len(ns)),
                  0.25 * BAR_L * 1e3))
    out.append("")
    rows = []
    for n in ns:
        a, b = by.get(("riemann", n)), by.get(("ulsph", n))
        if a is None or b is None:
            continue
        rows.append([n, "%.2f" % (a.run.particle_steps_per_s / b.run.particle_steps_per_s),
                     "%.2f" % (b.run.loop_time / a.run.loop_time),
                     "%d / %d" % (a.run.steps, b.run.steps),
                     "%.2f" % (a.ns_per_neighbour_pair / b.ns_per_neighbour_pair),
                     "%.2f" % (b.l1 / a.l1), "%.2f" % (a.neighbours / b.neighbours)])
    out.append(md_table(["N", "particle-steps/s riemann / ulsph", "time to solution "
                         "T_ulsph / T_riemann (> 1: riemann faster)", "steps riemann / ulsph",
                         "ns per kernel pair riemann / ulsph", "L1 ulsph / riemann (> 1: "
                         "riemann more accurate)", "kernel neighbours riemann / ulsph"], rows))
    out.append("")
    eq = bar_equal_time(points)
    inside = [(p, l1, r) for p, l1, r in eq if r is not None]
    ords = bar_orders(points, "l1")
    text = ("**At equal wall time**: for each sph/riemann run inside smd/ulsph's loop-time "
            "range, smd/ulsph's L1 at that time (interpolated in log L1 against log loop "
            "time) over sph/riemann's: %s."
            % ("; ".join("N = %d: %.2f" % (p.n, r) for p, _, r in inside) if inside
               else "no sph/riemann run lies inside that range"))
    if ords:
        text += (" Observed order of L1 in N (err ~ N^-p): %s."
                 % ", ".join("%s %.2f" % ({s[0]: s[1] for s in BAR_STYLES}[k], v)
                             for k, v in ords.items()))
    out.append(text)
    out.append("")
    out.append("![elastic bar](figures/%s)" % figure.name)
    out.append("")
    out.append("*Figure: %s*" % stamp_md)
    out.append("")
    return out, (inside, ords)
