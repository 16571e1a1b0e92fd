/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   fix sph/riemann: what it checks of the input and of the particles' state (bad
   input and unstable integration stop with the atom, its state and the
   remedy), and the initial stress of keyword stress.
------------------------------------------------------------------------- */

#include "fix_sph_riemann.h"

#include "atom.h"
#include "atom_vec_sph_riemann.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_sph_riemann.h"
#include "update.h"
#include "variable.h"

#include "core/kernel.h"
#include "core/strength.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void FixSPHRiemann::check_state(int i)
{
  const double rho = atom->rho[i];
  const double e = atom->esph[i];
  const double *v = atom->v[i];
  if (!(rho > 0.0) || !std::isfinite(rho) || !std::isfinite(e) || !std::isfinite(v[0]) ||
      !std::isfinite(v[1]) || !std::isfinite(v[2]))
    error->one(
        FLERR,
        "Fix sph/riemann: atom {} has density {}, energy {}, velocity ({} {} {}) at step {}: "
        "the integration is unstable (lower beta or the time step)",
        atom->tag[i], rho, e, v[0], v[1], v[2], update->ntimestep);
  if (e < 0.0 && type_ideal_gas[atom->type[i]]) {
    const auto &mat = pair->material_of_type(atom->type[i]);
    const double p = (mat.gamma - 1.0) * rho * e;
    // standard SPH (the baseline solver mean) overshoots at strong contacts for a step or
    // two (the blast wave of doc/validation.md section 6 at its first step) and recovers:
    // a warning, once per run; the contact solvers must not get there
    if (pair->contact_solver() == PairSPHRiemann::MEAN) {
      if (!negative_energy_warned)
        error->warning(FLERR,
                       "Fix sph/riemann: atom {} of ideal gas '{}' has internal energy E = {} < 0 "
                       "at step {} (pressure {}): standard SPH (solver mean) overshoots at a "
                       "strong contact; results near it are unreliable (reported once per run)",
                       atom->tag[i], mat.name, e, update->ntimestep, p);
      negative_energy_warned = 1;
      return;
    }
    error->one(FLERR,
               "Fix sph/riemann: atom {} of ideal gas '{}' has internal energy E = {} < 0 at step "
               "{}: its pressure (gamma - 1) rho E = {} would be negative (the integration is "
               "unstable: lower beta, now {}{})",
               atom->tag[i], mat.name, e, update->ntimestep, p, beta,
               pair->heat_model() == RiemannSPH::HeatModel::NONE
                   ? std::string()
                   : fmt::format(", or beta_heat, now {}", beta_heat));
  }
}

/* ----------------------------------------------------------------------
   at every setup, before the force call: the state the pair will read is
   one it can integrate (all particles: those outside the group still
   enter the pair sums).  The density and mass were checked by the pair's
   init_style.
------------------------------------------------------------------------- */

void FixSPHRiemann::check_initial_state()
{
  if (group->count(igroup) == 0)
    error->all(FLERR,
               "Fix sph/riemann {}: its group '{}' has no atoms: nothing to integrate and no "
               "particle to set the time step (B.17) from",
               id, group->names[igroup]);
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    // pair_style ... wall: the wall's pressure follows the fluid, its particles stay put
    if (pair->is_wall_type(atom->type[i]) && (atom->mask[i] & groupbit))
      error->one(FLERR,
                 "Fix sph/riemann {}: atom {} of wall type {} (pair_style sph/riemann wall) is in "
                 "its group '{}': wall particles stay outside the group (at rest, or moved by a "
                 "fix of their own)",
                 id, atom->tag[i], atom->type[i], group->names[igroup]);
    const double *v = atom->v[i];
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      error->one(FLERR,
                 "Fix sph/riemann: atom {} has velocity ({} {} {}), not a finite number (check "
                 "the velocity or set commands or the Velocities section of the data file)",
                 atom->tag[i], v[0], v[1], v[2]);
    const double e = atom->esph[i];
    if (!std::isfinite(e))
      error->one(FLERR, "Fix sph/riemann: atom {} has internal energy {}, not a finite number",
                 atom->tag[i], e);
    if (type_ideal_gas[atom->type[i]] && e < 0.0)
      error->one(FLERR,
                 "Fix sph/riemann: atom {} of ideal gas '{}' has internal energy E = {} < 0 (from "
                 "set sph/e or the data file): its pressure (gamma - 1) rho E would be negative; "
                 "an ideal gas needs E >= 0",
                 atom->tag[i], pair->material_of_type(atom->type[i]).name, e);
  }
}

