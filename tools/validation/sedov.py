"""Section 16: Sedov-Taylor blasts in 2D and 3D (examples/sedov) against the similarity
solution (tools/sedov.py, measured by tools/sedov_report.py)."""

import json
import re

import numpy as np

import sedov
from riemann_sph_tools import dumps, runner as lammps
from validation.common import run_loops, save_figure, variant_label

# (dim, n, lattice, method): the resolution studies with the defaults, then the comparisons
CASES_2D = [(2, 51, "hex", "default"), (2, 101, "hex", "default"), (2, 201, "hex", "default"),
            (2, 101, "sq", "default"), (2, 101, "hex", "paper")]
# the last 3D case: kernel (47) at eta 1.3, method muscl's 3D gas default before the Wendland
# C2 kernel at 1.4 (doc/theory.md section 15: its lattice modes at rest grow 26x slower on fcc)
CUBIC_3D = "kernel_shape cubic"
CASES_3D = [(3, 21, "fcc", "default"), (3, 31, "fcc", "default"), (3, 41, "fcc", "default"),
            (3, 31, "sc", "default"), (3, 41, "fcc", "default", CUBIC_3D)]
TARGET = 0.02    # issue "Shocks that converge": shock radius within 2 %
GAMMA = 5.0 / 3.0
T_END = {2: 0.08, 3: 0.05}


def run(tmp, dim, n, lattice, method, extra=""):
    out = tmp / ("sedov_%dd_%d_%s_%s%s" % (dim, n, lattice, method, extra.replace(" ", "_")))
    variables = dict(dim=dim, n=n, lattice=lattice, method=method, out=out)
    if extra:
        variables["extra"] = extra
    done, loop, steps = run_loops("sedov/in.sedov", timeout=3000, **variables)
    row = {"dim": dim, "n": n, "lattice": lattice, "method": variant_label(method, extra),
           "steps": steps, "loop": loop}
    stem = out / ("sedov_%dd_n%d_%s_%s" % (dim, n, lattice, method))
    path = stem.with_suffix(".json")
    if done.returncode != 0 or not path.exists():
        row["error"] = lammps.error_line(done.stdout).split(" (src/")[0] or "no ERROR line"
        # the step it stopped at (a run stopped by an error prints no loop time)
        stopped = re.search(r"at step (\d+)", row["error"])
        row.update(steps=int(stopped.group(1)) if stopped else None, loop=None)
        return row
    row.update(json.loads(path.read_text()))
    energies = lammps.thermo_column(done.stdout, "v_etotal")
    row["energy_drift"] = abs(energies[-1] - energies[0]) / abs(energies[0]) if energies else None
    row["dump"] = stem.with_suffix(".dump")
    return row


