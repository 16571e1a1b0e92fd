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

   Time step (B.17): dt = min_i beta D_i / sqrt(C_i^2 + (4 D_i eps_i)^2), with a
   solid particle's C_i of method muscl times sqrt(lambda_max(L_i)) (free faces and
   corners, core/correction_stiffness.h), and with heat conduction also (41):
   dt = min_i beta_heat rho_i Cv_i h_i^2 / lambda_i
   (fix_sph_riemann_timestep.cpp; the checks of the input in fix_sph_riemann_checks.cpp, the
   per-atom state of kdk in fix_sph_riemann_storage.cpp).
------------------------------------------------------------------------- */

#include "fix_sph_riemann.h"

#include "atom.h"
#include "atom_vec_sph_riemann.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "pair_sph_riemann.h"
#include "sph_riemann_keywords.h"
#include "update.h"
#include "variable.h"

#include "core/courant_limit.h"
#include "core/heat_exchange.h"
#include "core/kernel.h"
#include "core/strength.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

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
// euler with the 1D kernel: the paper's 0.8, or this fraction of the von Neumann limit
// (core/courant_limit.h: gamma / 2 for an ideal gas) where that is lower
static constexpr double BETA_EULER_1D = 0.8;
static constexpr double BETA_LIMIT_MARGIN = 0.85;
// kdk for method muscl in scenes of ideal gases, by kernel dimension: this margin of the
// smallest limit of the von Neumann analysis of the linearised scheme on lattices at rest
// (tools/courant_limit.py, doc/theory.md section 17: 0.372 on a line, 0.530 on the square
// lattice, 0.643 on the simple cubic one with kernel (47) at 1.3, over gamma 1.1-3), rounded
// down to 0.05; 3D keeps 0.5 with the Wendland C2 kernel at 1.4 that is now its default (its
// lowest limit 0.652: 0.77 of it)
static constexpr double BETA_KDK_GAS[4] = {0.3, 0.3, 0.45, 0.5};
// kdk for method muscl in scenes of solids (every material with a shear modulus), with each
// solid particle's sound speed times sqrt(lambda_max(L_i)) in (B.17) (core/correction_stiffness.h:
// a free face, edge or corner is stiffer than the bulk): 0.85 of the lowest limit measured on
// free bodies at rest (doc/theory.md section 17: 0.85-0.9 at the faces of a 3D bar, 0.9-0.95 at
// the rim of a 2D disc; the periodic lattices' 0.973 and 1.085), rounded down to 0.05; with the
// 1D kernel not analysed: 0.3, without the factor
static constexpr double BETA_KDK_SOLID[4] = {0.3, 0.3, 0.75, 0.7};
// every other scene: the measured limits of doc/validation.md section 5
static constexpr double BETA_DEFAULT = 0.3;

static const char *const FIX = "Fix sph/riemann";
// beta and beta_heat: Courant factors in (0, 1]
static const RiemannSPHKeywords::Bounds COURANT_FACTOR =
    RiemannSPHKeywords::between(0.0, false, 1.0, true);

/* ----------------------------------------------------------------------
   fix ID group sph/riemann [scheme euler|kdk] [beta B] [beta_heat B] [adapt yes|no]
                            [from_temperature yes|no] [stress v_xx v_yy v_zz v_xy v_xz v_yz]
                            [energy conservative|paper] [dtmax DT] [tstop T]
------------------------------------------------------------------------- */

