/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann: for every neighbour pair the acoustic solution
   of the discontinuity breakup at the contact point, eqs. (10)-(11), is
   used in the continuity, momentum and energy equations (14)-(16) instead
   of pair means.  Kernel (47), smoothing length (48)/(B.2).
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "atom_vec_sph_riemann.h"
#include "core/artificial_stress.h"
#include "core/gas_pair_terms.h"
#include "core/heat_exchange.h"
#include "core/kernel.h"
#include "core/kernel_sampling.h"
#include "core/material_file.h"
#include "core/neighbour_reach.h"
#include "core/reconstruction.h"
#include "core/riemann_exact.h"
#include "core/strength.h"
#include "sph_riemann_particle_states.h"
#include "sph_riemann_per_atom.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_store_atom.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>

using namespace LAMMPS_NS;
using namespace RiemannSPH;

// method muscl: density sums per force call (each with the diameters of the last)
static constexpr int DENSITY_PASSES = 2;
static constexpr int DENSITY_SETUP_PASSES = 50;
// spacing sparsest: the internal fix STORE/ATOM that keeps each particle's kernel factor
static const char *const FACTOR_STORE_ID = AtomVecSPHRiemann::kernel_factor_store_id;

/* ---------------------------------------------------------------------- */

PairSPHRiemann::PairSPHRiemann(LAMMPS *lmp) :
    Pair(lmp), fluid_gravity(nullptr), comm_payload(CommPayload::VISCOUS_PRESSURE),
    gradient_columns(6), cut_global(0.0), nmax(0),
    states(std::make_unique<SPHRiemannParticleStates>(lmp)), strain_rate(nullptr),
    stress_rates(nullptr), transport_sums(nullptr), tensile_stress(nullptr), gradients(nullptr),
    entropy_store(nullptr), integrated_groupbit(0), entropy_states(nullptr),
    entropy_factor(nullptr), entropy_rate(nullptr), factor_store(nullptr), kernel_factors(nullptr),
    sampling_sums(nullptr), sampling_columns_allocated(0), density_sums(nullptr),
    wall_sums(nullptr), list_state(nullptr)
{
  set_defaults();
  strength_on = 0;
  // the largest payloads: the gradient pass (GRADIENT_COLUMNS) both ways; the others carry
  // 1 (solver mean), 6 (deviatoric stress), 9 (stress and rotation rates), 4 (transport)
  comm_forward = GRADIENT_COLUMNS;
  comm_reverse = GRADIENT_COLUMNS;
  restartinfo = 0;    // like eam: pair_style and pair_coeff are given again after read_restart
  single_enable = 0;
  one_coeff = 1;
  manybody_flag = 0;
}

/* ---------------------------------------------------------------------- */

PairSPHRiemann::~PairSPHRiemann()
{
  memory->destroy(strain_rate);
  memory->destroy(stress_rates);
  memory->destroy(transport_sums);
  memory->destroy(tensile_stress);
  memory->destroy(gradients);
  memory->destroy(density_sums);
  memory->destroy(wall_sums);
  memory->destroy(list_state);
  memory->destroy(entropy_states);
  memory->destroy(entropy_factor);
  memory->destroy(entropy_rate);
  memory->destroy(kernel_factors);
  memory->destroy(sampling_sums);
  if (entropy_store && modify->get_fix_by_id(entropy_store_id))
    modify->delete_fix(entropy_store_id);
  if (factor_store && modify->get_fix_by_id(FACTOR_STORE_ID)) modify->delete_fix(FACTOR_STORE_ID);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHRiemann::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
}

/* ---------------------------------------------------------------------- */

