"""Section 5: the stability limit of the Courant factor beta (B.17): measured on the 3D box,
in 1D derived by the von Neumann analysis of tools/stability_analysis.py and measured on a
lattice at rest, and for every kernel dimension and scheme by the analysis of the plugin's
linearised rates (tools/courant_limit.py), measured on either side."""

import math
import pathlib
import tempfile

import numpy as np

import courant_limit
import free_body_stability
import lattice_stability
import stability_analysis
from riemann_sph_tools import dumps, runner as lammps
from validation.conservation import box_run

LINE_N = 200
LINE_STEPS = 10000
SEED_STEPS = 500


def line_at_rest(tmp, gamma, beta, contact, steps=LINE_STEPS, seed=0.0):
    """A periodic 1D line of LINE_N ideal-gas particles at rest (P = 1; the right half at
    density 1 against 1.4 when CONTACT, the masses carrying the step), STEPS euler steps
    of method paper at BETA (None: the default), from rest or from a zig-zag velocity of
    SEED C; returns the largest |U| / C and |rho - rho0| / rho0, or None where the run
    stopped."""
    dx = 1.0 / LINE_N
    right = 1.0 if contact else 1.4
    out = tmp / ("line_%g_%s_%s.dump" % (gamma, beta, contact))
    text = f"""
units si
atom_style sph/riemann
boundary p f f
atom_modify map array
region box block 0 1 -0.25 0.25 -0.25 0.25 units box
create_box 1 box
region line block 0 1 {-0.5 * dx} {0.5 * dx} {-0.5 * dx} {0.5 * dx} units box
lattice sc {dx} origin 0.5 0.0 0.0
create_atoms 1 region line
region right block 0.5 INF INF INF INF INF units box
set group all sph/rho 1.4
set group all mass {1.4 * dx}
set region right sph/rho {right}
set region right mass {right * dx}
set group all sph/e {1.0 / ((gamma - 1.0) * 1.4)}
set region right sph/e {1.0 / ((gamma - 1.0) * right)}
pair_style sph/riemann kernel 1d method paper
pair_coeff * * {tmp / 'gas.materials'} gas
fix integrate all sph/riemann {"" if beta is None else "beta %g" % beta}
fix line all setforce NULL 0 0
compute state all property/atom rho
run 0
write_dump all custom {tmp / 'start.dump'} id c_state modify sort id format float %.17g
variable zz atom {seed * np.sqrt(gamma / 1.4)}*cos(PI*(x/{dx}-0.5))
velocity all set v_zz NULL NULL
run {steps}
write_dump all custom {out} id vx c_state modify sort id format float %.17g
"""
    (tmp / "gas.materials").write_text("gas ideal_gas gamma %r\n" % gamma)
    (tmp / "in.line").write_text(text)
    done = lammps.run(lammps.command(["-in", tmp / "in.line", "-log", "none", "-nocite"]),
                      timeout=600)
    if done.returncode != 0:
        return None
    _, _, start = dumps.read_last_snapshot(tmp / "start.dump")
    _, _, end = dumps.read_last_snapshot(out)
    rho0 = np.asarray(start["c_state"])
    c = np.sqrt(gamma * 1.0 / rho0.max())
    return (float(np.abs(end["vx"]).max() / c),
            float(np.abs(np.asarray(end["c_state"]) - rho0).max() / rho0.max()))


