"""Section 3: the contact velocity of a pressure step across one pair (LAMMPS's drho of
eq. (14)) against the acoustic formula (10) and the exact Riemann solution."""

import exact_riemann

from riemann_sph_tools import scenes


def section():
    lines = ["## 3. Contact velocity of a pressure step across one pair", "",
             "Two air particles at rest (rho 1.2 | 1.0 kg/m^3, P = 1e5 (1 + dP/P) | 1e5 Pa, gamma 1.4); "
             "U* read back from LAMMPS's drho of eq. (14) after `run 0`, against the acoustic formula "
             "(10) and the exact Riemann solution. The acoustic solution is the first-order expansion of "
             "the exact one, so their relative difference should scale like dP/P.", "",
             "Regenerate: `tools/validate` (test: unittest/python/test_pair_contact.py).", "",
             "| dP/P | U* from LAMMPS [m/s] | acoustic (10) | exact | rel. diff. to exact |",
             "|---|---|---|---|---|"]
    for dp in (1e-3, 1e-2, 1e-1, 1.0):
        lmp = scenes.new_lammps()
        u_i, _ = scenes.two_particles(lmp, 1e5 * (1 + dp), 1e5)
        lmp.close()
        u_ac = scenes.acoustic_u_star(1e5 * (1 + dp), 1e5)
        _, u_ex = exact_riemann.star_state(1.2, 0, 1e5 * (1 + dp), 1.4, 1.0, 0, 1e5, 1.4)
        lines.append(f"| {dp:g} | {u_i:.6e} | {u_ac:.6e} | {u_ex:.6e} | {abs(u_i - u_ex) / abs(u_ex):.2e} |")
    lines.append("")
    return lines
