/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   The pair terms of pair_style sph/riemann for materials with a shear
   modulus, as gas_pair_terms.h is for fluids: what one pair adds to the
   forces, the internal energies and (for the paper's scheme) the density
   and stress rates of its two particles.

   Method paper, Parshikov & Medin (2002): the elastic-plastic contact
   problem (23)-(28) along e = (r_j - r_i)/|r_j - r_i| gives U* and the
   contact stress vector sigma*; with k = 2 m_i m_j W' / (rho_i rho_j h):
     F_i = -k sigma*,  F_j = -F_i                                      (31)
     m_i dE_i/dt = k sigma* . (U_i - U*),  m_j dE_j/dt = -k sigma* . (U_j - U*)   (32)
   so m_i dE_i + m_j dE_j = -F_i . (U_i - U_j): kinetic plus internal energy
   is exact.  Between different materials in free slip (55) the contact
   carries no shear (only the normal parts of the stress vectors, zero
   transverse impedances), each side keeps its tangential velocity in the
   energy terms, and a contact that would pull opens (no terms at all).
   The density rate is (14) with the contact (or, with continuity mean,
   the pair mean) normal velocity; the stress rates (A.4), (A.6) are built
   from du = U - U* of each side.

   Method muscl within a body (core/solid_gradient_terms.h): the Bonet-Lok
   force V_i V_j (sigma_i L_i + sigma_j L_j) grad_i W_ij, grad_i W_ij =
   |W'| / (h r) (r_j - r_i), plus along e the upwind part kd of the acoustic
   breakup of the limited reconstruction (core/reconstruction.h) of the
   normal velocities, kd = 2 V_i V_j |W'| / h Z_i Z_j / (Z_i + Z_j)
   (U^R - U^L); the work of that part is heat, shared at the pair mean
   normal velocity: m_i dE_i/dt = -kd (U_i - U_mean), m_j dE_j/dt =
   kd (U_j - U_mean), so m_i dE_i + m_j dE_j = -(kd e) . (U_i - U_j).  The
   central part's work is the stress power sigma : grad v of each particle
   (solid_gradient_terms.h), not a pair term.  Across a closed free-slip
   contact the central part is projected on e (the gradients took the
   pair's relative velocity along e only), and a wall particle is the
   mirror image of its body partner (mirror_image).
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_SOLID_PAIR_TERMS_H
#define RIEMANN_SPH_CORE_SOLID_PAIR_TERMS_H

#include "core/gradient.h"
#include "core/reconstruction.h"
#include "core/solid_gradient_terms.h"
#include "core/strength.h"

namespace RiemannSPH {

// One particle of a solid pair: mass, density, pressure, deviatoric stress, velocity and
// longitudinal and transverse impedances rho C^l, rho C^t
struct SolidParticle {
  double mass;
  double rho;
  double pressure;
  SymTensor deviator;
  Vec3 velocity;
  double impedance_l;
  double impedance_t;
};

// The geometry of a pair: dr = r_j - r_i, r = |dr|, e = dr / r, the pair smoothing length h
// and dw = W'(r/h) with its normalisation (<= 0)
struct PairGeometry {
  Vec3 dr;
  double r;
  Vec3 e;
  double h;
  double dw;
};

struct SolidPairTerms {
  bool open = false;                // a slipping contact that would pull: no terms
  Vec3 force{0.0, 0.0, 0.0};        // on i; on j it is -force
  double de_i = 0.0, de_j = 0.0;    // dE/dt of each (specific internal energy)
  // method paper: U_i - U* and U_j - U* (the stress rates (A.4), (A.6) of each side), and the
  // normal contact velocity of the density rate (14)
  Vec3 du_i{0.0, 0.0, 0.0}, du_j{0.0, 0.0, 0.0};
  double contact_normal_velocity = 0.0;
};

// Free slip (55): the contact of the two sides' normal stresses and velocities along e, with
// no transverse impedance (the tangential traction it gives is zero)
inline SolidContact slip_contact(const SolidParticle &pi, const SolidParticle &pj, const Vec3 &e)
{
  const Vec3 ti = dot(stress_vector(pi.pressure, pi.deviator, e), e) * e;
  const Vec3 tj = dot(stress_vector(pj.pressure, pj.deviator, e), e) * e;
  return solid_contact({pi.velocity, ti, pi.impedance_l, 0.0},
                       {pj.velocity, tj, pj.impedance_l, 0.0}, e);
}

// A slipping contact holds no tension: open (no terms, and in method muscl no part of either
// particle's gradients) where its normal traction would pull
inline bool slip_contact_open(const SolidParticle &pi, const SolidParticle &pj, const Vec3 &e)
{
  return dot(slip_contact(pi, pj, e).traction, e) > 0.0;
}

// A rigid frictionless wall (pair_style sph/riemann wall with solids): in each pair of a body
// particle and a wall particle the wall side is the body particle's mirror image in the
// wall, seen along e: its stress and impedances, its tangential velocity and the normal
// velocity reflected about the wall particle's, u_n' = 2 u_n,wall - u_n, with the wall
// particle's own mass and density (its volume).  The contact of the two is the rigid wall's,
// U*_n = u_n,wall (the acoustic solution of equal impedances), and the pair is a slipping
// one (55): no shear crosses it, and it opens where it would pull.
inline SolidParticle mirror_image(const SolidParticle &body, const SolidParticle &wall,
                                  const Vec3 &e)
{
  const Vec3 velocity = body.velocity + (2.0 * dot(wall.velocity - body.velocity, e)) * e;
  return {wall.mass, wall.rho,         body.pressure,   body.deviator,
          velocity,  body.impedance_l, body.impedance_t};
}

// Method paper: the elastic-plastic contact of (23)-(28) in (31), (32); slip: free slip (55)
inline SolidPairTerms solid_contact_pair_terms(const SolidParticle &pi, const SolidParticle &pj,
                                               const PairGeometry &g, bool slip)
{
  const Vec3 &e = g.e;
  const SolidContact c = slip
      ? slip_contact(pi, pj, e)
      : solid_contact({pi.velocity, stress_vector(pi.pressure, pi.deviator, e), pi.impedance_l,
                       pi.impedance_t},
                      {pj.velocity, stress_vector(pj.pressure, pj.deviator, e), pj.impedance_l,
                       pj.impedance_t},
                      e);
  SolidPairTerms t;
  if (slip && dot(c.traction, e) > 0.0) {
    t.open = true;
    return t;
  }
  const double k = 2.0 * pi.mass * pj.mass * g.dw / (pi.rho * pj.rho * g.h);
  const double uc = dot(c.velocity, e);
  // across a slipping contact each side keeps its own tangential velocity
  t.du_i = slip ? (dot(pi.velocity, e) - uc) * e : pi.velocity - c.velocity;
  t.du_j = slip ? (dot(pj.velocity, e) - uc) * e : pj.velocity - c.velocity;
  t.force = (-k) * c.traction;
  t.de_i = k * dot(c.traction, t.du_i) / pi.mass;
  t.de_j = -k * dot(c.traction, t.du_j) / pj.mass;
  t.contact_normal_velocity = uc;
  return t;
}

// Method muscl within a body: the Bonet-Lok force with the limited contact dissipation.
// l_i, l_j: the particles' correction matrices L (6-entry form); grad_v_i, grad_v_j: their
// corrected velocity gradients (g[3 a + b] = d v_a / d x_b, core/solid_gradient_terms.h).
// Across a closed free-slip contact (slip: the gradient pass took the pair's relative
// velocity along e only, ((v_j - v_i) . e) e) the central part is its projection on e, the
// force whose work is that share of the two stress powers: no shear crosses the pair.
// Always inlined, with reconstruct_pair and projected_change: gcc called all three out of
// line from the solid pair loop, which cost the elastic bar 13 % of its loop time and the
// 3D solid box 12 % (alternating runs; the results are bit-identical).
[[gnu::always_inline]] inline SolidPairTerms
solid_gradient_pair_terms(const SolidParticle &pi, const SolidParticle &pj, const PairGeometry &g,
                          const double *l_i, const double *l_j, const double *grad_v_i,
                          const double *grad_v_j, Limiter limiter, bool slip = false)
{
  const Vec3 &e = g.e;
  const double vv = pi.mass * pj.mass / (pi.rho * pj.rho);
  const double c = -g.dw / (g.h * g.r);
  Vec3 central = (vv * c) *
      (corrected_stress_vector(pi.pressure, pi.deviator, l_i, g.dr) +
       corrected_stress_vector(pj.pressure, pj.deviator, l_j, g.dr));
  if (slip) central = dot(central, e) * e;
  const double uni = dot(pi.velocity, e), unj = dot(pj.velocity, e);
  // e . (grad v) dr of each particle: its estimate of the normal velocity change
  const double ev[3] = {e.x, e.y, e.z}, d[3] = {g.dr.x, g.dr.y, g.dr.z};
  const PairStates un = reconstruct_pair(limiter, uni, unj, projected_change(grad_v_i, ev, d),
                                         projected_change(grad_v_j, ev, d));
  const double dissipation =
      normal_contact_dissipation(pi.impedance_l, pj.impedance_l, un.left, un.right);
  const double kd = 2.0 * vv * (-g.dw) / g.h * dissipation;    // |k| times the stress
  SolidPairTerms t;
  t.force = central + kd * e;
  const double umean = 0.5 * (uni + unj);
  t.de_i = -kd * (uni - umean) / pi.mass;
  t.de_j = kd * (unj - umean) / pj.mass;
  return t;
}

}    // namespace RiemannSPH

#endif