/* ----------------------------------------------------------------------
   a kernel of lower dimension d than the simulation (pair_style kernel 1d in
   2d or 3d, kernel 2d in 3d) models a d-dimensional problem: its particles
   must lie on one line (1d) or in one plane (2d) along the coordinate axes,
   within half a particle diameter.  Particles of a 2d or 3d lattice with such a
   kernel have the diameters D = m/rho or sqrt(m/rho) of masses per unit
   length or area that their spacing does not have (D = dx^3 for kernel 1d
   with m = rho dx^3): none has a neighbour, and the neighbour bins of such a
   small cutoff overflow before the setup could see it.  So this is checked
   here, in init, from the extents of the particles.
------------------------------------------------------------------------- */

void FixSPHRiemann::check_kernel_dimension()
{
  const int kdim = pair->kernel_dimension();
  const int dim = domain->dimension;
  if (kdim >= dim || atom->natoms < 2) return;
  double dmax = 0.0;
  for (int i = 0; i < atom->nlocal; i++) dmax = std::max(dmax, pair->particle_diameter(i));
  double lo_all[3], hi_all[3], dmax_all;
  pair->particle_extents(lo_all, hi_all);
  MPI_Allreduce(&dmax, &dmax_all, 1, MPI_DOUBLE, MPI_MAX, world);
  // at most kdim of the extents may exceed half a diameter (the line or plane
  // along coordinate axes)
  std::string spread;
  int nspread = 0;
  for (int k = 0; k < dim; k++)
    if (hi_all[k] - lo_all[k] > 0.5 * dmax_all) {
      nspread++;
      spread += fmt::format("{}{} = {:.6g} to {:.6g}", spread.empty() ? "" : ", ", "xyz"[k],
                            lo_all[k], hi_all[k]);
    }
  if (nspread > kdim)
    error->all(FLERR,
               "Fix sph/riemann: with kernel {}d in a {}d simulation the particles must lie {} "
               "(a {}d problem), but they spread over {}, more than half the largest diameter "
               "D = {} = {:.6g}: the particle spacing does not match the diameter of a {}d kernel "
               "(mass per unit {}); on a {}d lattice of spacing dx use kernel {}d with "
               "m = rho dx^{}",
               kdim, dim, kdim == 1 ? "on one line along x, y or z" : "in one coordinate plane",
               kdim, spread, kdim == 1 ? "m/rho" : "sqrt(m/rho)", dmax_all, kdim,
               kdim == 1 ? "cross-section" : "thickness", dim, dim, dim);
  // across a periodic direction the line or plane lies in, each particle meets its own
  // images: a box shorter there than the kernel support makes them neighbours, a lattice
  // of the dimension the kernel does not have
  const double support = RiemannSPH::kernel_support * pair->smoothing_factor() * dmax_all;
  for (int k = 0; k < dim; k++)
    if (hi_all[k] - lo_all[k] <= 0.5 * dmax_all && domain->periodicity[k] &&
        domain->prd[k] < support)
      error->all(FLERR,
                 "Fix sph/riemann: with kernel {}d the particles lie {}, but the box is "
                 "periodic along {} with length {:.6g}, less than the kernel support 2h = {:.6g}: "
                 "every particle would have its own periodic images as neighbours; make {} "
                 "non-periodic (boundary f) or the box longer than {:.6g} along it",
                 kdim, kdim == 1 ? "on a line" : "in a plane", "xyz"[k], domain -> prd[k], support,
                 "xyz"[k], support);
}

/* ----------------------------------------------------------------------
   at every setup: the particle diameters D = (m/rho)^(1/d) of the kernel
   dimension d must match the particle spacing.
   1. a particle much smaller than the distance to its nearest neighbour
      (D < r_min/100: its density is far too high for its mass, e.g. set
      sph/rho 1e300) would take the time step down with it;
   2. when no particle has a neighbour within the kernel support 2h, every
      particle flies freely: the diameters are those of a kernel of lower
      dimension than the lattice (kernel 1d or 2d on a 3d lattice, where
      m = rho dx^3), or the masses do not match the spacing.
   The pair's half list of the setup holds the pairs within its whole
   reach (2 eta growth D_max plus the skin, set_list_radii).
------------------------------------------------------------------------- */

