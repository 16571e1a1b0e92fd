"""Heat conduction by contact temperature, eqs. (33)-(46), paper Figs. 5-7.

Bounds and why:
- Fig. 5 aluminium | aluminium at t = 2 s, 100 particles: max error below 1 %
  of the 700 K jump.  For one material (40) and (46) are the three-point heat
  equation; its error against the erf solution is the insulated ends
  ((1 - erf(0.05 / (2 sqrt(a t))))/2 = 0.4 %) plus the discretisation of the
  initial step, O((dx / sqrt(a t))^2) = (1e-3 / 0.0133)^2 = 0.6 %.
- Against the insulated rod that the test poses (tools/heat_report.py solves
  it with a converged finite-volume reference), one material converges at
  second order (the three-point heat equation): observed order >= 1.5 from
  N = 100 to 400; at an aluminium | brass contact (40) keeps order >= 1.5 and
  (46) converges at first order (>= 0.7).
- An insulated body conserves energy to round-off (the pair exchange is
  antisymmetric): 1e-12 relative over a few thousand steps.
- A uniform temperature stays exactly uniform; two held-temperature ends give
  the linear steady profile (the steady state of the three-point scheme is
  exactly linear), to 1e-6 of the end difference once t >> L^2 / a.
- (40) and (46) coincide for equal diffusivities (to round-off).
- beta_heat 0.5 (the explicit-Euler limit of the three-point scheme) is stable:
  the profile stays monotone and within the initial temperatures (a discrete
  maximum principle, which an unstable step breaks first); 0.6 stops with a
  negative-temperature error, after a warning.
- With the 3D kernel a particle has ~30 neighbours, not 2, and the explicit
  limit is lower (measured on the aluminium | brass box of examples/heat-box:
  stable at 0.3, unstable at 0.35 for both models; 2D: 0.35 and 0.4): the
  default beta_heat of a 3D scene runs 2000 steps, the paper's 0.35 for (46)
  stops with a negative temperature after the warning naming the 3d limit.
"""

import json

import numpy as np
import pytest

import sod_report
from conftest import run_example, run_lmp


def run_heat(tmp_path, *args, nprocs=1):
    return run_example("heat/in.heat", tmp_path, *args, nprocs=nprocs)    # args: name, value, ...


def result(tmp_path, left, right, model, n):
    stem = tmp_path / f"heat_{left}_{right}_{model}_N{n}"
    errors = json.loads(pathlib_text(stem, ".json"))
    _, _, cols = sod_report.read_last_snapshot(str(stem) + ".dump")
    return errors, cols


def pathlib_text(stem, suffix):
    import pathlib
    return pathlib.Path(str(stem) + suffix).read_text()


@pytest.mark.parametrize("model", ["cleary", "contact"])
def test_aluminium_aluminium_against_exact_solution(tmp_path, model):
    done = run_heat(tmp_path, "model", model)
    assert done.returncode == 0, done.stdout[-3000:]
    errors, _ = result(tmp_path, "aluminium", "aluminium", model, 100)
    assert errors["max"] < 0.01
    # one material on a lattice symmetric about the contact: the scheme keeps the
    # profile antisymmetric about the exact T* (43), so the two particles next to
    # the contact average to it (to the 6 digits of the dump, +/- 1e-3 K)
    left, right = errors["contact_left_particle"], errors["contact_right_particle"]
    assert 0.5 * (left[1] + right[1]) == pytest.approx(errors["contact_exact"], abs=1e-3)
    assert right[1] - left[1] > 1.0    # and the run did not leave them at 300 and 1000 K


