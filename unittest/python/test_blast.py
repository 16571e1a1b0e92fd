"""Strong shocks: the paper's blast wave (Figs. 8-9) and a strong rarefaction.

- solver exact runs the blast (pressure ratio 3e5, gamma 1.3 | 1.4) to
  t = 0.2 us with positive densities and finite states; the contact is within
  2 initial spacings of its exact position (first-order capturing smears a
  front over a few particles); the shocked shell is under-compressed (density
  ~4 instead of 6, the paper's own observation for factor 2), so by mass
  conservation it is ~1.5 times wider and the shock runs up to
  0.0044 m * 0.5 = 4.4 spacings ahead: we bound it by 5.  The shell's
  compression stays between half and 1.1 times the strong-shock Hugoniot value
  rho*/rho = 6 (the paper's ~2/3 for factor 2 with margin; a compression above
  the Hugoniot limit would be unphysical beyond a 10 % overshoot at the front).
  These properties are of the paper's scheme: its input names solver exact,
  continuity contact, continuity_factor 2.
  The L1 errors (tools/sod_report.py, normalised by each field's range) stay
  below 0.05, the sum of: the shell under-compressed by 1/3 of 6 over its 4.4 %
  of [0, L] (0.33 * 6 / 5.44 * 0.044 = 0.016 for the density), the shock up to
  5 spacings ahead (5/200 * (6 - 1)/5.44 = 0.023), and the contact and the
  rarefaction tail smeared over ~3 spacings at half their jumps (2 * 3 * 0.5/200
  = 0.015): 0.054 at most, ~0.03 when the shock is 3 spacings ahead.
- solver acoustic fails this case, as the paper says: the contact particles
  over-expand and the errors are far above the exact solver's, with finite states.
- the artificial-viscosity baseline (solver mean, (53)) runs it with
  smoothing 1.5 (with h = D standard SPH cannot damp particle-scale noise).
- a strong double rarefaction (U = -/+ 1.9 C, close to vacuum) runs with the
  exact solver without NaN or negative density, and the particles follow the
  exact flow: the mass within |x| < X matches the exact solution's integral to
  2 particle masses (one per side from counting whole particles, one per side
  for the first-order smearing of the trajectories), for X across the fans.
"""

import json
import subprocess

import numpy as np
import pytest

import exact_riemann
import sod_report
from conftest import LMP, REPO, clean_environment, run_example

LEFT = (1.0, 0.0, 3.0e10, 1.3)
RIGHT = (1.0, 0.0, 1.0e5, 1.4)


def run_blast(tmp_path, *extra, method="paper"):
    """examples/blast with the paper's method unless told (most tests here are about it)."""
    return run_example("blast/in.blast", tmp_path, "method", method, *extra)    # name, value


def test_exact_solver_runs_the_blast_wave(tmp_path):
    done = run_blast(tmp_path, "solver", "exact", "continuity", "contact", "factor", "2.0")
    assert done.returncode == 0, done.stdout[-3000:]
    stem = "blast_N200_exact_f2.0"
    errors = json.loads((tmp_path / (stem + ".json")).read_text())
    for q in ("rho", "u", "p", "e"):
        assert errors[q] < 0.05, (q, errors[q])
    _, _, cols = sod_report.read_last_snapshot(tmp_path / (stem + ".dump"))
    x, u, rho, e = cols["x"], cols["vx"], cols["c_state[1]"], cols["c_state[2]"]
    assert np.all(rho > 0) and np.all(np.isfinite(rho)) and np.all(np.isfinite(e))
    t = errors["t"]
    wave = exact_riemann.wave_pattern(LEFT, RIGHT)
    dx = 0.1 / 200
    order = np.argsort(x)
    x, u, rho = x[order], u[order], rho[order]
    shock = 0.05 + wave["right"][1] * t
    front = x[np.flatnonzero(u > 0.5 * wave["u_star"])[-1]]
    assert abs(front - shock) < 5 * dx
    contact = 0.05 + wave["u_star"] * t
    shell = x[rho > 2.0]     # the shocked shell lies between contact and shock
    assert abs(shell.min() - contact) < 2 * dx
    # its compression (the box is periodic: the shell of the image blast lies beyond L)
    peak = rho[(x > contact - 2 * dx) & (x < 0.1)].max()
    assert 0.5 * wave["rho_star_r"] < peak < 1.1 * wave["rho_star_r"]


def test_acoustic_solver_fails_the_blast_wave(tmp_path):
    """The paper's observation: its linearised (acoustic) contact solution does not capture a
    pressure ratio of 3e5: the contact particles over-expand, to densities below a tenth of
    the lowest exact one. Until 2026-12-25 the run
    stopped there, when the cutoff of those particles passed 200 times the box's width across
    the line. The pair style now widens that fixed box to the reach, and the run ends with
    finite states and errors of twice the exact solver's bound (0.05) and more."""
    done = run_blast(tmp_path, "solver", "acoustic")
    assert done.returncode == 0, done.stdout[-3000:]
    stem = "blast_N200_acoustic_f2.0"
    errors = json.loads((tmp_path / (stem + ".json")).read_text())
    assert errors["rho"] > 0.1 and errors["u"] > 0.1, errors
    _, _, cols = sod_report.read_last_snapshot(tmp_path / (stem + ".dump"))
    rho, e = cols["c_state[1]"], cols["c_state[2]"]
    assert np.all(np.isfinite(rho)) and np.all(rho > 0) and np.all(np.isfinite(e))
    # over-expanded particles: density below a tenth of the lowest exact density (the
    # rarefied left gas at the contact, rho*_l = 0.56 kg/m^3)
    assert rho.min() < 0.1 * exact_riemann.wave_pattern(LEFT, RIGHT)["rho_star_l"]