void PairSPHRiemann::init_style()
{
  if (!AtomVecSPHRiemann::instance(lmp))
    error->all(FLERR, "Pair style sph/riemann requires atom_style sph/riemann");
  if (modify->get_fix_by_style("^sph/riemann").empty())
    error->all(FLERR, "Pair style sph/riemann requires fix sph/riemann to integrate the particles");

  if (kernel_dim == 0) kernel_dim = domain->dimension;
  if (kernel_dim > domain->dimension)
    error->all(FLERR, "Pair style sph/riemann: kernel {}d in a {}d simulation", kernel_dim,
               domain->dimension);

  // a size-based list (radius: core/neighbour_reach.h): each pair is listed by its own
  // particles' supports, set_list_radii() before every build
  if (!atom->radius_flag)
    error->all(FLERR, "Pair style sph/riemann needs per-atom radii (atom_style sph/riemann)");
  neighbor->add_request(this, NeighConst::REQ_SIZE);

  strength_on = 0;
  for (int itype = 1; itype <= atom->ntypes; itype++)
    if (material_of_type(itype).has_strength()) strength_on = 1;
  resolve_method();
  resolve_walls();
  // volume entropy: the entropy function of each particle, its rate and the density its
  // weights were taken at live with the atom (exchange, restart) in an internal fix
  // STORE/ATOM; A = 0: not set yet (prepare_volume_weights sets it)
  entropy_store = nullptr;
  if (volume_entropy) {
    entropy_store_id = AtomVecSPHRiemann::entropy_store_id;
    entropy_store = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(entropy_store_id));
    if (!entropy_store)
      entropy_store = dynamic_cast<FixStoreAtom *>(
          modify->add_fix(entropy_store_id + " all STORE/ATOM 3 0 0 1"));
    take_data_entropies();
    integrated_groupbit = 0;
    for (const auto *fix : modify->get_fix_by_style("^sph/riemann"))
      integrated_groupbit |= fix->groupbit;
  }
  // spacing sparsest: each particle's kernel factor lives with the atom (exchange, restart)
  // in an internal fix STORE/ATOM; 0: not set (a = 1)
  factor_store = nullptr;
  if (kernel_sampling_on) {
    factor_store = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(FACTOR_STORE_ID));
    if (!factor_store)
      factor_store = dynamic_cast<FixStoreAtom *>(
          modify->add_fix(std::string(FACTOR_STORE_ID) + " all STORE/ATOM 1 0 0 1"));
    take_data_kernel_factors();
  }

  type_gamma.assign(atom->ntypes + 1, 0.0);
  type_cv.assign(atom->ntypes + 1, 0.0);
  type_shear.assign(atom->ntypes + 1, 0.0);
  type_lambda.assign(atom->ntypes + 1, 0.0);
  type_shock_a.assign(atom->ntypes + 1, 0.0);
  type_shock_b.assign(atom->ntypes + 1, 0.0);
  type_pressure_floor.assign(atom->ntypes + 1, -std::numeric_limits<double>::infinity());
  for (int itype = 1; itype <= atom->ntypes; itype++) {
    const Material &mat = material_of_type(itype);
    // W(w) of core/riemann_two_shock.h: the exact Rankine-Hugoniot speed of an ideal gas,
    // Us = Ca + Sa Up of Mie-Gruneisen, acoustic otherwise; a gas holds no tension
    if (mat.eos == EosKind::IDEAL_GAS) {
      type_shock_a[itype] = type_shock_b[itype] = 0.25 * (mat.gamma + 1.0);
      type_pressure_floor[itype] = 0.0;
    } else if (mat.eos == EosKind::MIE_GRUNEISEN) {
      type_shock_a[itype] = mat.hugoniot_s;
    }
    if (heat != HeatModel::NONE && !mat.has_thermal())
      error->all(FLERR,
                 "Pair style sph/riemann: heat {} needs cv and lambda of every material; atom type "
                 "{} is material '{}' without them (add 'cv VALUE lambda VALUE' in {})",
                 heat == HeatModel::CLEARY ? "cleary" : "contact", itype, mat.name, materials_file);
    if (mechanics_on && mat.eos == EosKind::NONE)
      error->all(FLERR,
                 "Pair style sph/riemann: material '{}' (atom type {}) has no equation of state; "
                 "it can only be used with mechanics no",
                 mat.name, itype);
    type_cv[itype] = mat.heat_capacity;
    type_shear[itype] = mat.shear_modulus;
    type_lambda[itype] = mat.conductivity;
    // dissipation limited leaves a gas's rarefactions and contacts undamped: its shock tubes
    // oscillate
    if (dissipation_limited && mat.eos == EosKind::IDEAL_GAS)
      error->all(FLERR,
                 "Pair style sph/riemann: dissipation limited is the low-dissipation contact of "
                 "weakly compressible liquids (Zhang, Hu & Adams 2017); atom type {} is the ideal "
                 "gas '{}', whose shock tubes it leaves oscillating",
                 itype, mat.name);
    if (solver == EXACT && mat.eos != EosKind::IDEAL_GAS)
      error->all(FLERR,
                 "Pair style sph/riemann: solver exact needs ideal_gas materials; atom type {} is "
                 "material '{}'",
                 itype, mat.name);
    type_gamma[itype] = mat.gamma;
  }

  if (strength_on && ((solver != ACOUSTIC) || !mechanics_on))
    error->all(FLERR,
               "Pair style sph/riemann: materials with strength (G) need solver acoustic "
               "and mechanics yes");
  // dissipation limited: the low-dissipation contact of weakly compressible liquids
  // (doc/pair_sph_riemann.md; the material loop above refuses ideal gases)
  if (dissipation_limited &&
      (method != METHOD_PAPER || !mechanics_on || solver != ACOUSTIC || strength_on))
    error->all(FLERR,
               "Pair style sph/riemann: dissipation limited applies to method paper's contacts "
               "with solver acoustic in fluids (no shear modulus) with mechanics yes (method "
               "muscl's reconstruction already takes the dissipation of smooth flows away)");
  if (!STRENGTH_AND_HEAT_COMPILED && (strength_on || heat != HeatModel::NONE || !mechanics_on))
    error->all(FLERR,
               "Pair style sph/riemann: this build has the strength/heat paths compiled out "
               "(RIEMANN_SPH_PHYSICS=gas); {} needs a build with RIEMANN_SPH_PHYSICS=full",
               strength_on ? "a material with strength (G)" : "heat conduction");

  if (gradient_correction && method == METHOD_PAPER && (!mechanics_on || strength_on))
    error->all(FLERR,
               "Pair style sph/riemann: correction gradient is implemented for fluids (no shear "
               "modulus) with mechanics yes");

  if (transport_contact) {
    if (!mechanics_on || solver == MEAN || strength_on || continuity_mean)
      error->all(FLERR,
                 "Pair style sph/riemann: transport contact needs solver acoustic or exact, "
                 "continuity contact and fluids (no shear modulus), with mechanics yes");
  }

  if (plane_stress_on) {
    if (domain->dimension != 2 || kernel_dim != 2)
      error->all(FLERR, "Pair style sph/riemann: plane stress needs a 2d simulation and kernel");
    for (int itype = 1; itype <= atom->ntypes; itype++)
      if (!material_of_type(itype).has_strength())
        error->all(FLERR,
                   "Pair style sph/riemann: plane stress needs a shear modulus G of every "
                   "material (a thin fluid sheet carries no in-plane pressure); atom type {} is "
                   "material '{}'",
                   itype, material_of_type(itype).name);
  }

  SPHRiemannParticleStates::Model model;
  model.type_material.resize(atom->ntypes + 1);
  for (int itype = 1; itype <= atom->ntypes; itype++)
    model.type_material[itype] = material_of_type(itype);
  model.kernel_dim = kernel_dim;
  model.strength = strength_on;
  model.plane_stress = plane_stress_on;
  model.heat = heat != HeatModel::NONE;
  states->configure(model);

  // free slip (55) per pair of atom types: the default for different materials,
  // then the interface/pair choices by material name
  const int ntypes = atom->ntypes;
  type_pair_slip.assign((ntypes + 1) * (ntypes + 1), 0);
  for (int itype = 1; itype <= ntypes; itype++)
    for (int jtype = 1; jtype <= ntypes; jtype++)
      type_pair_slip[itype * (ntypes + 1) + jtype] =
          interface_slip && type_material[itype] != type_material[jtype];
  for (const auto &choice : interface_pairs) {
    const int ma = find_material(materials, choice.first.first);
    const int mb = find_material(materials, choice.first.second);
    for (const auto &name : {choice.first.first, choice.first.second})
      if (find_material(materials, name) < 0)
        error->all(FLERR,
                   "Pair style sph/riemann: interface/pair names material '{}', which is "
                   "not in {}",
                   name, materials_file);
    for (int itype = 1; itype <= ntypes; itype++)
      for (int jtype = 1; jtype <= ntypes; jtype++)
        if ((type_material[itype] == ma && type_material[jtype] == mb) ||
            (type_material[itype] == mb && type_material[jtype] == ma))
          type_pair_slip[itype * (ntypes + 1) + jtype] = choice.second;
  }

  // the neighbour cutoff follows from the largest particle: 2 h <= 2 D_max,
  // with room for the largest particle to grow by 'growth' during the run
  double dmax_local = 0.0;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->rmass[i] > 0.0) || !std::isfinite(atom->rmass[i]))
      error->one(FLERR, "Pair style sph/riemann: atom {} has mass {}; set a positive mass",
                 atom->tag[i], atom->rmass[i]);
    if (!(atom->rho[i] > 0.0) || !std::isfinite(atom->rho[i]))
      error->one(FLERR, "Pair style sph/riemann: atom {} has density {}; set a positive density",
                 atom->tag[i], atom->rho[i]);
    dmax_local = std::max(dmax_local, kernel_diameter(i));
  }
  double dmax = 0.0;
  MPI_Allreduce(&dmax_local, &dmax, 1, MPI_DOUBLE, MPI_MAX, world);
  if (!(dmax > 0.0)) error->all(FLERR, "Pair style sph/riemann: no particles to size the cutoff");
  // growth: as given, else 1.25 (the room the reach leaves before it is enlarged; a larger one
  // costs every particle bins and ghosts, a smaller one more enlargements)
  growth = growth_choice > 0.0 ? growth_choice : 1.25;
  // at a simulation's start a summed density's setup may still grow a particle at a free
  // surface or corner up to setup_list_factor (2) in diameter (core/neighbour_reach.h): room
  // for that until the first step's build (fix sph/riemann sizes it then)
  const double room = density_summation() && setup_at_start() ? std::max(growth, setup_list_factor)
                                                              : growth;
  cut_global = 2.0 * half_support(smoothing, room * dmax);    // two such particles' supports
  choose_skin(dmax);
  // a line or plane of particles: a fixed box across it no narrower than twice the reach
  // (pair_sph_riemann_list.cpp), before the run's setup bins it
  if (kernel_dim < domain->dimension) widen_box_across(dmax, cut_global + neighbor->skin);
}

