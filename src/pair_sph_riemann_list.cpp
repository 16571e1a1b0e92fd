/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann: the size-based neighbour list
   (core/neighbour_reach.h): the radius each owned particle is listed with
   before a build, the state the list checks keep of it (its position at
   the build and its half-support at the last two force calls), and
   whether it may outgrow its listed radius within the next step (fix
   sph/riemann then asks LAMMPS for a rebuild).
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "core/neighbour_reach.h"

#include "atom.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace RiemannSPH;

/* ----------------------------------------------------------------------
   what the list checks need of each owned particle (LIST_STATE_COLUMNS):
   its position at the last list build, its half-support at the force call
   before this one and at this one (atoms keep their indices between builds)
------------------------------------------------------------------------- */

void PairSPHRiemann::start_list_state()
{
  const double *const *x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    double *state = list_state[i];
    if (neighbor->ago == 0 || update->setupflag) {    // built for this force call
      for (int k = 0; k < 3; k++) state[k] = x[i][k];
      state[3] = state[4] = half_support(smoothing, particle_diameter(i));
    } else {
      state[3] = state[4];
    }
  }
}

void PairSPHRiemann::finish_list_state()
{
  const double *diameter = states->diameter;
  for (int i = 0; i < atom->nlocal; i++) list_state[i][4] = half_support(smoothing, diameter[i]);
}

/* ----------------------------------------------------------------------
   the radius each owned particle is listed with (core/neighbour_reach.h),
   before a neighbour list build: its half-support and the allowance, or
   at the setup of a simulation's start twice its half-support (within the
   reach of the cutoff), since the setup's density sums may still grow the
   particles (at free surfaces and corners); the fix then asks for a
   rebuild at the first step.  A run that continues a simulation keeps its
   densities at setup (compute_passes): its own supports suffice.
------------------------------------------------------------------------- */

bool PairSPHRiemann::setup_at_start() const
{
  return update->ntimestep == 0;
}

// how far owned particle i has moved since the last list build
double PairSPHRiemann::moved_since_build(int i) const
{
  const double *x = atom->x[i], *at_build = list_state[i];
  const double dx = x[0] - at_build[0], dy = x[1] - at_build[1], dz = x[2] - at_build[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

void PairSPHRiemann::set_list_radii(bool setup)
{
  double *radius = atom->radius;
  const bool room = setup && setup_at_start();
  for (int i = 0; i < atom->nlocal; i++) {
    const double s = half_support(smoothing, particle_diameter(i));
    radius[i] = room ? std::min(0.5 * cut_global, setup_list_factor * s) : list_radius(s);
  }
}

// some owned particle may outgrow its listed radius within the next step of length dt: by
// the growth its density rate predicts, or that of the last step (a summed density), past
// the slack the skin leaves it at the next force call (its displacement since the build and
// twice that of one more step: the rule of compute_diameters' check)
bool PairSPHRiemann::list_rebuild_wanted(double dt) const
{
  const double *radius = atom->radius;
  const double *const *v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    const double *state = list_state[i];
    const double observed = state[3] > 0.0 ? state[4] / state[3] - 1.0 : 0.0;
    const double growth =
        std::max(predicted_growth(kernel_dim, atom->rho[i], atom->drho[i], dt), observed);
    const double speed = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    const double moved = moved_since_build(i) + 2.0 * speed * dt;
    if (list_rebuild_needed(half_support(smoothing, particle_diameter(i)), radius[i], growth,
                            list_slack(neighbor->skin, moved)))
      return true;
  }
  return false;
}
