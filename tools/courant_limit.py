#!/usr/bin/python3
"""The stable Courant factor of fix sph/riemann's time step (B.17), by a von Neumann analysis of
the scheme as the plugin computes it, linearised about a periodic lattice of gas at rest
(doc/theory.md section 17; issue "Vacuum, walls and moving boundaries", section 3).

The pair's rates (acceleration, energy rate and, for method paper, density rate) are taken
from the plugin itself: LAMMPS's Python module evaluates them (`run 0`) with each degree of
freedom of each particle (position, velocity, internal energy, density) displaced in turn by
+-1e-6 of its scale, and central differences give the Jacobian of the rates at rest, every
particle and every pair of the periodic box at once, with whatever the pair does (kernel and
smoothing, corrected gradients, summed density, contact solver).  The time integrator of fix
sph/riemann (euler, (B.11)-(B.16); kdk, with its predicted velocity, energy and density of
the force call) is then applied to that linear system exactly, giving the amplification
matrix of one step, whose spectral radius is 1 at most for a stable step.  The largest beta
with dt = beta D / C that keeps it so is found by bisection.  The modes of a periodic box of n
particles per side are the Fourier modes of phase 2 pi k / n per spacing, so the analysis
holds the lattice modes that box has; the zig-zag (phase pi) is one of them for even n.

The analysis is linear, so the reconstruction must be too: `limiter none` (the first-order
variant of method muscl, the largest contact dissipation) is analysed; a limited
reconstruction (van Leer) is not linear even for small perturbations (its slope is a ratio of
two differences) and is measured instead (tools/lattice_stability.py with --fix beta).

    tools/courant_limit.py [--dim 1 2 3] [--n N] [--hex] [--method muscl paper]
                           [--scheme kdk euler] [--pair 'limiter none'] [--gamma G]

Printed per case: the limit, the growth per step just above it, and the growth rate of the
semi-discrete rates (positive: the spatial scheme itself grows, at every step size).
"""

import argparse
import itertools
import math
import os
import sys
import tempfile

import numpy as np

DX = 0.01                  # lattice spacing (m); sound speed 1 m/s, so the time unit D/C = DX
NEUTRAL = 1e-5             # |lambda| - 1 below this counts as neutral (see resolved_growth)
EPSILON = 1e-6             # relative displacement of each degree of freedom


def lattice_commands(dim, n, hexagonal, gamma, pair, method, materials,
                     fix="sph/riemann scheme euler adapt no"):
    """A periodic lattice of n per side (2D hex: n x n/2 cells of two particles; 3D fcc: n^3
    cells of four), spacing DX (the particle diameter (m/rho)^(1/d)), an ideal gas of GAMMA
    (file MATERIALS, material 'gas') at rho = 1.4 and P = rho / gamma: sound speed C = 1."""
    rho = 1.4
    pressure = rho / gamma
    e = pressure / ((gamma - 1.0) * rho)
    kernel = f"kernel {dim}d"
    length = ylength = n * DX
    zlo, zhi = -0.5 * DX, 0.5 * DX
    boundary, lattice, origin = "p p p", f"sq {DX}", "0.5 0.5 0.0"
    if dim == 1:
        boundary, ylength = "p f f", DX
        zlo, zhi = -0.5 * DX, 0.5 * DX
        lattice, origin = f"sc {DX}", "0.5 0.5 0.5"
    elif dim == 2 and hexagonal:
        a = DX * math.sqrt(2.0 / math.sqrt(3.0))
        length, ylength = n * a, 0.5 * n * math.sqrt(3.0) * a
        lattice, origin = f"hex {a}", "0.25 0.25 0.0"
    elif dim == 3:
        zlo, zhi = 0.0, length
        lattice, origin = f"sc {DX}", "0.5 0.5 0.5"
        if hexagonal:
            a = DX * 4.0 ** (1.0 / 3.0)
            length = ylength = zhi = n * a
            lattice, origin = f"fcc {a}", "0.25 0.25 0.25"
    ylo = 0.0 if dim > 1 else -0.5 * DX
    if dim == 1: ylength = 0.5 * DX
    return f"""units si
atom_style sph/riemann
dimension {2 if dim == 2 else 3}
boundary {boundary}
atom_modify map array sort 0 0
region box block 0 {length} {ylo} {ylength} {zlo} {zhi} units box
create_box 1 box
lattice {lattice} origin {origin}
create_atoms 1 box
set group all sph/rho {rho}
set group all mass {rho * DX ** dim}
set group all sph/e {e}
pair_style sph/riemann {kernel} method {method} {pair}
pair_coeff * * {materials} gas
neighbor {0.3 * DX} bin
timestep 1e-9
fix integrate all {fix}
run 0""".splitlines()