/* ----------------------------------------------------------------------
   LAMMPS's default skin is a fixed length per unit style (0.001 m in SI),
   unrelated to the particle size: while the user has not chosen one with
   the neighbor command (the skin is still that default), use 0.3 D_max.
   The skin never affects results (neigh_modify check yes), only speed.
------------------------------------------------------------------------- */

void PairSPHRiemann::choose_skin(double dmax)
{
  static const std::map<std::string, double> unit_default_skin = {
      {"lj", 0.3},  {"real", 2.0},     {"metal", 2.0}, {"si", 0.001},
      {"cgs", 0.1}, {"electron", 2.0}, {"micro", 0.1}, {"nano", 0.1}};
  const auto it = unit_default_skin.find(update->unit_style);
  if (it == unit_default_skin.end() || neighbor->skin != it->second) return;
  const double skin = 0.3 * dmax;
  if (skin == neighbor->skin) return;
  neighbor->skin = skin;
  if (comm->me == 0)
    utils::logmesg(
        lmp,
        "Pair sph/riemann: neighbor skin set to {:.6g} (0.3 particle diameters) in place "
        "of the {} units default {}; the neighbor command overrides this\n",
        skin, update->unit_style, it->second);
}

/* ---------------------------------------------------------------------- */

double PairSPHRiemann::init_one(int i, int j)
{
  if (setflag[i][j] == 0 && setflag[j][i] == 0)
    error->all(FLERR, "Pair style sph/riemann: pair_coeff not set for atom types {} {}", i, j);
  return cut_global;
}

