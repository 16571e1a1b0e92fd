"""The stable Courant factor of fix sph/riemann (tools/courant_limit.py, doc/theory.md section
17): the von Neumann analysis of the scheme's rates as the plugin computes them, linearised
about a lattice at rest, against the closed form of the 1D paper scheme, the defaults against
the analysed limits, and the analysis against LAMMPS runs of a lattice at rest."""

import pytest

import courant_limit
import lattice_stability


@pytest.mark.parametrize("gamma", [1.1, 1.4, 5.0 / 3.0])
def test_linearised_plugin_gives_the_closed_form_of_the_paper_scheme_in_1d(gamma):
    """The numerical linearisation of the plugin's rates reproduces the closed form
    min(1, gamma / 2) of the hand-derived 1D analysis (core/courant_limit.h) to the
    bisection's tolerance (2e-3) and the finite differences' 1e-5 of neutral growth."""
    r = courant_limit.analyse(1, 16, method="paper", scheme="euler", gamma=gamma)
    assert abs(r["limit"] - min(1.0, 0.5 * gamma)) <= 3e-3


@pytest.mark.parametrize("dim,hexagonal,n", [(1, False, 16), (2, False, 12), (2, True, 12),
                                             (3, False, 6), (3, True, 3)])
@pytest.mark.parametrize("gamma", [1.1, 1.4, 5.0 / 3.0])
def test_default_courant_factor_of_method_muscl_is_below_the_analysed_limit(dim, hexagonal, n,
                                                                             gamma):
    """The default kdk step of method muscl for an ideal gas keeps a margin below the limit
    of its first-order variant (the largest contact dissipation) on every lattice: at most
    0.9 of it (the defaults take 0.85 of the smallest limit, rounded down)."""
    r = courant_limit.analyse(dim, n, hexagonal, "muscl", "kdk", "limiter none", gamma)
    beta = courant_limit.default_beta(dim, hexagonal, gamma)
    assert beta <= 0.9 * r["limit"] + 1e-3, (beta, r["limit"])


def test_paper_scheme_defaults_are_below_the_analysed_limits():
    """Method paper: euler with 2D/3D kernels and kdk keep 0.3, below the limits of the step
    (in 2D and 3D the paper's h = D also grows at every step, a spatial instability)."""
    for dim in (2, 3):
        for scheme in ("euler", "kdk"):
            r = courant_limit.analyse(dim, 8 if dim == 2 else 4, method="paper", scheme=scheme)
            assert r["spatial_rate"] > 0.1    # 0.2 C/D, measured in validation section 5
            assert 0.3 <= 0.95 * r["limit"], (dim, scheme, r["limit"])


@pytest.mark.parametrize("factor,grows", [(0.9, False), (1.1, True)])
def test_lattice_at_rest_grows_where_the_analysis_says(factor, grows):
    """A 2D square lattice at rest under the defaults (method muscl with its van Leer limiter,
    kdk) with velocities of 1e-8 C: at 0.9 of the analysed limit of the first-order variant
    the seed does not grow in 2000 steps; at 1.1 of it it grows by orders of magnitude within
    a few hundred steps (the limiter is nonlinear, so the analysis cannot take it in; measured
    it changes the limit by less than these margins)."""
    limit = courant_limit.analyse(2, 12, pair="limiter none")["limit"]
    beta = factor * limit
    rows, _ = lattice_stability.run(2, 16, "cubic", 1.2, 2000, 1e-8, 100, fix=f"beta {beta}")
    largest = max(r[2] for r in rows)
    if grows:
        assert rows[-1][0] < 2000 or largest > 1e-5    # halted at 1e-5 C, 1000 x the seed
    else:
        assert largest <= 2e-8 and rows[-1][0] == 2000


@pytest.mark.parametrize("dim,hexagonal,n", [(2, False, 8), (2, True, 8), (3, False, 4)])
def test_default_courant_factor_of_solids_is_below_the_analysed_limit(dim, hexagonal, n):
    """Solids at rest (method muscl, kdk, the deviatoric stress rate in the analysis): the
    limit of a periodic lattice is set by the contact dissipation, near 1 in 2D and 3D; the
    default is 0.85 of the lower limits of free bodies, whose faces and corners are stiffer
    (test_body_at_rest.py, doc/theory.md section 17), so it lies at most 0.85 of the lattice's
    limit too."""
    material = ("parshikov-medin.materials", "aluminium-elastic")
    r = courant_limit.analyse(dim, n, hexagonal, "muscl", "kdk",
                              "limiter none artificial_stress 0", material=material)
    assert r["limit"] > 0.9
    beta = courant_limit.default_beta(dim, hexagonal, method="muscl", material=material)
    assert beta <= 0.85 * r["limit"], (beta, r["limit"])