def lattice(dim, n, hexagonal, gamma, pair, method, fix="sph/riemann scheme euler adapt no"):
    """A LAMMPS instance (Python module) holding the lattice after `run 0`."""
    from lammps import lammps
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    with tempfile.TemporaryDirectory() as tmp:
        materials = os.path.join(tmp, "gas.materials")
        with open(materials, "w") as f:
            f.write(f"gas ideal_gas gamma {gamma!r}\n")
        for line in lattice_commands(dim, n, hexagonal, gamma, pair, method, materials, fix):
            lmp.command(line)
    return lmp


def default_beta(dim, hexagonal=False, gamma=1.4, method="muscl"):
    """fix sph/riemann's default Courant factor for the lattice at rest: its step dt C / D."""
    lmp = lattice(dim, 4, hexagonal, gamma, "", method, fix="sph/riemann")
    beta = lmp.extract_global("dt") / DX
    lmp.close()
    return beta


class Rates:
    """The pair's rates of a lattice state, evaluated by the plugin (`run 0` of a fix with
    scheme euler at step 0: the force call sees each particle's own velocity, a summed density
    is iterated to its fixed point at the given positions)."""

    def __init__(self, dim, n, hexagonal=False, gamma=1.4, pair="", method="muscl"):
        self.dim, self.method = dim, method
        self.lmp = lattice(dim, n, hexagonal, gamma, pair, method)
        self.nlocal = self.lmp.extract_global("nlocal")
        self.summed = method == "muscl"
        box = [self.lmp.extract_box()[1][a] - self.lmp.extract_box()[0][a] for a in range(dim)]
        self.lengths = box
        self.base = self.state()

    def state(self):
        """(x, v, e, rho) of the atoms, copies."""
        a, nl, d = self.lmp.numpy.extract_atom, self.nlocal, self.dim
        return [a("x")[:nl, :d].copy(), a("v")[:nl, :d].copy(), a("esph")[:nl].copy(),
                a("rho")[:nl].copy()]

    def __call__(self, x, v, e, rho):
        a, nl, d = self.lmp.numpy.extract_atom, self.nlocal, self.dim
        a("x")[:nl, :d], a("v")[:nl, :d], a("esph")[:nl], a("rho")[:nl] = x, v, e, rho
        self.lmp.command("run 0")
        out = [a("f")[:nl, :d] / a("rmass")[:nl, None], a("desph")[:nl, None].copy()]
        if not self.summed: out.append(a("drho")[:nl, None].copy())
        return np.concatenate(out, axis=1)    # (particles, rates)

    def response(self):
        """The Jacobian's columns of one particle (number 0): d(rates of every particle)/d(each
        degree of freedom of particle 0), central differences, SI units; shape (columns,
        particles, rates) with columns x (d), v (d), e and, for method paper, rho, and rates
        the acceleration (d), dE/dt and, for method paper, drho/dt."""
        x0, v0, e0, rho0 = self.base
        blocks = [(0, DX, self.dim), (1, 1.0, self.dim), (2, float(e0[0]), 1)]
        if not self.summed: blocks.append((3, float(rho0[0]), 1))
        columns = []
        for which, scale, components in blocks:
            for c in range(components):
                step = EPSILON * scale
                pair = []
                for sign in (1.0, -1.0):
                    state = [f.copy() for f in self.base]
                    if components > 1:
                        state[which][0, c] += sign * step
                    else:
                        state[which][0] += sign * step
                    pair.append(self(*state))
                columns.append((pair[0] - pair[1]) / (2.0 * step))
        return np.array(columns)

    def blocks(self):
        """The rates' Jacobian of the Fourier modes of the box, one block per wave vector k
        (translation invariance of the periodic lattice: the response of particle j to a mode
        exp(i k . r) of particle 0's degrees of freedom, summed with the phases of j); shape
        (modes, rates, columns).  The wave vectors are 2 pi m / L per periodic side, m up to
        twice the particles per side (repeats are harmless)."""
        resp = self.response()
        x = self.lmp.numpy.extract_atom("x")[:self.nlocal, :self.dim]
        dr = x - x[0]
        for a in range(self.dim):    # minimum image
            dr[:, a] -= self.lengths[a] * np.round(dr[:, a] / self.lengths[a])
        axes = [2.0 * math.pi * np.arange(2 * round(length / DX)) / length
                for length in self.lengths]
        ks = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, self.dim)
        phase = np.exp(-1j * ks @ dr.T)    # (modes, particles)
        return np.einsum("kj,cjr->krc", phase, resp)