/* ---------------------------------------------------------------------- */

double PairSPHRiemann::particle_diameter(int i) const
{
  return states->diameter_of(i);
}

// spacing sparsest: a of owned particle i from the store (0: not set yet, 1), of a ghost
// from the last force call's forward communication
double PairSPHRiemann::kernel_factor_of(int i) const
{
  if (!kernel_sampling_on) return 1.0;
  if (i < atom->nlocal) {
    const double a = factor_store ? factor_store->vstore[i] : 0.0;
    return a > 0.0 ? a : 1.0;
  }
  return kernel_factors[i];
}

// transport contact: the kernel-weighted mean of the contact-velocity corrections
// U*^R - (U_i^R + U_j^R)/2 along the pair axes of owned particle i (zero without neighbours)
void PairSPHRiemann::transport_correction(int i, double *correction) const
{
  const double *sum = transport_sums[i];
  for (int k = 0; k < 3; k++) correction[k] = sum[3] > 0.0 ? sum[k] / sum[3] : 0.0;
}

// the pressure of (22): the EOS, or S^zz where plane stress holds sigma^zz = 0
double PairSPHRiemann::particle_pressure(int i) const
{
  if (plane_stress_on) return AtomVecSPHRiemann::instance(lmp)->sdev[i][2];
  return eos_state(material_of_type(atom->type[i]), atom->rho[i], atom->esph[i]).pressure;
}

