#!/usr/bin/python3
"""Report of the piston problem (examples/piston): the gas between the piston and
the shock against the exact piston solution, from a dump of id x vx rho esph.

Exact solution (ideal gas at rest, rho0 = 1, P0 = 1, piston speed up): the shock
runs at W = a + sqrt(a^2 + C0^2), a = (gamma + 1) up / 4, C0^2 = gamma P0 / rho0,
and leaves rho1 = rho0 W / (W - up), P1 = P0 + rho0 W up, U = up.  The plateau is
the gas from 5 spacings ahead of the piston to 5 spacings behind the exact shock;
the shock position is where rho last crosses (rho0 + rho1) / 2.

    /usr/bin/python3 tools/piston_report.py --dump F --t T --up U --gamma G --dx DX [--json F]
"""

import json
import sys

import numpy as np

from riemann_sph_tools.dumps import read_last_snapshot, snapshot_parser


def exact(up, gamma, rho0=1.0, p0=1.0):
    """Shock speed, post-shock density and pressure of the piston problem."""
    a = 0.25 * (gamma + 1.0) * up
    w = a + np.sqrt(a * a + gamma * p0 / rho0)
    return w, rho0 * w / (w - up), p0 + rho0 * w * up


def analyse(x, u, rho, e, t, up, gamma, dx):
    w, rho1, p1 = exact(up, gamma)
    order = np.argsort(x)
    x, u, rho, e = x[order], u[order], rho[order], e[order]
    p = (gamma - 1.0) * rho * e
    plateau = (x > up * t + 5 * dx) & (x < w * t - 5 * dx)
    half = 0.5 * (1.0 + rho1)
    above = np.nonzero(rho > half)[0]
    k = above[-1]
    shock = x[k] + (x[k + 1] - x[k]) * (rho[k] - half) / (rho[k] - rho[k + 1])
    return {"t": t, "W": w, "rho1": rho1, "P1": p1,
            "rho_plateau": float(rho[plateau].mean()), "P_plateau": float(p[plateau].mean()),
            "u_plateau": float(u[plateau].mean()),
            "rho_spread": float(rho[plateau].std() / rho1),
            "shock_position": float(shock), "shock_exact": float(w * t),
            "shock_offset_spacings": float((shock - w * t) / dx)}


def main(argv=None):
    ap = snapshot_parser(__doc__)
    for name in ("--up", "--gamma", "--dx"):
        ap.add_argument(name, type=float, required=True)
    args = ap.parse_args(argv)
    _, _, c = read_last_snapshot(args.dump)
    r = analyse(c["x"], c["vx"], c["c_state[1]"], c["c_state[2]"], args.t, args.up,
                args.gamma, args.dx)
    print(f"PISTON plateau rho {r['rho_plateau']:.5f} (exact {r['rho1']:.5f}), P "
          f"{r['P_plateau']:.5f} ({r['P1']:.5f}), U {r['u_plateau']:.5f} ({args.up:g}); shock "
          f"at {r['shock_position']:.5f} ({r['shock_exact']:.5f}, "
          f"{r['shock_offset_spacings']:+.2f} spacings)")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(r, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
