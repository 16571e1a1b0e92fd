/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann: for every neighbour pair the acoustic solution
   of the discontinuity breakup at the contact point, eqs. (10)-(11), is
   used in the continuity, momentum and energy equations (14)-(16) instead
   of pair means.  Kernel (47), smoothing length (48)/(B.2).
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "atom_vec_sph_riemann.h"
#include "core/gas_pair_terms.h"
#include "core/heat_exchange.h"
#include "core/kernel.h"
#include "core/material_file.h"
#include "core/riemann_exact.h"
#include "core/strength.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <map>

using namespace LAMMPS_NS;
using namespace RiemannSPH;

// cmake -D RIEMANN_SPH_PHYSICS=gas defines RIEMANN_SPH_GAS_ONLY: the pair loop is then
// compiled for gas dynamics only, without the strength (ELASTIC) and heat specialisations
// (tools/bench measures what the full build costs a gas scene against it)
#ifdef RIEMANN_SPH_GAS_ONLY
static constexpr bool STRENGTH_AND_HEAT_COMPILED = false;
#else
static constexpr bool STRENGTH_AND_HEAT_COMPILED = true;
#endif

/* ---------------------------------------------------------------------- */

PairSPHRiemann::PairSPHRiemann(LAMMPS *lmp) :
    Pair(lmp), kernel_dim(0), growth(1.25), smoothing(1.0), continuity_factor(2.0),
    continuity_mean(0), solver(ACOUSTIC), viscosity_quadratic(20.0), viscosity_linear(0.5),
    heat(HEAT_NONE), mechanics_on(1), strength_on(0), interface_slip(0), plane_stress_on(0),
    transport_contact(0), gradient_correction(0), comm_phase(0), cut_global(0.0), nmax(0),
    pressure(nullptr), impedance(nullptr), diameter(nullptr), strain_rate(nullptr),
    temperature_local(nullptr), impedance_t(nullptr), stress_rates(nullptr),
    transport_sums(nullptr), correction(nullptr)
{
  comm_forward = 6;    // viscous pressure of solver mean (1) or deviatoric stress (6)
  comm_reverse = 9;    // strain rate of solver mean (1) or stress and rotation rates (9)
  restartinfo = 0;     // like eam: pair_style and pair_coeff are given again after read_restart
  single_enable = 0;
  one_coeff = 1;
  manybody_flag = 0;
}

/* ---------------------------------------------------------------------- */