/* ----------------------------------------------------------------------
   pressure, impedance and diameter of all owned and ghost particles
------------------------------------------------------------------------- */

void PairSPHRiemann::compute_particle_states(int nall)
{
  states->update_eos(nall, "Pair style sph/riemann");
  if (!tensile_stress) return;
  // method muscl solids: the artificial stress against the tensile instability, of the
  // owned particles (a principal-stress decomposition each) and copied to their ghosts
  const double *pressure = states->pressure;
  const double *rho = atom->rho;
  const double *const *sdev = AtomVecSPHRiemann::instance(lmp)->sdev;
  for (int i = 0; i < atom->nlocal; i++)
    to_voigt(artificial_stress(pressure[i], from_voigt(sdev[i]), rho[i], artificial_stress_epsilon),
             tensile_stress[i]);
  comm_payload = CommPayload::TENSILE_STRESS;
  comm->forward_comm(this, 6);
}

template <int DIM> void PairSPHRiemann::compute_diameters(int nall)
{
  states->update_diameters<DIM>(nall);
  if (kernel_sampling_on)    // the kernel's diameter: a D (core/kernel_sampling.h)
    for (int i = 0; i < nall; i++) states->diameter[i] *= kernel_factors[i];
  // within a step each kernel is held to the reach of its list (past it the list could miss
  // pairs); at a setup the list has the room of setup_list_factor, and a particle past it
  // stops the run below: the density given is far off
  if (!update->setupflag) hold_listed_reach(nall);
  const double *diameter = states->diameter;
  const double dlimit = diameter_limit();
  for (int i = 0; i < nall; i++) {
    if (diameter[i] > dlimit)
      error->one(FLERR,
                 "Pair style sph/riemann: atom {} has diameter {} at step {}, more than the {} the "
                 "neighbour cutoff has room for (growth {}): {}; raise pair_style growth{}",
                 atom->tag[i], diameter[i], update->ntimestep, dlimit, growth,
                 update->setupflag
                     ? "the setup's density sums grew it by more than the room they have"
                     : "it grew faster within one step than its density rate foretold",
                 update->setupflag ? "" : " or lower the Courant factor");
  }
  if (!update->setupflag) return;
  const double *radius = atom->radius;
  for (int i = 0; i < atom->nlocal; i++) {
    const double moved = moved_since_build(i);
    const double reach = half_support(smoothing, diameter[i]);
    if (list_outgrown(reach, radius[i], list_slack(neighbor->skin, moved)))
      error->one(FLERR,
                 "Pair style sph/riemann: atom {} reaches {} at step {}, more than the {} it was "
                 "listed with at the last neighbour list build and the slack {} the skin leaves "
                 "it: the density sums of the setup grew its diameter by more than {}x (the "
                 "density given is far above the one its spacing gives)",
                 atom->tag[i], reach, update->ntimestep, radius[i],
                 std::max(0.0, list_slack(neighbor->skin, moved)), setup_list_factor);
  }
}

/* ----------------------------------------------------------------------
   per-atom work arrays of owned and ghost particles; a scene allocates only
   those of the physics it uses (the strain rate of solver mean, the
   temperature of heat, the transverse impedance and the stress rates of
   strength)
------------------------------------------------------------------------- */

