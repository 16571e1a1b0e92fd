"""Section 13: method muscl for solids (the default where a material has a shear modulus)
against the paper's scheme, on the targets of the issue "Elastic solids that stay elastic":
the rotating disc (Fig. 12), the rubber rings (Fig. 10), the cube at 80 and 0 degrees
(Figs. 13, 15), the oscillating cantilever, Fig. 4 and the elastic fronts of the solid bar."""

import json
import re

import numpy as np

import sod_report
from riemann_sph_tools import REPO, runner as lammps
from validation.common import FIGURES, run_loops

CANTILEVER = [(6, "muscl", None), (12, "muscl", None), (16, "muscl", None), (12, "muscl", 1.25),
              (16, "muscl artificial_stress 0", None), (6, "paper", None)]
# the same plate in 3D (3 periodic layers): the 3D default smoothing for solids and smaller ones
CANTILEVER_3D = [(6, "muscl", None), (6, "muscl", 1.3), (6, "muscl", 1.2)]
CANTILEVER_LAYERS = 3


def disc(tmp):
    rows = {}
    for method in ("muscl", "paper"):
        out = tmp / f"disc_{method}"
        done, wall, steps = run_loops("disc/in.disc", out=out, method=method)
        r = json.loads((out / "disc.json").read_text())
        rows[method] = (r["frames"][-1]["lz_ratio"], r["frames"][-1]["angle"], wall, steps)
        if method == "muscl":
            (out / "disc.png").replace(FIGURES / "disc_muscl.png")
    return rows


def rubber(tmp):
    rows = []
    for material, n_rows, method in [("rubber-monaghan2000", 3, "muscl"),
                                     ("rubber-monaghan2000", 3, "paper"),
                                     ("rubber-monaghan2000", 9, "muscl"),
                                     ("rubber-monaghan2000", 9, "paper"),
                                     ("rubber-fig10", 3, "muscl")]:
        out = tmp / f"rubber_{material}_{n_rows}_{method}"
        done, wall, steps = run_loops("rubber/in.rubber", out=out, rows=n_rows, method=method,
                                 rubber=material)
        if done.returncode != 0 or not (out / "rubber.json").exists():
            rows.append((material, n_rows, method, None, lammps.error_line(done.stdout), wall,
                         steps))
            continue
        if (material, n_rows, method) == ("rubber-monaghan2000", 3, "muscl"):
            (out / "rubber.png").replace(FIGURES / "rubber_muscl.png")
        r = json.loads((out / "rubber.json").read_text())
        rows.append((material, n_rows, method, r, "", wall, steps))
    return rows


def printed_g_text(rub):
    """What the rings with the paper's printed G do (the last rubber row)."""
    material, _, _, r, err, _, _ = rub[-1]
    if r is None:
        return "the run stops (%s)" % err[:70]
    return ("they keep %.3f of their kinetic energy and part at a restitution of %.3f%s" % (
        r["kinetic_energy_final_fraction"], r["restitution"],
        "" if r["rings_intact"] else ", no longer whole"))


def impact(tmp):
    """The cube at 80 degrees from both starts along the plate (examples/impact: 'edge', the
    default there, and 'centre') and at 0 degrees, both methods."""
    rows = []
    for angle, start in ((80, "edge"), (80, "centre"), (0, "centre")):
        for method in ("muscl", "paper"):
            out = tmp / f"impact_{angle}_{start}_{method}"
            done, wall, steps = run_loops("impact/in.impact", angle=angle, out=out, method=method,
                                          images="no", start=start)
            r = json.loads((out / f"impact_{angle}.json").read_text())
            rows.append((angle, start, method, r, wall, steps))
    return rows


