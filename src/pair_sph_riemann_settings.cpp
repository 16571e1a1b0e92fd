/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann: its keywords (settings), the materials file and the atom
   types' materials (coeff), and the keywords in effect for a run: those
   given and the defaults of the method (resolve_method).
------------------------------------------------------------------------- */

#include "pair_sph_riemann.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "utils.h"

#include "core/material_file.h"
#include "core/reconstruction.h"
#include "sph_riemann_keywords.h"

#include <cmath>
#include <string>

using namespace LAMMPS_NS;
using namespace RiemannSPH;

// method muscl: h = eta (D_i + D_j)/2 with this eta (by kernel dimension) unless smoothing
// is given.  A uniform lattice at rest is stable only in windows of eta, where the acoustic
// restoring force beats the uniform pressure acting through the kernel's curvature (the von
// Neumann analysis of tools/lattice_dispersion.py, doc/theory.md section 15, which the LAMMPS
// runs of tools/lattice_stability.py confirm): kernel (47) is stable on the 1D line at every
// eta, on the square lattice at 1.20-1.22, on the hexagonal one up to 1.19 (1.2: the weakest
// growth, 3.7e-3 C/D measured; 1.25: 0.05-0.1 C/D, 1e-15 to 1e-5 C in 2000-3000 steps), on
// the simple cubic one nowhere, on fcc at 1.1 only; 1.3 in 3D is the measured compromise
// (with kernel_shape cubic given: the 3D default is the Wendland kernel below)
static constexpr double MUSCL_SMOOTHING[4] = {0.0, 1.0, 1.2, 1.3};

// method muscl for fluids in 3D: the Wendland C2 kernel at eta = 1.4, the one setting of the
// von Neumann analysis (tools/courant_limit.py, doc/theory.md section 15) where round-off on a
// lattice at rest grows slowly on both 3D lattices: simple cubic 6.6e-5 C/D (measured: it
// decays), fcc 5.7e-3 C/D (measured 5.4e-3), where kernel (47) at 1.3 grows at 1.6e-2 and
// 0.14 C/D (a seed of 1e-8 C reaches 3e-4 C within 200 steps on fcc); no eta of either
// kernel holds both lattices exactly (the analysis scanned 1.2-2.0)
static constexpr double MUSCL_WENDLAND_SMOOTHING_3D = 1.4;

// method muscl for solids: the collocated velocity gradient cannot see particle-scale modes,
// which only the limited contact dissipation holds; with eta = 1.25 they grew into a hinge
// at the root of the 2D cantilever (12 rows, doc/validation.md section 13), with 1.5 they do
// not; a wider kernel smooths the bending stress over more of the thickness (period 6.4 %,
// 8.2 %, 10 % long at 1.5, 1.75, 2 with 12 rows); in 3D the plate extruded over 3 periodic
// layers swings at 1.5 and loses atoms within its first period at 1.2 and 1.3.  1D has no
// transverse modes: the paper's 1 (Fig. 4 as accurate as the paper's scheme)
static constexpr double SOLID_MUSCL_SMOOTHING[4] = {0.0, 1.0, 1.5, 1.5};

// method muscl for liquids (fluid scenes that are not all ideal gases): the paper's h = D.
// Their density is integrated by (14), whose contact velocity keeps a lattice at rest as the
// paper's scheme does (no summed density: no windows of eta); measured on Fig. 11, the water
// column at rest and the dam break (doc/validation.md sections 10 and 14): at 1.2 the sliding
// half-spaces' viscosity rises from 0.28-0.47 to 0.34-0.57 m^2/s and the fronts are the same
static constexpr double LIQUID_MUSCL_SMOOTHING = 1.0;

// method muscl for solids: epsilon of the artificial stress (core/artificial_stress.h), the
// value of Gray, Monaghan & Swift (2001) for all their solids, from Monaghan's (2000)
// dispersion analysis with n = 4
static constexpr double SOLID_ARTIFICIAL_STRESS = 0.3;