void PairSPHRiemann::grow_per_atom_arrays()
{
  using RiemannSPHPerAtom::keep;
  const bool grow = atom->nmax > nmax;
  if (grow) nmax = atom->nmax;
  states->grow();
  keep(memory, strain_rate, mechanics_on && solver == MEAN, grow, nmax, "pair:strain_rate");
  keep(memory, stress_rates, STRESS_RATE_COLUMNS, strength_on, grow, nmax, "pair:stress_rates");
  keep(memory, transport_sums, 4, transport_contact, grow, nmax, "pair:transport_sums");
  keep(memory, tensile_stress, 6, artificial_stress_on(), grow, nmax, "pair:tensile_stress");
  // the correction matrix alone (6) or with the gradients of the reconstruction
  const int columns = gradient_fields() ? GRADIENT_COLUMNS : 6;
  if (columns != gradient_columns) memory->destroy(gradients);
  keep(memory, gradients, columns, gradient_correction || gradient_fields(), grow, nmax,
       "pair:gradients");
  gradient_columns = columns;
  keep(memory, density_sums, density_summation(), grow, nmax, "pair:density_sums");
  keep(memory, wall_sums, WALL_COLUMNS, fluid_walls(), grow, nmax, "pair:wall_sums");
  keep(memory, list_state, LIST_STATE_COLUMNS, true, grow, nmax, "pair:list_state");
  keep(memory, entropy_states, 2, volume_entropy, grow, nmax, "pair:entropy_states");
  keep(memory, entropy_factor, volume_entropy, grow, nmax, "pair:entropy_factor");
  keep(memory, entropy_rate, volume_entropy, grow, nmax, "pair:entropy_rate");
  keep(memory, kernel_factors, kernel_sampling_on, grow, nmax, "pair:kernel_factors");
  // rows of the kernel's dimensions: a new kernel dimension (pair_style again) reallocates them
  if (sampling_sums && sampling_row_columns() != sampling_columns_allocated)
    memory->destroy(sampling_sums);
  keep(memory, sampling_sums, sampling_row_columns(), kernel_sampling_on, grow, nmax,
       "pair:sampling_sums");
  sampling_columns_allocated = sampling_row_columns();
}

double PairSPHRiemann::memory_usage()
{
  double columns = (strain_rate ? 1 : 0) + (stress_rates ? STRESS_RATE_COLUMNS : 0) +
      (transport_sums ? 4 : 0) + (tensile_stress ? 6 : 0) + (gradients ? gradient_columns : 0) +
      (density_sums ? 1 : 0) + (wall_sums ? WALL_COLUMNS : 0) + LIST_STATE_COLUMNS +
      (entropy_states ? 4 : 0) + (kernel_factors ? 1 + sampling_row_columns() : 0);
  return Pair::memory_usage() + columns * nmax * sizeof(double) + states->memory_usage() +
      supported_pairs.capacity() * sizeof(SupportedPair) +
      supported_begin.capacity() * sizeof(int) + weighted.capacity() * sizeof(WeightedParticle);
}

/* ---------------------------------------------------------------------- */

void PairSPHRiemann::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  grow_per_atom_arrays();
  start_list_state();
  const int nall = atom->nlocal + atom->nghost;
  if (strength_on) memset(&stress_rates[0][0], 0, sizeof(double) * STRESS_RATE_COLUMNS * nall);
  if (transport_contact) memset(&transport_sums[0][0], 0, sizeof(double) * 4 * nall);
  if (strength_on) {    // ghosts need their deviatoric stress (and, in plane stress, P = S^zz)
    comm_payload = CommPayload::DEVIATORIC_STRESS;
    comm->forward_comm(this, 6);
  }
  const bool viscous =
      mechanics_on && solver == MEAN && (viscosity_quadratic > 0.0 || viscosity_linear > 0.0);
  switch (kernel_dim) {
    case 1:
      compute_passes<1>(nall, viscous);
      break;
    case 2:
      compute_passes<2>(nall, viscous);
      break;
    default:
      compute_passes<3>(nall, viscous);
      break;
  }

  if (strength_on && force->newton_pair) {    // stress and rotation rates of ghosts to owners
    comm_payload = CommPayload::DEVIATORIC_STRESS;
    comm->reverse_comm(this, 9);
  }
  if (transport_contact && force->newton_pair) {    // transport sums of ghosts to owners
    comm_payload = CommPayload::TRANSPORT_SUMS;
    comm->reverse_comm(this, 4);
  }
  if (plane_stress_on) apply_plane_stress();
  finish_list_state();
  if (vflag_fdotr) virial_fdotr_compute();
}

