/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   fix sph/riemann.  The rates (f, drho, desph, fsph) come from pair
   sph/riemann.  Schemes:

   euler (default, the paper's Appendix B):
     U^{n+1} = U^n + dt F^n / m                                  (B.11)
     E^{n+1} = E^n + dt dE/dt^n                                   (B.11)
     rho^{n+1} = rho^n (2 + eps dt) / (2 - eps dt),
                 eps = (1/rho) drho/dt of (14)                     (B.12)*
     r^{n+1} = r^n + dt (U^n + U^{n+1}) / 2                       (B.16)
   * (B.12) as printed has the inverse factor with eps of (B.13); that
     lowers the density under compression.  Since (14) and (B.13) give
     eps = (1/rho) drho/dt > 0 under compression, the consistent update of
     d ln rho / dt = eps is the one above (see doc/theory.md).

   kdk: kick-drift-kick on (U, E, rho, S) with predicted values of U, E,
     rho, S at the end of the step used in the force call (second order);
     each half kick of S is (B.11) with the rotation (B.14) and the return
     (A.9)-(A.10) over half the step.

   Energy: the pair's dE/dt uses the velocity at the force call; the
   default 'energy conservative' replaces it by the mean velocity of the
   kick, so kinetic plus internal energy of a closed system is conserved
   to round-off.  The two differ by O(dt^2) per step, the order of the
   scheme's own truncation error.

   Time step (B.17): dt = min_i beta D_i / sqrt(C_i^2 + (4 D_i eps_i)^2),
   and with heat conduction also (41): dt = min_i beta_heat rho_i Cv_i h_i^2 / lambda_i.
------------------------------------------------------------------------- */

#include "fix_sph_riemann.h"

#include "atom.h"
#include "atom_vec_sph_riemann.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "output.h"
#include "pair.h"
#include "pair_sph_riemann.h"
#include "update.h"
#include "variable.h"

#include "core/heat_exchange.h"
#include "core/kernel.h"
#include "core/strength.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr double BIG = 1.0e300;
// largest stable beta_heat by kernel dimension: 1/2 is the limit of explicit Euler for the
// 1D three-point heat equation that (40) and (46) become for one material with h = D
// (doc/theory.md), measured on the paper's Fig. 5 tests: stable at 0.5, unstable at 0.6; with
// the 2D and 3D kernels a particle has more neighbours and the limit is lower: aluminium |
// brass boxes (test_heat.py) are stable at 0.35 (2D) and 0.3 (3D), unstable at 0.4 and 0.35,
// for both (40) and (46)
static constexpr double BETA_HEAT_LIMIT[4] = {0.0, 0.5, 0.35, 0.3};
// defaults: the paper's 0.15 for (40) and 0.35 for (46) where they are stable, below the
// limit where the paper's 0.35 is not
static constexpr double BETA_HEAT_CONTACT_DEFAULT[4] = {0.0, 0.35, 0.3, 0.25};
static constexpr double BETA_HEAT_CLEARY_DEFAULT = 0.15;

/* ----------------------------------------------------------------------
   fix ID group sph/riemann [scheme euler|kdk] [beta B] [beta_heat B] [adapt yes|no]
                            [from_temperature yes|no] [stress v_xx v_yy v_zz v_xy v_xz v_yz]
                            [energy conservative|paper] [dtmax DT] [tstop T]
------------------------------------------------------------------------- */

FixSPHRiemann::FixSPHRiemann(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), scheme(KDK), scheme_given(0), kdk_storage(0), beta(0.0), beta_heat(0.0),
    beta_heat_given(0), from_temperature(0), energy_set_from_temperature(0), adapt(1),
    energy_paper(0), dtmax(0.0), tstop(0.0), have_prediction(0), stored(nullptr), pair(nullptr),
    avec(nullptr), negative_energy_warned(0), spacing_list(nullptr), stress_set(0)
{
  avec = AtomVecSPHRiemann::instance(lmp);
  if (!avec) error->all(FLERR, "Fix sph/riemann requires atom_style sph/riemann");

  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/riemann " + key, error);
    const std::string value = arg[iarg + 1];
    if (key == "scheme") {
      scheme_given = 1;
      if (value == "euler")
        scheme = EULER;
      else if (value == "kdk")
        scheme = KDK;
      else
        error->all(FLERR, "Fix sph/riemann: scheme must be euler or kdk, not '{}'", value);
    } else if (key == "beta") {
      beta = utils::numeric(FLERR, value, false, lmp);
      if (!(beta > 0.0 && beta <= 1.0))
        error->all(FLERR, "Fix sph/riemann: beta must be in (0, 1], not {}", value);
    } else if (key == "beta_heat") {
      beta_heat = utils::numeric(FLERR, value, false, lmp);
      if (!(beta_heat > 0.0 && beta_heat <= 1.0))
        error->all(FLERR, "Fix sph/riemann: beta_heat must be in (0, 1], not {}", value);
    } else if (key == "stress") {
      if (iarg + 7 > narg) utils::missing_cmd_args(FLERR, "fix sph/riemann stress", error);
      stress_variables.clear();
      for (int k = 1; k <= 6; k++) {
        const std::string name = arg[iarg + k];
        if (!utils::strmatch(name, "^v_"))
          error->all(FLERR,
                     "Fix sph/riemann: stress takes six atom-style variables v_NAME, not '{}'",
                     name);
        stress_variables.push_back(name.substr(2));
      }
      iarg += 5;    // seven words in all
    } else if (key == "from_temperature") {
      from_temperature = utils::logical(FLERR, value, false, lmp);
    } else if (key == "adapt") {
      adapt = utils::logical(FLERR, value, false, lmp);
    } else if (key == "energy") {
      if (value == "conservative")
        energy_paper = 0;
      else if (value == "paper")
        energy_paper = 1;
      else
        error->all(FLERR, "Fix sph/riemann: energy must be conservative or paper, not '{}'", value);
    } else if (key == "tstop") {
      tstop = utils::numeric(FLERR, value, false, lmp);
      if (!(tstop > 0.0)) error->all(FLERR, "Fix sph/riemann: tstop must be > 0, not {}", value);
    } else if (key == "dtmax") {
      dtmax = utils::numeric(FLERR, value, false, lmp);
      if (!(dtmax > 0.0)) error->all(FLERR, "Fix sph/riemann: dtmax must be > 0, not {}", value);
    } else {
      error->all(FLERR, "Fix sph/riemann: unknown keyword '{}'", key);
    }
    iarg += 2;
  }

  beta_given = beta > 0.0;
  beta_heat_given = beta_heat > 0.0;
  time_integrate = 1;
  dynamic_group_allow = 0;
  scalar_flag = 1;    // the stable time step of (B.17)
  global_freq = 1;
  extscalar = 0;
  restart_global = 1;

  // only kdk keeps per-atom state between the two halves of a step; without a scheme
  // keyword the scheme follows the pair's method in init() (kdk for method muscl, the
  // paper's euler for method paper), so the storage exists from the start (restarts)
  if (scheme == KDK) allocate_kdk_storage();
}

