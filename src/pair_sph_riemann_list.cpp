/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann: the size-based neighbour list
   (core/neighbour_reach.h): the radius each owned particle is listed with
   before a build, the state the list checks keep of it (its position at
   the build and its half-support at the last two force calls), and
   whether it may outgrow its listed radius within the next step (fix
   sph/riemann then asks LAMMPS for a rebuild); and the one cutoff of the
   bins and the ghost shell, enlarged within a run when the largest
   particle may outgrow it.
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "core/neighbour_reach.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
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
  const bool built = neighbor->ago == 0 || update->setupflag;    // for this force call
  for (int i = 0; i < atom->nlocal; i++) {
    double *state = list_state[i];
    if (built) {
      for (int k = 0; k < 3; k++) state[k] = x[i][k];
      state[3] = state[4] = half_support(smoothing, kernel_diameter(i));
    } else {
      state[3] = state[4];
    }
  }
  // the ghosts' positions at the build (the borders of a build make them anew), so that a
  // ghost's kernel is held to its listed reach as its owner's is (hold_listed_reach)
  if (built)
    for (int i = atom->nlocal; i < atom->nlocal + atom->nghost; i++)
      for (int k = 0; k < 3; k++) list_state[i][k] = x[i][k];
}

void PairSPHRiemann::finish_list_state()
{
  const double *diameter = states->diameter;
  for (int i = 0; i < atom->nlocal; i++) list_state[i][4] = half_support(smoothing, diameter[i]);
}

/* ----------------------------------------------------------------------
   within a step (not at a setup): each kernel, owned or ghost, held to the
   reach the list holds for it (core/neighbour_reach.h held_diameter), so
   that no pair is missed where a particle's density fell faster than the
   rebuild rule foresaw; the owner and its ghosts hold alike (the same
   radius from the build's borders, the same displacement since).  Counted
   for the run's end (finish)
------------------------------------------------------------------------- */

void PairSPHRiemann::hold_listed_reach(int nall)
{
  double *diameter = states->diameter;
  const double *radius = atom->radius;
  for (int i = 0; i < nall; i++) {
    const double reach = listed_reach(radius[i], list_slack(neighbor->skin, moved_since_build(i)));
    const double s = half_support(smoothing, diameter[i]);
    if (s <= reach) continue;
    diameter[i] = held_diameter(diameter[i], s, reach);
    if (i < atom->nlocal) held_kernels++;
  }
}

void PairSPHRiemann::finish()
{
  bigint held = held_kernels, held_all = 0;
  MPI_Allreduce(&held, &held_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (held_all > 0 && comm->me == 0)
    utils::logmesg(lmp,
                   "Pair sph/riemann: {} times a particle's kernel was held to the reach of its "
                   "neighbour list within a step (its density fell faster than the list foresaw; "
                   "it grew on after the rebuild of the next step)\n",
                   held_all);
  held_kernels = 0;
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

// how far particle i (owned or ghost) has moved since the last list build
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
    const double s = half_support(smoothing, kernel_diameter(i));
    radius[i] = room ? std::min(0.5 * cut_global, setup_list_factor * s) : list_radius(s);
  }
}

// the relative growth of owned particle i's diameter to expect in one step of length dt: by its
// density rate, or by that of the last step (a summed density)
double PairSPHRiemann::growth_in_one_step(int i, double dt) const
{
  const double *state = list_state[i];
  const double observed = state[3] > 0.0 ? state[4] / state[3] - 1.0 : 0.0;
  return std::max(predicted_growth(kernel_dim, atom->rho[i], atom->drho[i], dt), observed);
}