PairSPHRiemann::~PairSPHRiemann()
{
  memory->destroy(pressure);
  memory->destroy(impedance);
  memory->destroy(diameter);
  memory->destroy(strain_rate);
  memory->destroy(temperature_local);
  memory->destroy(impedance_t);
  memory->destroy(stress_rates);
  memory->destroy(transport_sums);
  memory->destroy(correction);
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

/* ----------------------------------------------------------------------
   index of a keyword's value among its choices; otherwise an error that
   names the keyword, the value and the choices
------------------------------------------------------------------------- */

static int keyword_choice(Error *error, const std::string &key, const std::string &value,
                          const std::vector<std::string> &choices)
{
  for (std::size_t k = 0; k < choices.size(); k++)
    if (value == choices[k]) return static_cast<int>(k);
  std::string list;
  for (std::size_t k = 0; k < choices.size(); k++)
    list += (k == 0 ? "" : (k + 1 == choices.size() ? " or " : ", ")) + choices[k];
  error->all(FLERR, "Pair style sph/riemann: {} must be {}, not '{}'", key, list, value);
  return -1;
}

/* ----------------------------------------------------------------------
   pair_style sph/riemann [kernel 1d|2d|3d] [solver acoustic|exact|mean]
                          [viscosity A B] [growth G] [smoothing ETA]
                          [heat none|cleary|contact] [mechanics yes|no]
                          [interface bonded|slip]
                          [interface/pair MAT_A MAT_B bonded|slip] ...
                          [plane strain|stress]
                          [continuity contact|mean] [continuity_factor C]
------------------------------------------------------------------------- */

void PairSPHRiemann::settings(int narg, char **arg)
{
  kernel_dim = 0;
  growth = 1.25;
  continuity_factor = 2.0;
  continuity_mean = 0;
  smoothing = 1.0;
  solver = ACOUSTIC;
  viscosity_quadratic = 20.0;
  viscosity_linear = 0.5;
  heat = HEAT_NONE;
  mechanics_on = 1;
  interface_slip = 0;
  interface_pairs.clear();
  plane_stress_on = 0;
  transport_contact = 0;
  gradient_correction = 0;
  bool viscosity_given = false;
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/riemann " + key, error);
    const std::string value = arg[iarg + 1];
    if (key == "kernel") {
      kernel_dim = 1 + keyword_choice(error, key, value, {"1d", "2d", "3d"});
    } else if (key == "solver") {
      // the order of the choices is that of enum Solver
      solver = keyword_choice(error, key, value, {"acoustic", "exact", "mean"});
    } else if (key == "viscosity") {
      if (iarg + 3 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/riemann viscosity", error);
      viscosity_given = true;
      viscosity_quadratic = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      viscosity_linear = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(viscosity_quadratic >= 0.0) || !(viscosity_linear >= 0.0))
        error->all(FLERR, "Pair style sph/riemann: viscosity coefficients must be >= 0, not {} {}",
                   arg[iarg + 1], arg[iarg + 2]);
      iarg += 1;    // three words in all
    } else if (key == "heat") {
      heat = keyword_choice(error, key, value, {"none", "cleary", "contact"});    // enum Heat
    } else if (key == "interface") {
      interface_slip = keyword_choice(error, key, value, {"bonded", "slip"});
    } else if (key == "interface/pair") {
      if (iarg + 4 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/riemann interface/pair", error);
      const std::string a = arg[iarg + 1], b = arg[iarg + 2];
      if (a == b)
        error->all(FLERR,
                   "Pair style sph/riemann: interface/pair {} {}: a material is always bonded to "
                   "itself (give the second body its own material name)",
                   a, b);
      interface_pairs.push_back(
          {{a, b}, keyword_choice(error, key, arg[iarg + 3], {"bonded", "slip"})});
      iarg += 2;    // four words in all
    } else if (key == "correction") {
      gradient_correction = keyword_choice(error, key, value, {"none", "gradient"});
    } else if (key == "transport") {
      transport_contact = keyword_choice(error, key, value, {"particle", "contact"});
    } else if (key == "plane") {
      plane_stress_on = keyword_choice(error, key, value, {"strain", "stress"});
    } else if (key == "mechanics") {
      mechanics_on = utils::logical(FLERR, value, false, lmp);
    } else if (key == "growth") {
      growth = utils::numeric(FLERR, value, false, lmp);
      if (!(growth >= 1.0))
        error->all(FLERR, "Pair style sph/riemann: growth must be >= 1, not {}", value);
    } else if (key == "smoothing") {
      smoothing = utils::numeric(FLERR, value, false, lmp);
      if (!(smoothing >= 0.5 && smoothing <= 3.0))
        error->all(FLERR, "Pair style sph/riemann: smoothing must be in [0.5, 3], not {}", value);
    } else if (key == "continuity") {
      continuity_mean = keyword_choice(error, key, value, {"contact", "mean"});
    } else if (key == "continuity_factor") {
      continuity_factor = utils::numeric(FLERR, value, false, lmp);
      if (!(continuity_factor > 0.0))
        error->all(FLERR, "Pair style sph/riemann: continuity factor must be > 0, not {}", value);
    } else {
      error->all(FLERR, "Pair style sph/riemann: unknown keyword '{}'", key);
    }
    iarg += 2;
  }
  if (!mechanics_on && heat == HEAT_NONE)
    error->all(FLERR,
               "Pair style sph/riemann: mechanics no leaves nothing to compute without a "
               "heat model (heat cleary or heat contact)");
  if (solver == MEAN && smoothing <= 1.0 && comm->me == 0)
    error->warning(FLERR,
                   "Pair style sph/riemann: solver mean with smoothing {}: standard SPH needs "
                   "smoothing > 1 (with h <= D its pressure gradient and viscosity cannot damp "
                   "particle-scale noise; doc/validation.md section 6); use e.g. smoothing 1.5",
                   smoothing);
  if (viscosity_given && solver != MEAN)
    error->all(FLERR,
               "Pair style sph/riemann: viscosity applies to solver mean only (the contact "
               "solvers need no artificial viscosity)");
}

/* ----------------------------------------------------------------------
   pair_coeff * * FILE material_1 ... material_ntypes
------------------------------------------------------------------------- */

void PairSPHRiemann::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  const int ntypes = atom->ntypes;
  if (narg != 3 + ntypes)
    error->all(FLERR,
               "Pair coeff sph/riemann: expected '* * FILE' and {} material names (one per atom "
               "type), got {} arguments",
               ntypes, narg);
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "Pair coeff sph/riemann: the first two arguments must be '* *'");

  read_materials(arg[2]);

  type_material.assign(ntypes + 1, -1);
  for (int itype = 1; itype <= ntypes; itype++) {
    const int m = find_material(materials, arg[2 + itype]);
    if (m < 0) {
      std::string known;
      for (const auto &mat : materials) known += " " + mat.name;
      error->all(FLERR,
                 "Pair coeff sph/riemann: material '{}' for atom type {} is not in file {} "
                 "(it defines:{})",
                 arg[2 + itype], itype, materials_file, known);
    }
    type_material[itype] = m;
  }
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) setflag[i][j] = 1;
}

/* ----------------------------------------------------------------------
   read a materials file on rank 0 (searched like LAMMPS potential files,
   with its UNITS: tag checked), broadcast and parse it on every rank
------------------------------------------------------------------------- */