void FixSPHRiemann::allocate_kdk_storage()
{
  if (kdk_storage) return;
  kdk_storage = 1;
  restart_peratom = 1;
  FixSPHRiemann::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

void FixSPHRiemann::free_kdk_storage()
{
  if (!kdk_storage) return;
  kdk_storage = 0;
  restart_peratom = 0;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(stored);
}

/* ---------------------------------------------------------------------- */

FixSPHRiemann::~FixSPHRiemann()
{
  free_kdk_storage();
}

/* ---------------------------------------------------------------------- */

int FixSPHRiemann::setmask()
{
  // final_integrate does nothing for euler; the scheme may be resolved only in init()
  return INITIAL_INTEGRATE | POST_INTEGRATE | PRE_FORCE | END_OF_STEP | FINAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixSPHRiemann::init()
{
  pair = dynamic_cast<PairSPHRiemann *>(force->pair_match("^sph/riemann", 0));
  if (!pair) error->all(FLERR, "Fix sph/riemann requires pair_style sph/riemann");

  // default scheme: kick-drift-kick (second order) for the pair's method muscl, whose
  // limited reconstruction needs a second-order integrator to stay non-oscillatory; the
  // paper's euler (B.11)-(B.16) for method paper
  if (!scheme_given) {
    scheme = pair->method_in_use() == PairSPHRiemann::METHOD_MUSCL ? KDK : EULER;
    if (scheme == EULER) free_kdk_storage();
  }
  if (scheme == KDK && !kdk_storage) allocate_kdk_storage();

  // what the fix cannot do: minimisation (no potential energy; Minimize calls
  // no integrating fix, so the atoms would stay put or be lost) and rRESPA
  // (Respa calls initial_integrate_respa, which this fix does not have)
  if (update->whichflag == 2)
    error->all(FLERR,
               "Fix sph/riemann {}: minimize is not supported (pair sph/riemann has no potential "
               "energy to minimise); use run, or unfix {} before minimize",
               id, id);
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR,
               "Fix sph/riemann {}: run_style {} is not supported (rRESPA would not integrate the "
               "particles); use run_style verlet",
               id, update->integrate_style);

  // one fix sets the global time step and integrates: a second one (whatever
  // its group) would override the step of the first
  for (const auto &other : modify->get_fix_by_style("^sph/riemann$"))
    if (other != this)
      error->all(FLERR,
                 "Fix sph/riemann: fixes {} and {} are both sph/riemann; use one fix "
                 "sph/riemann (it integrates the particles and sets the one global time step)",
                 id, other->id);
  // fix move cannot follow a changing time step (it errors in reset_dt): say what to do
  if (adapt)
    for (const auto &other : modify->get_fix_by_style("^move"))
      error->all(FLERR,
                 "Fix sph/riemann {} sets the time step by (B.17) every step, which fix {} ({}) "
                 "cannot follow; use fix sph/riemann ... adapt no with a timestep command (below "
                 "the stable step (B.17) that f_{} reports)",
                 id, other->id, other->style, id);
  if (adapt)
    for (const auto &other : modify->get_fix_by_style("^dt/reset"))
      error->all(FLERR,
                 "Fix sph/riemann {} sets the time step by (B.17) every step, and fix {} ({}) "
                 "would override it; remove fix {} or use fix sph/riemann ... adapt no",
                 id, other->id, other->style, other->id);

  type_ideal_gas.assign(atom->ntypes + 1, 0);
  for (int itype = 1; itype <= atom->ntypes; itype++)
    type_ideal_gas[itype] =
        pair->mechanics() && pair->material_of_type(itype).eos == RiemannSPH::EosKind::IDEAL_GAS;

  check_kernel_dimension();
  // the particle-spacing check of the setup (check_particle_spacing)
  neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);

  // default Courant factor: the paper's 0.8 is stable for the euler scheme
  // with the 1D kernel; with 2D/3D kernels and for kdk the measured limit is
  // lower (doc/fix_sph_riemann.md, doc/validation.md)
  if (!beta_given) {
    const int kdim = pair->kernel_dimension() ? pair->kernel_dimension() : domain->dimension;
    if (scheme == KDK)
      beta = 0.3;
    else
      beta = (kdim == 1) ? 0.8 : 0.3;
  }
  if (!force->newton_pair && comm->me == 0)
    error->warning(FLERR,
                   "Fix sph/riemann: with newton off the pair rates are computed twice "
                   "across processor boundaries; newton on is faster and conserves momentum "
                   "to round-off");

  // thermal Courant factor of (41): the stability limits measured in
  // doc/validation.md (section 7) for the Fig. 5 tests
  if (pair->heat_model() != PairSPHRiemann::HEAT_NONE) {
    const bool cleary = pair->heat_model() == PairSPHRiemann::HEAT_CLEARY;
    const int hdim = pair->kernel_dimension() ? pair->kernel_dimension() : domain->dimension;
    const double limit = BETA_HEAT_LIMIT[hdim];
    if (!beta_heat_given)
      beta_heat = cleary ? BETA_HEAT_CLEARY_DEFAULT : BETA_HEAT_CONTACT_DEFAULT[hdim];
    if (beta_heat > limit && comm->me == 0)
      error->warning(
          FLERR,
          "Fix sph/riemann: beta_heat {} is above the measured stability limit {} of heat "
          "{} with the {}d kernel; expect the temperatures to oscillate and blow up",
          beta_heat, limit, cleary ? "cleary" : "contact", hdim);
    for (int itype = 1; itype <= atom->ntypes; itype++)
      if (!pair->material_of_type(itype).has_thermal())
        error->all(FLERR, "Fix sph/riemann: atom type {} has no thermal properties", itype);
  }
  if (from_temperature)
    for (int itype = 1; itype <= atom->ntypes; itype++)
      if (!(pair->material_of_type(itype).heat_capacity > 0.0))
        error->all(FLERR,
                   "Fix sph/riemann: from_temperature needs cv of every material; atom type {} is "
                   "material '{}' without it",
                   itype, pair->material_of_type(itype).name);
}