class LinearScheme:
    """One step of fix sph/riemann applied to the linearised rates of each Fourier mode (the
    integrator of src/fix_sph_riemann.cpp, each line linear about rest: the work correction
    fsph . (vest - mean velocity) is of second order there).  The blocks J have shape (modes,
    rates, columns); a state is an array (modes, degrees of freedom, basis vectors), so a
    step applied to the identity is the amplification matrix of every mode at once."""

    def __init__(self, blocks, dim, summed):
        self.j, self.d, self.summed = blocks, dim, summed

    def rates(self, x, vest, e, rho):
        parts = [x, vest, e] + ([] if self.summed else [rho])
        r = self.j @ np.concatenate(parts, axis=1)
        d = self.d
        return r[:, :d], r[:, d:d + 1], (None if self.summed else r[:, d + 1:])

    def size(self, name):
        return self.d if name in ("x", "v", "vest") else 1

    def fields(self, s, names):
        out, k = {}, 0
        for name in names:
            out[name] = s[:, k:k + self.size(name)]
            k += self.size(name)
        return out

    def euler_names(self):
        return ["x", "v", "e"] + ([] if self.summed else ["rho"])

    def kdk_names(self):
        extra = [] if self.summed else ["rho", "rhop"]
        return ["x", "v", "e", "vest", "ep"] + extra

    def euler_step(self, s, dt):
        """(B.11)-(B.16): the force call at the step's start with vest = U^n."""
        f = self.fields(s, self.euler_names())
        a, de, drho = self.rates(f["x"], f["v"], f["e"], f.get("rho"))
        v1 = f["v"] + dt * a
        out = [f["x"] + 0.5 * dt * (f["v"] + v1), v1, f["e"] + dt * de]
        if not self.summed: out.append(f["rho"] + dt * drho)    # linearised (B.12)
        return np.concatenate(out, axis=1)

    def kdk_step(self, s, dt):
        """Half kick with the last force call (made at the predicted state vest, ep, rhop),
        drift, prediction of U, E, rho at n+1, the force call there, half kick."""
        f = self.fields(s, self.kdk_names())
        h = 0.5 * dt
        a, de, drho = self.rates(f["x"], f["vest"], f["ep"], f.get("rhop"))
        vh, eh = f["v"] + h * a, f["e"] + h * de
        x1 = f["x"] + dt * vh
        vest1, ep1 = vh + h * a, eh + h * de
        rhoh = rhop1 = None
        if not self.summed:
            rhoh = f["rho"] + h * drho
            rhop1 = rhoh + h * drho
        a1, de1, drho1 = self.rates(x1, vest1, ep1, rhop1)
        out = [x1, vh + h * a1, eh + h * de1, vest1, ep1]
        if not self.summed: out += [rhoh + h * drho1, rhop1]
        return np.concatenate(out, axis=1)

    def matrix(self, scheme, dt):
        names = self.kdk_names() if scheme == "kdk" else self.euler_names()
        step = self.kdk_step if scheme == "kdk" else self.euler_step
        size = sum(self.size(name) for name in names)
        identity = np.broadcast_to(np.eye(size, dtype=complex), (len(self.j), size, size))
        return step(identity, dt)    # the step is linear: applied to every basis vector

    def semi_discrete_rate(self):
        """The largest real part of the eigenvalues of the rates as an ODE of (x, v, e[, rho])
        with vest = v, in C/D: positive where the spatial scheme grows at every step size."""
        d = self.d
        size = 2 * d + 1 + (0 if self.summed else 1)
        a = np.zeros((len(self.j), size, size), complex)
        a[:, :d, d:2 * d] = np.eye(d)
        a[:, d:, :] = self.j
        return np.linalg.eigvals(a).real.max() * DX