void PairSPHRiemann::read_materials(const std::string &file)
{
  materials_file = file;
  std::string text;
  if (comm->me == 0) {
    FILE *fp = utils::open_potential(file, lmp, nullptr);
    if (!fp)
      error->one(FLERR, "Pair coeff sph/riemann: cannot open materials file {}: {}", file,
                 utils::getsyserror());
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof(buf), fp)) > 0) text.append(buf, n);
    fclose(fp);
  }
  int len = text.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  text.resize(len);
  MPI_Bcast(text.data(), len, MPI_CHAR, 0, world);
  try {
    materials = parse_materials(text);
  } catch (MaterialFileError &e) {
    if (e.line_number > 0)
      error->all(FLERR, "Pair coeff sph/riemann: materials file {} line {}: {}", file,
                 e.line_number, e.what());
    error->all(FLERR, "Pair coeff sph/riemann: materials file {}: {}", file, e.what());
  }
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

  neighbor->add_request(this);

  type_gamma.assign(atom->ntypes + 1, 0.0);
  type_cv.assign(atom->ntypes + 1, 0.0);
  type_shear.assign(atom->ntypes + 1, 0.0);
  strength_on = 0;
  type_lambda.assign(atom->ntypes + 1, 0.0);
  for (int itype = 1; itype <= atom->ntypes; itype++) {
    const Material &mat = material_of_type(itype);
    if (heat != HEAT_NONE && !mat.has_thermal())
      error->all(FLERR,
                 "Pair style sph/riemann: heat {} needs cv and lambda of every material; atom type "
                 "{} is material '{}' without them (add 'cv VALUE lambda VALUE' in {})",
                 heat == HEAT_CLEARY ? "cleary" : "contact", itype, mat.name, materials_file);
    if (mechanics_on && mat.eos == EosKind::NONE)
      error->all(FLERR,
                 "Pair style sph/riemann: material '{}' (atom type {}) has no equation of state; "
                 "it can only be used with mechanics no",
                 mat.name, itype);
    type_cv[itype] = mat.heat_capacity;
    type_shear[itype] = mat.shear_modulus;
    if (mat.has_strength()) strength_on = 1;
    type_lambda[itype] = mat.conductivity;
    if (solver == EXACT && mat.eos != EosKind::IDEAL_GAS)
      error->all(FLERR,
                 "Pair style sph/riemann: solver exact needs ideal_gas materials; atom type {} is "
                 "material '{}'",
                 itype, mat.name);
    type_gamma[itype] = mat.gamma;
  }

  if (strength_on && (solver != ACOUSTIC || !mechanics_on))
    error->all(FLERR,
               "Pair style sph/riemann: materials with strength (G) need solver acoustic "
               "and mechanics yes");
  if (!STRENGTH_AND_HEAT_COMPILED && (strength_on || heat != HEAT_NONE || !mechanics_on))
    error->all(FLERR,
               "Pair style sph/riemann: this build has the strength/heat paths compiled out "
               "(RIEMANN_SPH_PHYSICS=gas); {} needs a build with RIEMANN_SPH_PHYSICS=full",
               strength_on ? "a material with strength (G)" : "heat conduction");

  if (gradient_correction && (!mechanics_on || strength_on))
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
    dmax_local = std::max(dmax_local, particle_diameter(i));
  }
  double dmax = 0.0;
  MPI_Allreduce(&dmax_local, &dmax, 1, MPI_DOUBLE, MPI_MAX, world);
  if (!(dmax > 0.0)) error->all(FLERR, "Pair style sph/riemann: no particles to size the cutoff");
  cut_global = kernel_support * smoothing * growth * dmax;
  choose_skin(dmax);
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
  return RiemannSPH::particle_diameter(kernel_dim, atom->rmass[i], atom->rho[i]);
}

double PairSPHRiemann::sound_speed(int i) const
{
  const Material &mat = material_of_type(atom->type[i]);
  const double c = eos_state(mat, atom->rho[i], atom->esph[i]).sound_speed;
  // solids: the longitudinal wave speed limits the step
  return mat.has_strength() ? longitudinal_wave_speed(c, mat.shear_modulus, atom->rho[i]) : c;
}

// C^l of (23)-(24), or the plate speed where plane stress holds sigma^zz = 0
double PairSPHRiemann::longitudinal_wave_speed(double bulk_speed, double shear_modulus,
                                               double rho) const
{
  return plane_stress_on ? plate_speed(bulk_speed, shear_modulus, rho)
                         : longitudinal_speed(bulk_speed, shear_modulus, rho);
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
  const double *rho = atom->rho;
  const double *esph = atom->esph;
  const int *type = atom->type;
  const double *const *sdev = AtomVecSPHRiemann::instance(lmp)->sdev;
  for (int i = 0; i < nall; i++) {
    if (!(rho[i] > 0.0) || !std::isfinite(esph[i]))
      error->one(FLERR, "Pair style sph/riemann: atom {} has density {} and energy {} at step {}",
                 atom->tag[i], rho[i], esph[i], update->ntimestep);
    const EosState s = eos_state(material_of_type(type[i]), rho[i], esph[i]);
    pressure[i] = s.pressure;
    if (strength_on) {    // longitudinal and transverse impedances of (23)-(28)
      const double g = type_shear[type[i]];
      if (plane_stress_on) pressure[i] = sdev[i][2];    // the thin plate: -P + S^zz = 0
      impedance[i] = rho[i] * longitudinal_wave_speed(s.sound_speed, g, rho[i]);
      impedance_t[i] = rho[i] * transverse_speed(g, rho[i]);
    } else {
      impedance[i] = rho[i] * s.sound_speed;
    }
    if (heat != HEAT_NONE) temperature_local[i] = esph[i] / type_cv[type[i]];
  }
}