@pytest.mark.parametrize("right,rho,tend,model,order", [
    ("aluminium", "2700", "2", "cleary", 1.5),
    ("aluminium", "2700", "2", "contact", 1.5),
    ("brass", "8700", "3", "cleary", 1.5),
    ("brass", "8700", "3", "contact", 0.7),
])
def test_convergence_against_the_insulated_rod(tmp_path, right, rho, tend, model, order):
    import convergence
    l2 = []
    ns = (100, 200, 400)
    for n in ns:
        done = run_heat(tmp_path, "right", right, "rho_right", rho,
                        "tend", tend, "N", str(n), "model", model)
        assert done.returncode == 0, done.stdout[-3000:]
        l2.append(result(tmp_path, "aluminium", right, model, n)[0]["rod_l2_K"])
    assert l2[0] > l2[1] > l2[2]
    assert convergence.fit_order(ns, l2) >= order


def test_models_coincide_for_equal_diffusivities(tmp_path):
    temps = []
    for model in ("cleary", "contact"):
        done = run_heat(tmp_path, "model", model, "beta_heat", "0.3")
        assert done.returncode == 0
        temps.append(result(tmp_path, "aluminium", "aluminium", model, 100)[1]["c_T"])
    np.testing.assert_allclose(temps[0], temps[1], rtol=1e-12)


def test_one_and_two_ranks_agree(tmp_path):
    from conftest import REPO, one_and_two_ranks
    # index variables: the first definition wins, so these override the example's
    # defaults; the example's ${out} is renamed, the helper fills in {out}
    example = (REPO / "examples/heat/in.heat").read_text().replace("${out}", "${heat_out}")
    text = (f"variable right index lead\nvariable rho_right index 11350\nvariable tend index 1\n"
            f"variable heat_out index {tmp_path}\n" + example
            + "\nwrite_dump all custom {out} id x c_T modify sort id format float %.17g\n")
    one, two = one_and_two_ranks(text, tmp_path, ("x", "c_T"))
    np.testing.assert_allclose(one, two, rtol=1e-12)
    assert one[1].min() > 300.0 and one[1].max() < 1000.0    # heat flowed


def test_stable_at_the_limit_and_reported_beyond(tmp_path):
    ok = run_heat(tmp_path, "right", "china", "rho_right", "2500", "tend",
                  "10", "beta_heat", "0.5")
    assert ok.returncode == 0
    # stable: an explicit step beyond the limit grows a particle-to-particle
    # oscillation; at the limit the update's weights are non-negative, so the profile
    # keeps the exact solution's properties: within the initial range [300, 1000] K
    # and monotone in x (the dump's 6 digits: +/- 5e-3 K)
    _, cols = result(tmp_path, "aluminium", "china", "contact", 100)
    t = np.asarray(cols["c_T"])[np.argsort(cols["x"])]
    assert t.min() >= 300.0 - 5e-3 and t.max() <= 1000.0 + 5e-3
    assert np.all(np.diff(t) >= -1e-2)
    assert t[49] > 300.0 + 1.0    # heat flowed across the contact
    bad = run_heat(tmp_path, "beta_heat", "0.6", "model", "cleary")
    assert bad.returncode == 1
    assert "above the measured stability limit 0.5" in bad.stdout
    error = [line for line in bad.stdout.splitlines() if line.startswith("ERROR")][0]
    assert "negative temperature" in error and "beta_heat" in error


ROD = """
units si
atom_style sph/riemann
atom_modify map array
boundary f f f
region box block -0.001 0.011 -0.0005 0.0005 -0.0005 0.0005 units box
create_box 2 box
lattice sc 0.001 origin 0.5 0.5 0.5
region rod block 0 0.01 INF INF INF INF units box
create_atoms 1 region rod
region right block 0.005 0.01 INF INF INF INF units box
set region right type 2
set type * sph/rho 2700
set type * mass 2.7
{temperatures}
pair_style sph/riemann kernel 1d mechanics no heat contact
pair_coeff * * parshikov-medin.materials aluminium {second}
compute T all property/atom temperature
compute esum all reduce sum c_e
"""