def plot(rows, name):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [r for r in rows if "error" not in r and r["method"] == "default"]
    fig, axes = plt.subplots(1, len(ok), figsize=(4.2 * len(ok), 3.6), squeeze=False)
    for ax, r in zip(axes[0], ok):
        _, _, c = dumps.read_last_snapshot(r["dump"])
        x = np.stack([c["x"], c["y"], c["z"]], axis=1)[:, :r["dim"]]
        radius = np.linalg.norm(x, axis=1)
        ax.plot(radius, c["c_state[1]"], ".", ms=1.0, alpha=0.4, label="particles")
        rr = np.linspace(0.0, 0.45, 600)
        ax.plot(rr, sedov.density(GAMMA, r["dim"], 1.0, 1.0, r["t"], rr), "k-", lw=1,
                label="similarity solution")
        ax.set_xlim(0.0, 0.45)
        ax.set_xlabel("r")
        ax.set_ylabel("rho")
        ax.set_title("%dD %s n = %d (%d particles)" % (r["dim"], r["lattice"], r["n"],
                                                      r["particles"]), fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
    return save_figure(fig, name)


def table(rows):
    lines = ["| d | lattice | method | n | particles | shock radius / R | peak (shell) / 4 | "
             "densest particle / 4 | row - between front / R | L1 rho (r < 1.1 R) | centre rho | "
             "energy drift | steps | loop s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        head = "| %d | %s | %s | %d |" % (r["dim"], r["lattice"], r["method"], r["n"])
        if "error" in r:
            lines.append(head + " stopped: %s | | | | | | | | %s | - |" % (
                r["error"][:140], "-" if r["steps"] is None else r["steps"]))
            continue
        lines.append(head + " %d | %.4f | %.3f | %.3f | %+.4f | %.3f | %.4f | %s | %d | %.3g |" % (
            r["particles"], r["shock_radius"], r["peak_density"], r["particle_peak_density"],
            r["anisotropy"], r["density_l1"], r["centre_density"],
            "-" if r["energy_drift"] is None else "%.1e" % r["energy_drift"], r["steps"],
            r["loop"]))
    return lines


def section(tmp):
    rows2 = [run(tmp, *case) for case in CASES_2D]
    rows3 = [run(tmp, *case) for case in CASES_3D]
    finest = {}
    for rows in (rows2, rows3):
        default = [r for r in rows if r["method"] == "default" and r["lattice"] in ("hex", "fcc")]
        finest[rows[0]["dim"]] = max(default, key=lambda r: r["n"])
    lines = ["## 16. Sedov-Taylor blasts in 2D and 3D", "",
             "Targets (issue \"Shocks that converge\"), with the defaults (method muscl):", "",
             "| target | measured | met |", "|---|---|---|"]
    for dim, r in sorted(finest.items()):
        if "error" in r:
            lines.append("| %dD shock radius within 2 %% (n = %d) | stopped | no |" % (dim, r["n"]))
            continue
        lines.append("| %dD shock radius within 2 %% (%s, n = %d, %d particles) | %.4f R | %s |" % (
            dim, r["lattice"], r["n"], r["particles"], r["shock_radius"],
            "yes" if abs(r["shock_radius"] - 1.0) <= TARGET else "no"))
    lines += ["| peak density and its symmetry against resolution | reported below | - |", ""]
    lines += ["`examples/sedov` (`-var dim 2|3 -var n N -var lattice L`): gamma 5/3, cold gas "
              "rho0 = 1 at rest in a disc or ball of radius 1/2 on a lattice with a particle at "
              "the origin, spacing dx = 1/n (dx^d the volume per particle), E = 1 spread over "
              "the particles by a Gaussian of width dx; t = %g (2D) and %g (3D), where the "
              "exact shock radius is R = %.4f and %.4f (xi0 = %.4f and %.4f, "
              "`tools/sedov.py`), exact peak density 4. The input is one run: as the centre empties, "
              "the pair style enlarges the reach of ghosts and bins within it. In 3D the default "
              "kernel is Wendland C2 at eta = 1.4 (method muscl for fluids: its lattice modes "
              "at rest grow far slower than those of kernel (47), doc/theory.md section 15); "
              "the row `default kernel_shape cubic` runs kernel (47) at eta = 1.3, the 3D "
              "default before. "
              "Measures (`tools/sedov_report.py`): the front radius where the mean density of "
              "shells dx wide falls, outward of its peak, half-way to rho0 (a captured shock "
              "is spread over a few particles; the peak lies behind the jump); the shell and "
              "particle peaks over 4; the front radius within 10 degrees of the lattice's "
              "nearest-neighbour rows through the origin less that between them; the mean "
              "|rho - rho_exact| over the volume inside 1.1 R; the innermost particle's "
              "density; the drift of kinetic plus internal energy over the run." % (
                  T_END[2], T_END[3], sedov.shock_radius(GAMMA, 2, 1.0, 1.0, T_END[2]),
                  sedov.shock_radius(GAMMA, 3, 1.0, 1.0, T_END[3]),
                  sedov.similarity_profile(GAMMA, 2)[4], sedov.similarity_profile(GAMMA, 3)[4]),
              ""]
    lines += table(rows2 + rows3)
    lines += [""]
    for rows, name in ((rows2, "sedov_2d.png"), (rows3, "sedov_3d.png")):
        if any("error" not in r and r["method"] == "default" for r in rows):
            lines.append("![Sedov %dD](figures/%s)" % (rows[0]["dim"], plot(rows, name).name))
    def trend(rows, lattice):
        runs = sorted((r for r in rows if r["method"] == "default" and r["lattice"] == lattice
                       and "error" not in r), key=lambda r: r["n"])
        return ", ".join("%+.1f %%" % (100.0 * (r["shock_radius"] - 1.0)) for r in runs), \
            ", ".join("%.2f" % (4.0 * r["peak_density"]) for r in runs)
    front2, peak2 = trend(rows2, "hex")
    front3, peak3 = trend(rows3, "fcc")
    cubic = [r for r in rows3 if r["method"] == variant_label("default", CUBIC_3D) and "error" not in r]
    kernels = ""
    if cubic and "error" not in finest[3] and cubic[0]["n"] == finest[3]["n"]:
        c, w = cubic[0], finest[3]
        kernels = (" At n = %d the 3D default (Wendland C2 at eta 1.4) against kernel (47) at "
                   "1.3 (the last row): front %.4f R against %.4f R, density L1 %.3f against "
                   "%.3f, loop time %.3g s against %.3g s (%.2fx), for lattice modes at rest "
                   "that grow far slower on fcc and not on the simple cubic lattice (the "
                   "spatial rates of section 5)." % (
                       w["n"], w["shock_radius"], c["shock_radius"], w["density_l1"],
                       c["density_l1"], w["loop"], c["loop"], w["loop"] / c["loop"]))
    lines += ["", "Front radius error against resolution: 2D hex %s, 3D fcc %s; the shell peak "
              "(exact 4): 2D %s, 3D %s. A captured shock is a few particles wide, so at the "
              "3D resolutions a laptop runs the peak is spread to half its height. In 3D the "
              "particles on the lattice's rows through the origin form spikes ahead of the "
              "front (the densest particle; on the simple cubic lattice the rows are the axes "
              "and the spikes larger: hence the fcc default of the example): the radial "
              "compression squeezes them as a planar one does, and the support stops reaching "
              "the rows beside them (section 18). In 2D the default `spacing sparsest` widens "
              "those kernels, and the densest particle stays below the exact peak (section 18 "
              "runs n = 101 with `spacing mean` too). The paper's "
              "scheme (`method paper`, continuity (14)) lets the central particles' density, "
              "and so their diameters, run away until the reach they need can no longer be "
              "binned or listed (the error in the table).%s" % (front2, front3, peak2, peak3, kernels), ""]
    return lines
