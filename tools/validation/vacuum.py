"""Section 15: near vacuum and the size-based neighbour list: Toro's double rarefaction (the
"123 problem", examples/sod -var case toro123) against the exact solution, with the defaults
in one run (the example's: the reach of ghosts and bins is enlarged within it), in runs of 10
steps (each sizing the reach at its setup) and in one run with room for all the growth; the
gas sphere expanding into vacuum; and LAMMPS's shock2d, whose free ends outgrow the rest, at
s = 1 and 0.25: pairs per particle, the reach's enlargements and particle-steps/s."""

import json
import re
import time

import numpy as np

import exact_riemann
import free_expansion
from riemann_sph_tools import dumps, runner as lammps
from validation.common import variant_label

TORO_NS = (400, 1600)
TORO_LEFT = (1.0, -2.0, 0.4, 1.4)
TORO_RIGHT = (1.0, 2.0, 0.4, 1.4)
DEFAULT_GROWTH = 1.25    # pair sph/riemann's default
# spacing, pair_style growth: the input's 1.25 (the pair's default); at s = 0.25 the
# outermost particles, at the free ends expanding into vacuum, grow about 40-fold by t = 20
SHOCK2D = ((1.0, 1.25), (0.25, 1.25))
SHOCK2D_ETA = 1.2    # method muscl's smoothing with the 2D kernel
SHOCK2D_SKIN = 0.3    # of the spacing (the input's neighbor command)
ALLOWANCE = 0.1       # core/neighbour_reach.h


# the variants of each N: the example's own settings (the pair's default growth, one run that
# enlarges the reach; chunk None: nothing passed), runs of 10 steps each sizing the reach at
# its setup, one run with room for all the growth, and the example's with pair keywords added
TORO_VARIANTS = ((DEFAULT_GROWTH, None, ""), (DEFAULT_GROWTH, 10, ""), (100, 0, ""),
                 (DEFAULT_GROWTH, None, "volume entropy"))
ENLARGED = re.compile(r"neighbour cutoff enlarged from (\S+) to (\S+) at step")


def enlargements(stdout):
    """How often the pair style enlarged the reach: its log lines' opening words (the output
    of a `shell` command after the run, e.g. the example's report, can split a line of LAMMPS's
    unflushed output, which a match of the whole line would then miss)."""
    return stdout.count("neighbour cutoff enlarged")


def toro(tmp):
    rows = []
    rho_star = exact_riemann.wave_pattern(TORO_LEFT, TORO_RIGHT)["rho_star_l"]
    for n in TORO_NS:
        for growth, chunk, extra in TORO_VARIANTS:
            out = tmp / ("toro_%d_%s_%s_%s" % (n, growth, chunk, extra.replace(" ", "_")))
            variables = [("case", "toro123"), ("N", n), ("out", out)]
            if chunk is not None:    # not the example's own settings
                variables += [("growth", growth), ("chunk", chunk)]
            if extra:
                variables += [("extra", extra)]
            start = time.time()
            done = lammps.run_example("sod/in.sod", variables, check=False)
            wall = time.time() - start
            loops = lammps.loops(done.stdout)
            runs = "of %d steps" % chunk if chunk else "one"
            row = {"n": n, "growth": growth, "runs": runs + (", " + extra if extra else ""),
                   "extra": extra, "example": chunk is None and not extra, "wall": wall,
                   "steps": sum(l.steps for l in loops),
                   "enlarged": enlargements(done.stdout)}
            stem = out / ("toro123_N%d_default_muscl" % n)
            if done.returncode != 0 or not stem.with_suffix(".json").exists():
                row["error"] = lammps.error_line(done.stdout)
            else:
                row.update(json.loads(stem.with_suffix(".json").read_text()))
                _, _, c = dumps.read_last_snapshot(str(stem) + ".dump")
                x, rho = np.asarray(c["x"]), np.asarray(c["c_state[1]"])
                inside = (x >= 0.0) & (x <= 1.0)
                row["rho_centre"] = float(rho[inside].min())
                row["loop"] = sum(l.time for l in loops)
                # runs in parts print no statistics (post no)
                pairs = re.findall(r"Ave neighs/atom = (\S+)", done.stdout)
                row["pairs"] = float(pairs[-1]) if pairs else None
                try:
                    row["neigh"] = lammps.parse_sections(done.stdout)["Neigh"]["total"]
                except lammps.LammpsError:    # runs in parts (post no) print no breakdown
                    row["neigh"] = None
            rows.append(row)
    return rows, rho_star


