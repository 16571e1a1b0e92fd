#!/usr/bin/python3
"""Compare a 1D heat-conduction run (LAMMPS text dump: id x c_T) with the exact
solution of the temperature discontinuity breakup, Parshikov & Medin (2002)
eqs. (42)-(44):

    T - T* = (T* - T_l) erf((x - x0) / (2 sqrt(a_l t)))   for x < x0
    T - T* = (T_r - T*) erf((x - x0) / (2 sqrt(a_r t)))   for x > x0
    T* = (l_l T_l + l_r T_r s) / (l_l + l_r s),  s = sqrt(a_l / a_r),  a = l / (rho Cv)

(an infinite medium: on a finite insulated rod it holds only while the
diffusion lengths stay well inside the rod).  The rod of the test, [0, L]
with insulated ends, is also solved by a converged finite-volume reference
(4000 cells with the contact on a face, harmonic face conductances,
Crank-Nicolson with implicit-Euler start-up steps); errors are given against
both.  Prints the max and L2 errors in kelvin and relative to the initial
jump, the largest relative error (T - T_a)/T_a, and the exact T* against the
particles next to the contact.

    /usr/bin/python3 tools/heat_report.py --dump F --t T --x0 X0 \\
        --left T_l RHO_l MATERIAL --right T_r RHO_r MATERIAL [--png F] [--png-relative F] [--json F]
"""

import argparse
import json
import math
import pathlib
import sys

import numpy as np

from riemann_sph_tools.dumps import read_last_snapshot

REPO = pathlib.Path(__file__).resolve().parents[1]


def read_materials(path):
    """name -> {key: value} of a materials file (doc/materials.md)."""
    out = {}
    for line in pathlib.Path(path).read_text().splitlines():
        words = line.split("#", 1)[0].split()
        if len(words) >= 2:
            out[words[0]] = {k: float(v) for k, v in zip(words[2::2], words[3::2])}
    return out


class Side:
    def __init__(self, temperature, rho, props):
        self.T = float(temperature)
        self.rho = float(rho)
        self.conductivity = props["lambda"]
        self.cv = props["cv"]
        self.diffusivity = self.conductivity / (self.rho * self.cv)


def contact_temperature(left, right):
    s = math.sqrt(left.diffusivity / right.diffusivity)
    return (left.conductivity * left.T + right.conductivity * right.T * s) / (
        left.conductivity + right.conductivity * s)


def exact_temperature(x, t, x0, left, right):
    x = np.asarray(x, dtype=float)
    t_star = contact_temperature(left, right)
    erf = np.vectorize(math.erf, otypes=[float])
    out = np.empty_like(x)
    lft = x < x0
    out[lft] = t_star + (t_star - left.T) * erf((x[lft] - x0) / (2 * math.sqrt(left.diffusivity * t)))
    rgt = ~lft
    out[rgt] = t_star + (right.T - t_star) * erf((x[rgt] - x0) / (2 * math.sqrt(right.diffusivity * t)))
    return out