def line_section():
    lines = ["### 1D: the von Neumann limit of the paper's scheme", "",
             "Analysis (doc/theory.md section 17, `tools/stability_analysis.py`, the unit test "
             "`CourantLimit`): the euler update linearised about a lattice at rest is stable up "
             "to beta = min(1, rho C^2 / (2 P)) = min(1, gamma / 2) for an ideal gas. Measured: "
             "a periodic line of %d particles at rest (P = 1; uniform at density 1.4, or a "
             "stationary contact 1.4 | 1), %d euler steps of method paper, the largest |U| / C "
             "and |rho - rho0| / rho0 at the end (round-off stays near 1e-13; a growing mode "
             "reaches the nonlinear range or stops the run). default: fix sph/riemann's default "
             "beta, 0.8 or 0.85 of the limit where that is lower." % (LINE_N, LINE_STEPS), "",
             "| gamma | limit (analysis) | closed form | beta | at rest, uniform: U/C, rho | "
             "at rest, contact: U/C, rho | zig-zag of 1e-10 C after %d steps: U/C |" % SEED_STEPS,
             "|---|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as d:
        tmp = pathlib.Path(d)
        for gamma in (1.4, 5.0 / 3.0):
            found = stability_analysis.limit(1.0 / gamma)
            for beta in (None, 0.8, round(0.95 * found, 3), round(1.05 * found, 3)):
                cells = []
                for contact in (False, True):
                    r = line_at_rest(tmp, gamma, beta, contact)
                    cells.append("stopped" if r is None else "%.1e, %.1e" % r)
                r = line_at_rest(tmp, gamma, beta, False, steps=SEED_STEPS, seed=1e-10)
                cells.append("stopped" if r is None else "%.1e" % r[0])
                lines.append("| %.4g | %.4f | %.4f | %s | %s |" % (
                    gamma, found, min(1.0, 0.5 * gamma),
                    "default (%.3g)" % min(0.8, 0.85 * found) if beta is None else "%g" % beta,
                    " | ".join(cells)))
    lines += ["", "Below the limit the lattice keeps round-off and the zig-zag does not grow; "
              "above it the zig-zag grows as the analysis predicts (the paper's 0.8 lies above "
              "the limit for gamma < 1.6); from round-off alone it takes longer to appear, and "
              "once grown it saturates and heats the gas.", ""]
    lines += plane_section()
    return lines


def section(tmp=None):
    """Section 5 (its runs keep their own scratch folders: TMP, for tools/validate --only,
    is not used)."""
    lines = ["## 5. Stability limit of the Courant factor beta (B.17)", "",
             "The paper found (B.17) stable for beta <= 0.8. Measured here: the 3D air box at rest on a "
             "perfect lattice (6^3 particles, speed 0, so any motion grows from round-off), 600 steps, "
             "and a 10^3 box with the 20 m/s random field, 5000 steps; a stable run keeps the lattice at rest and damps the "
             "random field to below 1 m/s. The last column is the total particle volume sum m/rho "
             "over the box volume, minus 1, at the end of the long run: the continuity equation (14) "
             "does not conserve it exactly; a stable run settles at a fixed offset, a slowly unstable "
             "one drifts away (its particles outgrow their neighbour list within steps and are held to it, "
             "pair sph/riemann's kernel hold, or stop the run at a setup). In 1D kdk fails the Sod case "
             "at 0.6; the 1D euler limit is derived below.", "",
             "Regenerate: `tools/validate`.", "",
             "| scheme | beta | lattice at rest: max U [m/s] | random field: max U [m/s] | volume offset |",
             "|---|---|---|---|---|"]
    for scheme in ("euler", "kdk"):
        for beta in (0.2, 0.3, 0.4, 0.5, 0.6, 0.8):
            rest = box_run(600, scheme=scheme, beta=beta, speed=0.0)
            moving = box_run(5000, scheme=scheme, beta=beta, speed=20.0, n=10)
            fmt = lambda r: f"{r['vmax']:.2g}" if r["ok"] else "run stopped (instability)"
            drift = f"{moving['volume_drift']:.4f}" if moving["ok"] else ""
            lines.append(f"| {scheme} | {beta} | {fmt(rest)} | {fmt(moving)} | {drift} |")
    lines += ["", "These runs are of the paper's scheme (method paper), whose default with the "
              "2D/3D kernels, 0.3 for euler and kdk, was chosen from this table; at its h = D "
              "the box at rest grows at every beta (a spatial instability, below), and a larger "
              "beta covers more time in the same 600 steps, so the table mixes that growth with "
              "the step's. The analysis at the end of this section separates the two and "
              "tables the limits of the paper's step; method muscl's defaults follow it. With 2D/3D kernels a "
              "particle has ~10-50 neighbours instead of 2, so the contact solver's damping of "
              "the fastest modes is stronger than in 1D.", ""]
    lines += line_section()
    lines += analysis_section()
    return lines


def plane_section():
    """2D and 3D: the growth of random velocities of 1e-9 on a lattice at rest (16 particles
    along x, 4 across, periodic) under the paper's scheme, per unit time D / C."""
    lines = ["### 2D and 3D: the lattice at rest under the paper's scheme", "",
             "Random velocities of about 1e-9 C on a periodic lattice at rest (air, 16 x 4 or "
             "16 x 4 x 4 particles), method paper, euler; the e-folding rate of the largest "
             "|U| between steps 300 and 900, per unit time D / C (a rate that does not change "
             "with beta is an instability of the spatial scheme, not of the step).", "",
             "| kernel | smoothing | beta | e-folding rate per D / C | largest U/C at steps 300, 900 |",
             "|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as d:
        tmp = pathlib.Path(d)
        for dim, smoothing in ((2, 1.0), (2, 1.25), (3, 1.0)):
            for beta in (0.05, 0.1, 0.3):
                r = lattice_growth(tmp, dim, smoothing, beta)
                lines.append("| %dd | %g | %g | %s | %s |" % (
                    dim, smoothing, beta, "stopped" if r is None else "%.3f" % r[0],
                    "" if r is None else "%.1e, %.1e" % r[1]))
    lines += ["", "At the paper's h = D the 2D and 3D lattices are unstable at every beta: no "
              "Courant factor makes a gas at rest under the paper's scheme stay at rest there "
              "(the grown mode saturates and the lattice rearranges). At smoothing "
              "1.25 the 2D lattice of this box keeps round-off (method muscl's 2D default is "
              "1.2, theory section 15).", ""]
    return lines


def lattice_growth(tmp, dim, smoothing, beta):
    dx = 0.01
    mass = 1.4 * dx ** dim
    z = "-0.02 0.02" if dim == 3 else f"{-0.5 * dx} {0.5 * dx}"
    text = f"""
units si
atom_style sph/riemann
dimension {dim}
boundary p p p
region box block 0 0.16 -0.02 0.02 {z} units box
create_box 1 box
lattice {"sq" if dim == 2 else "sc"} {dx} origin 0.5 0.5 {0.0 if dim == 2 else 0.5}
create_atoms 1 box
set group all sph/rho 1.4
set group all mass {mass}
set group all sph/e {1.0 / (0.4 * 1.4)}
pair_style sph/riemann kernel {dim}d method paper smoothing {smoothing}
pair_coeff * * gas-dynamics.materials diatomic-gas
neighbor {0.3 * dx} bin
fix integrate all sph/riemann beta {beta}
velocity all create 1e-9 4928459 dist gaussian
variable speed atom sqrt(vx*vx+vy*vy+vz*vz)
compute vmax all reduce max v_speed
variable u equal c_vmax
thermo_style custom step v_u
thermo 300
run 900
"""
    (tmp / "in.lattice").write_text(text)
    done = lammps.run(lammps.command(["-in", tmp / "in.lattice", "-log", "none", "-nocite"]),
                      timeout=600)
    if done.returncode != 0:
        return None
    u = {}
    for line in done.stdout.splitlines():
        w = line.split()
        if len(w) == 2 and w[0] in ("300", "900"):
            u[int(w[0])] = float(w[1])
    c = np.sqrt(1.4 * 1.0 / 1.4)
    rate = np.log(u[900] / u[300]) / (600 * beta)    # per step: dt = beta D / C
    return rate, (u[300] / c, u[900] / c)


ANALYSIS_LATTICES = ((1, False, 32, "line"), (2, False, 16, "square"), (2, True, 16, "hexagonal"),
                     (3, False, 8, "simple cubic"), (3, True, 4, "fcc"))
ANALYSIS_GAMMAS = (1.1, 1.4, 5.0 / 3.0, 3.0)
ANALYSIS_SCHEMES = (("muscl", "kdk"), ("muscl", "euler"), ("paper", "kdk"), ("paper", "euler"))


def analysis_section():
    """The von Neumann limits of tools/courant_limit.py for every lattice, gamma and scheme,
    and LAMMPS runs of the default (van Leer) scheme on either side of the analysed limit."""
    lines = ["### Every kernel dimension and both schemes: the von Neumann limit of the scheme "
             "as coded", "",
             "Analysis (doc/theory.md section 17, `tools/courant_limit.py`, test_courant_limit.py): "
             "the pair's rates at a periodic lattice of ideal gas at rest, linearised by central "
             "differences of the plugin's own force calls, one block per Fourier mode of the box; "
             "fix sph/riemann's euler or kdk step applied to them; the largest beta whose step "
             "grows no mode faster than the rates themselves. Method muscl is analysed with "
             "`limiter none` (its first-order variant: the reconstruction must be linear); "
             "spatial rate: the largest growth rate of the rates themselves, C/D (positive: a "
             "lattice mode that grows at every step size, theory section 15); default: fix "
             "sph/riemann's default beta for the scene (kdk for method muscl, euler for the "
             "paper's).", "",
             "| lattice | n | gamma | muscl kdk | muscl euler | paper kdk | paper euler | "
             "spatial rate muscl | spatial rate paper | default muscl | default paper |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    lowest, limits, muscl_defaults = {}, {}, {}
    for dim, hexagonal, n, name in ANALYSIS_LATTICES:
        for gamma in ANALYSIS_GAMMAS:
            cells, rates = [], {}
            for method, scheme in ANALYSIS_SCHEMES:
                pair = "limiter none" if method == "muscl" else ""
                r = courant_limit.analyse(dim, n, hexagonal, method, scheme, pair, gamma)
                cells.append("%.3f" % r["limit"])
                rates[method] = r["spatial_rate"]
                key = (dim, method, scheme)
                lowest[key] = min(lowest.get(key, 9.0), r["limit"])
                limits[(dim, hexagonal, gamma, method, scheme)] = r["limit"]
            defaults = [courant_limit.default_beta(dim, hexagonal, gamma, m)
                        for m in ("muscl", "paper")]
            muscl_defaults[(dim, hexagonal, gamma)] = defaults[0]
            lines.append("| %s | %d | %.4g | %s | %s | %.2f | %.2f |" % (
                name, n, gamma, " | ".join(cells),
                " | ".join("%+.1e" % max(rates[m], 0.0) if rates[m] > 1e-5 else "0"
                           for m in ("muscl", "paper")), defaults[0], defaults[1]))
    lines += ["", "Lowest limit over lattices and gamma, by kernel dimension: " + "; ".join(
        "%dD %s" % (dim, ", ".join("%s %s %.3f" % (m, s, lowest[(dim, m, s)])
                                   for m, s in ANALYSIS_SCHEMES)) for dim in (1, 2, 3)) + ".", ""]
    solid_lines, solid_defaults = solid_analysis_lines()
    lines += solid_lines + free_body_lines()
    lines += ["Measured with the defaults (method muscl, van Leer limiter, kdk) on either side "
              "of the analysed limit of the first-order variant at gamma 1.4 (the limiter is "
              "nonlinear and outside the analysis): velocities seeded at 1e-8 C on a periodic "
              "lattice at rest (`tools/lattice_stability.py`), the growth rate of the largest "
              "speed fitted between 1e-12 and 1e-5 C, per unit time D / C; a run stops once the "
              "speed passes 1e-5 C.", "",
              "| lattice | analysed limit | beta | growth rate C/D | steps | largest U/C at the end |",
              "|---|---|---|---|---|---|"]
    for dim, n, steps in ((2, 16, 4000), (3, 8, 2000)):
        found = limits[(dim, False, 1.4, "muscl", "kdk")]    # the table's n, as these runs
        for factor in (0.5, 0.9, 1.1):
            beta = round(factor * found, 3)
            rows, _ = lattice_stability.run(dim, n, "default", None, steps, 1e-8, 100,
                                            fix="beta %g" % beta)
            halted = rows[-1][0] < steps    # the speed passed 1e-5 C
            rate = "%+.2e" % lattice_stability.fit(rows)[0] if len(rows) >= 5 else ""
            if halted: rate += " (passed 1e-5 C: stopped)"
            lines.append("| %s %d^%d | %.3f | %g | %s | %d | %.1e |" % (
                "square" if dim == 2 else "simple cubic", n, dim, found, beta, rate,
                rows[-1][0], rows[-1][2]))
    defaults = {dim: muscl_defaults[(dim, False, 1.4)] for dim in (1, 2, 3)}
    paper_kdk = min(lowest[(dim, "paper", "kdk")] for dim in (2, 3))
    # the rule of the gas defaults: 0.85 of the lowest kdk limit, rounded down to 0.05
    rule = {dim: math.floor(20.0 * 0.85 * lowest[(dim, "muscl", "kdk")] + 1e-9) / 20.0
            for dim in (1, 2, 3)}
    kept = [dim for dim in (1, 2, 3) if abs(rule[dim] - defaults[dim]) > 1e-9]
    lines += ["", "Below the analysed limit the lattices stay below their seed or grow only at "
              "the spatial rate of the table above, the same at half the limit "
              "(the lattice mode of theory section 15, not the step); above it the step's own "
              "mode passes 1e-5 C within a hundred steps. The defaults for method muscl in "
              "scenes of ideal gases are 0.85 of the lowest limit of their kernel dimension "
              "rounded down to 0.05%s (1D %.2f, 2D %.2f, 3D %.2f), and in scenes of solids "
              "(every material with a shear modulus) 0.85 of the lowest limit of the free bodies above, "
              "rounded down to 0.05, with each particle's sound speed times sqrt(lambda_max(L)) "
              "(2D %.2f, 3D %.2f; the solid cases of sections 11-14 run at these). Every other scene keeps 0.3: below every kdk limit "
              "of the paper's scheme in 2D and 3D (the tightest %.3f) and its euler limits but "
              "one, the hexagonal lattice at gamma 1.1 (%.3f): there a mode has no damping, "
              "and forward Euler amplifies an undamped oscillation of frequency omega by about "
              "(omega dt)^2 / 2 per step at every step size (the paper's scheme is kept to "
              "reproduce the paper; method muscl's kdk has no such mode). 0.3 is measured for "
              "liquids (section 14) and is kept for solids with the 1D kernel (not analysed) "
              "and for scenes that mix kinds of material." % (
                  "" if not kept else " where that gives them (%s: %s, set from the "
                  "kernel (47) that was the 3D default before Wendland C2, whose lowest limit "
                  "gave it; the rule would give %s now)" % (
                      ", ".join("%dD" % d for d in kept),
                      ", ".join("%.2f" % defaults[d] for d in kept),
                      ", ".join("%.2f" % rule[d] for d in kept)),
                  defaults[1], defaults[2], defaults[3], solid_defaults[(2, SOLIDS[0])],
                  solid_defaults[(3, SOLIDS[0])],
                  paper_kdk, lowest[(2, "paper", "euler")]), ""]
    return lines


SOLIDS = (("parshikov-medin.materials", "aluminium-elastic"), ("parshikov-medin.materials",
          "steel-cube"), ("parshikov-medin.materials", "rubber-monaghan2000"),
          ("elastic-benchmarks.materials", "beam-gray2001"))


FREE_BODY_BETAS = ("default", "0.85", "0.9", "0.95", "1.0")


def free_body_lines():
    """Free bodies of aluminium at rest (tools/free_body_stability.py) at the default step and
    above it: where the faces and corners, not the periodic lattices, set the limit."""
    lines = ["Free bodies at rest (`tools/free_body_stability.py`, theory section 17): "
             "aluminium-elastic, spacing 2.55 mm, velocities seeded at 1 mm/s, 2000 steps of "
             "method muscl's defaults at beta; (B.17) takes each solid particle's sound speed "
             "times sqrt(lambda_max(L_i)), the root of its correction's largest eigenvalue (2 at "
             "a face, 4.3 at a square lattice's corner, 5.7 at a simple cubic one's), so a "
             "body's step is set by its stiffest particle: dt below in D/C^l. KE/KE0 is the "
             "kinetic energy at the end over the initial one (the body has no other energy: "
             "above 1 a mode grows).", "",
             "| body | beta | dt (D/C^l) | KE/KE0 | largest speed (m/s) |", "|---|---|---|---|---|"]
    names = {"bar": "3D bar, free end faces (N = 50, periodic across)",
             "cube": "3D cube, simple cubic 10^3", "fcc": "3D cube, fcc 5^3 cells",
             "block": "2D square block 20^2, plane strain",
             "disc": "2D disc of radius 20 spacings, plane stress"}
    for body in free_body_stability.BODIES:
        for beta in FREE_BODY_BETAS:
            r = free_body_stability.run(body, beta)
            cells = ("stopped: %s" % r["error"], "-") if r["stopped"] else (
                "%.2e" % r["ke_ratio"], "%.1e" % r["vmax"])
            lines.append("| %s | %s | %s | %s | %s |" % (
                names[body], beta, "%.3f" % r["dt"] if r["dt"] else "-", *cells))
    return lines + [""]


def solid_analysis_lines():
    """The same analysis for solids at rest (P = 0, S = 0), 2D plane strain and 3D; and the
    default method muscl beta of each (simple cubic or square lattice, material)."""
    lines = ["Solids at rest (P = 0, S = 0; the rates of the deviatoric stress are part of the "
             "analysis), method muscl analysed with `limiter none artificial_stress 0` and the "
             "paper's scheme; 2D plane strain. Default: fix sph/riemann's for the scene (kdk for "
             "method muscl, euler for the paper's).", "",
             "| material | lattice | muscl kdk | paper euler | paper kdk | spatial rate muscl | "
             "default muscl | default paper |", "|---|---|---|---|---|---|---|---|"]
    lowest, muscl_defaults = {}, {}
    for material in SOLIDS:
        for dim, hexagonal, n, name in ANALYSIS_LATTICES[1:]:
            cells, rate = [], 0.0
            for method, scheme in (("muscl", "kdk"), ("paper", "euler"), ("paper", "kdk")):
                pair = "limiter none artificial_stress 0" if method == "muscl" else ""
                r = courant_limit.analyse(dim, min(n, 8), hexagonal, method, scheme, pair,
                                          material=material)
                cells.append("%.3f" % r["limit"])
                if method == "muscl":
                    rate = r["spatial_rate"]
                    lowest[dim] = min(lowest.get(dim, 9.0), r["limit"])
            defaults = [courant_limit.default_beta(dim, hexagonal, method=m, material=material)
                        for m in ("muscl", "paper")]
            if not hexagonal: muscl_defaults[(dim, material)] = defaults[0]
            lines.append("| %s | %s | %s | %s | %.2f | %.2f |" % (
                material[1], name, " | ".join(cells),
                "%+.1e" % rate if rate > 1e-5 else "0", defaults[0], defaults[1]))
    lines += ["", "Lowest limit of method muscl with kdk for solids: 2D %.3f, 3D %.3f, the same "
              "for every material (the contact dissipation along each pair, with the "
              "longitudinal impedance, sets it, not the elastic frequencies)." % (
                  lowest[2], lowest[3]), ""]
    return lines, muscl_defaults
