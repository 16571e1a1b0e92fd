"""Section 4: conservation of momentum and energy in a closed periodic box; box_run is
also section 5's."""

import numpy as np

from riemann_sph_tools.scenes import commands, gas_box_commands, new_lammps, per_atom, totals


def box_run(steps, scheme="euler", energy="conservative", beta=None, speed=20.0, stats=False, n=6,
            method="paper"):
    """The gas box with pair method METHOD (the paper's unless told: sections 4 and 5
    describe its continuity equation (14) and the schemes of its fix)."""
    volume = (n * 0.01) ** 3    # gas_box_commands: n x n x n particles of 1 cm
    lmp = new_lammps()
    text = gas_box_commands(n=n, speed=speed, scheme=scheme, energy=energy,
                            extra_pair="method " + method)
    if beta is not None:
        text = text.replace(f"energy {energy}", f"energy {energy} beta {beta}")
    commands(lmp, text)
    lmp.command("run 0")
    m0, p0, e0, pscale = totals(lmp)
    try:
        lmp.command(f"run {steps}")
        m1, p1, e1, _ = totals(lmp)
        vmax = float(np.abs(per_atom(lmp, "v")).max())
        drift = float((per_atom(lmp, "rmass") / per_atom(lmp, "rho")).sum() / volume - 1.0)
        ok = True
    except Exception as err:    # an instability stops the run with a LAMMPS error
        ok, vmax, p1, e1, drift = False, float("nan"), p0, e0, float("nan")
        if stats:
            raise err
    lmp.close()
    dp = float(np.abs(p1 - p0).max() / pscale) if pscale > 0 else 0.0
    return {"ok": ok, "vmax": vmax, "volume_drift": drift, "dp": dp,
            "de": float(abs(e1 - e0) / e0)}


def section():
    lines = ["## 4. Conservation in a closed periodic box", "",
             "216 air particles in a periodic 3D box, jittered lattice, random velocities of 20 m/s "
             "(unittest/python/conftest.py gas_box_commands), 1000 steps. Relative change of total "
             "momentum (divided by sum m|U|) and of kinetic + internal energy. Mass is per particle and "
             "exactly constant.", "",
             "Regenerate: `tools/validate` (test: unittest/python/test_conservation.py).", "",
             "| scheme | energy update | momentum drift | energy drift |", "|---|---|---|---|"]
    for scheme, energy in (("euler", "conservative"), ("kdk", "conservative"), ("euler", "paper")):
        r = box_run(1000, scheme=scheme, energy=energy, stats=True)
        lines.append(f"| {scheme} | {energy} | {r['dp']:.1e} | {r['de']:.1e} |")
    lines += ["", "`energy paper` is (B.11) as printed: the internal energy rate uses the velocity at the "
              "start of the step, which does not conserve total energy; the default `energy conservative` "
              "uses the mean velocity of the kick (doc/theory.md).", ""]
    return lines