void FixSPHRiemann::init_list(int /*id*/, NeighList *ptr)
{
  spacing_list = ptr;
}

/* ----------------------------------------------------------------------
   before the setup force call: make the velocity (and for kdk the density
   and energy) seen by the pair those of the uninterrupted run
------------------------------------------------------------------------- */

void FixSPHRiemann::setup_pre_force(int /*vflag*/)
{
  if (!stress_variables.empty() && !stress_set) {
    set_initial_stress();
    stress_set = 1;
  }
  if (from_temperature && !energy_set_from_temperature) {
    // E = Cv T for every particle (also those outside the group: held temperatures)
    for (int i = 0; i < atom->nlocal; i++)
      atom->esph[i] = pair->material_of_type(atom->type[i]).heat_capacity * atom->temperature[i];
    energy_set_from_temperature = 1;
  }
  check_initial_state();
  check_particle_spacing();
  negative_energy_warned = 0;
  if (pair->heat_model() != PairSPHRiemann::HEAT_NONE)
    for (int i = 0; i < atom->nlocal; i++) update_temperature(i);
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **v = atom->v;
  double **vest = atom->vest;
  if (scheme == EULER || !have_prediction) {
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit)
        for (int k = 0; k < 3; k++) vest[i][k] = v[i][k];
  }
  if (scheme == KDK && have_prediction) swap_stored();    // predicted rho, E into the atoms
  velocities_of_other_fixes();
  comm->forward_comm();
}

