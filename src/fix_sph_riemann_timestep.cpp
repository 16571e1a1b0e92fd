/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   fix sph/riemann: the adaptive time step, eq. (B.17) (with the stiffness
   of method muscl's solids at free faces and corners,
   core/correction_stiffness.h, and the heat limit of core/heat_exchange.h),
   over the atoms of the group: each rank's limit, one reduction per step
   at the end of the step (with the size-based list's rebuild request and
   the largest diameter foreseen), and the step it sets (at most dtmax,
   landing on tstop).
------------------------------------------------------------------------- */

#include "fix_sph_riemann.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "pair_sph_riemann.h"
#include "sph_riemann_particle_states.h"
#include "update.h"

#include "core/correction_stiffness.h"
#include "core/heat_exchange.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void FixSPHRiemann::end_of_step()
{
  // one reduction for all three: the stable step (min), whether some rank wants the list
  // rebuilt before the next step (-1 there, the min of -1 and 0) and the largest diameter a
  // particle may reach by then (the min of its negatives)
  const PairSPHRiemann::ListOutlook outlook = pair->list_outlook(update->dt);
  double local[3] = {adapt ? local_stable_timestep() : BIG, outlook.rebuild ? -1.0 : 0.0,
                     -outlook.largest_diameter};
  double all[3];
  MPI_Allreduce(local, all, 3, MPI_DOUBLE, MPI_MIN, world);
  if (adapt) set_timestep(all[0]);
  if (all[1] < 0.0) next_reneighbor = update->ntimestep + 1;
  // the bins and ghosts have no room for it: enlarged before the next step's list build
  // (pre_exchange)
  if (-all[2] > pair->diameter_limit()) {
    reach_wanted = -all[2];
    next_reneighbor = update->ntimestep + 1;
  }
}

/* ----------------------------------------------------------------------
   (B.17) over the atoms of the group: this rank's (local_stable_timestep)
   and all ranks'
------------------------------------------------------------------------- */

double FixSPHRiemann::stable_timestep()
{
  const double dtmin = local_stable_timestep();
  double dtall;
  MPI_Allreduce(&dtmin, &dtall, 1, MPI_DOUBLE, MPI_MIN, world);
  return dtall;
}

double FixSPHRiemann::local_stable_timestep()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double dtmin = BIG;
  const bool mechanics = pair->mechanics();
  const bool heat_on = pair->heat_model() != RiemannSPH::HeatModel::NONE;
  const double eta = pair->smoothing_factor();
  // the shared particle states of the group at the state this step ended with
  SPHRiemannParticleStates &states = *pair->particle_states();
  states.grow();
  states.update_diameters(nlocal, mask, groupbit);
  if (mechanics) states.update_eos(nlocal, "Fix sph/riemann", mask, groupbit);
  const double *diameter = states.diameter;
  const double *sound_speed = states.sound_speed;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double d = diameter[i];
    if (mechanics) {
      const double c = type_corrected_solid[atom->type[i]]
          ? sound_speed[i] * RiemannSPH::correction_speed_factor(pair->correction(i))
          : sound_speed[i];
      const double eps = atom->drho[i] / atom->rho[i];
      const double speed = std::sqrt(c * c + 16.0 * d * d * eps * eps);
      if (!std::isfinite(speed))
        error->one(FLERR,
                   "Fix sph/riemann: atom {} has sound speed {} and strain rate {} (density {}, "
                   "energy {}) at step {}: no time step (B.17)",
                   atom->tag[i], c, eps, atom->rho[i], atom->esph[i], update->ntimestep);
      if (speed > 0.0) dtmin = std::min(dtmin, beta * d / speed);
    }
    if (heat_on) {
      const auto &mat = pair->material_of_type(atom->type[i]);
      dtmin = std::min(dtmin,
                       RiemannSPH::thermal_time_step(beta_heat, atom->rho[i], mat.heat_capacity,
                                                     eta * d, mat.conductivity));
    }
  }
  return dtmin;
}

void FixSPHRiemann::stable_timestep_set()
{
  set_timestep(stable_timestep());
}

// the step from the stable one of all ranks: at most dtmax, landing on tstop
void FixSPHRiemann::set_timestep(double dt)
{
  if (dtmax > 0.0) dt = std::min(dt, dtmax);
  if (dt >= BIG) {
    if (dtmax > 0.0)
      dt = dtmax;
    else
      error->all(FLERR,
                 "Fix sph/riemann {}: no signal speed anywhere: the sound speeds and strain rates "
                 "of all {} particles of group '{}' are zero (e.g. gas with E = 0 at rest); set "
                 "dtmax or use adapt no",
                 id, group->count(igroup), group->names[igroup]);
  }
  if (tstop > 0.0) {
    // land exactly on tstop: the time after this step is atime + (steps since atimestep + 1) dt
    const double now = update->atime + (update->ntimestep - update->atimestep) * update->dt;
    const double remaining = tstop - now;
    if (remaining > 1.0e-12 * tstop && dt > remaining) dt = remaining;
  }
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
}

void FixSPHRiemann::reset_dt() {}

double FixSPHRiemann::compute_scalar()
{
  return stable_timestep();
}