def excess_growth(m, beta, spatial_rate):
    """How much the largest |lambda| of the amplification matrix M of a step beta D / C
    exceeds the growth exp(sigma beta) of the semi-discrete rates over that step (sigma their
    growth rate in C/D; 1 where they do not grow), where it exceeds NEUTRAL: the neutral modes
    (a uniform translation and velocity, a Jordan block; the entropy modes) sit at 1 within
    the finite differences' sqrt(1e-12) = 1e-6; a growing mode is integrated by the schemes
    with an error below (sigma beta)^2 per step.  A positive excess is an instability of the
    step, not of the spatial scheme."""
    sigma_dt = max(spatial_rate, 0.0) * beta
    allowed = math.exp(sigma_dt)
    g = np.abs(np.linalg.eigvals(m)).max() - allowed    # over every mode
    return g if g > (NEUTRAL + sigma_dt ** 2) * allowed else 0.0


def limit(model, scheme, lo=0.0, hi=1.5, tol=2e-3):
    """The largest beta in (lo, hi) whose step does not grow beyond the semi-discrete rates
    (bisection), and the excess growth per step at 1.05 of it."""
    sigma = model.semi_discrete_rate()

    def excess(beta):
        return excess_growth(model.matrix(scheme, beta * DX), beta, sigma)

    if excess(hi) == 0.0: return hi, 0.0
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if excess(mid) > 0.0:
            hi = mid
        else:
            lo = mid
    return lo, excess(1.05 * lo)


def analyse(dim, n, hexagonal=False, method="muscl", scheme="kdk", pair="", gamma=1.4):
    rates = Rates(dim, n, hexagonal, gamma, pair, method)
    model = LinearScheme(rates.blocks(), dim, rates.summed)
    beta, above = limit(model, scheme)
    rates.lmp.close()
    return dict(dim=dim, n=n, hex=hexagonal, method=method, scheme=scheme, pair=pair,
                gamma=gamma, limit=beta, growth_above=above,
                spatial_rate=model.semi_discrete_rate())


def default_text(dim, hexagonal, gamma, method, scheme):
    """fix sph/riemann's default beta where SCHEME is the method's default scheme."""
    if scheme != ("kdk" if method == "muscl" else "euler"): return "-"
    return f"{default_beta(dim, hexagonal, gamma, method):.3f}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dim", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--n", type=int, default=0, help="particles per side (default 32/16/8 in 1/2/3D)")
    ap.add_argument("--hex", action="store_true", help="2D hexagonal, 3D fcc lattices")
    ap.add_argument("--method", nargs="+", default=["muscl"])
    ap.add_argument("--scheme", nargs="+", default=["kdk"])
    ap.add_argument("--pair", default="limiter none")
    ap.add_argument("--gamma", type=float, nargs="+", default=[1.4])
    a = ap.parse_args(argv)
    print("dim lattice n gamma method scheme pair | beta limit | excess growth/step at 1.05 "
          "limit | spatial rate C/D | default beta")
    for dim in a.dim:
        n = a.n or {1: 32, 2: 16, 3: 8}[dim]
        for method, scheme, gamma in itertools.product(a.method, a.scheme, a.gamma):
            pair = a.pair if method == "muscl" else ""
            r = analyse(dim, n, a.hex, method, scheme, pair, gamma)
            name = {1: "line", 2: "hex" if a.hex else "square", 3: "fcc" if a.hex else "cubic"}
            print(f"{dim}D {name[dim]} {n} gamma {gamma:.4g} {method} {scheme} '{pair}' | "
                  f"{r['limit']:.3f} | {r['growth_above']:.2e} | {r['spatial_rate']:+.2e} | "
                  f"{default_text(dim, a.hex, gamma, method, scheme)}",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