def shock2d(tmp):
    rows = []
    for spacing, growth in SHOCK2D:
        out = tmp / ("shock2d_%g" % spacing)
        args = ["-var", "spacing", str(spacing), "-var", "yhalf", str(4 * spacing),
                "-var", "growth", str(growth), "-var", "out", str(out)]
        cmd = lammps.command(["-in", "examples/lammps-shock-tube/in.shock2d", "-log", "none",
                              "-nocite", *args])
        start = time.time()
        done = lammps.run(cmd, timeout=1200)
        wall = time.time() - start
        row = {"spacing": spacing, "growth": growth}
        if done.returncode != 0:
            row["error"] = lammps.error_line(done.stdout)
        else:
            r = lammps.parse_output(done.stdout, cmd, lammps.REPO, wall)
            row.update(atoms=r.atoms, steps=r.steps, loop=r.loop_time, pairs=r.pairs_per_atom,
                       rate=r.particle_steps_per_s, builds=r.neigh_builds,
                       neigh=r.pct("Neigh"), cutoff=r.cutoff)
            enlarged = ENLARGED.findall(done.stdout)
            # the reach at the end of the run over the one it started with
            row.update(enlarged=enlargements(done.stdout),
                       reach=float(enlarged[-1][1]) / float(enlarged[0][0]) if enlarged else 1.0)
        rows.append(row)
    return rows


def sphere(tmp):
    rows = []
    # the last: kernel (47) at eta 1.3, method muscl's 3D gas default before Wendland C2 at 1.4
    # and the entropy-weighted volumes of the summed density (pair_style ... volume entropy)
    for limiter, extra in (("vanleer", ""), ("minmod", ""), ("vanleer", "kernel_shape cubic"),
                           ("vanleer", "volume entropy")):
        out = tmp / ("sphere_%s%s" % (limiter, extra.replace(" ", "_")))
        start = time.time()
        done = lammps.run_example("vacuum-sphere/in.vacuum-sphere",
                                  [("limiter", limiter), ("extra", extra), ("out", out)],
                                  check=False)
        wall = time.time() - start
        loops = lammps.loops(done.stdout)
        row = {"limiter": variant_label(limiter, extra), "wall": wall,
               "steps": sum(l.steps for l in loops),
               "runs": len(loops), "enlarged": enlargements(done.stdout)}
        path = out / ("vacuum_sphere_dx0.1_%s.json" % limiter)
        if done.returncode != 0 or not path.exists():
            row["error"] = lammps.error_line(done.stdout)
            times = re.findall(r"^\s*\d+\s+(\S+)\s+\S+\s+\S+\s*$", done.stdout, re.M)
            row["t_reached"] = float(times[-1]) if times else None
        else:
            row.update(json.loads(path.read_text()))
        rows.append(row)
    return rows


def blocks(tmp):
    """The hot blocks of tools/free_expansion.py with the defaults and with limiter none (the
    first-order scheme)."""
    rows = []
    for lattice in ("sc", "fcc", "sq", "hex"):
        for extra in ("", "limiter none"):
            r = free_expansion.run(lattice, tmp / ("block_%s_%s" % (lattice, extra.replace(" ", "_"))),
                                   extra)
            r.update(lattice=lattice, variant=extra or "default",
                     steps=free_expansion.BLOCKS[lattice][-1])
            rows.append(r)
    return rows


