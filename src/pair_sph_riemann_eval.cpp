/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann: the pair loop eval<>, specialised at compile
   time on what the scene uses (dimension, newton, continuity form, contact
   solver, heat model, reconstruction), and its dispatch.  For every pair
   the contact (Riemann) problem is solved along the pair axis and its
   solution enters the continuity, momentum and energy equations
   (14)-(16), or for solids (23)-(28) in (31), (32), (A.4), (A.6).
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "atom_vec_sph_riemann.h"
#include "core/artificial_stress.h"
#include "core/gas_pair_terms.h"
#include "core/gradient.h"
#include "core/heat_exchange.h"
#include "core/kernel.h"
#include "core/reconstruction.h"
#include "core/riemann_exact.h"
#include "core/riemann_two_shock.h"
#include "core/solid_gradient_terms.h"
#include "core/solid_pair_terms.h"
#include "core/strength.h"
#include "core/wall_pressure.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"

#include <cmath>
#include <type_traits>

using namespace LAMMPS_NS;
using namespace RiemannSPH;

/* ----------------------------------------------------------------------
   the dispatch: one eval<> per combination a scene can use
------------------------------------------------------------------------- */

template <int DIM> void PairSPHRiemann::eval_dispatch()
{
  const int newton = force->newton_pair;
  const int solver = mechanics_on ? (strength_on ? ELASTIC : this->solver) : NO_MECHANICS;
  // solver mean is standard SPH and mechanics no has no density rate: the continuity form
  // makes no difference there (CONTACT names their one instantiation)
  if (solver == ELASTIC) {
    // method muscl: the gradient form with the dissipation of the reconstructed contact
    // (RECONSTRUCT true; limiter none gives it first-order normal velocities)
    if constexpr (STRENGTH_AND_HEAT_COMPILED) {
      if (solid_muscl())
        newton ? eval_heat_dispatch<DIM, 1, ContinuityForm::MEAN, ELASTIC, true>()
               : eval_heat_dispatch<DIM, 0, ContinuityForm::MEAN, ELASTIC, true>();
      else if (newton)
        continuity_mean ? eval_heat_dispatch<DIM, 1, ContinuityForm::MEAN, ELASTIC, false>()
                        : eval_heat_dispatch<DIM, 1, ContinuityForm::CONTACT, ELASTIC, false>();
      else
        continuity_mean ? eval_heat_dispatch<DIM, 0, ContinuityForm::MEAN, ELASTIC, false>()
                        : eval_heat_dispatch<DIM, 0, ContinuityForm::CONTACT, ELASTIC, false>();
    }
  } else if (solver == NO_MECHANICS) {
    if constexpr (STRENGTH_AND_HEAT_COMPILED)
      newton ? eval_heat_dispatch<DIM, 1, ContinuityForm::CONTACT, NO_MECHANICS, false>()
             : eval_heat_dispatch<DIM, 0, ContinuityForm::CONTACT, NO_MECHANICS, false>();
  } else if (solver == MEAN) {
    newton ? eval_heat_dispatch<DIM, 1, ContinuityForm::CONTACT, MEAN, false>()
           : eval_heat_dispatch<DIM, 0, ContinuityForm::CONTACT, MEAN, false>();
  } else if (solver == EXACT) {
    eval_continuity_dispatch<DIM, EXACT>(newton);
  } else if (solver == TWO_SHOCK) {
    eval_continuity_dispatch<DIM, TWO_SHOCK>(newton);
  } else {
    eval_continuity_dispatch<DIM, ACOUSTIC>(newton);
  }
}