/* ----------------------------------------------------------------------
   the defaults of every keyword, stated once (doc/pair_sph_riemann.md, Default)
------------------------------------------------------------------------- */

void PairSPHRiemann::set_defaults()
{
  method_choice = solver_choice = continuity_choice = correction_choice = limiter_choice =
      work_choice = volume_choice = spacing_choice = NOT_GIVEN;
  smoothing_choice = 0.0;             // not given
  artificial_stress_choice = -1.0;    // not given
  method = METHOD_PAPER;
  gas_scene = 1;
  limiter = static_cast<int>(Limiter::NONE);
  kernel_dim = 0;
  kernel_shape = KernelShape::CUBIC;    // resolve_method sets the one in use
  kernel_shape_choice = NOT_GIVEN;
  growth_choice = 0.0;    // not given
  smoothing = 1.0;
  continuity_factor = 2.0;
  continuity_mean = 0;
  solver = ACOUSTIC;
  dissipation_limited = 0;
  viscosity_quadratic = 20.0;
  viscosity_linear = 0.5;
  heat = HeatModel::NONE;
  mechanics_on = 1;
  interface_slip = 0;
  interface_pairs.clear();
  plane_stress_on = 0;
  transport_contact = 0;
  gradient_correction = 0;
  work_volume = 0;
  volume_entropy = 0;
  kernel_sampling_on = 0;
  artificial_stress_epsilon = 0.0;
  wall_types.clear();
}

static const char *const PAIR = "Pair style sph/riemann";

static int keyword_choice(LAMMPS *lmp, const std::string &key, const std::string &value,
                          const std::vector<std::string> &choices)
{
  return RiemannSPHKeywords::choice(lmp, PAIR, key, value, choices);
}

/* ----------------------------------------------------------------------
   pair_style sph/riemann [method paper|muscl] [limiter none|minmod|vanleer|mc]
                          [kernel 1d|2d|3d] [kernel_shape cubic|wendland]
                          [solver acoustic|exact|mean|twoshock]
                          [dissipation full|limited]
                          [viscosity A B] [growth G] [smoothing ETA]
                          [heat none|cleary|contact] [mechanics yes|no]
                          [interface bonded|slip]
                          [interface/pair MAT_A MAT_B bonded|slip] ...
                          [plane strain|stress]
                          [continuity contact|mean] [continuity_factor C]
                          [correction none|gradient] [transport particle|contact]
                          [work contact|volume] [volume number|entropy]
                          [artificial_stress EPSILON] [wall TYPES]
------------------------------------------------------------------------- */

