"""Section 9: the impact of rubber cylinders (paper Fig. 10, examples/rubber/in.rubber)."""

import json
import os

from riemann_sph_tools import runner as lammps
from validation.common import FIGURES, run_example


def section(tmp):
    rows = []
    for n_rows in (3, 9):    # ~133 and ~1190 particles per ring (the paper: 135 and 1080)
        out = tmp / f"rubber_{n_rows}"
        out.mkdir()
        stdout = run_example("rubber/in.rubber", out=out, rows=n_rows, method="paper",
                             rubber="rubber-fig10")
        r = json.loads((out / "rubber.json").read_text())
        loop = lammps.loops(stdout)[-1]
        rows.append(f"| {n_rows} | {int(loop[3]) // 2} | {loop[2]} | {float(loop[0]):.2f} | "
                    f"{r['restitution']:.3f} | {r['kinetic_energy_final_fraction']:.2e} | "
                    f"{r['rings_intact']} |")
        if n_rows == 3:
            os.replace(out / "rubber.png", FIGURES / "rubber.png")
    return ["## 9. Impact of rubber cylinders (paper Fig. 10): not reproduced", "",
            "Two rubber rings (outer radius 0.0425 m, inner 0.0275 m, rho0 = 1200 kg/m^3, C0 = "
            "850 m/s, G = 0.22 MPa) at +/- 50 m/s, 3 and 9 rows of particles (the paper: 135 and "
            "1080 per ring), 2D, two materials with `interface slip` (separate bodies: no shear, "
            "no tension across their contact), to 18 ms (examples/rubber/in.rubber, "
            "tools/rubber_report.py).", "",
            "Regenerate: `tools/validate` (alone: `tools/lmp -in examples/rubber/in.rubber -var "
            "rows 3`).", "",
            "| rows | particles per ring | steps | wall s | coefficient of restitution | final KE / "
            "initial | rings in one piece |",
            "|---|---|---|---|---|---|---|"] + rows + [
            "",
            "The rings flatten, close their holes and stay together: nearly all kinetic energy "
            "becomes internal energy, while the paper's rings bounce, at both resolutions. The "
            "method's numerical bulk viscosity is of order rho C0 D = 1200 x 850 x 0.005 = 5e3 Pa s "
            "(3 rows); with G = 0.22 MPa the rings' elastic recovery time eta/G is ~20 ms, longer "
            "than the whole run, so the deformation is overdamped; three times finer particles "
            "cut that viscosity by three and still leave the recovery time longer than the run. "
            "This is the paper's own stated weakness, numerical viscosity, and the target of the "
            "low-dissipation variant on the roadmap.", "",
            "![rubber](figures/rubber.png)", ""]