FixSPHRiemann::FixSPHRiemann(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), scheme(KDK), scheme_given(0), kdk_storage(0), beta(0.0), beta_heat(0.0),
    beta_heat_given(0), from_temperature(0), energy_set_from_temperature(0), adapt(1),
    energy_paper(0), dtmax(0.0), tstop(0.0), have_prediction(0), stored(nullptr), pair(nullptr),
    avec(nullptr), negative_energy_warned(0), stress_set(0)
{
  avec = AtomVecSPHRiemann::instance(lmp);
  if (!avec) error->all(FLERR, "Fix sph/riemann requires atom_style sph/riemann");
  // a particle about to outgrow its radius in the size-based list forces a rebuild
  force_reneighbor = 1;
  next_reneighbor = -1;
  reach_wanted = 0.0;

  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/riemann " + key, error);
    const std::string value = arg[iarg + 1];
    if (key == "scheme") {
      scheme_given = 1;
      scheme = RiemannSPHKeywords::choice(lmp, FIX, key, value, {"euler", "kdk"});    // enum Scheme
    } else if (key == "beta") {
      beta = RiemannSPHKeywords::number(lmp, FIX, key, value, COURANT_FACTOR);
    } else if (key == "beta_heat") {
      beta_heat = RiemannSPHKeywords::number(lmp, FIX, key, value, COURANT_FACTOR);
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
      energy_paper = RiemannSPHKeywords::choice(lmp, FIX, key, value, {"conservative", "paper"});
    } else if (key == "tstop") {
      tstop = RiemannSPHKeywords::number(lmp, FIX, key, value, RiemannSPHKeywords::positive());
    } else if (key == "dtmax") {
      dtmax = RiemannSPHKeywords::number(lmp, FIX, key, value, RiemannSPHKeywords::positive());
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

/* ---------------------------------------------------------------------- */

FixSPHRiemann::~FixSPHRiemann()
{
  free_kdk_storage();
}

/* ---------------------------------------------------------------------- */

int FixSPHRiemann::setmask()
{
  // final_integrate does nothing for euler; the scheme may be resolved only in init()
  return INITIAL_INTEGRATE | POST_INTEGRATE | PRE_EXCHANGE | PRE_FORCE | END_OF_STEP |
      FINAL_INTEGRATE;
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

  // a free face, edge or corner of a solid is stiffer than its bulk (core/correction_stiffness.h)
  const int kdim = pair->kernel_dimension() ? pair->kernel_dimension() : domain->dimension;
  const bool corrected = pair->solid_muscl() && pair->mechanics() && kdim >= 2;
  type_corrected_solid.assign(atom->ntypes + 1, 0);
  for (int itype = 1; itype <= atom->ntypes; itype++)
    type_corrected_solid[itype] = corrected && pair->material_of_type(itype).has_strength();

  // default Courant factor: for the euler scheme with the 1D kernel the paper's 0.8, or
  // below the von Neumann limit gamma / 2 of an ideal gas at rest where that is lower
  // (core/courant_limit.h: 0.8 is unstable for gamma < 1.6); for kdk that of the analysis of
  // the linearised scheme for gases (tools/courant_limit.py), with 2D/3D kernels otherwise the
  // measured limit (doc/fix_sph_riemann.md, doc/validation.md section 5)
  if (!beta_given) {
    bool all_ideal_gases = true, all_solids = true;
    for (int itype = 1; itype <= atom->ntypes; itype++) {
      all_ideal_gases = all_ideal_gases && type_ideal_gas[itype];
      all_solids = all_solids && pair->material_of_type(itype).has_strength();
    }
    const bool muscl = pair->method_in_use() == PairSPHRiemann::METHOD_MUSCL;
    if (scheme == KDK) {
      beta = BETA_DEFAULT;
      if (muscl && all_ideal_gases) beta = BETA_KDK_GAS[kdim];
      if (muscl && all_solids && pair->mechanics()) beta = BETA_KDK_SOLID[kdim];
    } else if (kdim == 1) {
      beta = BETA_EULER_1D;
      for (int itype = 1; itype <= atom->ntypes; itype++)
        if (type_ideal_gas[itype])
          beta = std::min(
              beta,
              BETA_LIMIT_MARGIN *
                  RiemannSPH::paper_euler_courant_limit_1d(pair->material_of_type(itype).gamma));
    } else {
      beta = BETA_DEFAULT;
    }
  }
  if (!force->newton_pair && comm->me == 0)
    error->warning(FLERR,
                   "Fix sph/riemann: with newton off the pair rates are computed twice "
                   "across processor boundaries; newton on is faster and conserves momentum "
                   "to round-off");

  // thermal Courant factor of (41): the stability limits measured in
  // doc/validation.md (section 7) for the Fig. 5 tests
  if (pair->heat_model() != RiemannSPH::HeatModel::NONE) {
    const bool cleary = pair->heat_model() == RiemannSPH::HeatModel::CLEARY;
    const double limit = BETA_HEAT_LIMIT[kdim];
    if (!beta_heat_given)
      beta_heat = cleary ? BETA_HEAT_CLEARY_DEFAULT : BETA_HEAT_CONTACT_DEFAULT[kdim];
    if (beta_heat > limit && comm->me == 0)
      error->warning(
          FLERR,
          "Fix sph/riemann: beta_heat {} is above the measured stability limit {} of heat "
          "{} with the {}d kernel; expect the temperatures to oscillate and blow up",
          beta_heat, limit, cleary ? "cleary" : "contact", kdim);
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
  if (pair->heat_model() != RiemannSPH::HeatModel::NONE)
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
  // the setup's list had room for the setup's density sums (setup_pre_exchange): from the
  // first step on, each particle is listed by its own support and the allowance
  if (pair->setup_at_start()) next_reneighbor = update->ntimestep + 1;
  if (scheme == KDK) {
    if (have_prediction)
      swap_stored();    // actual rho, E back; prediction kept
    else {
      for (int i = 0; i < atom->nlocal; i++) store_state(i);
      have_prediction = 1;
    }
  }
  if (adapt) stable_timestep_set();
  // a simulation's start with a summed density: the pair's cutoff had room for the setup's
  // density sums; at the first step's build it is sized for the grown particles and the room
  // of its growth
  if (pair->setup_at_start() && pair->density_summation()) {
    const double local = pair->setup_reach_diameter(update->dt);
    MPI_Allreduce(&local, &reach_wanted, 1, MPI_DOUBLE, MPI_MAX, world);
  }
}

// the atom's state and the stored one exchanged (a summed density is not integrated)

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
  const bool heat_on = pair->heat_model() != RiemannSPH::HeatModel::NONE;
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
      // keep the half-step values, predict E, S and rho at n+1 for the force call
      store_state(i);
      atom->esph[i] += dth * atom->desph[i];
      if (strength) update_stress(i, dth);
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
  const bool heat_on = pair->heat_model() != RiemannSPH::HeatModel::NONE;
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

/* ----------------------------------------------------------------------
   before each neighbour list build: the radii the size-based list of the
   pair is built with (core/neighbour_reach.h); at setup with room for the
   setup's density sums
------------------------------------------------------------------------- */

void FixSPHRiemann::setup_pre_exchange()
{
  reach_wanted = 0.0;            // a run's setup sizes the pair's cutoff from the particles (init)
  pair->set_list_radii(true);    // init() found the pair
}

void FixSPHRiemann::pre_exchange()
{
  if (reach_wanted > 0.0 && next_reneighbor == update->ntimestep) pair->resize_reach(reach_wanted);
  reach_wanted = 0.0;
  pair->set_list_radii(false);
}