def test_artificial_viscosity_baseline_runs_the_blast_wave(tmp_path):
    done = run_blast(tmp_path, "solver", "mean", "smoothing", "1.5")
    assert done.returncode == 0, done.stdout[-3000:]
    errors = json.loads((tmp_path / "blast_N200_mean_f2.0.json").read_text())
    # the density's share of the exact solver's error budget (module docstring): the
    # viscous fronts are wider by the smoothing factor 1.5, the shell less under-compressed
    assert errors["rho"] < 0.05


def test_strong_rarefaction_stays_positive(tmp_path):
    """Two gases pulled apart at 1.9 times their sound speed (vacuum would form
    at 5 C for gamma 1.4): the exact solver's star pressure is tiny but positive."""
    c = np.sqrt(1.4 * 1e5 / 1.2)
    text = f"""
units si
atom_style sph/riemann
boundary p f f
atom_modify map array
region box block -0.05 0.05 -0.00025 0.00025 -0.00025 0.00025 units box
create_box 1 box
lattice sc 0.0005 origin 0.5 0.5 0.5
create_atoms 1 box
set type 1 sph/rho 1.2
set type 1 sph/e {1e5 / (0.4 * 1.2)}
set type 1 mass {1.2 * 0.0005}
variable vx atom -{1.9 * c}*(x<0)+{1.9 * c}*(x>=0)
velocity all set v_vx 0 0
pair_style sph/riemann kernel 1d method paper solver exact growth 4
pair_coeff * * parshikov-medin.materials gas-gamma1.4
fix integrate all sph/riemann tstop 2e-5
fix line all setforce NULL 0 0
compute state all property/atom rho esph
variable t equal time
fix stop all halt 1 v_t >= $(2e-5*(1-1e-12)) error continue
run 10000
write_dump all custom {tmp_path}/rare.dump id x vx c_state[1] c_state[2]
"""
    (tmp_path / "in.rare").write_text(text)
    done = subprocess.run([LMP, "-in", str(tmp_path / "in.rare"), "-log", "none"], cwd=REPO,
                          capture_output=True, text=True, timeout=600, env=clean_environment())
    assert done.returncode == 0, done.stdout[-3000:]
    _, _, cols = sod_report.read_last_snapshot(tmp_path / "rare.dump")
    rho, e = cols["c_state[1]"], cols["c_state[2]"]
    assert np.all(rho > 0) and np.all(e > 0) and np.all(np.isfinite(cols["vx"]))
    # the centre is strongly rarefied (exact star density 0.09 rho, Toro's 123-type
    # problem), and the particles carry the exact mass distribution (module docstring)
    assert rho.min() < 0.5 * 1.2
    left, right = (1.2, -1.9 * c, 1e5, 1.4), (1.2, 1.9 * c, 1e5, 1.4)
    x, m = cols["x"], 1.2 * 0.0005
    for half_width in (0.005, 0.01, 0.015, 0.02):
        grid = np.linspace(-half_width, half_width, 20001)
        exact = np.trapz(exact_riemann.sample(grid, 2e-5, 0.0, left, right)["rho"], grid)
        assert abs((np.abs(x) < half_width).sum() * m - exact) <= 2 * m, half_width


@pytest.mark.parametrize("solver", ["twoshock", "exact"])
def test_muscl_compresses_the_blast_shell_to_the_hugoniot(tmp_path, solver):
    """Method muscl (the default) at 400 particles: the shocked shell between the exact
    contact and shock has the strong-shock Hugoniot compression rho*/rho = 6 within 10 %
    (median over the shell; the issue's target), where the paper's scheme reaches ~4.  With
    solver exact the rarefaction grows particles by more than the list's allowance within a
    step: the skin's slack covers it (core/neighbour_reach.h)."""
    done = run_blast(tmp_path, "N", 400, "solver", solver, method="muscl")
    assert done.returncode == 0, done.stdout[-3000:]
    _, _, cols = sod_report.read_last_snapshot(tmp_path / f"blast_N400_{solver}_f2.0.dump")
    errors = json.loads((tmp_path / f"blast_N400_{solver}_f2.0.json").read_text())
    wave = exact_riemann.wave_pattern(LEFT, RIGHT)
    t = errors["t"]
    x, rho = cols["x"], cols["c_state[1]"]
    shell = (x > 0.05 + wave["u_star"] * t) & (x < 0.05 + wave["right"][1] * t)
    assert np.median(rho[shell]) == pytest.approx(wave["rho_star_r"], rel=0.1)