def normal_impact_text(imp):
    """What the table's 0-degree rows show, in words."""
    r = {method: r for angle, start, method, r, _, _ in imp if angle == 0}
    muscl, paper = r["muscl"], r["paper"]
    if muscl["outcome"] == "perforation":
        return (f"At 0 degrees method muscl perforates the plate and drives out a plug of "
                f"{muscl['plug_particles']} particles at {muscl['plug_vx']:.0f} m/s, the cube "
                f"leaving at {muscl['cube_vx']:.0f} m/s (the paper's scheme: a plug of "
                f"{paper['plug_particles']} particles, the cube's whole footprint, and the cube "
                f"at {paper['cube_vx']:.0f} m/s). With 3 particles across, every plate particle "
                "is a surface particle and the outcome depends on how the plate's particles "
                "separate, which neither scheme models (no fracture model). Before the "
                "slipping contact of method muscl took part in both bodies' gradients "
                "(2026-12-24, theory section 16) its contact held only about half the contact "
                "stress and the plate dished into a cone ahead of the cube.")
    return (f"At 0 degrees method muscl's outcome is '{muscl['outcome']}' (the paper's scheme: "
            f"'{paper['outcome']}'): with 3 particles across, every plate particle is a surface "
            "particle, and the outcome depends on how the plate's particles separate, which "
            "neither scheme models (no fracture model).")


def cantilever(tmp):
    rows = []
    for dim, cases in ((2, CANTILEVER), (3, CANTILEVER_3D)):
        for n_rows, method, smoothing in cases:
            out = tmp / f"cantilever_{dim}d_{n_rows}_{method}_{smoothing}".replace(" ", "_")
            spec = method if smoothing is None else f"{method} smoothing {smoothing}"
            done, wall, steps = run_loops("cantilever/in.cantilever", out=out, rows=n_rows,
                                          method=spec, periods=2, dim=dim, nz=CANTILEVER_LAYERS)
            r = (json.loads((out / "cantilever.json").read_text()) if done.returncode == 0
                 else {"error": lammps.error_line(done.stdout)})
            rows.append((dim, n_rows, spec, r, wall, steps))
            if (dim, n_rows, method, smoothing) == (2, 12, "muscl", None):
                (out / "cantilever.png").replace(FIGURES / "cantilever.png")
    return rows


def smaller_3d_text(cant):
    """What the 3D cantilever rows at a smoothing below the default show."""
    parts = []
    for dim, n_rows, spec, r, _, _ in cant:
        if dim != 3 or "smoothing" not in spec:
            continue
        eta = spec.split("smoothing")[1].strip()
        if "error" in r:
            parts.append("at smoothing %s the run stops (%s)" % (eta, r["error"][:60]))
        elif "period_ratio" in r:
            parts.append("at smoothing %s it swings at %.3f of Euler-Bernoulli, losing %.1f %% "
                         "per period" % (eta, r["period_ratio"],
                                         100 * r.get("amplitude_loss_per_period", float("nan"))))
        else:
            parts.append("at smoothing %s it does not swing" % eta)
    return "; ".join(parts) if parts else "none run"


def bar_fronts(tmp):
    """Solid bar at 1 m/s: the front speed between t/2 and t, its start-up offset and the
    velocity overshoot behind it; Fig. 4 L1 at N = 200, both methods."""
    c_l = np.sqrt((73e9 + 4 * 23e9 / 3) / 2700.0)
    rows = []
    for method in ("muscl", "paper"):
        fronts = []
        for tend in (2.5e-6, 5e-6):
            out = tmp / f"bar_{method}_{tend}"
            run_loops("solid-bar/in.bar", out=out, method=method, tend=tend)
            _, _, c = sod_report.read_last_snapshot(out / "bar_aluminium-elastic_v1.0.dump")
            right = c["x"] > 0.05
            fronts.append(c["x"][right][c["vx"][right] > -0.5].max())
            overshoot = c["vx"][right].max()
        out = tmp / f"fig4_{method}"
        run_loops("fig4/in.fig4", out=out, method=method)
        l1 = json.loads((out / "fig4_N200.json").read_text())["l1_sigma"]
        speed = (fronts[1] - fronts[0]) / 2.5e-6
        lag = (0.05 + c_l * 5e-6 - fronts[1]) / 0.00025
        rows.append((method, speed, c_l, lag, overshoot, l1))
    return rows