/* ---------------------------------------------------------------------- */

void FixSPHRiemann::setup(int /*vflag*/)
{
  if (scheme == KDK) {
    if (have_prediction)
      swap_stored();    // actual rho, E back; prediction kept
    else {
      const int nlocal = atom->nlocal;
      for (int i = 0; i < nlocal; i++) {
        stored[i][0] = atom->rho[i];
        stored[i][1] = atom->esph[i];
        for (int k = 0; k < 6; k++) stored[i][2 + k] = avec->sdev[i][k];
      }
      have_prediction = 1;
    }
  }
  if (adapt) stable_timestep_set();
}

/* ---------------------------------------------------------------------- */

void FixSPHRiemann::swap_stored()
{
  for (int i = 0; i < atom->nlocal; i++) swap_stored(i);
}

// the atom's state and the stored one exchanged (a summed density is not integrated)
void FixSPHRiemann::swap_stored(int i)
{
  if (!pair->density_summation()) std::swap(atom->rho[i], stored[i][0]);
  std::swap(atom->esph[i], stored[i][1]);
  if (pair->strength())
    for (int k = 0; k < 6; k++) std::swap(avec->sdev[i][k], stored[i][2 + k]);
}

/* ----------------------------------------------------------------------
   one kick of length dt for the atoms of the group:
   U += dt F/m; E += dt dE/dt; rho *= (2 + eps dt)/(2 - eps dt)
------------------------------------------------------------------------- */