void FixSPHRiemann::check_particle_spacing()
{
  static constexpr double SMALL_DIAMETER = 0.01;    // of the nearest-neighbour distance
  const NeighList *pairs = pair->list;
  const double eta = pair->smoothing_factor();
  double **x = atom->x;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  std::vector<double> rmin2(nlocal, BIG);    // squared distance to the nearest listed neighbour
  bigint supported_local = 0;                // pairs within the kernel support
  for (int ii = 0; ii < pairs->inum; ii++) {
    const int i = pairs->ilist[ii];
    const double di = pair->particle_diameter(i);
    for (int jj = 0; jj < pairs->numneigh[i]; jj++) {
      const int j = pairs->firstneigh[i][jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      rmin2[i] = std::min(rmin2[i], r2);
      if (j < nlocal) rmin2[j] = std::min(rmin2[j], r2);
      const double support =
          RiemannSPH::kernel_support * eta * 0.5 * (di + pair->particle_diameter(j));
      if (r2 < support * support) supported_local++;
    }
  }
  for (int i = 0; i < nlocal; i++) {
    const double di = pair->particle_diameter(i);
    if (rmin2[i] < BIG && di < SMALL_DIAMETER * std::sqrt(rmin2[i]))
      error->one(FLERR,
                 "Fix sph/riemann: atom {} has density {} and mass {}: its diameter D = {:.6g} "
                 "({}d kernel) is {:.3g} times smaller than the distance {:.6g} to its nearest "
                 "neighbour; the density does not match the particle spacing (D should be about "
                 "the spacing)",
                 tag[i], atom->rho[i], atom->rmass[i], di, pair->kernel_dimension(),
                 std::sqrt(rmin2[i]) / di, std::sqrt(rmin2[i]));
  }
  bigint supported_all = 0;
  MPI_Allreduce(&supported_local, &supported_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (supported_all == 0 && atom->natoms > 1) {
    // the first particle (lowest ID) as an example
    tagint first = MAXTAGINT;
    for (int i = 0; i < atom->nlocal; i++) first = std::min(first, tag[i]);
    tagint first_all = 0;
    MPI_Allreduce(&first, &first_all, 1, MPI_LMP_TAGINT, MPI_MIN, world);
    double example[3] = {0.0, 0.0, 0.0}, example_all[3];
    for (int i = 0; i < atom->nlocal; i++)
      if (tag[i] == first_all) {
        example[0] = atom->rmass[i];
        example[1] = atom->rho[i];
        example[2] = pair->particle_diameter(i);
      }
    MPI_Allreduce(example, example_all, 3, MPI_DOUBLE, MPI_MAX, world);
    const int kdim = pair->kernel_dimension();
    error->all(
        FLERR,
        "Fix sph/riemann: none of the {} particles has a neighbour within the kernel "
        "support 2h = 2 eta D (atom {}: m = {}, rho = {}, D = {} = {:.6g}): the masses do not "
        "match the particle spacing (kernel {}d needs m = rho dx^{} on a lattice of "
        "spacing dx)",
        atom->natoms, first_all, example_all[0], example_all[1],
        kdim == 1 ? "m/rho" : (kdim == 2 ? "sqrt(m/rho)" : "cbrt(m/rho)"), example_all[2], kdim,
        kdim);
  }
}

/* ----------------------------------------------------------------------
   keyword stress: the initial deviatoric stress of the group's particles
   from six atom-style variables (xx yy zz xy xz yz), at the first run
------------------------------------------------------------------------- */

void FixSPHRiemann::set_initial_stress()
{
  const int nlocal = atom->nlocal;
  std::vector<double> values(nlocal > 0 ? nlocal : 1);
  double **sdev = avec->sdev;
  for (int k = 0; k < 6; k++) {
    const int ivar = input->variable->find(stress_variables[k].c_str());
    if (ivar < 0)
      error->all(FLERR, "Fix sph/riemann: stress variable {} does not exist", stress_variables[k]);
    if (!input->variable->atomstyle(ivar))
      error->all(FLERR, "Fix sph/riemann: stress variable {} is not atom-style",
                 stress_variables[k]);
    input->variable->compute_atom(ivar, igroup, values.data(), 1, 0);
    for (int i = 0; i < nlocal; i++)
      if (atom->mask[i] & groupbit) sdev[i][k] = values[i];
  }
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const auto &mat = pair->material_of_type(atom->type[i]);
    const double trace = sdev[i][0] + sdev[i][1] + sdev[i][2];
    const double scale = std::fabs(sdev[i][0]) + std::fabs(sdev[i][1]) + std::fabs(sdev[i][2]) +
        std::fabs(sdev[i][3]) + std::fabs(sdev[i][4]) + std::fabs(sdev[i][5]);
    if (std::fabs(trace) > 1e-12 * scale)
      error->one(FLERR, "Fix sph/riemann: initial stress of atom {} is not deviatoric (trace {})",
                 atom->tag[i], trace);
    if (!mat.has_strength() && scale > 0.0)
      error->one(FLERR,
                 "Fix sph/riemann: atom {} of material '{}' (no shear modulus) cannot carry a "
                 "deviatoric stress",
                 atom->tag[i], mat.name);
  }
}
