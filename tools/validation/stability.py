"""Section 5: the measured stability limit of the Courant factor beta (B.17)."""

from validation.conservation import box_run


def section():
    lines = ["## 5. Stability limit of the Courant factor beta (B.17)", "",
             "The paper found (B.17) stable for beta <= 0.8. Measured here: the 3D air box at rest on a "
             "perfect lattice (6^3 particles, speed 0, so any motion grows from round-off), 600 steps, "
             "and a 10^3 box with the 20 m/s random field, 5000 steps; a stable run keeps the lattice at rest and damps the "
             "random field to below 1 m/s. The last column is the total particle volume sum m/rho "
             "over the box volume, minus 1, at the end of the long run: the continuity equation (14) "
             "does not conserve it exactly; a stable run settles at a fixed offset, a slowly unstable "
             "one drifts away and eventually stops with a particle outgrowing the cutoff. In 1D (examples/sod) the euler scheme runs at 0.8; kdk fails the Sod case "
             "at 0.6.", "",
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
    lines += ["", "Defaults chosen from this table: euler 0.8 with the 1D kernel (the paper's value), "
              "0.3 with the 2D/3D kernels; kdk 0.3. With 2D/3D kernels a particle has ~10-50 neighbours "
              "instead of 2, so the contact solver's damping of the fastest modes is stronger and the "
              "explicit step must be shorter; beyond the limit a lattice-scale mode grows from round-off.",
              ""]
    return lines