void PairSPHRiemann::settings(int narg, char **arg)
{
  set_defaults();
  bool viscosity_given = false;
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/riemann " + key, error);
    const std::string value = arg[iarg + 1];
    if (key == "kernel") {
      kernel_dim = 1 + keyword_choice(lmp, key, value, {"1d", "2d", "3d"});
    } else if (key == "kernel_shape") {
      // the order of enum RiemannSPH::KernelShape
      kernel_shape_choice = keyword_choice(lmp, key, value, {"cubic", "wendland"});
    } else if (key == "method") {
      method_choice = keyword_choice(lmp, key, value, {"paper", "muscl"});    // enum Method
    } else if (key == "limiter") {
      // the order of enum RiemannSPH::Limiter
      limiter_choice = keyword_choice(lmp, key, value, {"none", "minmod", "vanleer", "mc"});
    } else if (key == "solver") {
      // the order of the choices is that of enum Solver
      solver_choice = keyword_choice(lmp, key, value, {"acoustic", "exact", "mean", "twoshock"});
    } else if (key == "dissipation") {
      dissipation_limited = keyword_choice(lmp, key, value, {"full", "limited"});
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
      heat = static_cast<HeatModel>(
          keyword_choice(lmp, key, value, {"none", "cleary", "contact"}));    // enum HeatModel
    } else if (key == "interface") {
      interface_slip = keyword_choice(lmp, key, value, {"bonded", "slip"});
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
          {{a, b}, keyword_choice(lmp, key, arg[iarg + 3], {"bonded", "slip"})});
      iarg += 2;    // four words in all
    } else if (key == "correction") {
      correction_choice = keyword_choice(lmp, key, value, {"none", "gradient"});
    } else if (key == "work") {
      work_choice = keyword_choice(lmp, key, value, {"contact", "volume"});
    } else if (key == "volume") {
      volume_choice = keyword_choice(lmp, key, value, {"number", "entropy"});
    } else if (key == "spacing") {
      spacing_choice = keyword_choice(lmp, key, value, {"mean", "sparsest"});
    } else if (key == "transport") {
      transport_contact = keyword_choice(lmp, key, value, {"particle", "contact"});
    } else if (key == "plane") {
      plane_stress_on = keyword_choice(lmp, key, value, {"strain", "stress"});
    } else if (key == "mechanics") {
      mechanics_on = utils::logical(FLERR, value, false, lmp);
    } else if (key == "growth") {
      growth_choice =
          RiemannSPHKeywords::number(lmp, PAIR, key, value, RiemannSPHKeywords::at_least(1.0));
    } else if (key == "smoothing") {
      smoothing_choice = RiemannSPHKeywords::number(
          lmp, PAIR, key, value, RiemannSPHKeywords::between(0.5, true, 3.0, true));
    } else if (key == "artificial_stress") {
      artificial_stress_choice = RiemannSPHKeywords::number(
          lmp, PAIR, "artificial_stress", value, RiemannSPHKeywords::between(0.0, true, 1.0, true));
    } else if (key == "wall") {
      wall_types = value;    // a type range, checked against the types in init_style
    } else if (key == "continuity") {
      continuity_choice = keyword_choice(lmp, key, value, {"contact", "mean"});
    } else if (key == "continuity_factor") {
      continuity_factor = RiemannSPHKeywords::number(lmp, PAIR, "continuity factor", value,
                                                     RiemannSPHKeywords::positive());
    } else {
      error->all(FLERR, "Pair style sph/riemann: unknown keyword '{}'", key);
    }
    iarg += 2;
  }
  if (!mechanics_on && heat == HeatModel::NONE)
    error->all(FLERR,
               "Pair style sph/riemann: mechanics no leaves nothing to compute without a "
               "heat model (heat cleary or heat contact)");
  const double smoothing_given = smoothing_choice > 0.0 ? smoothing_choice : 1.0;
  if (solver_choice == MEAN && smoothing_given <= 1.0 && comm->me == 0)
    error->warning(FLERR,
                   "Pair style sph/riemann: solver mean with smoothing {}: standard SPH needs "
                   "smoothing > 1 (with h <= D its pressure gradient and viscosity cannot damp "
                   "particle-scale noise; doc/validation.md section 6); use e.g. smoothing 1.5",
                   smoothing_given);
  if (viscosity_given && solver_choice != MEAN)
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

/* ----------------------------------------------------------------------
   the keywords in effect for this run: those given, and the defaults of the
   method for the others (method muscl for fluids, the paper's for solids
   and for heat conduction alone)
------------------------------------------------------------------------- */