// one pass over the owned particles before the next step of length dt: whether some may
// outgrow its listed radius within it, by the growth its density rate predicts or that of
// the last step (a summed density), past the slack the skin leaves it at the next force call
// (its displacement since the build and twice that of one more step: the rule of
// compute_diameters' check); and the largest diameter one may reach by then (the bins' and
// ghosts' cutoff, foreseen_diameter)
PairSPHRiemann::ListOutlook PairSPHRiemann::list_outlook(double dt) const
{
  const double *radius = atom->radius;
  const double *const *v = atom->v;
  ListOutlook outlook{false, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    const double growth = growth_in_one_step(i, dt);
    const double diameter = kernel_diameter(i);
    const double speed = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    const double moved = moved_since_build(i) + 2.0 * speed * dt;
    if (list_rebuild_needed(half_support(smoothing, diameter), radius[i], growth,
                            list_slack(neighbor->skin, moved)))
      outlook.rebuild = true;
    outlook.largest_diameter =
        std::max(outlook.largest_diameter, foreseen_diameter(diameter, growth));
  }
  return outlook;
}

/* ----------------------------------------------------------------------
   a kernel of lower dimension than the simulation (kernel 1d: a line, 2d in
   3d: a plane; fix sph/riemann checks that the particles lie so): LAMMPS
   bins each axis in bins of about half the cutoff, but no wider than the
   box, and its stencil reaches the cutoff in bins, so across a line in a box
   much narrower than the cutoff every particle's build visits about
   (cutoff / width)^2 empty bins (Toro's double rarefaction at N = 800, the
   box twice the first cutoff wide and the cutoff enlarged 46x within the
   run: 67 % of the loop in list builds).  When the reach is sized (init_style,
   resize_reach), an axis across the line or plane with fixed boundaries (f)
   that is narrower than twice the reach is widened to it about the
   particles (as change_box would), so that it holds a few bins of the
   usual size; periodic axes (the images are the physics) and shrink-wrapped
   ones (LAMMPS wraps them about the particles again) keep their box
------------------------------------------------------------------------- */

void PairSPHRiemann::particle_extents(double *lo_all, double *hi_all) const
{
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  const double *const *x = atom->x;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) {
      lo[k] = std::min(lo[k], x[i][k]);
      hi[k] = std::max(hi[k], x[i][k]);
    }
  MPI_Allreduce(lo, lo_all, 3, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(hi, hi_all, 3, MPI_DOUBLE, MPI_MAX, world);
}

void PairSPHRiemann::widen_box_across(double dmax, double reach)
{
  if (domain->triclinic) return;
  double lo_all[3], hi_all[3];
  particle_extents(lo_all, hi_all);
  std::string widened;
  for (int k = 0; k < domain->dimension; k++) {
    // an axis across the line or plane: the particles' extent along it within half the
    // largest diameter (fix sph/riemann's check)
    if (!(hi_all[k] - lo_all[k] <= 0.5 * dmax)) continue;
    if (domain->boundary[k][0] != 1 || domain->boundary[k][1] != 1) continue;
    if (domain->prd[k] >= 2.0 * reach) continue;
    const double centre = 0.5 * (lo_all[k] + hi_all[k]);
    domain->boxlo[k] = std::min(domain->boxlo[k], centre - reach);
    domain->boxhi[k] = std::max(domain->boxhi[k], centre + reach);
    widened += fmt::format("{}{} {:.6g} to {:.6g}", widened.empty() ? "" : ", ", "xyz"[k],
                           domain -> boxlo[k], domain -> boxhi[k]);
  }
  if (widened.empty()) return;
  domain->set_initial_box();
  domain->set_global_box();
  domain->set_local_box();
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "Pair sph/riemann: box widened across the {} of the particles at step {} ({}), "
                   "so that LAMMPS's neighbour bins across it are not narrower than a fraction "
                   "of the cutoff {:.6g}\n",
                   kernel_dim == 1 ? "line" : "plane", update->ntimestep, widened, reach);
}

/* ----------------------------------------------------------------------
   the one cutoff of the bins and the ghost shell (core/neighbour_reach.h):
   the largest diameter it has room for, the diameter the first step sizes
   it from, and its resizing within a run
------------------------------------------------------------------------- */

