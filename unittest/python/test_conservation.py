"""Closed systems conserve momentum and total energy to round-off.

A periodic box of air with a random velocity field (Mach ~ 0.1 at particle
scale, so strong pressure fluctuations) runs 1000 steps.  Pair forces are
antisymmetric, so momentum is conserved to round-off; with the default
'energy conservative' update, kinetic plus internal energy is conserved to
round-off as well (doc/theory.md).  Round-off bound: 1000 steps of
additions of relative size 2^-52 per atom give at most ~1000 * 2.2e-16 =
2.2e-13 relative drift; we allow 1e-11.  (Mass needs no test: each particle
keeps its mass, nothing in the plugin writes rmass.)
"""

import numpy as np
import pytest

from conftest import commands, gas_box_commands, liquid_box_commands, per_atom, totals

STEPS = 1000
ROUNDOFF = 1e-11
# The 1000 steps cover ~9 ms, some 300 acoustic times dx/C = 29 us of a particle
# spacing: the particle-scale random field is rearranged (its rms change is of
# the order of its rms speed); we require half of that.
VELOCITY_CHANGE = 0.5


def assert_run_conserves(lmp, steps=STEPS):
    """Runs STEPS steps of the scene set up in LMP: momentum and kinetic plus internal
    energy stay at their values to ROUNDOFF."""
    lmp.command("run 0")
    _, p0, e0, pscale = totals(lmp)
    lmp.command(f"run {steps}")
    _, p1, e1, _ = totals(lmp)
    np.testing.assert_allclose(p1, p0, rtol=0, atol=ROUNDOFF * pscale)
    assert abs(e1 - e0) <= ROUNDOFF * e0


@pytest.mark.parametrize("transport", ["particle", "contact"])
@pytest.mark.parametrize("scheme", ["euler", "kdk"])
@pytest.mark.parametrize("newton", ["on", "off"])
def test_closed_box_conserves_momentum_energy(lmp, scheme, newton, transport):
    """Also with transport contact: the particle positions do not enter the
    energy balance of a pair (doc/theory.md), so moving them with the contact
    velocities keeps the conservation to round-off."""
    commands(lmp, gas_box_commands(newton=newton, scheme=scheme,
                                   extra_pair=f"transport {transport}"))
    lmp.command("run 0")
    _, p0, e0, pscale = totals(lmp)
    v0 = per_atom(lmp, "v")
    lmp.command(f"run {STEPS}")
    _, p1, e1, _ = totals(lmp)
    np.testing.assert_allclose(p1, p0, rtol=0, atol=ROUNDOFF * pscale)
    assert abs(e1 - e0) <= ROUNDOFF * e0
    # the run did something: the velocity field has changed (VELOCITY_CHANGE)
    change = np.sqrt(((per_atom(lmp, "v") - v0) ** 2).sum(axis=1).mean())
    assert change > VELOCITY_CHANGE * np.sqrt((v0 ** 2).sum(axis=1).mean())


@pytest.mark.parametrize("newton", ["on", "off"])
def test_volume_entropy_conserves_momentum_energy(lmp, newton):
    """The entropy-weighted volumes (volume entropy): the pair force and the work shares
    with the weights of the summed density stay antisymmetric and energy-sharing pair by
    pair (core/gas_pair_terms.h), so the box conserves momentum and total energy to
    round-off; its entropies vary from particle to particle by the dissipation of the random
    field, so the weights are not all 1."""
    commands(lmp, gas_box_commands(newton=newton, scheme="kdk", extra_pair="volume entropy"))
    assert_run_conserves(lmp)


@pytest.mark.parametrize("pair", ["", "method paper", "dissipation limited"])
def test_liquid_box_conserves_momentum_energy(lmp, pair):
    """The same box of water (water-c20: P = (rho - rho0) C0^2, C0 = 20 m/s) with random
    velocities of Mach 0.1, with the default (method muscl: the paper's pair terms (14)-(16) on
    the reconstructed states, by kick-drift-kick), the paper's scheme, and the low-dissipation
    contact (dissipation limited, method paper), which changes P* of each pair: in each P* and
    U* are one value per pair, shared by both particles' force and work, so momentum and
    kinetic plus internal energy stay conserved to round-off."""
    commands(lmp, liquid_box_commands(speed=2.0, extra_pair=pair))
    assert_run_conserves(lmp)


def test_paper_energy_update_is_not_conservative(lmp):
    """The energy update as printed (B.11) drifts by O(dt^2) per step: the
    conservation test above is able to detect a non-conservative update."""
    commands(lmp, gas_box_commands(energy="paper"))
    lmp.command("run 0")
    _, _, e0, _ = totals(lmp)
    lmp.command("run 100")
    _, _, e1, _ = totals(lmp)
    assert abs(e1 - e0) > 1e3 * ROUNDOFF * e0


def test_mechanics_with_heat_conduction_conserves_energy():
    """Heat exchange (46) in the same pair loop as the gas dynamics: a closed box
    with a hot half still conserves kinetic + internal energy to round-off, and
    heat flows (the temperature spread narrows faster than without conduction)."""
    def spread(heat):
        from conftest import new_lammps, per_atom
        box = new_lammps()
        text = gas_box_commands(extra_pair=f"heat {heat}").replace("gas-gamma1.4", "air")
        commands(box, text)
        box.command("region hot block INF 0.03 INF INF INF INF units box")
        box.command(f"set region hot sph/e {3 * 2.0833e5}")
        box.command("run 0")
        _, _, e0, _ = totals(box)
        box.command("run 300")
        _, _, e1, _ = totals(box)
        t = per_atom(box, "esph") / 718.0
        box.close()
        return abs(e1 - e0) / e0, t.max() - t.min()

    drift_heat, spread_heat = spread("contact")
    drift_none, spread_none = spread("none")
    assert drift_heat <= ROUNDOFF
    assert drift_none <= ROUNDOFF
    assert spread_heat < spread_none