// the contact solvers: continuity (14) with U* (ContinuityForm::CONTACT), with the pair mean
// (ContinuityForm::MEAN), or (14) with the particles moved by their contact velocities
// (ContinuityForm::CONTACT_TRANSPORT, pair_style ... transport contact); method muscl: the
// reconstructed contact states with the mean form (gases) or with (14) (liquids; continuity
// mean gives the mean form)
template <int DIM, int SOLVER> void PairSPHRiemann::eval_continuity_dispatch(int newton)
{
  if (reconstruct()) {
    // method muscl in a 2d simulation: the in-plane loop (PLANAR in eval)
    auto reconstructed = [&](auto form) {
      constexpr ContinuityForm FORM = decltype(form)::value;
      if (in_plane())
        newton ? eval_heat_dispatch<DIM, 1, FORM, SOLVER, true, DIM == 2>()
               : eval_heat_dispatch<DIM, 0, FORM, SOLVER, true, DIM == 2>();
      else
        newton ? eval_heat_dispatch<DIM, 1, FORM, SOLVER, true>()
               : eval_heat_dispatch<DIM, 0, FORM, SOLVER, true>();
    };
    if (continuity_mean)
      reconstructed(std::integral_constant<ContinuityForm, ContinuityForm::MEAN>{});
    else
      reconstructed(std::integral_constant<ContinuityForm, ContinuityForm::CONTACT>{});
    return;
  }
  const ContinuityForm mode = transport_contact
      ? ContinuityForm::CONTACT_TRANSPORT
      : (continuity_mean ? ContinuityForm::MEAN : ContinuityForm::CONTACT);
  if (newton) {
    if (mode == ContinuityForm::CONTACT_TRANSPORT)
      eval_heat_dispatch<DIM, 1, ContinuityForm::CONTACT_TRANSPORT, SOLVER, false>();
    else if (mode == ContinuityForm::MEAN)
      eval_heat_dispatch<DIM, 1, ContinuityForm::MEAN, SOLVER, false>();
    else
      eval_heat_dispatch<DIM, 1, ContinuityForm::CONTACT, SOLVER, false>();
  } else {
    if (mode == ContinuityForm::CONTACT_TRANSPORT)
      eval_heat_dispatch<DIM, 0, ContinuityForm::CONTACT_TRANSPORT, SOLVER, false>();
    else if (mode == ContinuityForm::MEAN)
      eval_heat_dispatch<DIM, 0, ContinuityForm::MEAN, SOLVER, false>();
    else
      eval_heat_dispatch<DIM, 0, ContinuityForm::CONTACT, SOLVER, false>();
  }
}

template <int DIM, int NEWTON_PAIR, ContinuityForm CONTINUITY, int SOLVER, bool RECONSTRUCT,
          bool PLANAR>
void PairSPHRiemann::eval_heat_dispatch()
{
  if constexpr (!STRENGTH_AND_HEAT_COMPILED) {
    // init_style refuses heat models in this build
    eval<DIM, NEWTON_PAIR, CONTINUITY, SOLVER, HeatModel::NONE, RECONSTRUCT, PLANAR>();
  } else if constexpr (SOLVER == NO_MECHANICS) {
    // init_style refuses mechanics no without a heat model
    heat == HeatModel::CLEARY
        ? eval<DIM, NEWTON_PAIR, ContinuityForm::CONTACT, SOLVER, HeatModel::CLEARY, false>()
        : eval<DIM, NEWTON_PAIR, ContinuityForm::CONTACT, SOLVER, HeatModel::CONTACT, false>();
  } else {
    switch (heat) {
      case HeatModel::CLEARY:
        eval<DIM, NEWTON_PAIR, CONTINUITY, SOLVER, HeatModel::CLEARY, RECONSTRUCT, PLANAR>();
        break;
      case HeatModel::CONTACT:
        eval<DIM, NEWTON_PAIR, CONTINUITY, SOLVER, HeatModel::CONTACT, RECONSTRUCT, PLANAR>();
        break;
      default:
        eval<DIM, NEWTON_PAIR, CONTINUITY, SOLVER, HeatModel::NONE, RECONSTRUCT, PLANAR>();
    }
  }
}

// two particles closer than 1e-10 h: no pair direction (both passes that walk the pairs check)
void PairSPHRiemann::coincident_atoms_error(int i, int j) const
{
  error->one(FLERR, "Pair style sph/riemann: atoms {} and {} are at the same position {} {} {}",
             atom->tag[i], atom->tag[j], atom->x[i][0], atom->x[i][1], atom->x[i][2]);
}