void FixSPHRiemann::kick(int i, double dt)
{
  double **v = atom->v;
  double **f = atom->f;
  double **vest = atom->vest;
  double **fsph = avec->fsph;
  const double m = atom->rmass[i];
  const double dtm = dt / m;
  double work_correction = 0.0;    // fsph . (vest - mean velocity) / m
  for (int k = 0; k < 3; k++) {
    const double vold = v[i][k];
    v[i][k] += dtm * f[i][k];
    work_correction += fsph[i][k] * (vest[i][k] - 0.5 * (vold + v[i][k]));
  }
  double de = atom->desph[i];
  if (!energy_paper) de += work_correction / m;
  atom->esph[i] += dt * de;
  if (pair->density_summation()) return;    // the pair sums rho at every force call
  const double eps_dt = atom->drho[i] / atom->rho[i] * dt;
  atom->rho[i] *= (2.0 + eps_dt) / (2.0 - eps_dt);
}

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
               pair->heat_model() == PairSPHRiemann::HEAT_NONE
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
  double lo[3] = {BIG, BIG, BIG}, hi[3] = {-BIG, -BIG, -BIG}, dmax = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int k = 0; k < 3; k++) {
      lo[k] = std::min(lo[k], atom->x[i][k]);
      hi[k] = std::max(hi[k], atom->x[i][k]);
    }
    dmax = std::max(dmax, pair->particle_diameter(i));
  }
  double lo_all[3], hi_all[3], dmax_all;
  MPI_Allreduce(lo, lo_all, 3, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(hi, hi_all, 3, MPI_DOUBLE, MPI_MAX, world);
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
   The occasional full list holds the pairs within the pair's cutoff
   (2 eta growth D_max) plus the skin.
------------------------------------------------------------------------- */

void FixSPHRiemann::check_particle_spacing()
{
  static constexpr double SMALL_DIAMETER = 0.01;    // of the nearest-neighbour distance
  neighbor->build_one(spacing_list);
  const double eta = pair->smoothing_factor();
  double **x = atom->x;
  const tagint *tag = atom->tag;
  const int inum = spacing_list->inum;
  const int *ilist = spacing_list->ilist;
  const int *numneigh = spacing_list->numneigh;
  int **firstneigh = spacing_list->firstneigh;
  bigint supported_local = 0;    // particles with a neighbour within the kernel support
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double di = pair->particle_diameter(i);
    double rmin2 = BIG;
    bool supported = false;
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = firstneigh[i][jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      rmin2 = std::min(rmin2, r2);
      const double support =
          RiemannSPH::kernel_support * eta * 0.5 * (di + pair->particle_diameter(j));
      if (r2 < support * support) supported = true;
    }
    if (supported) supported_local++;
    if (rmin2 < BIG && di < SMALL_DIAMETER * std::sqrt(rmin2))
      error->one(FLERR,
                 "Fix sph/riemann: atom {} has density {} and mass {}: its diameter D = {:.6g} "
                 "({}d kernel) is {:.3g} times smaller than the distance {:.6g} to its nearest "
                 "neighbour; the density does not match the particle spacing (D should be about "
                 "the spacing)",
                 tag[i], atom->rho[i], atom->rmass[i], di, pair->kernel_dimension(),
                 std::sqrt(rmin2) / di, std::sqrt(rmin2));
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

/* ---------------------------------------------------------------------- */

void FixSPHRiemann::update_temperature(int i)
{
  if (!(atom->esph[i] >= 0.0))
    error->one(FLERR,
               "Fix sph/riemann: atom {} has a negative temperature ({} J/kg) at step {}: the heat "
               "conduction is unstable (lower beta_heat, now {})",
               atom->tag[i], atom->esph[i], update->ntimestep, beta_heat);
  atom->temperature[i] = atom->esph[i] / pair->material_of_type(atom->type[i]).heat_capacity;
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

/* ----------------------------------------------------------------------
   deviatoric stress of a solid: (B.11) with the rate (A.4), the rotation
   correction (B.14) with (A.8), the Wilkins return (A.9)-(A.10)
------------------------------------------------------------------------- */

void FixSPHRiemann::update_stress(int i, double dt)
{
  const auto &mat = pair->material_of_type(atom->type[i]);
  if (!mat.has_strength()) return;
  double *s = avec->sdev[i];
  const double *ds = pair->stress_rate(i);
  const double *w = ds + 6;
  RiemannSPH::add_voigt(s, dt, RiemannSPH::from_voigt(ds));    // (B.11)
  RiemannSPH::SymTensor stress =
      RiemannSPH::rotate_deviator(RiemannSPH::from_voigt(s), {w[0], w[1], w[2]}, dt);
  if (mat.yield_stress > 0.0) stress = RiemannSPH::von_mises_return(stress, mat.yield_stress);
  RiemannSPH::to_voigt(stress, s);
}

void FixSPHRiemann::initial_integrate(int /*vflag*/)
{
  const bool strength = pair->strength();
  const bool heat_on = pair->heat_model() != PairSPHRiemann::HEAT_NONE;
  const bool transport = pair->transport();
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **vest = atom->vest;
  const double dt = update->dt;

  if (scheme == EULER) {
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      double vold[3] = {v[i][0], v[i][1], v[i][2]};
      double shift[3] = {0.0, 0.0, 0.0};
      if (transport) pair->transport_correction(i, shift);
      kick(i, dt);
      if (strength) update_stress(i, dt);
      check_state(i);
      if (heat_on) update_temperature(i);
      for (int k = 0; k < 3; k++) {
        x[i][k] += dt * (0.5 * (vold[k] + v[i][k]) + shift[k]);    // (B.16)
        vest[i][k] = v[i][k];
      }
    }
  } else {
    const double dth = 0.5 * dt;
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      double shift[3] = {0.0, 0.0, 0.0};
      if (transport) pair->transport_correction(i, shift);
      kick(i, dth);    // half kick: U, E, rho (and S) at n+1/2
      if (strength) update_stress(i, dth);
      check_state(i);
      if (heat_on) update_temperature(i);
      const double dtm = dth / atom->rmass[i];
      for (int k = 0; k < 3; k++) {
        x[i][k] += dt * (v[i][k] + shift[k]);
        vest[i][k] = v[i][k] + dtm * f[i][k];    // predicted U^{n+1}
      }
      // keep the half-step values, predict E and rho at n+1 for the force call
      stored[i][0] = atom->rho[i];
      stored[i][1] = atom->esph[i];
      atom->esph[i] += dth * atom->desph[i];
      if (strength) {
        for (int k = 0; k < 6; k++) stored[i][2 + k] = avec->sdev[i][k];
        update_stress(i, dth);
      }
      if (pair->density_summation()) continue;    // the force call sums rho at the new positions
      const double eps_dt = atom->drho[i] / atom->rho[i] * dth;
      atom->rho[i] *= (2.0 + eps_dt) / (2.0 - eps_dt);
    }
  }
}

/* ----------------------------------------------------------------------
   particles outside the group (held, or moved by fix move, nve, rigid ...)
   enter the pair sums with the velocity their own fix gave them this step:
   after every fix's initial_integrate, before the ghosts are communicated
------------------------------------------------------------------------- */

void FixSPHRiemann::post_integrate()
{
  velocities_of_other_fixes();
}

void FixSPHRiemann::velocities_of_other_fixes()
{
  const int *mask = atom->mask;
  double **v = atom->v;
  double **vest = atom->vest;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(mask[i] & groupbit))
      for (int k = 0; k < 3; k++) vest[i][k] = v[i][k];
}