def block_lines(rows):
    lines = ["### Hot blocks of air expanding into vacuum (`tools/free_expansion.py`)", "",
             "A lattice block at rest (rho 1.2, e 2e5 J/kg, gamma 1.4; 3D: 7^3 simple cubic, "
             "4^3 fcc cells; 2D: 13^2 square, 12 x 12 hexagonal cells), free surfaces all round, "
             "run until its cloud has grown some thousand times (density below 1e-8 of the "
             "start). No shock after the start-up: each particle's entropy function "
             "A = e / rho^(gamma - 1) should keep its value of step 20, and the internal energy "
             "turns into kinetic (over 99 % in the exact isentropic flow). 'lowest A': the "
             "lowest over the particles of A at the end over A at step 20; 'kinetic': the "
             "kinetic share of the total energy at the end; 'drift': of the total energy.", "",
             "| block | scheme | steps | densest / rho0 | lowest A | kinetic | drift |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["stopped"]:
            lines.append("| %s | %s | %d | stopped at step %d: %s | | | |" % (
                r["lattice"], r["variant"], r["steps"], r["last_step"], r["stopped"][:120]))
        else:
            lines.append("| %s | %s | %d | %.2g | %.3g | %.3f | %.1e |" % (
                r["lattice"], r["variant"], r["steps"], r["densest"], r["lowest_entropy_ratio"],
                r["kinetic_share"], r["energy_drift"]))
    lines += ["", "The expansion fallback of the reconstruction (`core/reconstruction.h`, "
              "theory section 15) gives a gas pair that separates across a pressure ratio "
              "of 2.7x and more first-order states; before it (2026-12-25) each default run "
              "stopped with a negative energy within 100-200 steps: a particle of low entropy "
              "among hotter ones took the contact pressure near the pair mean for its volume "
              "work and its entropy fell to 0.02 of the median. The first-order scheme keeps the "
              "entropies but dissipates more of the expansion's kinetic energy.", ""]
    return lines


def fmt(v, spec="%.4g"):
    return "-" if v is None else spec % v


def section(tmp):
    toro_rows, rho_star = toro(tmp)
    s2d = shock2d(tmp)
    spheres = sphere(tmp)
    block_rows = blocks(tmp)
    lines = ["## 15. Near vacuum and the size-based neighbour list", ""]
    ok = {r["spacing"]: r for r in s2d if "pairs" in r}
    ratio = ok[0.25]["pairs"] / ok[1.0]["pairs"] if 0.25 in ok and 1.0 in ok else None
    default_runs = [r for r in toro_rows if r["example"]]
    lines += ["Targets (issue \"Vacuum, walls and moving boundaries\", section 1):", "",
              "| target | measured | met |", "|---|---|---|",
              "| shock2d pairs per atom at s = 0.25 within 20 %% of s = 1 | %s | %s |" % (
                  "%.3f x" % ratio if ratio else "-",
                  "yes" if ratio and abs(ratio - 1.0) <= 0.2 else "no"),
              "| Toro's double rarefaction at 400 and 1600 particles with the defaults (one "
              "run) | %s | %s |"
              % ("; ".join("N = %d: %s" % (r["n"], "stopped at the reach" if "error" in r
                                           else "L1(rho) %.4g" % r["rho"])
                           for r in default_runs),
                 "yes" if all("error" not in r for r in default_runs) else "no"),
              "| a 3D gas sphere expands freely to 10x its radius (defaults, limiter vanleer) "
              "| %s | %s |" % (
                  "stopped after t = %s (R = %s R0)" % (
                      fmt(spheres[0]["t_reached"]),
                      fmt(np.sqrt(1.0 + 5.0 * spheres[0]["t_reached"] ** 2), "%.2f")
                      if spheres[0]["t_reached"] is not None else "-")
                  if "error" in spheres[0] else
                  "rms radius / exact %.4f, velocity L1 %.4f" % (spheres[0]["rms_radius"],
                                                              spheres[0]["velocity_l1"]),
                  "no" if "error" in spheres[0] else "yes"),
              "| the same with limiter minmod | %s | %s |" % (
                  "stopped" if "error" in spheres[1] else
                  "rms radius / exact %.4f, velocity L1 %.4f" % (spheres[1]["rms_radius"],
                                                              spheres[1]["velocity_l1"]),
                  "no" if "error" in spheres[1] else "yes"), ""]
    def pick(n, growth, runs):
        found = [r for r in toro_rows if r["n"] == n and r["growth"] == growth
                 and r["runs"] == runs and not r["extra"] and "loop" in r]
        return found[0] if found else None

    example = [r for r in default_runs if r["n"] == TORO_NS[-1] and "loop" in r]
    example = example[0] if example else None
    parts, whole = pick(TORO_NS[-1], DEFAULT_GROWTH, "of 10 steps"), pick(TORO_NS[-1], 100, "one")
    lines += ["How one run gets there: the list follows each particle (pairs per atom are "
              "those of its own support), and LAMMPS sizes the ghost shell and the neighbour "
              "bins from one cutoff for all when a run starts; `growth` is the room it leaves "
              "the largest particle. The particles between the two fans grow %.0fx (the exact "
              "rho* = %.4f), 1.5x within their first 15 steps, so the pair style enlarges the "
              "cutoff within the run one step before the largest particle could pass it, to "
              "`growth` times its diameter (%s times at N = %d; the log says when), redoing "
              "the neighbour lists' init, the communication setup and the bins as a run's "
              "start does. Runs of 10 steps (`-var chunk 10`, each sizing the reach at its "
              "setup; a run that continues a simulation keeps the densities summed at its last "
              "step) give the same result (the L1 below agree to the digits shown) at a setup "
              "each: at N = %d one run takes %s s of loop, the runs of 10 steps %s s, one run "
              "with `growth 100` (bins and ghosts of the final reach from the start) %s s. The "
              "difference is the neighbour builds' (Neigh %%): the example's box across the "
              "line is 2 G spacings wide each way, sized for its bins at the start, so with "
              "growth %g the grown reach's bins extend across the line to the ghost cutoff, "
              "hundreds of empty bins that every build visits, while with growth 100 the box "
              "is as wide as the reach. A quasi-1D tube whose particles grow many-fold runs "
              "fastest in a box as wide across the line as the final reach." % (
                  1.0 / rho_star, rho_star, example["enlarged"] if example else "-",
                  TORO_NS[-1], TORO_NS[-1], fmt(example["loop"] if example else None, "%.3g"),
                  fmt(parts["loop"] if parts else None, "%.3g"),
                  fmt(whole["loop"] if whole else None, "%.3g"), DEFAULT_GROWTH), ""]
    lines += ["### Toro's double rarefaction (`examples/sod -var case toro123`)", "",
              "rho 1, P 0.4, U -2 | +2, gamma 1.4, t = 0.15 (Toro 2009, test 2), method muscl; "
              "L1 over [0, 1] normalised by each field's range (`tools/sod_report.py`); lowest "
              "rho: the lowest density in [0, 1] (between the fans) against the exact rho* = "
              "%.4f. Runs: one (the example's) or of 10 steps each (`-var chunk 10`); enlarged: how "
              "often the pair style enlarged the reach within the runs; loop s: the sum over the "
              "runs." % rho_star,
              "", "| N | growth | runs | L1 rho | L1 u | L1 p | L1 e | lowest rho | pairs/atom | "
              "enlarged | steps | loop s | Neigh % |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in toro_rows:
        if "error" in r:
            lines.append("| %d | %g | %s | stopped: %s | | | | | | %d | %d | | |" % (
                r["n"], r["growth"], r["runs"], r["error"][:150], r["enlarged"], r["steps"]))
        else:
            lines.append("| %d | %g | %s | %.4g | %.4g | %.4g | %.4g | %s | %s | %d | %d | %.3g | %s |"
                         % (r["n"], r["growth"], r["runs"], r["rho"], r["u"], r["p"], r["e"],
                            fmt(r["rho_centre"]), fmt(r["pairs"], "%.2f"), r["enlarged"],
                            r["steps"], r["loop"], fmt(r["neigh"], "%.0f")))
    lines += ["", "The energy error is the wall-heating of the centre (the few particles "
              "left between the fans carry the error of the first steps, where the velocity "
              "jump has no width).", ""]
    lines += ["### A gas sphere expanding into vacuum (`examples/vacuum-sphere`)", "",
              "gamma 5/3, at rest with rho = (1 - r^2)^(3/2), P = rho^(5/3), R0 = 1, 3544 particles "
              "(dx = 0.1), method muscl, to t = sqrt(99/5) where the exact homologous solution "
              "has R = 10 R0 (R^2 = R0^2 + 5 t^2, `tools/vacuum_sphere_report.py`). Every "
              "particle grows 10x in one run: the pair style enlarges the reach of ghosts and bins "
              "within it (enlarged: how often). Errors: the mass-weighted rms radius over sqrt(3/8) R; the radial "
              "velocity L1 over dR/dt; the density L1 inside 0.8 R; the innermost particle's "
              "density over the exact central one.", "",
              "| limiter | runs | enlarged | steps | R / R0 | rms radius | velocity L1 | density "
              "L1 (r < 0.8 R) | centre density | wall s |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in spheres:
        if "error" in r:
            lines.append("| %s | %d | %d | %d | stopped: %s | | | | | %.3g |" % (
                r["limiter"], r["runs"], r["enlarged"], r["steps"], r["error"][:160], r["wall"]))
        else:
            lines.append("| %s | %d | %d | %d | %.3f | %.4f | %.4f | %.4f | %.3f | %.3g |" % (
                r["limiter"], r["runs"], r["enlarged"], r["steps"], r["R_over_R0"],
                r["rms_radius"], r["velocity_l1"], r["density_l1_inner"], r["centre_density"],
                r["wall"]))
    lines += ["", "The outermost particles have no neighbour beyond them: their corrected "
              "gradient is one-sided, the TVD limiter sees a smooth field and extrapolates the "
              "pressure to the pair mean, many times the particle's own, and the contact work at "
              "that pressure drained the edge particles' internal energy below zero (without "
              "the bound the default van Leer limiter stopped at step 45, R = 2.1 R0). The "
              "positivity bound of the reconstruction (`core/reconstruction.h`: each particle's "
              "linear profile stays above the floor at the contact point and at its mirror "
              "image, so a state stays within [0, 2 P_i]) keeps them positive with every "
              "limiter; in the interior, where the TVD limiter already bounds the slopes, it is "
              "rarely active. The edge particles still "
              "heat: their energy ends above the adiabatic value (the first-order contact "
              "dissipation at the edge), which the density and velocity errors above do not "
              "see.", ""]
    ve = next((r for r in spheres if r["limiter"].endswith("volume entropy")), None)
    if ve and "error" not in ve:
        lines += ["With the entropy-weighted volumes (`volume entropy`, the last row; the Toro "
                  "rows `volume entropy` above) the sphere expands to 10 R0 as well: velocity "
                  "L1 %.4f against %.4f, density L1 inside 0.8 R %.4f against %.4f and the "
                  "centre's density %.3f against %.3f of the default." % (ve["velocity_l1"], spheres[0]["velocity_l1"],
                                       ve["density_l1_inner"], spheres[0]["density_l1_inner"],
                                       ve["centre_density"], spheres[0]["centre_density"]), ""]
    lines += block_lines(block_rows)
    lines += ["### LAMMPS's shock2d, method muscl: pairs per atom with the end particles grown",
              "", "`examples/lammps-shock-tube/in.shock2d -var spacing s -var yhalf 4s` (8 "
              "rows), with the input's growth G = 1.25: the free ends expand into vacuum and the "
              "pair style enlarges the reach of ghosts and bins as their particles grow "
              "(enlarged: how often; reach: the last reach over the first). 'fixed cutoff': the "
              "pairs per atom a list of one cutoff for all, the last reach 2 eta G D reach + "
              "skin, would hold on this lattice, ((2 eta G reach + 0.3) / (2.2 eta + 0.3))^2 "
              "times the size-based list's (eta = %g), as every particle paid before this "
              "list." % SHOCK2D_ETA, "",
              "| s | growth | particles | steps | pairs/atom | enlarged | reach | fixed cutoff | "
              "list builds | Neigh % | loop s | particle-steps/s |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in s2d:
        if "error" in r:
            lines.append("| %g | %g | stopped: %s | | | | | | | | | |" % (
                r["spacing"], r["growth"], r["error"][:150]))
        else:
            grown = 2.0 * SHOCK2D_ETA * r["growth"] * r["reach"]
            fixed = r["pairs"] * ((grown + SHOCK2D_SKIN) /
                                  (2.0 * (1.0 + ALLOWANCE) * SHOCK2D_ETA + SHOCK2D_SKIN)) ** 2
            lines.append("| %g | %g | %d | %d | %.2f | %d | %.3g | %.0f | %d | %.1f | %.3g | %.3g |"
                         % (r["spacing"], r["growth"], r["atoms"], r["steps"], r["pairs"],
                            r["enlarged"], r["reach"], fixed, r["builds"], r["neigh"], r["loop"],
                            r["rate"]))
    lines += ["", "The list is rebuilt nearly every step here (the particles move more than "
              "half the skin, 0.3 s, per step), so at s = 0.25 the bins of the grown reach take "
              "the `Neigh` share shown: LAMMPS bins all particles with one bin size, that of "
              "the largest pair, so a few grown end particles make every particle's stencil "
              "visit their large bins.", "",
              "Regenerate: `tools/validate` (one case: `tools/lmp -in examples/sod/in.sod -var "
              "case toro123 -var N 400`).", ""]
    return lines

