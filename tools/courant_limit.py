#!/usr/bin/python3
"""The stable Courant factor of fix sph/riemann's time step (B.17), by a von Neumann analysis of
the scheme as the plugin computes it, linearised about a periodic lattice at rest (doc/theory.md
section 17; issue "Vacuum, walls and moving boundaries", section 3).

The pair's rates (acceleration, energy rate and, where the density is integrated, density
rate; the deviatoric stress rate of a solid) are taken from the plugin itself: LAMMPS's Python
module evaluates them with each degree of freedom of one particle (position, velocity,
internal energy, density, stress) displaced in turn by +-1e-6 of its scale; central
differences give its column of the Jacobian of the rates at rest, with whatever the pair does
(kernel and smoothing, corrected gradients, summed density, contact solver), and the
translation invariance of the periodic lattice turns it into one small block per Fourier mode
of the box.  The time integrator of fix sph/riemann (euler, (B.11)-(B.16); kdk, with its
predicted velocity, energy, density and stress at the force call) is then applied to that
linear system exactly, giving the amplification matrix of one step for every mode.  The
largest beta (dt = beta D / C, D / C the fix's own step at beta 1) whose step grows no mode
faster than the rates themselves is found by bisection.  A periodic box of n particles per
side holds the Fourier modes of phase 2 pi k / n per spacing; the zig-zag (phase pi) is one
of them for even n.

The analysis is linear, so the reconstruction must be too: `limiter none` (the first-order
variant of method muscl, the largest contact dissipation) is analysed; a limited
reconstruction (van Leer) is not linear even for small perturbations (its slope is a ratio of
two differences) and is measured instead (tools/lattice_stability.py with --fix beta).
Likewise solids are analysed with `artificial_stress 0` (its repulsion acts on the tensile
part of the stress only).

    tools/courant_limit.py [--dim 1 2 3] [--n N] [--hex] [--method muscl paper]
                           [--scheme kdk euler] [--pair 'limiter none'] [--gamma G ...]
                           [--material FILE NAME (a solid or liquid of potentials/)]

Printed per case: the limit, the excess growth per step just above it, the growth rate of the
semi-discrete rates (positive: the spatial scheme itself grows, at every step size) and fix
sph/riemann's default beta for the scene.
"""

import argparse
import itertools
import math
import os
import sys
import tempfile

import numpy as np

DX = 0.01                  # lattice spacing (m)
NEUTRAL = 1e-5             # |lambda| - 1 below this counts as neutral (see excess_growth)
EPSILON = 1e-6             # relative displacement of each degree of freedom


PAIR_DEFAULT = "limiter none"    # the linear first-order variant of method muscl
GAS = ("", "gas")          # (materials file, material): "" is an ideal gas of --gamma