/* ---------------------------------------------------------------------- */

void FixSPHRiemann::final_integrate()
{
  if (scheme != KDK) return;
  const bool heat_on = pair->heat_model() != PairSPHRiemann::HEAT_NONE;
  const bool strength = pair->strength();
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const double dth = 0.5 * update->dt;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    // back to the half-step state, keeping the prediction for restarts
    // (a summed density is that of the new positions already)
    swap_stored(i);
    kick(i, dth);
    if (strength) update_stress(i, dth);
    check_state(i);
    if (heat_on) update_temperature(i);
  }
}

/* ---------------------------------------------------------------------- */

void FixSPHRiemann::end_of_step()
{
  if (adapt) stable_timestep_set();
}

/* ----------------------------------------------------------------------
   (B.17) over the atoms of the group
------------------------------------------------------------------------- */

double FixSPHRiemann::stable_timestep()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double dtmin = BIG;
  const bool mechanics = pair->mechanics();
  const bool heat_on = pair->heat_model() != PairSPHRiemann::HEAT_NONE;
  const double eta = pair->smoothing_factor();
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double d = pair->particle_diameter(i);
    if (mechanics) {
      const double c = pair->sound_speed(i);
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
  double dtall;
  MPI_Allreduce(&dtmin, &dtall, 1, MPI_DOUBLE, MPI_MIN, world);
  return dtall;
}

