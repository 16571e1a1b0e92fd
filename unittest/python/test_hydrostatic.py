"""A water column at rest under gravity between walls of boundary particles
(examples/hydrostatic: three layers outside the fix group, at rest, with the hydrostatic state
set in them once, or with the pressure extrapolated into them from the water at every step by
pair_style ... wall, eq. (27) of Adami, Hu & Adams 2012), 10^4 steps, with the default
(method muscl for a liquid: the density integrated by (14), the contact states reconstructed)
and the paper's scheme.  Against the exact state at rest,
rho = rho0 (1 + g (H - y) / C0^2):
- it stays at rest: no speed above 1 % of sqrt(2 g H), the front speed it would reach if the
  walls let it go;
- it does not compact (the failure of fix wall/reflect, 20 % of H in 10^4 steps): its centre
  of mass stays within a quarter spacing of H/2;
- its pressure carries its weight: the density's slope d rho / dy through the bulk is
  -rho0 g / C0^2 to the resolution dx / H = 5 %.
"""

import json

import pytest

from conftest import run_example


@pytest.mark.parametrize("method,walls", [("default", "set"), ("paper", "set"),
                                          ("default", "extrapolate"), ("paper", "extrapolate")])
def test_water_column_stays_hydrostatic(method, walls, tmp_path):
    done = run_example("hydrostatic/in.hydrostatic", tmp_path, "method", method, "walls", walls)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    e = json.loads((tmp_path / f"hydrostatic_{method}_{walls}.json").read_text())
    assert e["speed_max"] < 0.01, e
    assert abs(e["centre_drift"]) < 0.25, e
    assert e["slope"] == pytest.approx(1.0, abs=0.05), e
