#!/usr/bin/python3
"""Exact solution of the linearised elastic-perfectly-plastic Riemann problem in
uniaxial strain (paper Fig. 4), and the comparison of a run with it.

Material: bulk modulus K (EOS (50), C_b = sqrt(K/rho0)), shear modulus G
(C_l = sqrt((K + 4G/3)/rho0)), yield stress Y0 (von Mises: |S_xx| <= 2Y0/3).
In uniaxial strain sigma = (K + 4G/3) eps while elastic and sigma = K eps -/+ 2Y0/3
once plastic, so from each initial state (deviator zero) a wave family splits
into an elastic precursor of amplitude Delta sigma_HEL = (K + 4G/3) Y0/(2G) at
C_l and a plastic wave at C_b.  Across a wave running into the right state
sigma - sigma_R = -Z (u - u_R), into the left state sigma - sigma_L = Z (u - u_L),
with Z = rho0 C of that wave (linear acoustics: small strains, rho ~ rho0).

    /usr/bin/python3 tools/elastic_plastic_riemann.py --dump F --t T --x0 X0 \\
        --sigma-left S_L --sigma-right S_R [--png F] [--json F]
"""

import argparse
import json
import pathlib
import sys

import numpy as np

from riemann_sph_tools.dumps import read_last_snapshot
from riemann_sph_tools.profile_errors import length_weights

K, G, RHO0, Y0 = 73e9, 23e9, 2700.0, 0.3e9


def speeds(k=K, g=G, rho0=RHO0):
    return np.sqrt((k + 4 * g / 3) / rho0), np.sqrt(k / rho0)


def solution(sigma_l, sigma_r, k=K, g=G, rho0=RHO0, y0=Y0):
    """States and wave speeds; each initial state at rest with zero deviator.
    Assumes the jump is strong enough that both families yield."""
    c_l, c_b = speeds(k, g, rho0)
    z_l, z_b = rho0 * c_l, rho0 * c_b
    hel = (k + 4 * g / 3) * y0 / (2 * g)
    # the side at higher pressure (more negative sigma) releases, the other compresses
    sign = 1.0 if sigma_l < sigma_r else -1.0
    sigma_l1 = sigma_l + sign * hel          # after the left elastic wave
    u_l1 = (sigma_l1 - sigma_l) / z_l
    sigma_r1 = sigma_r - sign * hel          # after the right elastic wave
    u_r1 = -(sigma_r1 - sigma_r) / z_l
    # plastic waves: sigma* - sigma_l1 = z_b (u* - u_l1), sigma* - sigma_r1 = -z_b (u* - u_r1)
    u_star = (sigma_r1 - sigma_l1 + z_b * (u_l1 + u_r1)) / (2 * z_b)
    sigma_star = sigma_l1 + z_b * (u_star - u_l1)
    if abs(sigma_star - sigma_l) < hel or abs(sigma_star - sigma_r) < hel:
        raise ValueError("jump too weak for plastic waves: not handled")
    return {"c_l": c_l, "c_b": c_b, "hel": hel, "sigma_l1": sigma_l1, "u_l1": u_l1,
            "sigma_r1": sigma_r1, "u_r1": u_r1, "sigma_star": sigma_star, "u_star": u_star,
            "sigma_l": sigma_l, "sigma_r": sigma_r}


def sample(x, t, x0, sol):
    x = np.asarray(x, dtype=float)
    xi = (x - x0) / t
    sigma = np.select([xi < -sol["c_l"], xi < -sol["c_b"], xi < sol["c_b"], xi < sol["c_l"]],
                      [sol["sigma_l"], sol["sigma_l1"], sol["sigma_star"], sol["sigma_r1"]],
                      sol["sigma_r"])
    u = np.select([xi < -sol["c_l"], xi < -sol["c_b"], xi < sol["c_b"], xi < sol["c_l"]],
                  [0.0, sol["u_l1"], sol["u_star"], sol["u_r1"]], 0.0)
    return sigma, u


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dump", required=True)
    ap.add_argument("--t", type=float, required=True)
    ap.add_argument("--x0", type=float, required=True)
    ap.add_argument("--sigma-left", type=float, required=True)
    ap.add_argument("--sigma-right", type=float, required=True)
    ap.add_argument("--xmin", type=float, default=0.0)
    ap.add_argument("--xmax", type=float, default=0.1)
    ap.add_argument("--png")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    sol = solution(args.sigma_left, args.sigma_right)
    _, _, cols = read_last_snapshot(args.dump)
    x = np.asarray(cols["x"], float)
    order = np.argsort(x)
    x = x[order]
    sigma = (np.asarray(cols["c_s[1]"], float) - np.asarray(cols["c_eos[1]"], float))[order]
    u = np.asarray(cols["vx"], float)[order]
    inside = (x >= args.xmin) & (x <= args.xmax)
    exact_sigma, exact_u = sample(x, args.t, args.x0, sol)
    w = length_weights(x[inside])
    jump = abs(args.sigma_left - args.sigma_right)
    l1 = float((w * np.abs(sigma[inside] - exact_sigma[inside])).sum() / w.sum() / jump)

    def front(level):    # right-going front where sigma crosses level, from the right
        right = (x > args.x0) & (x <= args.xmax)
        below = x[right][sigma[right] < level]
        return float(below.max()) if below.size else float("nan")

    elastic = front(0.5 * (sol["sigma_r"] + sol["sigma_r1"]))
    plastic = front(0.5 * (sol["sigma_r1"] + sol["sigma_star"]))
    out = {"t": args.t, "l1_sigma": l1, "n_particles": int(inside.sum()),
           "elastic_front": elastic, "elastic_front_exact": args.x0 + sol["c_l"] * args.t,
           "plastic_front": plastic, "plastic_front_exact": args.x0 + sol["c_b"] * args.t,
           "sigma_star": sol["sigma_star"], "u_star": sol["u_star"], "hel": sol["hel"],
           "max_von_mises_over_y0": float(np.sqrt(1.5 * sum(np.asarray(cols[f"c_s[{k}]"]) ** 2
                                                         for k in (1, 2, 3))).max() / Y0)}
    print(f"L1 sigma_xx {l1:.3e}")
    print(f"elastic front {elastic:.5f} m (exact {out['elastic_front_exact']:.5f}), plastic front "
          f"{plastic:.5f} m (exact {out['plastic_front_exact']:.5f})")
    print(f"max sqrt(3/2 S:S)/Y0 {out['max_von_mises_over_y0']:.15f}")
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5))
        grid = np.linspace(args.xmin, args.xmax, 4001)
        ax.plot(grid, sample(grid, args.t, args.x0, sol)[0] / 1e9, "k-", label="exact (linearised)")
        ax.plot(x[inside], sigma[inside] / 1e9, "o", ms=3, mfc="none", color="tab:red", label="SPH")
        ax.set_xlabel("x [m]")
        ax.set_ylabel(r"$\sigma^{xx}$ [GPa]")
        ax.set_title(f"elastic-plastic Riemann problem (Fig. 4), t = {args.t:g} s")
        ax.legend()
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