double PairSPHRiemann::diameter_limit() const
{
  return cut_global / (kernel_support * smoothing);
}

// after the setup of a simulation's start: the diameter the first step's cutoff is sized
// from, the largest particle's as a run's start takes it, or more where a particle may grow
// past the room of 'growth' by the next force call (the growth the setup's sums made is no
// rate: the density rate's prediction alone)
double PairSPHRiemann::setup_reach_diameter(double dt) const
{
  const double *diameter = states->diameter;
  double largest = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double g = predicted_growth(kernel_dim, atom->rho[i], atom->drho[i], dt);
    largest = std::max({largest, diameter[i], foreseen_diameter(diameter[i], g) / growth});
  }
  return largest;
}

// called by fix sph/riemann before the exchange of a step it asked a list build for: the
// cutoff gives the largest particle (diameter dmax) the room of 'growth' again (within a run;
// at the first step of a simulation also less than the room the setup's sums had).  LAMMPS sizes
// its bins, stencils and ghost shell from the cutoff when a run starts (Neighbor::init,
// Comm::setup, Neighbor::setup_bins); they are redone here in that order, as fix tune/kspace
// redoes them for a new Coulomb cutoff, with this style's neighbour request, the only one
void PairSPHRiemann::resize_reach(double dmax)
{
  const double wanted = 2.0 * half_support(smoothing, growth * dmax);
  if (wanted == cut_global) return;
  // another style's list would be dropped: keep a larger reach, refuse to enlarge it
  if (neighbor->old_nrequest != 1 && wanted < cut_global) return;
  if (neighbor->old_nrequest != 1)
    error->all(FLERR,
               "Pair style sph/riemann: some particle may outgrow the diameter {} the neighbour "
               "cutoff has room for at step {}, and the cutoff cannot be enlarged within a run "
               "while other styles hold neighbour lists ({} lists): split the run into shorter "
               "runs (run N every M NULL sizes it again every M steps) or raise pair_style "
               "growth",
               diameter_limit(), update->ntimestep, neighbor->old_nrequest);
  const double old_cut = cut_global;
  if (kernel_dim < domain->dimension) widen_box_across(dmax, wanted + neighbor->skin);
  // LAMMPS stops at a bin larger than 100 times the box along any axis, z in 2d too
  // (NBinStandard::setup_bins): say why first
  if (neighbor->style == Neighbor::BIN && !neighbor->binsizeflag)
    for (int d = 0; d < 3; d++) {
      const char axis = "xyz"[d];
      if (0.5 * (wanted + neighbor->skin) > 100.0 * domain->prd[d])
        error->all(FLERR,
                   "Pair style sph/riemann: particles of diameter {} at step {} need a neighbour "
                   "cutoff of {}, more than 200 times the box's length along {} ({}), beyond which "
                   "LAMMPS cannot bin it: widen the box along {}",
                   dmax, update->ntimestep, wanted, axis, domain->prd[d], axis);
    }
  cut_global = wanted;
  cutforce = cut_global;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = 1; j <= atom->ntypes; j++) cutsq[i][j] = cut_global * cut_global;
  neighbor->add_request(this, NeighConst::REQ_SIZE);    // the same as init_style's: kept
  const bigint builds = neighbor->ncalls, dangerous = neighbor->ndanger;
  neighbor->init();
  neighbor->ncalls = builds;    // Neighbor::init zeroes the run's statistics
  neighbor->ndanger = dangerous;
  comm->setup();
  neighbor->setup_bins();
  // each enlargement gives the room of 'growth' again: log_G of the total growth lines
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "Pair sph/riemann: neighbour cutoff {} from {:.6g} to {:.6g} at step {} "
                   "(largest diameter {:.6g}, growth {})\n",
                   cut_global > old_cut ? "enlarged" : "sized for the setup's densities", old_cut,
                   cut_global, update->ntimestep, dmax, growth);
}