def finite_rod_reference(x, t, x0, length, left, right, cells=4000, steps=4000):
    """Temperatures at x of the insulated rod [0, length], contact at x0."""
    from scipy.linalg import solve_banded
    cells = int(round(cells))
    d = length / cells
    centres = (np.arange(cells) + 0.5) * d
    on_left = centres < x0
    lam = np.where(on_left, left.conductivity, right.conductivity)
    capacity = np.where(on_left, left.rho * left.cv, right.rho * right.cv) * d
    temperature = np.where(on_left, left.T, right.T).astype(float)
    g = 1.0 / (0.5 * d / lam[:-1] + 0.5 * d / lam[1:])     # face conductances
    main = np.zeros(cells)
    main[:-1] -= g
    main[1:] -= g

    def banded(factor):
        ab = np.zeros((3, cells))
        ab[0, 1:] = -factor * g
        ab[1] = capacity - factor * main
        ab[2, :-1] = -factor * g
        return ab

    def apply(vec, factor):    # (C + factor A) vec
        out = capacity * vec + factor * main * vec
        out[:-1] += factor * g * vec[1:]
        out[1:] += factor * g * vec[:-1]
        return out

    dt = t / steps
    startup = 4    # implicit-Euler half steps damp the start-up oscillation of Crank-Nicolson
    for _ in range(startup):
        temperature = solve_banded((1, 1), banded(0.5 * dt), capacity * temperature)
    cn = banded(0.5 * dt)
    for _ in range(steps - startup // 2):
        temperature = solve_banded((1, 1), cn, apply(temperature, 0.5 * dt))
    return np.interp(x, centres, temperature)


def errors(x, temperature, t, x0, left, right, length=None):
    exact = exact_temperature(x, t, x0, left, right)
    diff = temperature - exact
    jump = abs(right.T - left.T)
    order = np.argsort(x)
    xs, ts = x[order], temperature[order]
    k = np.searchsorted(xs, x0)
    result = {
        "t": float(t), "n_particles": int(len(x)),
        "max_K": float(np.abs(diff).max()), "l2_K": float(np.sqrt(np.mean(diff ** 2))),
        "max": float(np.abs(diff).max() / jump), "l2": float(np.sqrt(np.mean(diff ** 2)) / jump),
        "max_relative": float(diff[np.argmax(np.abs(diff / exact))] / exact[np.argmax(np.abs(diff / exact))]),
        "contact_exact": contact_temperature(left, right),
        "contact_left_particle": [float(xs[k - 1]), float(ts[k - 1]),
                                  float(exact_temperature([xs[k - 1]], t, x0, left, right)[0])],
        "contact_right_particle": [float(xs[k]), float(ts[k]),
                                   float(exact_temperature([xs[k]], t, x0, left, right)[0])],
    }
    if length is not None:
        reference = finite_rod_reference(x, t, x0, length, left, right)
        rdiff = temperature - reference
        result.update(rod_max_K=float(np.abs(rdiff).max()),
                      rod_l2_K=float(np.sqrt(np.mean(rdiff ** 2))),
                      rod_max=float(np.abs(rdiff).max() / jump),
                      rod_vs_infinite_K=float(np.abs(reference - exact).max()))
    return result


def plot(path, x, temperature, t, x0, left, right, names, relative=False):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    grid = np.linspace(x.min(), x.max(), 4001)
    if relative:
        exact = exact_temperature(x, t, x0, left, right)
        ax.plot(x, (temperature - exact) / exact, "o", ms=3, mfc="none")
        ax.set_ylabel(r"$(T - T_a) / T_a$")
    else:
        ax.plot(grid, exact_temperature(grid, t, x0, left, right), "k-", label="exact (42)-(43)")
        ax.plot(x, temperature, "o", ms=3, mfc="none", color="tab:red", label="SPH")
        ax.set_ylabel("temperature [K]")
        ax.legend()
    ax.axvline(x0, color="0.7", lw=0.8)
    ax.set_xlabel("x [m]")
    ax.set_title(f"{names[0]} | {names[1]}, t = {t:g} s")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dump", required=True)
    ap.add_argument("--t", type=float, required=True)
    ap.add_argument("--x0", type=float, required=True)
    ap.add_argument("--left", nargs=3, required=True, metavar=("T", "RHO", "MATERIAL"))
    ap.add_argument("--right", nargs=3, required=True, metavar=("T", "RHO", "MATERIAL"))
    ap.add_argument("--length", type=float, default=None,
                    help="rod length L: also compare with the insulated-rod reference on [0, L]")
    ap.add_argument("--materials", default=str(REPO / "potentials/parshikov-medin.materials"))
    ap.add_argument("--col-x", default="x")
    ap.add_argument("--col-T", default="c_T")
    ap.add_argument("--png")
    ap.add_argument("--png-relative")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    mats = read_materials(args.materials)
    left = Side(args.left[0], args.left[1], mats[args.left[2]])
    right = Side(args.right[0], args.right[1], mats[args.right[2]])
    _, _, cols = read_last_snapshot(args.dump)
    x = np.asarray(cols[args.col_x], dtype=float)
    temperature = np.asarray(cols[args.col_T], dtype=float)
    e = errors(x, temperature, args.t, args.x0, left, right, args.length)
    print(f"# {args.left[2]} | {args.right[2]}  t {args.t:g} s  {e['n_particles']} particles")
    print(f"max error {e['max_K']:.4g} K  ({e['max']:.3e} of the jump)")
    print(f"L2 error {e['l2_K']:.4g} K  ({e['l2']:.3e} of the jump)")
    print(f"largest relative error (T - Ta)/Ta {e['max_relative']:.3e}")
    if args.length is not None:
        print(f"against the insulated rod [0, {args.length:g}]: max error {e['rod_max_K']:.4g} K, "
              f"L2 {e['rod_l2_K']:.4g} K (the rod and the infinite medium differ by up to "
              f"{e['rod_vs_infinite_K']:.3g} K)")
    print(f"contact temperature (43) {e['contact_exact']:.2f} K; particles next to the contact: "
          f"{e['contact_left_particle'][1]:.2f} K (exact {e['contact_left_particle'][2]:.2f}), "
          f"{e['contact_right_particle'][1]:.2f} K (exact {e['contact_right_particle'][2]:.2f})")
    names = (args.left[2], args.right[2])
    if args.png:
        plot(args.png, x, temperature, args.t, args.x0, left, right, names)
    if args.png_relative:
        plot(args.png_relative, x, temperature, args.t, args.x0, left, right, names, relative=True)
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(e, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
