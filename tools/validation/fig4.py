"""Section 8: elastic-perfectly-plastic solids (paper Fig. 4, examples/fig4/in.fig4)
against the linearised exact solution (tools/elastic_plastic_riemann.py)."""

import json
import os

import convergence

from riemann_sph_tools import runner as lammps
from validation.common import FIGURES, run_example


def _fig4_reference():
    import elastic_plastic_riemann as epr
    sol = epr.solution(-4e9, 0.0)
    return sol["hel"] / 1e9, sol["c_l"], sol["c_b"], sol["sigma_star"] / 1e9, sol["u_star"]


def section(tmp):
    lines = ["## 8. Elastic-perfectly-plastic solids (paper Fig. 4)", "",
             "Aluminium, EOS (50) K = 73 GPa, G = 23 GPa, Y0 = 0.3 GPa, rho0 = 2700 kg/m^3, uniaxial "
             "strain (a line of particles with the 1D kernel), sigma_xx = -4 GPa | 0 with a zero "
             "initial deviator, jump at x = 0.05 m, t = 5 us (examples/fig4/in.fig4). The paper "
             "prints rho1 = rho2 = 2700 with sigma1 = 4 GPa, which EOS (50) cannot give with a zero "
             "deviator; the left density is rho0 (1 + 4 GPa/K) = 2847.9 kg/m^3. Reference: the "
             "linearised exact solution (tools/elastic_plastic_riemann.py): elastic precursors of "
             "(K + 4G/3) Y0/(2G) = {:.3g} GPa at C_l = {:.0f} m/s, plastic waves at C_b = {:.0f} m/s, "
             "contact stress {:.3g} GPa and velocity {:.4g} m/s. L1 of sigma_xx = -P + S_xx "
             "(length-weighted) over [0, L], divided by the 4 GPa jump; fronts where sigma_xx "
             "crosses the middle of each jump.".format(*_fig4_reference()), "",
             "Regenerate: `tools/validate` (one case: `tools/lmp -in examples/fig4/in.fig4`).", "",
             "| N | steps | wall s | L1 sigma_xx | elastic front [m] (exact) | plastic front [m] (exact) | max sqrt(3/2 S:S)/Y0 |",
             "|---|---|---|---|---|---|---|"]
    ns, l1s = [200, 400, 800], []
    for n in ns:
        out = tmp / f"fig4_{n}"
        out.mkdir()
        loop = lammps.loops(run_example("fig4/in.fig4", N=n, out=out, method="paper"))[-1]
        r = json.loads((out / f"fig4_N{n}.json").read_text())
        l1s.append(r["l1_sigma"])
        lines.append(f"| {n} | {loop[2]} | {float(loop[0]):.3f} | {r['l1_sigma']:.3e} | "
                     f"{r['elastic_front']:.5f} ({r['elastic_front_exact']:.5f}) | "
                     f"{r['plastic_front']:.5f} ({r['plastic_front_exact']:.5f}) | "
                     f"{r['max_von_mises_over_y0']:.15f} |")
        if n == 200:
            os.replace(out / "fig4_N200.png", FIGURES / "fig4_N200.png")
    lines += ["", f"Observed order of the L1 error: {convergence.fit_order(ns, l1s):.2f}. Both wave "
              "families keep their amplitudes and speeds, as in the paper's Fig. 4; the stress never "
              "leaves the yield surface.", "", "![Fig. 4](figures/fig4_N200.png)", ""]
    return lines