template <int DIM> void PairSPHRiemann::compute_diameters(int nall)
{
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  const double dlimit = cut_global / (kernel_support * smoothing);
  for (int i = 0; i < nall; i++) {
    diameter[i] = RiemannSPH::particle_diameter<DIM>(rmass[i], rho[i]);
    if (diameter[i] > dlimit)
      error->one(FLERR,
                 "Pair style sph/riemann: atom {} has diameter {} at step {}, more than the {} the "
                 "neighbour cutoff was sized for at the start of this run (growth {}): split the "
                 "run into shorter runs or raise pair_style growth",
                 atom->tag[i], diameter[i], update->ntimestep, dlimit, growth);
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
  const bool grow = atom->nmax > nmax;
  if (grow) nmax = atom->nmax;
  auto vector = [&](double *&array, bool needed, const char *name) {
    if (!needed)
      memory->destroy(array);
    else if (grow || !array)
      memory->grow(array, nmax, name);
  };
  vector(pressure, true, "pair:pressure");
  vector(impedance, true, "pair:impedance");
  vector(diameter, true, "pair:diameter");
  vector(strain_rate, mechanics_on && solver == MEAN, "pair:strain_rate");
  vector(temperature_local, heat != HEAT_NONE, "pair:temperature");
  vector(impedance_t, strength_on, "pair:impedance_t");
  if (!strength_on)
    memory->destroy(stress_rates);
  else if (grow || !stress_rates)
    memory->grow(stress_rates, nmax, STRESS_RATE_COLUMNS, "pair:stress_rates");
  if (!transport_contact)
    memory->destroy(transport_sums);
  else if (grow || !transport_sums)
    memory->grow(transport_sums, nmax, 4, "pair:transport_sums");
  if (!gradient_correction)
    memory->destroy(correction);
  else if (grow || !correction)
    memory->grow(correction, nmax, 6, "pair:correction");
}

double PairSPHRiemann::memory_usage()
{
  double columns = 3.0 + (strain_rate ? 1 : 0) + (temperature_local ? 1 : 0) +
      (impedance_t ? 1 : 0) + (stress_rates ? STRESS_RATE_COLUMNS : 0) + (transport_sums ? 4 : 0) +
      (correction ? 6 : 0);
  return Pair::memory_usage() + columns * nmax * sizeof(double);
}

/* ----------------------------------------------------------------------
   correction gradient: M_i = sum_j V_j |W'|/h r e (x) e, the SPH gradient of
   a linear field being M times the exact one; each particle keeps L = M^-1
   (6 entries, xx yy zz xy xz yz), the identity where M is near singular
   (free surfaces)
------------------------------------------------------------------------- */

template <int DIM> void PairSPHRiemann::compute_gradient_correction()
{
  const int nall = atom->nlocal + atom->nghost;
  const int nlocal = atom->nlocal;
  const int newton = force->newton_pair;
  const double *const *x = atom->x;
  const double *rmass = atom->rmass, *rho = atom->rho;
  memset(&correction[0][0], 0, sizeof(double) * 6 * nall);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double h = smoothing * pair_smoothing_length(diameter[i], diameter[j]);
      if (rsq >= kernel_support * kernel_support * h * h || rsq <= 0.0) continue;
      const double r = std::sqrt(rsq);
      const double c = -kernel_derivative<DIM>(r, h) / (h * r);    // |W'| r / (h r^2)
      const double m[6] = {dx * dx, dy * dy, dz * dz, dx * dy, dx * dz, dy * dz};
      const double vi = rmass[j] / rho[j] * c, vj = rmass[i] / rho[i] * c;
      for (int k = 0; k < 6; k++) correction[i][k] += vi * m[k];
      if (newton || j < nlocal)
        for (int k = 0; k < 6; k++) correction[j][k] += vj * m[k];
    }
  }
  if (newton) {
    comm_phase = 3;
    comm->reverse_comm(this, 6);
  }
  for (int i = 0; i < nlocal; i++) {
    double *a = correction[i];
    if (DIM < 3) a[2] = 1.0, a[4] = a[5] = 0.0;
    if (DIM < 2) a[1] = 1.0, a[3] = 0.0;
    const double det = a[0] * (a[1] * a[2] - a[5] * a[5]) - a[3] * (a[3] * a[2] - a[5] * a[4]) +
        a[4] * (a[3] * a[5] - a[1] * a[4]);
    if (!(det > 0.7)) {    // a free surface or too few neighbours: no correction
      a[0] = a[1] = a[2] = 1.0;
      a[3] = a[4] = a[5] = 0.0;
      continue;
    }
    const double inv[6] = {(a[1] * a[2] - a[5] * a[5]) / det, (a[0] * a[2] - a[4] * a[4]) / det,
                           (a[0] * a[1] - a[3] * a[3]) / det, (a[4] * a[5] - a[3] * a[2]) / det,
                           (a[3] * a[5] - a[4] * a[1]) / det, (a[3] * a[4] - a[0] * a[5]) / det};
    for (int k = 0; k < 6; k++) a[k] = inv[k];
  }
  comm_phase = 3;
  comm->forward_comm(this, 6);
}

/* ---------------------------------------------------------------------- */