template void PairSPHRiemann::eval_dispatch<1>();
template void PairSPHRiemann::eval_dispatch<2>();
template void PairSPHRiemann::eval_dispatch<3>();

/* ----------------------------------------------------------------------
   one particle's share of a pair in (A.4) (times 2G) and (A.6), with
   coefficient m_other W'/(rho_other h), du = U - U*, dr towards the other
------------------------------------------------------------------------- */

static inline void add_stress_rates(double *rates, double two_g, double coefficient, const Vec3 &du,
                                    const Vec3 &dr, double r)
{
  add_voigt(rates, two_g, deviatoric_strain_rate_term(coefficient, du, dr, r));
  const Vec3 w = rotation_rate_term(coefficient, du, dr, r);
  rates[6] += w.x;
  rates[7] += w.y;
  rates[8] += w.z;
}

// a pair force into LAMMPS's f and into fsph, the pair style's own share of it (AXES 2: in
// the plane z = 0, fz = 0)
template <int AXES = 3>
static inline void add_pair_force(double *f, double *fsph, double fx, double fy, double fz)
{
  f[0] += fx;
  f[1] += fy;
  fsph[0] += fx;
  fsph[1] += fy;
  if constexpr (AXES == 3) {
    f[2] += fz;
    fsph[2] += fz;
  }
}

// PLANAR (method muscl's fluids in a 2d simulation, whose z coordinates and velocities are 0):
// the pair terms of the fluid path in x and y only (callgrind, shock2d: the z terms were about
// a tenth of this loop's instructions)
template <int DIM, int NEWTON_PAIR, ContinuityForm CONTINUITY, int SOLVER, HeatModel HEAT,
          bool RECONSTRUCT, bool PLANAR>