def rod_state(lmp_text, tmp_path, steps):
    out = tmp_path / "rod.dump"
    text = lmp_text + f"""
run {steps}
write_dump all custom {out} id x c_T modify sort id format float %.17g
"""
    stdout = run_lmp(text, tmp_path)
    _, _, cols = sod_report.read_last_snapshot(out)
    return stdout, cols


def test_insulated_body_conserves_energy(tmp_path):
    text = ROD.format(temperatures="set type 1 temperature 300\nset type 2 temperature 1000",
                      second="china") + """
set type 2 sph/rho 2500
set type 2 mass 2.5
fix integrate all sph/riemann from_temperature yes
compute e all property/atom esph
variable me atom mass*c_e
compute energy all reduce sum v_me
thermo_style custom step time c_energy
thermo_modify format float %.17g
thermo 3000
""".replace("compute esum all reduce sum c_e\n", "")
    stdout, cols = rod_state(text.replace("compute esum all reduce sum c_e", ""), tmp_path, 3000)
    rows = [line.split() for line in stdout.splitlines()
            if line.strip() and line.split()[0] in ("0", "3000") and len(line.split()) == 3]
    assert [row[0] for row in rows] == ["0", "3000"], rows    # both thermo rows were found
    e0, e1 = float(rows[0][2]), float(rows[1][2])
    assert abs(e1 - e0) <= 1e-12 * e0
    assert cols["c_T"].min() > 300.5    # heat did flow into the cold side


def test_uniform_temperature_stays_uniform(tmp_path):
    text = ROD.format(temperatures="set type * temperature 500", second="brass").replace(
        "compute esum all reduce sum c_e\n", "") + "fix integrate all sph/riemann from_temperature yes\n"
    _, cols = rod_state(text, tmp_path, 500)
    assert np.all(cols["c_T"] == 500.0)


def test_held_ends_give_a_linear_profile(tmp_path):
    """The first and last two particles are left out of the fix group: they keep
    their temperatures (300 K and 400 K); the rod between relaxes to a line."""
    text = ROD.format(temperatures="set type * temperature 350", second="aluminium").replace(
        "compute esum all reduce sum c_e\n", "") + """
region cold block INF 0.002 INF INF INF INF units box
region hot block 0.008 INF INF INF INF INF units box
group cold region cold
group hot region hot
set group cold temperature 300
set group hot temperature 400
group held union cold hot
group free subtract all held
fix integrate free sph/riemann from_temperature yes
"""
    # the held particles' energy must also follow their temperature: set it through
    # from_temperature, which converts every particle (group or not) at the first setup
    _, cols = rod_state(text, tmp_path, 20000)
    x, t = cols["x"], cols["c_T"]
    order = np.argsort(x)
    x, t = x[order], t[order]
    inner = slice(1, -1)    # from the last cold to the first hot particle
    line = 300.0 + (x[inner] - x[1]) / (x[-2] - x[1]) * 100.0
    np.testing.assert_allclose(t[inner], line, atol=1e-6 * 100.0)


def heat_box(beta_heat, model="contact"):
    from conftest import REPO
    text = (REPO / "examples/heat-box/in.heatbox").read_text()
    option = f" beta_heat {beta_heat}" if beta_heat else ""
    return text.replace(" beta_heat 0.15", option)


@pytest.mark.parametrize("model", ["contact", "cleary"])
def test_3d_default_beta_heat_is_stable_and_the_paper_value_is_not(tmp_path, model):
    out = run_lmp(heat_box(None), tmp_path, args=["-var", "n", "10", "-var", "steps", "2000",
                                                  "-var", "model", model])
    assert "Loop time" in out and "WARNING" not in out
    with pytest.raises(RuntimeError) as bad:
        run_lmp(heat_box(0.35), tmp_path, args=["-var", "n", "10", "-var", "steps", "2000",
                                                "-var", "model", model])
    assert "above the measured stability limit 0.3" in str(bad.value)
    assert "with the 3d kernel" in str(bad.value)
    assert "negative temperature" in str(bad.value)