void PairSPHRiemann::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  grow_per_atom_arrays();
  const int nall = atom->nlocal + atom->nghost;
  if (strength_on) memset(&stress_rates[0][0], 0, sizeof(double) * STRESS_RATE_COLUMNS * nall);
  if (transport_contact) memset(&transport_sums[0][0], 0, sizeof(double) * 4 * nall);
  if (strength_on) {    // ghosts need their deviatoric stress (and, in plane stress, P = S^zz)
    comm_phase = 1;
    comm->forward_comm(this, 6);
  }
  compute_particle_states(nall);
  const bool viscous =
      mechanics_on && solver == MEAN && (viscosity_quadratic > 0.0 || viscosity_linear > 0.0);
  switch (kernel_dim) {
    case 1:
      compute_diameters<1>(nall);
      if (gradient_correction) compute_gradient_correction<1>();
      if (viscous) add_artificial_viscosity<1>();
      eval_dispatch<1>();
      break;
    case 2:
      compute_diameters<2>(nall);
      if (gradient_correction) compute_gradient_correction<2>();
      if (viscous) add_artificial_viscosity<2>();
      eval_dispatch<2>();
      break;
    default:
      compute_diameters<3>(nall);
      if (gradient_correction) compute_gradient_correction<3>();
      if (viscous) add_artificial_viscosity<3>();
      eval_dispatch<3>();
      break;
  }

  if (strength_on && force->newton_pair) {    // stress and rotation rates of ghosts to owners
    comm_phase = 1;
    comm->reverse_comm(this, 9);
  }
  if (transport_contact && force->newton_pair) {    // transport sums of ghosts to owners
    comm_phase = 2;
    comm->reverse_comm(this, 4);
  }
  if (plane_stress_on) apply_plane_stress();
  if (vflag_fdotr) virial_fdotr_compute();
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

/* ----------------------------------------------------------------------
   the pair loop, specialised at compile time on what the scene uses
------------------------------------------------------------------------- */

template <int DIM> void PairSPHRiemann::eval_dispatch()
{
  const int newton = force->newton_pair;
  const int solver = mechanics_on ? (strength_on ? ELASTIC : this->solver) : NO_MECHANICS;
  // solver mean is standard SPH: the continuity form makes no difference there
  if (solver == ELASTIC) {
    if constexpr (STRENGTH_AND_HEAT_COMPILED) {
      if (newton)
        continuity_mean ? eval_heat_dispatch<DIM, 1, 1, ELASTIC>()
                        : eval_heat_dispatch<DIM, 1, 0, ELASTIC>();
      else
        continuity_mean ? eval_heat_dispatch<DIM, 0, 1, ELASTIC>()
                        : eval_heat_dispatch<DIM, 0, 0, ELASTIC>();
    }
  } else if (solver == NO_MECHANICS) {
    if constexpr (STRENGTH_AND_HEAT_COMPILED)
      newton ? eval_heat_dispatch<DIM, 1, 0, NO_MECHANICS>()
             : eval_heat_dispatch<DIM, 0, 0, NO_MECHANICS>();
  } else if (solver == MEAN) {
    newton ? eval_heat_dispatch<DIM, 1, 0, MEAN>() : eval_heat_dispatch<DIM, 0, 0, MEAN>();
  } else if (solver == EXACT) {
    eval_continuity_dispatch<DIM, EXACT>(newton);
  } else {
    eval_continuity_dispatch<DIM, ACOUSTIC>(newton);
  }
}

// the contact solvers: continuity (14) with U* (CONTINUITY_CONTACT), with the pair mean
// (CONTINUITY_MEAN), or (14) with the particles moved by their contact velocities
// (CONTINUITY_TRANSPORT, pair_style ... transport contact)
template <int DIM, int SOLVER> void PairSPHRiemann::eval_continuity_dispatch(int newton)
{
  const int mode = transport_contact ? CONTINUITY_TRANSPORT
                                     : (continuity_mean ? CONTINUITY_MEAN : CONTINUITY_CONTACT);
  if (newton) {
    if (mode == CONTINUITY_TRANSPORT)
      eval_heat_dispatch<DIM, 1, CONTINUITY_TRANSPORT, SOLVER>();
    else if (mode == CONTINUITY_MEAN)
      eval_heat_dispatch<DIM, 1, CONTINUITY_MEAN, SOLVER>();
    else
      eval_heat_dispatch<DIM, 1, CONTINUITY_CONTACT, SOLVER>();
  } else {
    if (mode == CONTINUITY_TRANSPORT)
      eval_heat_dispatch<DIM, 0, CONTINUITY_TRANSPORT, SOLVER>();
    else if (mode == CONTINUITY_MEAN)
      eval_heat_dispatch<DIM, 0, CONTINUITY_MEAN, SOLVER>();
    else
      eval_heat_dispatch<DIM, 0, CONTINUITY_CONTACT, SOLVER>();
  }
}

template <int DIM, int NEWTON_PAIR, int CONTINUITY, int SOLVER>
void PairSPHRiemann::eval_heat_dispatch()
{
  if constexpr (!STRENGTH_AND_HEAT_COMPILED) {
    // init_style refuses heat models in this build
    eval<DIM, NEWTON_PAIR, CONTINUITY, SOLVER, HEAT_NONE>();
  } else if constexpr (SOLVER == NO_MECHANICS) {
    // init_style refuses mechanics no without a heat model
    heat == HEAT_CLEARY ? eval<DIM, NEWTON_PAIR, 0, SOLVER, HEAT_CLEARY>()
                        : eval<DIM, NEWTON_PAIR, 0, SOLVER, HEAT_CONTACT>();
  } else {
    switch (heat) {
      case HEAT_CLEARY:
        eval<DIM, NEWTON_PAIR, CONTINUITY, SOLVER, HEAT_CLEARY>();
        break;
      case HEAT_CONTACT:
        eval<DIM, NEWTON_PAIR, CONTINUITY, SOLVER, HEAT_CONTACT>();
        break;
      default:
        eval<DIM, NEWTON_PAIR, CONTINUITY, SOLVER, HEAT_NONE>();
    }
  }
}