def elastic_bar_row():
    """The target row of the elastic bar against smd/ulsph, from the equal-wall-time ratios
    tools/bench wrote into doc/performance.md (section 8); Fig. 11, a liquid, is section 10's."""
    text = (REPO / "doc/performance.md").read_text()
    found = re.search(r"\*\*At equal wall time\*\*: for each sph/riemann run inside "
                      r"smd/ulsph's[^:]*: ((?:N = \d+: \d+(?:\.\d+)?(?:; )?)+)", text)
    ratios = re.findall(r"N = (\d+): (\d+(?:\.\d+)?)", found.group(1)) if found else []
    measured = ", ".join("%s at N = %s" % (r, n) for n, r in ratios) or "not measured"
    met = "yes" if ratios and all(float(r) >= 2.0 for _, r in ratios) else "no"
    return ("| elastic bar: half smd/ulsph's L1 at equal wall time (ratio >= 2) | %s "
            "([performance](performance.md) section 8) | %s |" % (measured, met))


def section(tmp):
    d, rub, imp, cant, bars = disc(tmp), rubber(tmp), impact(tmp), cantilever(tmp), bar_fronts(tmp)
    lz = d["muscl"][0]
    r3 = next(r for r in rub if r[:3] == ("rubber-monaghan2000", 3, "muscl"))[3]
    r9 = next(r for r in rub if r[:3] == ("rubber-monaghan2000", 9, "muscl"))[3]
    e80 = next(r for r in imp if r[:3] == (80, "edge", "muscl"))[3]
    normal80 = e80["cube_vx"]
    finest_rows = max(r[1] for r in cant if r[:3:2] == (2, "muscl"))
    c12 = next(r for r in cant if r[:3] == (2, finest_rows, "muscl"))[3]

    def ok(flag):
        return "yes" if flag else "**no**"

    lines = ["## 13. Method muscl for solids (the default with a shear modulus) against the "
             "paper's scheme", "",
             "`pair_style sph/riemann method muscl` for materials with a shear modulus: the "
             "corrected velocity gradient in the stress, density and energy rates, the Bonet-Lok "
             "force, the limited acoustic contact along each pair for dissipation, smoothing 1.5 "
             "(2D, 3D), kick-drift-kick ([theory](theory.md) section 16). Sections 8-12 run the "
             "paper's scheme (`method paper`) on the paper's figures; this section runs both.",
             "",
             "Regenerate: `tools/validate` (one case, e.g. `tools/lmp -in "
             "examples/cantilever/in.cantilever -var rows 12`).", "",
             "Targets (issue \"Elastic solids that stay elastic\"), method muscl with the defaults:",
             "",
             "| target | measured | met |", "|---|---|---|",
             f"| Fig. 12 disc: L_z/L0 >= 0.9 at 1.74 ms | {lz:.6f} (paper's scheme "
             f"{d['paper'][0]:.3f}) | {ok(lz >= 0.9)} |",
             "| free rotating disc keeps L_z to 1e-10 | test_strength.py, test_plane_stress.py "
             "assert it | yes |",
             f"| Fig. 10 rubber rings bounce, restitution >= 0.3 (3 and 9 rows) | "
             f"{r3['restitution']:.3f}, {r9['restitution']:.3f} (Monaghan's G) | "
             f"{ok(r3['restitution'] >= 0.3 and r9['restitution'] >= 0.3)} |",
             f"| Fig. 15 cube at 80 degrees rebounds (normal velocity reverses) | "
             f"v_x = {normal80:.0f} m/s (into the plate: > 0; the cube started at the plate's "
             f"upstream edge) | {ok(normal80 < 0)} |",
             f"| cantilever period within 5 %, loss < 5 % per period | "
             f"{c12.get('period_ratio', float('nan')):.3f} of Euler-Bernoulli, "
             f"{c12.get('amplitude_loss_per_period', float('nan')):.3f} per period ({finest_rows} rows) | "
             f"{ok(abs(c12.get('period_ratio', 9) - 1) <= 0.05 and c12.get('amplitude_loss_per_period', 1) < 0.05)} |",
             elastic_bar_row(), ""]

    lines += ["**Rotating disc** (examples/disc, section 11's case): L_z/L0 and the turn of the "
              "outer half at 1.74 ms.", "",
              "| method | L_z/L0 | turn [rad] (rigid: 5.22) | steps | wall s |", "|---|---|---|---|---|"]
    for method, (ratio, angle, wall, steps) in d.items():
        lines.append(f"| {method} | {ratio:.6f} | {angle:.3f} | {steps} | {wall:.1f} |")
    lines += ["", "![disc muscl](figures/disc_muscl.png)", ""]

    lines += ["**Rubber rings** (examples/rubber). The paper prints G = 0.22 MPa; its source "
              "(Monaghan, JCP 159 (2000) 290, as run by Spheral's RubberCylinders test) has "
              "G = 0.22 rho0 C0^2 = 190.7 MPa with the impact at 0.059 C0 = 50 m/s. With the "
              "printed value the shear waves (13.5 m/s) are 7x slower than the impact and the "
              "rings are in effect a liquid: %s (last row)." % printed_g_text(rub), "",
              "| material | rows | method | restitution | final KE / initial | rings whole | "
              "steps | wall s |", "|---|---|---|---|---|---|---|---|"]
    for material, n_rows, method, r, err, wall, steps in rub:
        if r is None:
            lines.append(f"| {material} | {n_rows} | {method} | stopped: {err[:90]} | | | "
                         f"{steps} | {wall:.1f} |")
        else:
            lines.append(f"| {material} | {n_rows} | {method} | {r['restitution']:.3f} | "
                         f"{r['kinetic_energy_final_fraction']:.3f} | {r['rings_intact']} | "
                         f"{steps} | {wall:.1f} |")
    lines += ["", "![rubber muscl](figures/rubber_muscl.png)", ""]

    lines += ["**Cube on plate** (examples/impact), last frame (tools/impact_report.py).", "",
              "| angle | start | method | outcome | cube velocity (x, y) [m/s] | plug particles | "
              "plate back face [m] | steps | wall s |", "|---|---|---|---|---|---|---|---|---|"]
    for angle, start, method, r, wall, steps in imp:
        lines.append(f"| {angle} | {start} | {method} | {r['outcome']} | ({r['cube_vx']:.0f}, "
                     f"{r['cube_vy']:.0f}) | {r['plug_particles']} | {r['plate_back_face']:.4f} | "
                     f"{steps} | {wall:.1f} |")
    d = 0.01 / 6    # the example's spacing; the plate spans y = -20 d ... 20 d, the cube 6 d
    v_along = 2000.0 * np.sin(np.radians(80.0))
    lines += ["", f"At 80 degrees (2000 m/s: {2000.0 * np.cos(np.radians(80.0)):.0f} m/s along "
              f"the plate normal, {v_along:.0f} m/s along the plate) the cube's normal velocity "
              "falls through the contact. Started over its centre (start 'centre') the cube's "
              f"leading face passes the plate's far edge after {17 * d / v_along * 1e6:.0f} us "
              f"and its trailing face after {23 * d / v_along * 1e6:.0f} us: it leaves the plate "
              "still moving into it (outcome 'deflection'), with both methods. Started over the "
              "plate's upstream edge (the example's default at 80 degrees) it has "
              f"{34 * d / v_along * 1e6:.0f} us of travel over the plate, its normal velocity "
              "reverses and it rebounds (outcome 'ricochet', the paper's Fig. 15), with both "
              "methods. The paper gives no starting point; its frames to 50 us show a cube that "
              "bounces off the plate. The contact is "
              "plastic (Y0 = 0.5 GPa "
              "against an impact stress of order rho C v = 10 GPa). "
              + normal_impact_text(imp), ""]

    lines += ["**Oscillating cantilever** (examples/cantilever: Gray, Monaghan & Swift 2001; "
              "L = 0.2 m, H = 0.02 m, plane strain, E = 2 MPa, nu = 0.3975, first-mode velocity "
              "with a tip speed of 0.01 c0, clamped over 4 rows by fix setforce, 2 periods; "
              "tools/cantilever_report.py).", "",
              "| kernel | rows across H | method | period / Euler-Bernoulli | amplitude lost per "
              "period | steps | wall s |", "|---|---|---|---|---|---|---|"]
    for dim, n_rows, spec, r, wall, steps in cant:
        kernel = "2D" if dim == 2 else f"3D ({CANTILEVER_LAYERS} periodic layers)"
        if "error" in r:
            ratio = "stopped: " + r["error"][:90]
        else:
            ratio = f"{r['period_ratio']:.4f}" if "period_ratio" in r else "no swing (stays bent)"
        loss = (f"{r['amplitude_loss_per_period']:.4f}"
                if "amplitude_loss_per_period" in r and "period_ratio" in r else "-")
        lines.append(f"| {kernel} | {n_rows} | {spec} | {ratio} | {loss} | {steps} | {wall:.1f} |")
    study = sorted(((n, r) for dim, n, spec, r, _, _ in cant
                    if (dim, spec) == (2, "muscl") and "period_ratio" in r), key=lambda nr: nr[0])
    r3 = next(r for dim, n, spec, r, _, _ in cant if (dim, spec) == (3, "muscl"))
    periods = ", ".join("%+.1f %% at %d rows" % (100 * (r["period_ratio"] - 1), n) for n, r in study)
    losses = ", ".join("%.1f %% at %d rows" % (100 * r.get("amplitude_loss_per_period",
                                                          float("nan")), n) for n, r in study)
    lines += ["", "The period converges from above with the particles across the thickness "
              "(the support 2h = 3 spacings smooths the bending stress over a fixed share of "
              "the plate): %s; the amplitude lost per period: %s. Without the artificial stress "
              "(`artificial_stress 0`, the row above) the 16-row plate loses far more per "
              "period: near the root, on the side in tension, neighbouring rows pair up and "
              "open gaps (the tensile instability of SPH, Swegle et al., J. Comput. Phys. 116 "
              "(1995) 123, which Gray, Monaghan & Swift ran this test with an artificial stress "
              "to suppress); with it (the default, pairs closer than the spacing pushed apart "
              "under tension, theory section 16) the rows stay ordered. Before the artificial "
              "stress, smoothing 1.25 grew a hinge of disordered particles at the root (the "
              "12-row plate 32 %% slow, 38 %% lost per period); the row above shows it with "
              "the artificial stress. The "
              "paper's scheme freezes the plate bent: its numerical viscosity turns the swing "
              "into heat." % (periods, losses),
              "", "The 3D rows run the same plane-strain plate with the 3D kernel (`-var dim 3 "
              f"-var nz {CANTILEVER_LAYERS}`): at the 3D default smoothing 1.5 it swings as in 2D "
              f"(period {r3.get('period_ratio', float('nan')):.3f} of Euler-Bernoulli at 6 rows); "
              "with the smaller supports that would make the elastic bar of performance section 8 "
              "cheaper and its fronts sharper: %s (the rows above). Before the time step took "
              "the stiffness of free faces and corners (theory section 17) both lost their "
              "corner and edge particles within the first period." % smaller_3d_text(cant), "",
              "![cantilever](figures/cantilever.png)", ""]

    lines += ["**Elastic fronts** (examples/solid-bar at 1 m/s, 400 particles, 1D kernel) and "
              "Fig. 4 (N = 200):", "",
              "| method | front speed t/2 -> t [m/s] (C_l) | front lag at 5 us [spacings] | "
              "velocity overshoot behind the front [m/s] | Fig. 4 L1 sigma_xx |",
              "|---|---|---|---|---|"]
    for method, speed, c_l, lag, overshoot, l1 in bars:
        lines.append(f"| {method} | {speed:.0f} ({c_l:.0f}) | {lag:.2f} | {overshoot:.3f} | "
                     f"{l1:.3e} |")
    lines += ["", "Method muscl's fronts run at C_l but start late (its central gradient "
              "spreads the initial velocity step over the neighbours) and ring behind (the "
              "Bonet-Lok force has no upwinding of its own; the limited dissipation acts on "
              "the normal velocity jumps only); in the elastic-plastic bar the ringing unloads "
              "the plastic plateau to about 0.95 of the yield stress, where the paper's scheme "
              "keeps it on the surface. Fig. 4's L1 is about the same for both.", ""]
    return lines