bool PairSPHRiemann::in_plane() const
{
  return kernel_dim == 2 && domain->dimension == 2;
}

/* ----------------------------------------------------------------------
   the neighbour passes of one force call in their order: the diameters,
   the summed density (method muscl), the particle states (pressure,
   impedance) of that density, the wall pressures, the correction matrices and gradients,
   the viscous pressure of solver mean, the pair loop
------------------------------------------------------------------------- */

template <int DIM> void PairSPHRiemann::compute_passes(int nall, bool viscous)
{
  const bool planar = in_plane();
  if (kernel_sampling_on) share_kernel_factors(nall);
  compute_diameters<DIM>(nall);
  if (density_summation()) {
    // the density sums with the diameters of the last density, twice: once more with the
    // diameters they give, since a shock compresses the gas by more than the kernel's
    // lag within a step (measured on Noh, doc/validation.md)
    // at the setup of a simulation's start (timestep 0) the sums are iterated to their
    // fixed point (the density that the diameters it gives reproduce), so that a lattice
    // at rest starts in equilibrium; a run that continues one (timestep > 0: after an
    // earlier run or read_restart) keeps the densities summed at its last step, those of
    // these positions, so that run N then run M continues run N + M (chunked runs size
    // the neighbour reach anew without perturbing the flow)
    int passes = DENSITY_PASSES;
    if (update->setupflag) passes = setup_at_start() ? DENSITY_SETUP_PASSES : 0;
    if (volume_entropy) prepare_volume_weights(nall);
    for (int pass = 0; pass < passes; pass++) {
      // spacing sparsest: the sums of the step's last pass give the next step's factors
      const bool sampled = kernel_sampling_on && !update->setupflag && pass == passes - 1;
      double change;
      if (volume_entropy)
        change = planar ? sum_density<DIM, DIM == 2, true>(sampled)
                        : sum_density<DIM, false, true>(sampled);
      else
        change = planar ? sum_density<DIM, DIM == 2, false>(sampled)
                        : sum_density<DIM, false, false>(sampled);
      compute_diameters<DIM>(nall);
      if (update->setupflag && change <= 1.0e-15) break;
    }
    if (volume_entropy) prepare_entropy_rates(nall);
    if constexpr (DIM > 1)
      if (kernel_sampling_on && passes > 0 && !update->setupflag) update_kernel_factors<DIM>();
  }
  compute_particle_states(nall);    // pressure, impedance (and T) of the density in use
  if (fluid_walls()) extrapolate_wall_pressures<DIM>();
  if (gradient_fields() && solid_muscl())
    planar ? compute_gradients<DIM, true, DIM == 2, true>()
           : compute_gradients<DIM, true, false, true>();
  else if (gradient_fields())
    planar ? compute_gradients<DIM, true, DIM == 2>() : compute_gradients<DIM, true, false>();
  else if (gradient_correction)
    planar ? compute_gradients<DIM, false, DIM == 2>() : compute_gradients<DIM, false, false>();
  if (viscous) add_artificial_viscosity<DIM>();
  eval_dispatch<DIM>();
  if (volume_entropy) keep_entropy_rates();
}

/* ----------------------------------------------------------------------
   plane stress: the 2D loop gave the plane-strain deviatoric rate; add the
   thinning of the plate that keeps sigma^zz = 0 (core/strength.h)
------------------------------------------------------------------------- */

void PairSPHRiemann::apply_plane_stress()
{
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    double *dsdev = stress_rates[i];
    const Material &mat = material_of_type(atom->type[i]);
    const double c = eos_state(mat, atom->rho[i], atom->esph[i]).sound_speed;
    const SymTensor rate =
        plane_stress_rate(from_voigt(dsdev), atom->rho[i] * c * c, mat.shear_modulus);
    to_voigt(rate, dsdev);
  }
}