/* ----------------------------------------------------------------------
   solver mean: the artificial viscosity (53) of standard SPH,
     pi_i = A rho_i D_i^2 eps_i |eps_i| + B rho_i D_i C_i eps_i,
   with eps_i = (1/rho_i) d rho_i/dt of the standard continuity equation
   (6) at the current state (a first pass over the pairs), added to the
   pressure of each particle as a "friction momentum flux density"
------------------------------------------------------------------------- */

template <int DIM> void PairSPHRiemann::add_artificial_viscosity()
{
  comm_phase = 0;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) strain_rate[i] = 0.0;
  if (force->newton_pair) {
    strain_rate_pass<DIM, 1>();
    comm->reverse_comm(this, 1);
  } else {
    strain_rate_pass<DIM, 0>();
  }
  const double *rho = atom->rho;
  for (int i = 0; i < nlocal; i++) {
    // compression only (eps > 0): (53) as printed keeps the sign of eps, and
    // in expansion it lowers the pressure until the run blows up (measured:
    // doc/validation.md); like von Neumann-Richtmyer viscosity, it acts in
    // compression
    const double eps = std::max(strain_rate[i], 0.0);
    const double d = diameter[i];
    const double c = impedance[i] / rho[i];
    // the viscous pressure replaces the strain rate, for the ghosts' copy
    strain_rate[i] =
        viscosity_quadratic * rho[i] * d * d * eps * eps + viscosity_linear * rho[i] * d * c * eps;
  }
  comm->forward_comm(this, 1);
  for (int i = 0; i < nall; i++) pressure[i] += strain_rate[i];
}

template <int DIM, int NEWTON_PAIR> void PairSPHRiemann::strain_rate_pass()
{
  const double *const *const x = atom->x;
  const double *const *const vest = atom->vest;
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  const int nlocal = atom->nlocal;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    double epsi = 0.0;
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double h = smoothing * pair_smoothing_length(diameter[i], diameter[j]);
      if (rsq >= kernel_support * kernel_support * h * h || rsq == 0.0) continue;
      const double r = std::sqrt(rsq);
      // eq. (6) divided by rho_i: -m_j/(rho_j h) W' (U_i^R - U_j^R), e_R from i to j
      const double du_r = ((vest[i][0] - vest[j][0]) * dx + (vest[i][1] - vest[j][1]) * dy +
                           (vest[i][2] - vest[j][2]) * dz) /
          r;
      const double g = -kernel_derivative<DIM>(r, h) / h * du_r;
      epsi += rmass[j] / rho[j] * g;
      if (NEWTON_PAIR || j < nlocal) strain_rate[j] += rmass[i] / rho[i] * g;
    }
    strain_rate[i] += epsi;
  }
}

/* ----------------------------------------------------------------------
   the pair's own communication: phase 0 the viscosity of solver mean (one
   value), phase 1 the strength model (forward: deviatoric stress, reverse:
   its rate and the rotation rate)
------------------------------------------------------------------------- */

int PairSPHRiemann::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/,
                                      int * /*pbc*/)
{
  if (comm_phase == 0) {
    for (int k = 0; k < n; k++) buf[k] = strain_rate[list_[k]];
    return n;
  }
  double **src = comm_phase == 3 ? correction : AtomVecSPHRiemann::instance(lmp)->sdev;
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int c = 0; c < 6; c++) buf[m++] = src[list_[k]][c];
  return m;
}

void PairSPHRiemann::unpack_forward_comm(int n, int first, double *buf)
{
  if (comm_phase == 0) {
    for (int k = 0; k < n; k++) strain_rate[first + k] = buf[k];
    return;
  }
  double **dst = comm_phase == 3 ? correction : AtomVecSPHRiemann::instance(lmp)->sdev;
  int m = 0;
  for (int k = first; k < first + n; k++)
    for (int c = 0; c < 6; c++) dst[k][c] = buf[m++];
}

int PairSPHRiemann::pack_reverse_comm(int n, int first, double *buf)
{
  if (comm_phase == 0) {
    for (int k = 0; k < n; k++) buf[k] = strain_rate[first + k];
    return n;
  }
  int m = 0;
  if (comm_phase == 2 || comm_phase == 3) {
    double **src = comm_phase == 2 ? transport_sums : correction;
    const int cols = comm_phase == 2 ? 4 : 6;
    for (int k = first; k < first + n; k++)
      for (int c = 0; c < cols; c++) buf[m++] = src[k][c];
    return m;
  }
  for (int k = first; k < first + n; k++)
    for (int c = 0; c < STRESS_RATE_COLUMNS; c++) buf[m++] = stress_rates[k][c];
  return m;
}

