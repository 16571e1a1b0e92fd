/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Exact solution of the discontinuity breakup between two ideal gases
   (each with its own gamma) at the contact point of a pair, for strong
   shocks where the acoustic solution (10)-(11) fails (paper section 4,
   blast wave).  Star pressure from the pressure function of
   E.F. Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics,
   ch. 4 (shock branch from the Rankine-Hugoniot relations, rarefaction
   branch from the isentropic Riemann invariants), solved by a safeguarded
   Newton iteration started from Toro's adaptive guess (ch. 9: PVRS, two
   rarefactions or two shocks).  Vacuum generation gives P* = 0.
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_RIEMANN_EXACT_H
#define RIEMANN_SPH_CORE_RIEMANN_EXACT_H

#include "riemann_acoustic.h"

#include <algorithm>
#include <cmath>

namespace RiemannSPH {

struct GasSide {
  double rho;
  double velocity;    // normal velocity U^R
  double pressure;
  double gamma;
};

struct ExactContact {
  double velocity;    // U*
  double pressure;    // P*
  int iterations;     // Newton iterations used (0: closed form or guess exact)
  bool vacuum;        // the waves leave a vacuum between them
};

namespace detail {

  inline double sound_speed(const GasSide &s)
  {
    return std::sqrt(s.gamma * s.pressure / s.rho);
  }

  // f_K(p) and df_K/dp of Toro's pressure function for one side
  inline void pressure_function(const GasSide &s, double c, double p, double &f, double &df)
  {
    if (p > s.pressure) {    // shock
      const double a = 2.0 / ((s.gamma + 1.0) * s.rho);
      const double b = (s.gamma - 1.0) / (s.gamma + 1.0) * s.pressure;
      const double root = std::sqrt(a / (p + b));
      f = (p - s.pressure) * root;
      df = root * (1.0 - 0.5 * (p - s.pressure) / (p + b));
    } else {    // rarefaction
      const double z = (s.gamma - 1.0) / (2.0 * s.gamma);
      const double ratio = p / s.pressure;
      f = 2.0 * c / (s.gamma - 1.0) * (std::pow(ratio, z) - 1.0);
      df = 1.0 / (s.rho * c) * std::pow(ratio, -(s.gamma + 1.0) / (2.0 * s.gamma));
    }
  }

  // Toro's adaptive initial guess (PVRS inside the data range, else two
  // rarefactions below it, two shocks above it)
  inline double initial_guess(const GasSide &l, double cl, const GasSide &r, double cr)
  {
    const double pmin = std::min(l.pressure, r.pressure);
    const double pmax = std::max(l.pressure, r.pressure);
    const double ppv =
        std::max(0.0,
                 0.5 * (l.pressure + r.pressure) -
                     0.125 * (r.velocity - l.velocity) * (l.rho + r.rho) * (cl + cr));
    if (pmax / pmin <= 2.0 && ppv >= pmin && ppv <= pmax) return ppv;
    if (ppv < pmin) {    // two rarefactions, exponent averaged for unequal gammas
      const double zl = (l.gamma - 1.0) / (2.0 * l.gamma);
      const double zr = (r.gamma - 1.0) / (2.0 * r.gamma);
      const double z = 0.5 * (zl + zr);
      const double num =
          cl / (0.5 * (l.gamma - 1.0)) + cr / (0.5 * (r.gamma - 1.0)) - (r.velocity - l.velocity);
      const double den = cl / (0.5 * (l.gamma - 1.0)) / std::pow(l.pressure, z) +
          cr / (0.5 * (r.gamma - 1.0)) / std::pow(r.pressure, z);
      return std::pow(std::max(num, 0.0) / den, 1.0 / z);
    }
    // two shocks, evaluated at the PVRS pressure
    const double p0 = std::max(ppv, pmin);
    const double gl = std::sqrt(2.0 / ((l.gamma + 1.0) * l.rho) /
                                (p0 + (l.gamma - 1.0) / (l.gamma + 1.0) * l.pressure));
    const double gr = std::sqrt(2.0 / ((r.gamma + 1.0) * r.rho) /
                                (p0 + (r.gamma - 1.0) / (r.gamma + 1.0) * r.pressure));
    return (gl * l.pressure + gr * r.pressure - (r.velocity - l.velocity)) / (gl + gr);
  }

}    // namespace detail

// Exact star state.  Pressures and densities must be > 0.  The iteration
// stops when the relative pressure change is below tol (at most max_iter).
inline ExactContact exact_contact(const GasSide &l, const GasSide &r, double tol = 1.0e-10,
                                  int max_iter = 40)
{
  const double cl = detail::sound_speed(l);
  const double cr = detail::sound_speed(r);
  const double du = r.velocity - l.velocity;

  // vacuum generation: the two rarefactions cannot meet
  const double front_l = l.velocity + 2.0 * cl / (l.gamma - 1.0);
  const double front_r = r.velocity - 2.0 * cr / (r.gamma - 1.0);
  if (front_l <= front_r) return {0.5 * (front_l + front_r), 0.0, 0, true};

  double p = detail::initial_guess(l, cl, r, cr);
  const double pfloor = 1.0e-14 * std::min(l.pressure, r.pressure);
  if (!(p > pfloor)) p = pfloor;
  double fl, dfl, fr, dfr;
  int iter = 0;
  for (; iter < max_iter; ++iter) {
    detail::pressure_function(l, cl, p, fl, dfl);
    detail::pressure_function(r, cr, p, fr, dfr);
    const double f = fl + fr + du;
    double pnew = p - f / (dfl + dfr);
    // f is increasing and concave in p: Newton from below can overshoot
    // to negative values; halve towards zero instead
    if (!(pnew > 0.0)) pnew = 0.5 * p;
    const double change = std::fabs(pnew - p) / (0.5 * (pnew + p));
    p = pnew;
    if (change < tol) break;
  }
  detail::pressure_function(l, cl, p, fl, dfl);
  detail::pressure_function(r, cr, p, fr, dfr);
  const double u = 0.5 * (l.velocity + r.velocity) + 0.5 * (fr - fl);
  return {u, p, iter + 1, false};
}

// The contact state for a pair in the form the SPH pair terms use.
inline ContactState exact_contact_state(const GasSide &l, const GasSide &r)
{
  const ExactContact s = exact_contact(l, r);
  return {s.velocity, s.pressure};
}

}    // namespace RiemannSPH

#endif