void FixSPHRiemann::stable_timestep_set()
{
  double dt = stable_timestep();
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

/* ---------------------------------------------------------------------- */

void FixSPHRiemann::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    double list[2] = {static_cast<double>(scheme), static_cast<double>(have_prediction)};
    int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2, fp);
  }
}

void FixSPHRiemann::restart(char *buf)
{
  auto list = reinterpret_cast<double *>(buf);
  const int saved_scheme = static_cast<int>(list[0]);
  have_prediction = (saved_scheme == scheme) ? static_cast<int>(list[1]) : 0;
}

/* ---------------------------------------------------------------------- */

double FixSPHRiemann::memory_usage()
{
  return kdk_storage ? double(STORED_COLUMNS) * atom->nmax * sizeof(double) : 0.0;
}

void FixSPHRiemann::grow_arrays(int nmax)
{
  memory->grow(stored, nmax, STORED_COLUMNS, "fix_sph_riemann:stored");
}

void FixSPHRiemann::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < STORED_COLUMNS; k++) stored[j][k] = stored[i][k];
}

int FixSPHRiemann::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < STORED_COLUMNS; k++) buf[k] = stored[i][k];
  return STORED_COLUMNS;
}

int FixSPHRiemann::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < STORED_COLUMNS; k++) stored[nlocal][k] = buf[k];
  return STORED_COLUMNS;
}

int FixSPHRiemann::pack_restart(int i, double *buf)
{
  buf[0] = STORED_COLUMNS + 1;    // number of values including this count
  for (int k = 0; k < STORED_COLUMNS; k++) buf[1 + k] = stored[i][k];
  return STORED_COLUMNS + 1;
}

void FixSPHRiemann::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < STORED_COLUMNS; k++) stored[nlocal][k] = extra[nlocal][m++];
}

int FixSPHRiemann::size_restart(int /*nlocal*/)
{
  return STORED_COLUMNS + 1;
}

int FixSPHRiemann::maxsize_restart()
{
  return STORED_COLUMNS + 1;
}