void PairSPHRiemann::unpack_reverse_comm(int n, int *list_, double *buf)
{
  if (comm_phase == 0) {
    for (int k = 0; k < n; k++) strain_rate[list_[k]] += buf[k];
    return;
  }
  int m = 0;
  if (comm_phase == 2 || comm_phase == 3) {
    double **dst = comm_phase == 2 ? transport_sums : correction;
    const int cols = comm_phase == 2 ? 4 : 6;
    for (int k = 0; k < n; k++)
      for (int c = 0; c < cols; c++) dst[list_[k]][c] += buf[m++];
    return;
  }
  for (int k = 0; k < n; k++)
    for (int c = 0; c < STRESS_RATE_COLUMNS; c++) stress_rates[list_[k]][c] += buf[m++];
}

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

// a pair force into LAMMPS's f and into fsph, the pair style's own share of it
static inline void add_pair_force(double *f, double *fsph, double fx, double fy, double fz)
{
  f[0] += fx;
  f[1] += fy;
  f[2] += fz;
  fsph[0] += fx;
  fsph[1] += fy;
  fsph[2] += fz;
}

template <int DIM, int NEWTON_PAIR, int CONTINUITY, int SOLVER, int HEAT>
void PairSPHRiemann::eval()
{
  constexpr bool MECHANICS = SOLVER != NO_MECHANICS;
  constexpr ContinuityForm form = CONTINUITY == CONTINUITY_MEAN ? ContinuityForm::MEAN
                                                                : ContinuityForm::CONTACT;
  constexpr bool TRANSPORT = CONTINUITY == CONTINUITY_TRANSPORT;
  constexpr HeatModel heat_model = static_cast<HeatModel>(HEAT);
  auto avec = AtomVecSPHRiemann::instance(lmp);
  const double *const *const x = atom->x;
  const double *const *const vest = atom->vest;
  double *const *const f = atom->f;
  double *const *const fsph = avec->fsph;
  [[maybe_unused]] const double *const *const sdev = avec->sdev;
  [[maybe_unused]] double *const *const rates = stress_rates;
  [[maybe_unused]] const double *const *const correction = this->correction;
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  const int *type = atom->type;
  double *drho = atom->drho;
  double *desph = atom->desph;
  const int nlocal = atom->nlocal;
  [[maybe_unused]] const int ntypes = atom->ntypes;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int *const *firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double vxi = vest[i][0], vyi = vest[i][1], vzi = vest[i][2];
    const double di = diameter[i];
    GasParticle pi{rmass[i], rho[i], pressure[i], impedance[i], 0.0};
    [[maybe_unused]] const double gammai = type_gamma[itype];
    [[maybe_unused]] ThermalParticle ti{};
    if constexpr (HEAT != HEAT_NONE)
      ti = {rmass[i], rho[i], temperature_local[i], type_lambda[itype], type_cv[itype]};
    double fxi = 0.0, fyi = 0.0, fzi = 0.0, drhoi = 0.0, desphi = 0.0;

    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - xi;    // r_j - r_i: the R axis points from i to j
      const double dy = x[j][1] - yi;
      const double dz = x[j][2] - zi;
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double h = smoothing * pair_smoothing_length(di, diameter[j]);
      const double support = kernel_support * h;
      if (rsq >= support * support) continue;
      if (rsq < 1.0e-20 * h * h)
        error->one(FLERR,
                   "Pair style sph/riemann: atoms {} and {} are at the same position {} {} {}",
                   atom->tag[i], atom->tag[j], xi, yi, zi);

      const double r = std::sqrt(rsq);
      const double dw = kernel_derivative<DIM>(r, h);
      const bool j_owned_here = NEWTON_PAIR || j < nlocal;

      if constexpr (SOLVER == ELASTIC) {
        // elastic-plastic contact, (23)-(28), in (31), (32), (14), (A.4), (A.6)
        const double inv_r = 1.0 / r;
        const Vec3 e{dx * inv_r, dy * inv_r, dz * inv_r};
        const Vec3 dr{dx, dy, dz};
        const Vec3 ui{vxi, vyi, vzi}, uj{vest[j][0], vest[j][1], vest[j][2]};
        const SymTensor si = from_voigt(sdev[i]), sj = from_voigt(sdev[j]);
        Vec3 ti = stress_vector(pressure[i], si, e), tj = stress_vector(pressure[j], sj, e);
        double zti = impedance_t[i], ztj = impedance_t[j];
        const bool slip = type_pair_slip[itype * (ntypes + 1) + type[j]];
        if (slip) {
          // free slip (55): no shear stress across a contact of different materials
          ti = dot(ti, e) * e;
          tj = dot(tj, e) * e;
          zti = ztj = 0.0;
        }
        const SolidContact c =
            solid_contact({ui, ti, impedance[i], zti}, {uj, tj, impedance[j], ztj}, e);
        // separate bodies hold no tension: a slipping contact that would pull opens
        if (slip && dot(c.traction, e) > 0.0) continue;
        // F_i = -k sigma*, m_i dE_i = k sigma*.(U_i - U*); j sees the axis -e and the
        // stress vector -sigma*: F_j = -F_i, m_j dE_j = -k sigma*.(U_j - U*)
        const double k = 2.0 * rmass[i] * rmass[j] * dw / (rho[i] * rho[j] * h);
        // across a slipping contact each side keeps its own tangential velocity
        const Vec3 du_i = slip ? (dot(ui, e) - dot(c.velocity, e)) * e : ui - c.velocity;
        const Vec3 du_j = slip ? (dot(uj, e) - dot(c.velocity, e)) * e : uj - c.velocity;
        const double fx = -k * c.traction.x, fy = -k * c.traction.y, fz = -k * c.traction.z;
        fxi += fx;
        fyi += fy;
        fzi += fz;
        desphi += k * dot(c.traction, du_i) / rmass[i];
        const double ustar = CONTINUITY == CONTINUITY_MEAN ? 0.5 * (dot(ui, e) + dot(uj, e))
                                                           : dot(c.velocity, e);
        drhoi -= continuity_factor * rmass[j] * rho[i] / (rho[j] * h) * dw * (dot(ui, e) - ustar);
        const double ci = rmass[j] * dw / (rho[j] * h), cj = rmass[i] * dw / (rho[i] * h);
        add_stress_rates(rates[i], 2.0 * type_shear[itype], ci, du_i, dr, r);
        if (j_owned_here) {
          add_pair_force(f[j], fsph[j], -fx, -fy, -fz);
          desph[j] -= k * dot(c.traction, du_j) / rmass[j];
          drho[j] +=
              continuity_factor * rmass[i] * rho[j] / (rho[i] * h) * dw * (dot(uj, e) - ustar);
          add_stress_rates(rates[j], 2.0 * type_shear[type[j]], cj, du_j, -1.0 * dr, r);
        }
      } else if constexpr (MECHANICS) {
        const double inv_r = 1.0 / r;

        const double ex = dx * inv_r, ey = dy * inv_r, ez = dz * inv_r;
        pi.velocity_r = vxi * ex + vyi * ey + vzi * ez;
        const GasParticle pj{rmass[j], rho[j], pressure[j], impedance[j],
                             vest[j][0] * ex + vest[j][1] * ey + vest[j][2] * ez};
        ContactState star;
        if constexpr (SOLVER == MEAN) {
          star = mean_contact(pi, pj);
        } else if constexpr (SOLVER == EXACT) {
          if (pi.pressure > 0.0 && pj.pressure > 0.0)
            star = exact_contact_state({pi.rho, pi.velocity_r, pi.pressure, gammai},
                                       {pj.rho, pj.velocity_r, pj.pressure, type_gamma[type[j]]});
          else    // no ideal-gas Riemann solution without positive pressures
            star = acoustic_contact({pi.velocity_r, pi.pressure, pi.impedance},
                                    {pj.velocity_r, pj.pressure, pj.impedance});
        } else {
          star = acoustic_contact({pi.velocity_r, pi.pressure, pi.impedance},
                                  {pj.velocity_r, pj.pressure, pj.impedance});
        }
        // U*^R less the pair mean: the contact velocity vector is the pair mean plus jump e
        [[maybe_unused]] const double jump = star.velocity - 0.5 * (pi.velocity_r + pj.velocity_r);
        // kernel-gradient correction: the pair direction L e with L the mean of the two
        // particles' renormalisation matrices; the contact solution stays along e
        double gx = ex, gy = ey, gz = ez;
        GasParticle pi_g = pi, pj_g = pj;
        ContactState star_g = star;
        if (gradient_correction) {
          const double *li = correction[i], *lj = correction[j];
          gx = 0.5 * ((li[0] + lj[0]) * ex + (li[3] + lj[3]) * ey + (li[4] + lj[4]) * ez);
          gy = 0.5 * ((li[3] + lj[3]) * ex + (li[1] + lj[1]) * ey + (li[5] + lj[5]) * ez);
          gz = 0.5 * ((li[4] + lj[4]) * ex + (li[5] + lj[5]) * ey + (li[2] + lj[2]) * ez);
          const double ux = 0.5 * (vxi + vest[j][0]) + jump * ex;
          const double uy = 0.5 * (vyi + vest[j][1]) + jump * ey;
          const double uz = 0.5 * (vzi + vest[j][2]) + jump * ez;
          pi_g.velocity_r = vxi * gx + vyi * gy + vzi * gz;
          pj_g.velocity_r = vest[j][0] * gx + vest[j][1] * gy + vest[j][2] * gz;
          star_g.velocity = ux * gx + uy * gy + uz * gz;
        }
        const GasPairTerms t = gas_pair_terms<form>(pi_g, pj_g, star_g, h, dw, continuity_factor);
        if constexpr (TRANSPORT) {
          // each particle moves with the mean of its pairs' jump e
          const double w = kernel_value<DIM>(r, h);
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

        const double fx = t.force_r * gx, fy = t.force_r * gy, fz = t.force_r * gz;
        fxi += fx;
        fyi += fy;
        fzi += fz;
        drhoi += t.drho_i;
        desphi += t.de_i;
        if (j_owned_here) {
          add_pair_force(f[j], fsph[j], -fx, -fy, -fz);
          drho[j] += t.drho_j;
          desph[j] += t.de_j;
        }
      }

      if constexpr (HEAT != HEAT_NONE) {
        const int jtype = type[j];
        const ThermalParticle tj{rmass[j], rho[j], temperature_local[j], type_lambda[jtype],
                                 type_cv[jtype]};
        const HeatPairTerms q = heat_pair_terms<heat_model>(ti, tj, h, dw, r);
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