void PairSPHRiemann::eval()
{
  const double *pressure = states->pressure;
  const double *impedance = states->impedance;
  // C = impedance / rho (fluids; C^l = impedance / rho with strength), stored: the
  // two-shock solver's sides take it without a division per pair
  [[maybe_unused]] const double *sound_speed = states->sound_speed;
  [[maybe_unused]] const double *impedance_t = states->impedance_t;
  [[maybe_unused]] const double *temperature = states->temperature;
  const double *diameter = states->diameter;
  constexpr bool MECHANICS = SOLVER != NO_MECHANICS;
  constexpr int AXES = PLANAR ? 2 : 3;    // the axes the fluid path sums over
  constexpr bool TRANSPORT = CONTINUITY == ContinuityForm::CONTACT_TRANSPORT;
  auto avec = AtomVecSPHRiemann::instance(lmp);
  const double *const *const x = atom->x;
  const double *const *const vest = atom->vest;
  double *const *const f = atom->f;
  double *const *const fsph = avec->fsph;
  [[maybe_unused]] const double *const *const sdev = avec->sdev;
  [[maybe_unused]] double *const *const rates = stress_rates;
  [[maybe_unused]] const double *const *const tensile = tensile_stress;
  // L (the correction matrix) of each particle at 0-5, the gradients of the
  // reconstruction after it (pair_sph_riemann_gradients.cpp)
  [[maybe_unused]] const double *const *const correction = this->gradients;
  [[maybe_unused]] const Limiter limiter_kind = static_cast<Limiter>(limiter);
  [[maybe_unused]] const bool low_dissipation = dissipation_limited;
  // walls: the unit normal of each wall particle at 2-4 (pair_sph_riemann_walls.cpp)
  [[maybe_unused]] const double *const *const wall_normal = fluid_walls() ? wall_sums : nullptr;
  // solids: the wall types of pair_style ... wall (mirror walls, core/solid_pair_terms.h)
  [[maybe_unused]] const char *const solid_wall = solid_walls() ? type_wall.data() : nullptr;
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  const int *type = atom->type;
  double *drho = atom->drho;
  double *desph = atom->desph;
  const int nlocal = atom->nlocal;
  [[maybe_unused]] const int ntypes = atom->ntypes;
  const KernelShape shape = kernel_shape;    // loop-invariant: the branch in kernel.h predicts
  [[maybe_unused]] const bool volume_work = RECONSTRUCT && work_volume;
  // gas scenes of method muscl: the expansion fallback (core/reconstruction.h)
  [[maybe_unused]] const bool gas_fallback = RECONSTRUCT && density_summation();

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int *const *firstneigh = list->firstneigh;

  // a particle of a solid as core/solid_pair_terms.h takes it (strength: sdev and
  // impedance_t exist)
  [[maybe_unused]] auto solid_particle = [&](int k) -> SolidParticle {
    return {rmass[k],
            rho[k],
            pressure[k],
            from_voigt(sdev[k]),
            {vest[k][0], vest[k][1], vest[k][2]},
            impedance[k],
            impedance_t[k]};
  };

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double vxi = vest[i][0], vyi = vest[i][1], vzi = vest[i][2];
    const double di = diameter[i];
    GasParticle pi{rmass[i], rho[i], pressure[i], impedance[i], 0.0};
    [[maybe_unused]] SolidParticle si{};
    [[maybe_unused]] SymTensor tensile_i{};    // method muscl solids: R of the artificial stress
    if constexpr (SOLVER == ELASTIC) {
      si = solid_particle(i);
      if (tensile) tensile_i = from_voigt(tensile[i]);
    }
    [[maybe_unused]] const double gammai = type_gamma[itype];
    [[maybe_unused]] ThermalParticle ti{};
    if constexpr (HEAT != HeatModel::NONE)
      ti = {rmass[i], rho[i], temperature[i], type_lambda[itype], type_cv[itype]};
    double fxi = 0.0, fyi = 0.0, fzi = 0.0, drhoi = 0.0, desphi = 0.0;
    if constexpr (SOLVER == ELASTIC && RECONSTRUCT) {
      // method muscl, the particle's own terms from its corrected velocity gradient
      // (core/solid_gradient_terms.h): d rho/dt = -rho div v, dE/dt = sigma : grad v / rho,
      // dS/dt = 2 G dev(sym grad v) and the rotation rate curl v / 2
      const double *grad_v = correction[i] + 12;
      drhoi -= rho[i] * velocity_divergence(grad_v);
      desphi += stress_power(pressure[i], from_voigt(sdev[i]), grad_v) / rho[i];
      add_voigt(rates[i], 2.0 * type_shear[itype], deviatoric_strain_rate(grad_v));
      const Vec3 w = rotation_rate(grad_v);
      rates[i][6] += w.x;
      rates[i][7] += w.y;
      rates[i][8] += w.z;
    }

    // method muscl's fluids walk the pairs within their support that the gradient pass
    // kept, with its distance and kernel derivative (the same numbers; the smoothing length
    // is as cheap to form again from the diameters as to store)
    constexpr bool SUPPORTED = RECONSTRUCT && MECHANICS && SOLVER != ELASTIC;
    const int *jlist = firstneigh[i];
    [[maybe_unused]] const SupportedPair *supported =
        SUPPORTED ? supported_pairs.data() + supported_begin[ii] : nullptr;
    const int jnum = SUPPORTED ? supported_begin[ii + 1] - supported_begin[ii] : numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = SUPPORTED ? supported[jj].j : jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - xi;    // r_j - r_i: the R axis points from i to j
      const double dy = x[j][1] - yi;
      const double dz = PLANAR ? 0.0 : x[j][2] - zi;
      double r, h, dw;
      if constexpr (SUPPORTED) {
        r = supported[jj].r;
        h = smoothing * pair_smoothing_length(di, diameter[j]);
        dw = supported[jj].dw;
      } else {
        const double rsq = PLANAR ? dx * dx + dy * dy : dx * dx + dy * dy + dz * dz;
        h = smoothing * pair_smoothing_length(di, diameter[j]);
        const double support = kernel_support * h;
        if (rsq >= support * support) continue;
        if (rsq < 1.0e-20 * h * h) coincident_atoms_error(i, j);
        r = std::sqrt(rsq);
        dw = kernel_derivative<DIM>(r, h, shape);
      }
      const bool j_owned_here = NEWTON_PAIR || j < nlocal;

      if constexpr (SOLVER == ELASTIC) {
        // core/solid_pair_terms.h: the paper's contact (31), (32), or method muscl's
        // Bonet-Lok force with the limited contact dissipation within a body
        const double inv_r = 1.0 / r;
        const PairGeometry pair{{dx, dy, dz}, r, {dx * inv_r, dy * inv_r, dz * inv_r}, h, dw};
        // the two sides as the pair sees them: a wall particle (solid_wall) is the mirror
        // image of its body partner, with the body's correction and gradient; wall-wall
        // pairs are no pairs
        const bool wall_i = solid_wall && solid_wall[itype];
        const bool wall_j = solid_wall && solid_wall[type[j]];
        if (wall_i && wall_j) continue;
        const SolidParticle own_j = solid_particle(j);
        SolidParticle image;    // the wall side's mirror image, set for a wall pair only
        const SolidParticle *side_i = &si, *side_j = &own_j;
        if (wall_j) {
          image = mirror_image(si, own_j, pair.e);
          side_j = &image;
        } else if (wall_i) {
          image = mirror_image(own_j, si, pair.e);
          side_i = &image;
        }
        const SolidParticle &sa = *side_i, &sj = *side_j;
        [[maybe_unused]] const double *l_a = nullptr, *l_b = nullptr;
        if constexpr (RECONSTRUCT) {
          l_a = correction[wall_i ? j : i];
          l_b = correction[wall_j ? i : j];
        }
        const bool slip = wall_i || wall_j || type_pair_slip[itype * (ntypes + 1) + type[j]];
        // method muscl: an open slipping contact is no pair (nor in the gradients)
        if (RECONSTRUCT && slip && slip_contact_opens(sa, sj, pair.e)) continue;
        const SolidPairTerms t = RECONSTRUCT
            ? solid_gradient_pair_terms(sa, sj, pair, l_a, l_b, l_a + 12, l_b + 12, limiter_kind,
                                        slip)
            : solid_contact_pair_terms(sa, sj, pair, slip);
        if (t.open) continue;
        // a pair force on i (-force on j) and the energy rates of both
        auto add_pair_terms = [&](const Vec3 &force, double de_i, double de_j) {
          fxi += force.x;
          fyi += force.y;
          fzi += force.z;
          desphi += de_i;
          if (j_owned_here) {
            add_pair_force(f[j], fsph[j], -force.x, -force.y, -force.z);
            desph[j] += de_j;
          }
        };
        add_pair_terms(t.force, t.de_i, t.de_j);
        // method muscl within a body: the artificial stress against the tensile
        // instability (core/artificial_stress.h), the particle spacing dp = (D_i + D_j) / 2
        if (RECONSTRUCT && !slip && tensile) {
          const double weight = artificial_stress_weight(r, h, h / smoothing);
          if (weight > 0.0) {
            const ArtificialStressTerms a = artificial_stress_pair_terms(
                si.mass, sj.mass, tensile_i, from_voigt(tensile[j]), pair.e, h, dw, weight,
                dot(si.velocity, pair.e), dot(sj.velocity, pair.e));
            add_pair_terms(a.force, a.de_i, a.de_j);
          }
        }
        // method paper: the density (14) and stress rates (A.4), (A.6) from the contact;
        // method muscl takes them from each particle's velocity gradient
        if constexpr (!RECONSTRUCT) {
          const Vec3 &e = pair.e;
          const double ustar = CONTINUITY == ContinuityForm::MEAN
              ? 0.5 * (dot(si.velocity, e) + dot(sj.velocity, e))
              : t.contact_normal_velocity;
          drhoi -= continuity_factor * rmass[j] * rho[i] / (rho[j] * h) * dw *
              (dot(si.velocity, e) - ustar);
          const double ci = rmass[j] * dw / (rho[j] * h), cj = rmass[i] * dw / (rho[i] * h);
          add_stress_rates(rates[i], 2.0 * type_shear[itype], ci, t.du_i, pair.dr, r);
          if (j_owned_here) {
            drho[j] += continuity_factor * rmass[i] * rho[j] / (rho[i] * h) * dw *
                (dot(sj.velocity, e) - ustar);
            add_stress_rates(rates[j], 2.0 * type_shear[type[j]], cj, t.du_j, -1.0 * pair.dr, r);
          }
        }
      } else if constexpr (MECHANICS) {
        const double inv_r = 1.0 / r;

        const double ex = dx * inv_r, ey = dy * inv_r, ez = dz * inv_r;
        // the velocities the contact sees: the particles' own, except on the wall's side of
        // a fluid-wall pair (pair_style ... wall): the fluid's mirrored in the wall
        double vi[3] = {vxi, vyi, vzi}, vj[3] = {vest[j][0], vest[j][1], vest[j][2]};
        bool wall_pair = false;
        if (wall_normal) {
          const bool wall_i = type_wall[itype], wall_j = type_wall[type[j]];
          if (wall_i != wall_j) {
            wall_pair = true;
            if (wall_j)
              mirrored_wall_velocity(vi, vest[j], wall_normal[j] + 2, vj);
            else
              mirrored_wall_velocity(vj, vest[i], wall_normal[i] + 2, vi);
          }
        }
        // a . b over the axes in use (x, y in a plane)
        auto dot = [](double ax, double ay, double az, double bx, double by, double bz) {
          return PLANAR ? ax * bx + ay * by : ax * bx + ay * by + az * bz;
        };
        pi.velocity_r = dot(vi[0], vi[1], vi[2], ex, ey, ez);
        const GasParticle pj{rmass[j], rho[j], pressure[j], impedance[j],
                             dot(vj[0], vj[1], vj[2], ex, ey, ez)};
        // the two sides of the contact: the particles' own states (first order, the
        // paper) or the limited linear reconstruction at the pair midpoint (method muscl;
        // a fluid-wall pair keeps first-order velocities, the wall having no fluid gradients,
        // and reconstructs the pressure with the fluid particle's gradient, below)
        double rho_l = pi.rho, u_l = pi.velocity_r, p_l = pi.pressure;
        double rho_r = pj.rho, u_r = pj.velocity_r, p_r = pj.pressure;
        if (RECONSTRUCT) {
          // a fluid-wall pair: the wall's extrapolated pressure continues the fluid's field,
          // so both sides take the fluid particle's gradients (of which only the pressure's
          // is used: the velocities and the density stay first order)
          const int fluid = wall_pair && type_wall[itype] ? j : i;    // of a fluid-wall pair
          const double *gi = correction[wall_pair ? fluid : i];
          const double *gj = correction[wall_pair ? fluid : j];
          auto along = [&](const double *g) {
            return dot(g[0], g[1], g[2], dx, dy, dz);
          };
          if (!wall_pair) {
            // e . (grad v) dr: the change of U^R over the pair
            const double ev[3] = {ex, ey, ez}, d[3] = {dx, dy, dz};
            const PairStates u =
                reconstruct_pair(limiter_kind, u_l, u_r, projected_change<AXES>(gi + 12, ev, d),
                                 projected_change<AXES>(gj + 12, ev, d));
            u_l = u.left;
            u_r = u.right;
          }
          // pressure and density within the positivity bound (core/reconstruction.h): each
          // particle's linear profile stays above the EOS's floor at the contact point and
          // at its mirror image, so a free surface's one-sided gradient cannot lift the
          // contact pressure far above the particle's own
          const PairStates p =
              positive_pair_states(limiter_kind, p_l, p_r, along(gi + 9), along(gj + 9),
                                   type_pressure_floor[itype], type_pressure_floor[type[j]]);
          p_l = p.left;
          p_r = p.right;
          if constexpr (SOLVER == EXACT) {
            if (!wall_pair) {
              const PairStates d = positive_pair_states(limiter_kind, rho_l, rho_r, along(gi + 6),
                                                        along(gj + 6), 0.0, 0.0);
              rho_l = d.left;
              rho_r = d.right;
            }
          }
        }
        // a gas pair separating across a pressure ratio no resolved wave has: first-order
        // states, whose velocity jump keeps the low-pressure side's energy positive
        // (core/reconstruction.h expansion_fallback)
        if (RECONSTRUCT && gas_fallback && !wall_pair) {
          const double b =
              expansion_fallback(pi.pressure, pj.pressure, pj.velocity_r - pi.velocity_r,
                                 sound_speed[i], sound_speed[j]);
          if (b > 0.0) {
            p_l = towards_first_order(p_l, pi.pressure, b);
            p_r = towards_first_order(p_r, pj.pressure, b);
            u_l = towards_first_order(u_l, pi.velocity_r, b);
            u_r = towards_first_order(u_r, pj.velocity_r, b);
            rho_l = towards_first_order(rho_l, pi.rho, b);
            rho_r = towards_first_order(rho_r, pj.rho, b);
          }
        }
        ContactState star;
        if constexpr (SOLVER == MEAN) {
          star = mean_contact(pi, pj);
        } else if constexpr (SOLVER == EXACT) {
          if (p_l > 0.0 && p_r > 0.0)
            star = exact_contact_state({rho_l, u_l, p_l, gammai},
                                       {rho_r, u_r, p_r, type_gamma[type[j]]});
          else    // no ideal-gas Riemann solution without positive pressures
            star = acoustic_contact({u_l, p_l, pi.impedance}, {u_r, p_r, pj.impedance});
        } else if constexpr (SOLVER == TWO_SHOCK) {
          const int jtype = type[j];
          star = two_shock_contact({rho_l, u_l, p_l, sound_speed[i], type_shock_a[itype],
                                    type_shock_b[itype], type_pressure_floor[itype]},
                                   {rho_r, u_r, p_r, sound_speed[j], type_shock_a[jtype],
                                    type_shock_b[jtype], type_pressure_floor[jtype]});
        } else if (low_dissipation) {    // dissipation limited (Zhang, Hu & Adams 2017)
          star = low_dissipation_contact({u_l, p_l, pi.impedance}, {u_r, p_r, pj.impedance}, rho_l,
                                         rho_r);
        } else {
          star = acoustic_contact({u_l, p_l, pi.impedance}, {u_r, p_r, pj.impedance});
        }
        // U*^R less the pair mean: the contact velocity vector is the pair mean plus jump e
        [[maybe_unused]] const double jump = star.velocity - 0.5 * (pi.velocity_r + pj.velocity_r);
        // kernel-gradient correction (correction gradient): the pair direction L e with L
        // the mean of the two particles' renormalisation matrices; the contact solution
        // stays along e.  Method muscl for a gas in 1D leaves it off by default: its summed
        // density changes at the rate of the plain kernel gradient, and the L-weighted work
        // of (16) departs from that compression wherever the spacing is irregular, which
        // grows entropy waves of 5-8 spacings at rest (doc/theory.md section 15)
        double gx = ex, gy = ey, gz = ez;
        GasParticle pi_g = pi, pj_g = pj;
        ContactState star_g = star;
        if (gradient_correction) {
          const double *li = correction[i], *lj = correction[j];
          gx = 0.5 * dot(li[0] + lj[0], li[3] + lj[3], li[4] + lj[4], ex, ey, ez);
          gy = 0.5 * dot(li[3] + lj[3], li[1] + lj[1], li[5] + lj[5], ex, ey, ez);
          gz = PLANAR ? 0.0 : 0.5 * dot(li[4] + lj[4], li[5] + lj[5], li[2] + lj[2], ex, ey, ez);
          const double ux = 0.5 * (vi[0] + vj[0]) + jump * ex;
          const double uy = 0.5 * (vi[1] + vj[1]) + jump * ey;
          const double uz = PLANAR ? 0.0 : 0.5 * (vi[2] + vj[2]) + jump * ez;
          pi_g.velocity_r = dot(vi[0], vi[1], vi[2], gx, gy, gz);
          pj_g.velocity_r = dot(vj[0], vj[1], vj[2], gx, gy, gz);
          star_g.velocity = dot(ux, uy, uz, gx, gy, gz);
        }
        // method muscl: the pair's work shared by the particles' own volume changes
        // (work volume, core/gas_pair_terms.h); the paper's (15)-(16) otherwise
        // (volume entropy: with the weights of the summed density, core/volume_weights.h)
        const PairVolumeWeights v = volume_entropy ? volume_weights_of(i, j)
                                                   : PairVolumeWeights{1.0, 1.0};
        const double w_ij = v.of_j_in_i, w_ji = v.of_i_in_j;
        const GasPairTerms t = volume_work
            ? volume_gas_pair_terms<CONTINUITY>(pi_g, pj_g, star_g, h, dw, continuity_factor, w_ij,
                                                w_ji)
            : gas_pair_terms<CONTINUITY>(pi_g, pj_g, star_g, h, dw, continuity_factor);
        if constexpr (TRANSPORT) {
          // each particle moves with the mean of its pairs' jump e
          const double w = kernel_value<DIM>(r, h, shape);
          const double cx = jump * ex;
          const double cy = jump * ey;
          const double cz = jump * ez;
          const double wi = rmass[j] / rho[j] * w, wj = rmass[i] / rho[i] * w;
          double *ti_sum = transport_sums[i];
          ti_sum[0] += wi * cx;
          ti_sum[1] += wi * cy;
          ti_sum[2] += wi * cz;
          ti_sum[3] += wi;
          if (j_owned_here) {
            double *tj_sum = transport_sums[j];
            tj_sum[0] += wj * cx;
            tj_sum[1] += wj * cy;
            tj_sum[2] += wj * cz;
            tj_sum[3] += wj;
          }
        }

        const double fx = t.force_r * gx, fy = t.force_r * gy, fz = PLANAR ? 0.0 : t.force_r * gz;
        fxi += fx;
        fyi += fy;
        if constexpr (!PLANAR) fzi += fz;
        drhoi += t.drho_i;
        desphi += t.de_i;
        if (j_owned_here) {
          add_pair_force<AXES>(f[j], fsph[j], -fx, -fy, -fz);
          drho[j] += t.drho_j;
          desph[j] += t.de_j;
        }
        if (volume_entropy) {
          // each particle's dissipation: its energy rate less P times its volume's rate,
          // -dV_i/dt = V_i^2 w_ij W'/h (U_j - U_i) (volume_weights.h), as dA/dt
          const double closing = (dw / h) * (pj_g.velocity_r - pi_g.velocity_r);
          const double vi = rmass[i] / rho[i], vj = rmass[j] / rho[j];
          entropy_rate[i] +=
              entropy_factor[i] * (t.de_i - pressure[i] * vi * vi * w_ij * closing / rmass[i]);
          if (j_owned_here)
            entropy_rate[j] +=
                entropy_factor[j] * (t.de_j - pressure[j] * vj * vj * w_ji * closing / rmass[j]);
        }
      }

      if constexpr (HEAT != HeatModel::NONE) {
        const int jtype = type[j];
        const ThermalParticle tj{rmass[j], rho[j], temperature[j], type_lambda[jtype],
                                 type_cv[jtype]};
        const HeatPairTerms q = heat_pair_terms<HEAT>(ti, tj, h, dw, r);
        desphi += q.de_i;
        if (j_owned_here) desph[j] += q.de_j;
      }
    }
    if constexpr (MECHANICS) {
      add_pair_force(f[i], fsph[i], fxi, fyi, fzi);
      drho[i] += drhoi;
    }
    desph[i] += desphi;
  }
}