void PairSPHRiemann::resolve_method()
{
  auto given_or = [](int choice, int fallback) {
    return choice != NOT_GIVEN ? choice : fallback;
  };
  const bool paper_keywords = solver_choice == MEAN || transport_contact || dissipation_limited;
  // method muscl sums the density of gas scenes; liquids (which have free surfaces, where the
  // summed density loses part of its support) and solids integrate it
  bool any_gas = false;
  gas_scene = 1;
  for (int itype = 1; itype <= atom->ntypes; itype++) {
    if (material_of_type(itype).eos == EosKind::IDEAL_GAS)
      any_gas = true;
    else
      gas_scene = 0;
  }
  method = given_or(method_choice, mechanics_on && !paper_keywords ? METHOD_MUSCL : METHOD_PAPER);
  const int dim = kernel_dim ? kernel_dim : domain->dimension;
  const bool liquid_muscl = method == METHOD_MUSCL && !strength_on && !gas_scene;
  // the kernel of every pass: Wendland C2 for method muscl's gases in 3D (at
  // MUSCL_WENDLAND_SMOOTHING_3D), kernel (47) for everything else
  const bool wendland_default = method == METHOD_MUSCL && !strength_on && gas_scene && dim == 3;
  kernel_shape = static_cast<KernelShape>(
      given_or(kernel_shape_choice,
               static_cast<int>(wendland_default ? KernelShape::WENDLAND : KernelShape::CUBIC)));
  if (method == METHOD_MUSCL) {
    if (!mechanics_on)
      error->all(FLERR, "Pair style sph/riemann: method muscl needs mechanics yes");
    if (solver_choice == MEAN)
      error->all(FLERR,
                 "Pair style sph/riemann: method muscl reconstructs the states of a contact "
                 "solver: solver acoustic, exact or twoshock, not mean");
    if (transport_contact)
      error->all(FLERR,
                 "Pair style sph/riemann: transport contact belongs to method paper (method "
                 "muscl keeps the density consistent by its continuity form)");
    if (continuity_choice == 0 && !liquid_muscl)
      error->all(FLERR,
                 "Pair style sph/riemann: method muscl for {} uses the continuity form (6) with "
                 "the particle velocities (continuity mean); continuity contact (14) belongs to "
                 "method paper and to method muscl's liquids",
                 strength_on ? "solids" : "gases");
    if (strength_on && solver_choice != NOT_GIVEN && solver_choice != ACOUSTIC)
      error->all(FLERR,
                 "Pair style sph/riemann: method muscl for materials with a shear modulus G "
                 "dissipates by the acoustic breakup (23)-(24): solver acoustic, not {}",
                 solver_choice == EXACT ? "exact" : "twoshock");
    // the two-shock solver where a gas may be shocked from cold (rho C -> 0), else the
    // acoustic breakup (23)-(24) of solids and liquids
    solver = given_or(solver_choice, !strength_on && any_gas ? TWO_SHOCK : ACOUSTIC);
    // liquids: the paper's continuity (14) with the contact velocity of the reconstructed
    // states, whose pressure term holds the integrated density to the particles' spacing
    continuity_mean = liquid_muscl ? given_or(continuity_choice, 0) : 1;
    if (strength_on && work_choice != NOT_GIVEN)
      error->all(FLERR,
                 "Pair style sph/riemann: work {} applies to fluid scenes (with a material of "
                 "shear modulus G every pair takes method muscl's solid path)",
                 work_choice ? "volume" : "contact");
    if (liquid_muscl && work_choice == 1)
      error->all(FLERR,
                 "Pair style sph/riemann: work volume shares a pair's work by the volume changes "
                 "of the summed density, that of gas scenes; here a material is not an ideal gas "
                 "(method muscl integrates a liquid's density by (14): work contact)");
    // gases: the work of each pair shared by the particles' own volume changes, which the
    // summed density follows (core/gas_pair_terms.h); work contact: the paper's (15)-(16)
    work_volume = strength_on || liquid_muscl ? 0 : given_or(work_choice, 1);
    // the summed density's volumes: the number density, or weighted by each particle's
    // entropy (core/volume_weights.h), whose pair force and work shares are those of work volume
    volume_entropy = given_or(volume_choice, 0);
    if (volume_entropy && (strength_on || !work_volume))
      error->all(FLERR,
                 "Pair style sph/riemann: volume entropy weights the volumes whose changes work "
                 "volume shares the work by: it needs a fluid scene with work volume{}",
                 strength_on ? " (a material here has a shear modulus G)" : "");
    // gases in 2D and 3D, spacing sparsest: the kernel follows the sparsest spacing where a
    // planar compression leaves the support one row or plane only (core/kernel_sampling.h);
    // the default in 2D (the planar wakes within 1-2 %, the 2D Sedov blast's density L1
    // 0.167 -> 0.097); in 3D spacing mean (the 3D Sedov blast's L1 rose 0.320 -> 0.379 with
    // it, and the default fcc lattice's bias is 1-2 %: doc/validation.md section 18)
    const bool summed = !strength_on && !liquid_muscl;
    if (spacing_choice == 1 && !(summed && dim > 1))
      error->all(FLERR,
                 "Pair style sph/riemann: spacing sparsest enlarges the kernel of a summed "
                 "density where its support misses a direction: it needs method muscl with a gas "
                 "scene and a 2d or 3d kernel{}",
                 dim > 1 ? " (a material here is not an ideal gas)" : " (the kernel is 1d)");
    kernel_sampling_on = summed && dim > 1 ? given_or(spacing_choice, dim == 2 ? 1 : 0) : 0;
    limiter = given_or(limiter_choice, static_cast<int>(Limiter::VAN_LEER));
    if (!strength_on && artificial_stress_choice > 0.0)
      error->all(FLERR,
                 "Pair style sph/riemann: artificial_stress {} applies to materials with a shear "
                 "modulus (the tensile instability of solids); no material here has one",
                 artificial_stress_choice);
    artificial_stress_epsilon = !strength_on ? 0.0
        : artificial_stress_choice >= 0.0    ? artificial_stress_choice
                                             : SOLID_ARTIFICIAL_STRESS;
    // a gas in 1D: the plain kernel gradient in the pair force, at the rate of which the
    // summed density changes.  L is 1 on any evenly spaced line there (h scales with D) and
    // acts only where the spacing is irregular, where it makes the work of (16) depart from
    // the summed compression and grows entropy waves of 5-8 spacings at rest (doc/theory.md
    // section 15).  In 2D and 3D L corrects the anisotropic compression of a lattice;
    // solids take their corrected velocity gradient regardless
    gradient_correction = given_or(correction_choice, strength_on || dim > 1 ? 1 : 0);
    const double fluid_smoothing = (dim == 3 && kernel_shape == KernelShape::WENDLAND)
        ? MUSCL_WENDLAND_SMOOTHING_3D
        : MUSCL_SMOOTHING[dim];
    smoothing = smoothing_choice > 0.0 ? smoothing_choice
        : strength_on                  ? SOLID_MUSCL_SMOOTHING[dim]
        : liquid_muscl                 ? LIQUID_MUSCL_SMOOTHING
                                       : fluid_smoothing;
  } else {
    if (limiter_choice != NOT_GIVEN && limiter_choice != static_cast<int>(Limiter::NONE))
      error->all(FLERR,
                 "Pair style sph/riemann: limiter applies to method muscl (method paper uses "
                 "first-order contact states)");
    if (artificial_stress_choice > 0.0)
      error->all(FLERR,
                 "Pair style sph/riemann: artificial_stress {} applies to method muscl (the "
                 "paper's solid scheme has none)",
                 artificial_stress_choice);
    if (work_choice == 1)
      error->all(FLERR,
                 "Pair style sph/riemann: work volume belongs to method muscl (it shares a pair's "
                 "work by the volume changes of the summed density; method paper integrates (14))");
    if (volume_choice == 1)
      error->all(FLERR,
                 "Pair style sph/riemann: volume entropy belongs to method muscl (it weights the "
                 "summed density; method paper integrates (14))");
    if (spacing_choice == 1)
      error->all(FLERR,
                 "Pair style sph/riemann: spacing sparsest belongs to method muscl (it enlarges "
                 "the kernel of the summed density; method paper integrates (14))");
    kernel_sampling_on = 0;
    work_volume = 0;
    volume_entropy = 0;
    artificial_stress_epsilon = 0.0;
    solver = given_or(solver_choice, ACOUSTIC);
    continuity_mean = given_or(continuity_choice, 0);
    gradient_correction = given_or(correction_choice, 0);
    limiter = static_cast<int>(Limiter::NONE);
    smoothing = smoothing_choice > 0.0 ? smoothing_choice : 1.0;
  }
}