def lattice_commands(dim, n, hexagonal, pair, method, materials, material, state,
                     fix="sph/riemann scheme euler adapt no"):
    """A periodic lattice of n per side (2D hex: n x n/2 cells of two particles; 3D fcc: n^3
    cells of four), spacing DX (the particle diameter (m/rho)^(1/d)) of MATERIAL from the
    file MATERIALS at STATE = (rho, E) (lattice() chooses it)."""
    rho, e = state
    kernel = f"kernel {dim}d"
    length = ylength = n * DX
    zlo, zhi = -0.5 * DX, 0.5 * DX
    boundary, lattice, origin = "p p p", f"sq {DX}", "0.5 0.5 0.0"
    if dim == 1:
        boundary, lattice, origin = "p f f", f"sc {DX}", "0.5 0.5 0.5"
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
pair_coeff * * {materials} {material}
neighbor {0.3 * DX} bin
timestep 1e-9
fix integrate all {fix}
run 0""".splitlines()


def lattice(dim, n, hexagonal, gamma, pair, method, material=GAS,
            fix="sph/riemann scheme euler adapt no"):
    """A LAMMPS instance (Python module) holding the lattice after `run 0`: of the ideal gas of
    GAMMA at rho = 1.4 and P = rho / gamma (sound speed 1 m/s), or of a solid or liquid
    MATERIAL at its rho0 and E = 0 (P = 0)."""
    from lammps import lammps
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    with tempfile.TemporaryDirectory() as tmp:
        if material[0]:
            materials, name = material
            state = (material_fields(material)["rho0"], 0.0)
        else:
            materials, name = os.path.join(tmp, "gas.materials"), "gas"
            with open(materials, "w") as f:
                f.write(f"gas ideal_gas gamma {gamma!r}\n")
            state = (1.4, 1.0 / (gamma * (gamma - 1.0)))    # P = rho / gamma: C = 1
        for line in lattice_commands(dim, n, hexagonal, pair, method, materials, name, state,
                                     fix):
            lmp.command(line)
    return lmp


def material_fields(material):
    """The fields of a named material of a potentials/ file: {'rho0': ..., 'G': ...}."""
    path = material[0]
    if not os.path.isabs(path):
        path = os.path.join(os.environ.get("LAMMPS_POTENTIALS", "potentials"), path)
    with open(path) as f:
        for line in f:
            words = line.split("#")[0].split()
            if words and words[0] == material[1]:
                return {k: float(v) for k, v in zip(words[2::2], words[3::2])}
    raise ValueError(f"no material {material[1]} in {path}")


def step_at_beta_one(lmp, then_fix):
    """D / C of the lattice in LMP: fix sph/riemann's step at beta 1 ((B.17) at rest); the fix
    THEN_FIX replaces it afterwards."""
    lmp.command("unfix integrate")
    lmp.command("fix integrate all sph/riemann beta 1")
    lmp.command("run 0")
    tau = lmp.extract_global("dt")
    lmp.command("unfix integrate")
    lmp.command("fix integrate all " + then_fix)
    return tau


def default_beta(dim, hexagonal=False, gamma=1.4, method="muscl", material=GAS):
    """fix sph/riemann's default Courant factor for the lattice at rest: its step over that
    of beta 1, D / C."""
    lmp = lattice(dim, 4, hexagonal, gamma, "", method, material, fix="sph/riemann")
    beta = lmp.extract_global("dt") / step_at_beta_one(lmp, "sph/riemann")
    lmp.close()
    return beta


class Rates:
    """The pair's rates of a lattice state, evaluated by the plugin (`run 0` of a fix with
    scheme euler at step 0: the force call sees each particle's own velocity, a summed density
    is iterated to its fixed point at the given positions).  The fields the fix integrates
    besides position and velocity ('integrated fields' q): E; rho where it is not summed
    (method paper, solids); the deviatoric stress S (six components) of a material with a
    shear modulus, whose rate the pair keeps to itself: it is read as the change of S over one
    euler step of 1 % of D / C (exact for the linear rate: the rotation term and the return to
    the yield surface are of second order at S = 0)."""

    def __init__(self, dim, n, hexagonal=False, gamma=1.4, pair="", method="muscl",
                 material=GAS):
        self.dim = dim
        self.lmp = lattice(dim, n, hexagonal, gamma, pair, method, material)
        self.nlocal = self.lmp.extract_global("nlocal")
        self.strength = bool(material[0]) and material_fields(material).get("G", 0.0) > 0.0
        self.summed = method == "muscl" and not self.strength
        lo, hi = self.lmp.extract_box()[:2]
        self.lengths = [hi[a] - lo[a] for a in range(dim)]
        self.tau = self.time_unit()
        self.base = self.fields()
        e0, rho0, c = float(self.base[2][0, 0]), float(self.lmp.numpy.extract_atom("rho")[0]), \
            DX / self.tau
        # scales of the integrated fields: E (a gas: its own; else C^2), rho, S (rho C^2)
        self.scales = [e0 if e0 > 0.0 else c * c]
        if not self.summed: self.scales.append(rho0)
        if self.strength: self.scales += [rho0 * c * c] * 6

    def time_unit(self):
        """D / C of the lattice, and the rates' fix back with a step of 0.01 D / C."""
        tau = step_at_beta_one(self.lmp, "sph/riemann scheme euler adapt no")
        self.lmp.command(f"timestep {0.01 * tau!r}")
        self.lmp.command("run 0")
        return tau

    def fields(self):
        """[x, v, q] of the atoms (copies; q: particles x integrated fields)."""
        a, nl, d = self.lmp.numpy.extract_atom, self.nlocal, self.dim
        q = [a("esph")[:nl, None]]
        if not self.summed: q.append(a("rho")[:nl, None])
        if self.strength: q.append(a("d2_sdev")[:nl, :6])
        return [a("x")[:nl, :d].copy(), a("v")[:nl, :d].copy(),
                np.concatenate(q, axis=1).copy()]

    def set_fields(self, x, v, q):
        a, nl, d = self.lmp.numpy.extract_atom, self.nlocal, self.dim
        a("x")[:nl, :d], a("v")[:nl, :d], a("esph")[:nl] = x, v, q[:, 0]
        if not self.summed: a("rho")[:nl] = q[:, 1]
        if self.strength: a("d2_sdev")[:nl, :6] = q[:, -6:]

    def __call__(self, x, v, q):
        """(particles, rates): the acceleration (d), dE/dt, drho/dt (not summed), dS/dt."""
        a, nl, d = self.lmp.numpy.extract_atom, self.nlocal, self.dim
        self.set_fields(x, v, q)
        self.lmp.command("run 0")
        out = [a("f")[:nl, :d] / a("rmass")[:nl, None], a("desph")[:nl, None].copy()]
        if not self.summed: out.append(a("drho")[:nl, None].copy())
        if self.strength:
            self.lmp.command("run 1")    # one euler step of dt = 0.01 D / C
            out.append((a("d2_sdev")[:nl, :6] - q[:, -6:]) / self.lmp.extract_global("dt"))
            self.lmp.command("reset_timestep 0")
        return np.concatenate(out, axis=1)

    def response(self):
        """The Jacobian's columns of one particle (number 0): d(rates of every particle)/d(each
        degree of freedom of particle 0), central differences, SI units; shape (columns,
        particles, rates), columns x (d), v (d), q."""
        c = DX / self.tau
        dofs = [(0, k, DX) for k in range(self.dim)] + [(1, k, c) for k in range(self.dim)]
        dofs += [(2, k, scale) for k, scale in enumerate(self.scales)]
        columns = []
        for which, k, scale in dofs:
            step = EPSILON * scale
            pair = []
            for sign in (1.0, -1.0):
                state = [f.copy() for f in self.base]
                state[which][0, k] += sign * step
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
        x = self.base[0]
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
    fsph . (vest - mean velocity) and the stress rotation are of second order there).  The
    blocks J have shape (modes, rates, columns) for the state (x, v, q) of d + d + m
    components; a state is an array (modes, components, basis vectors), so a step applied to
    the identity is the amplification matrix of every mode at once.  Time in units of
    D / C: dt = beta."""

    def __init__(self, blocks, dim, tau, scales):
        self.d, self.m = dim, blocks.shape[1] - dim
        c = DX / tau
        rows = np.array([c] * dim + list(scales))
        columns = np.array([DX] * dim + [c] * dim + list(scales))
        self.j = blocks * tau * columns[None, None, :] / rows[None, :, None]

    def rates(self, x, vest, q):
        r = self.j @ np.concatenate([x, vest, q], axis=1)
        return r[:, :self.d], r[:, self.d:]

    def split(self, s, names):
        sizes = {"x": self.d, "v": self.d, "vest": self.d, "q": self.m, "qp": self.m}
        out, k = {}, 0
        for name in names:
            out[name] = s[:, k:k + sizes[name]]
            k += sizes[name]
        return out

    def euler_step(self, s, dt):
        """(B.11)-(B.16): the force call at the step's start with vest = U^n; rho by the
        linearised (B.12), S by (B.11)."""
        f = self.split(s, ("x", "v", "q"))
        a, r = self.rates(f["x"], f["v"], f["q"])
        v1 = f["v"] + dt * a
        return np.concatenate([f["x"] + 0.5 * dt * (f["v"] + v1), v1, f["q"] + dt * r], axis=1)

    def kdk_step(self, s, dt):
        """Half kick with the last force call (made at the predicted state vest, qp), drift,
        prediction of U and q at n+1, the force call there, half kick."""
        f = self.split(s, ("x", "v", "q", "vest", "qp"))
        h = 0.5 * dt
        a, r = self.rates(f["x"], f["vest"], f["qp"])
        vh, qh = f["v"] + h * a, f["q"] + h * r
        x1 = f["x"] + dt * vh
        vest1, qp1 = vh + h * a, qh + h * r
        a1, r1 = self.rates(x1, vest1, qp1)
        return np.concatenate([x1, vh + h * a1, qh + h * r1, vest1, qp1], axis=1)

    def matrix(self, scheme, beta):
        size = (3 * self.d + 2 * self.m) if scheme == "kdk" else (2 * self.d + self.m)
        step = self.kdk_step if scheme == "kdk" else self.euler_step
        identity = np.broadcast_to(np.eye(size, dtype=complex), (len(self.j), size, size))
        return step(identity, beta)    # the step is linear: applied to every basis vector

    def semi_discrete_rate(self):
        """The largest real part of the eigenvalues of the rates as an ODE of (x, v, q) with
        vest = v, in C/D: positive where the spatial scheme grows at every step size."""
        d = self.d
        size = 2 * d + self.m
        a = np.zeros((len(self.j), size, size), complex)
        a[:, :d, d:2 * d] = np.eye(d)
        a[:, d:, :] = self.j
        return np.linalg.eigvals(a).real.max()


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
        return excess_growth(model.matrix(scheme, beta), beta, sigma)

    if excess(hi) == 0.0: return hi, 0.0
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if excess(mid) > 0.0:
            hi = mid
        else:
            lo = mid
    return lo, excess(1.05 * lo)


def analyse(dim, n, hexagonal=False, method="muscl", scheme="kdk", pair="", gamma=1.4,
            material=GAS):
    rates = Rates(dim, n, hexagonal, gamma, pair, method, material)
    model = LinearScheme(rates.blocks(), dim, rates.tau, rates.scales)
    beta, above = limit(model, scheme)
    rates.lmp.close()
    return dict(dim=dim, n=n, hex=hexagonal, method=method, scheme=scheme, pair=pair,
                gamma=gamma, material=material, limit=beta, growth_above=above,
                spatial_rate=model.semi_discrete_rate())


def default_text(dim, hexagonal, gamma, method, scheme, material=GAS):
    """fix sph/riemann's default beta where SCHEME is the method's default scheme."""
    if scheme != ("kdk" if method == "muscl" else "euler"): return "-"
    return f"{default_beta(dim, hexagonal, gamma, method, material):.3f}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dim", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--n", type=int, default=0, help="particles per side (default 32/16/8 in 1/2/3D)")
    ap.add_argument("--hex", action="store_true", help="2D hexagonal, 3D fcc lattices")
    ap.add_argument("--method", nargs="+", default=["muscl"])
    ap.add_argument("--scheme", nargs="+", default=["kdk"])
    ap.add_argument("--pair", default=PAIR_DEFAULT)
    ap.add_argument("--gamma", type=float, nargs="+", default=[1.4])
    ap.add_argument("--material", nargs=2, metavar=("FILE", "NAME"),
                    help="a solid or liquid of a potentials/ file instead of the ideal gas")
    a = ap.parse_args(argv)
    material = tuple(a.material) if a.material else GAS
    print("dim lattice n gamma method scheme pair | beta limit | excess growth/step at 1.05 "
          "limit | spatial rate C/D | default beta")
    for dim in a.dim:
        n = a.n or {1: 32, 2: 16, 3: 8}[dim]
        for method, scheme, gamma in itertools.product(a.method, a.scheme, a.gamma):
            # the default --pair belongs to method muscl (its linear first-order variant); an
            # explicit one applies to either method
            pair = a.pair if method == "muscl" or a.pair != PAIR_DEFAULT else ""
            r = analyse(dim, n, a.hex, method, scheme, pair, gamma, material)
            name = {1: "line", 2: "hex" if a.hex else "square", 3: "fcc" if a.hex else "cubic"}
            what = material[1] if material[0] else "gamma %.4g" % gamma
            print(f"{dim}D {name[dim]} {n} {what} {method} {scheme} '{pair}' | "
                  f"{r['limit']:.3f} | {r['growth_above']:.2e} | {r['spatial_rate']:+.2e} | "
                  f"{default_text(dim, a.hex, gamma, method, scheme, material)}",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
