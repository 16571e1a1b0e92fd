/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   pair_style sph/riemann: contact-Riemann SPH of Parshikov & Medin (2002)
   (method paper) and its consistent second-order extension (method muscl:
   corrected gradients, limited reconstruction of the contact states, the
   two-shock or exact contact solver).  See doc/pair_sph_riemann.md.

   Where things are: the pair loop eval<> and its dispatch in
   pair_sph_riemann_eval.cpp, the passes before it each in its own file
   (the summed density: _density, the correction matrices and gradients of
   the reconstruction: _gradients, the wall pressures: _walls, the viscous
   pressure of solver mean: _viscosity), the size-based list in _list, the
   communication in _comm, the keywords in _settings, the per-particle
   state that the fix reads too (pressure, sound speed, impedances,
   diameter) in sph_riemann_particle_states, the physics (kernel, solvers,
   limiters, pair terms) in src/core/.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_SPH_RIEMANN_H
#define LMP_PAIR_SPH_RIEMANN_H

#include "pair.h"
#include "sph_riemann_particle_states.h"

#include "core/eos.h"
#include "core/gas_pair_terms.h"
#include "core/heat_exchange.h"
#include "core/kernel.h"
#include "core/reconstruction.h"
#include "core/volume_weights.h"

#include <memory>
#include <string>
#include <vector>

namespace RiemannSPH {
struct SolidParticle;    // core/solid_pair_terms.h
struct Vec3;             // core/strength.h
}    // namespace RiemannSPH

namespace LAMMPS_NS {

// cmake -D RIEMANN_SPH_PHYSICS=gas defines RIEMANN_SPH_GAS_ONLY: the pair loop is then
// compiled for gas dynamics only, without the strength (ELASTIC) and heat specialisations
// (tools/bench measures what the full build costs a gas scene against it)
#ifdef RIEMANN_SPH_GAS_ONLY
inline constexpr bool STRENGTH_AND_HEAT_COMPILED = false;
#else
inline constexpr bool STRENGTH_AND_HEAT_COMPILED = true;
#endif

class PairSPHRiemann : public Pair {
 public:
  PairSPHRiemann(class LAMMPS *);
  ~PairSPHRiemann() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;

  // interface used by fix sph/riemann and the computes
  int kernel_dimension() const { return kernel_dim; }
  const RiemannSPH::Material &material_of_type(int itype) const
  {
    return materials[type_material[itype]];
  }
  double particle_diameter(int i) const;
  // the owned particles' smallest and largest coordinates over all ranks
  void particle_extents(double *lo_all, double *hi_all) const;
  // the diameter the kernel takes for particle i (owned or ghost): D of (B.1) times the
  // factor of spacing sparsest (core/kernel_sampling.h; 1 otherwise)
  double kernel_diameter(int i) const { return kernel_factor_of(i) * particle_diameter(i); }
  double kernel_factor_of(int i) const;
  // the per-particle state (pressure, sound speed, impedances, diameter) that the pair
  // fills at each force call and the fix reads (sph_riemann_particle_states.h)
  SPHRiemannParticleStates *particle_states() { return states.get(); }
  // the size-based neighbour list (core/neighbour_reach.h)
  void set_list_radii(bool setup);
  // the setup of a simulation's start (timestep 0): the density sums are iterated to their
  // fixed point and the setup's list has room for them; a continuing run keeps its state
  bool setup_at_start() const;
  // before the next step: whether the list must be rebuilt, and the largest diameter an owned
  // particle may reach by the next force call
  struct ListOutlook {
    bool rebuild;
    double largest_diameter;
  };
  ListOutlook list_outlook(double dt) const;
  // the one cutoff of the bins and ghosts: the diameter it has room for, the diameter the
  // first step of a simulation sizes it from, and its resizing
  double diameter_limit() const;
  double setup_reach_diameter(double dt) const;
  void resize_reach(double dmax);
  double particle_pressure(int i) const;
  int plane_stress() const { return plane_stress_on; }
  // pair_style ... wall: the atom type's particles are walls (core/wall_pressure.h)
  bool is_wall_type(int itype) const { return !type_wall.empty() && type_wall[itype]; }
  // strength: (A.4) deviatoric stress rate (6, Voigt) and (A.6) rotation rate (3) of owned
  // particle i from the last force call
  static constexpr int STRESS_RATE_COLUMNS = 9;
  const double *stress_rate(int i) const { return stress_rates[i]; }
  // method muscl's solids: the correction matrix L_i of owned particle i (6 entries) from the
  // last force call's gradient pass
  const double *correction(int i) const { return gradients[i]; }
  double memory_usage() override;
  void finish() override;
  int transport() const { return transport_contact; }
  enum Method { METHOD_PAPER = 0, METHOD_MUSCL = 1 };
  int method_in_use() const { return method; }
  // method muscl for gases: the density is summed over the neighbours
  // (pair_sph_riemann_density.cpp), the fix does not integrate it; liquids and solids, whose
  // bodies have free surfaces, integrate it ((14), d rho/dt = -rho div v)
  bool density_summation() const { return method == METHOD_MUSCL && !strength_on && gas_scene; }
  // method muscl for materials with a shear modulus (core/solid_gradient_terms.h)
  bool solid_muscl() const { return method == METHOD_MUSCL && strength_on; }
  void transport_correction(int i, double *correction) const;
  RiemannSPH::HeatModel heat_model() const { return heat; }
  int mechanics() const { return mechanics_on; }
  double smoothing_factor() const { return smoothing; }
  RiemannSPH::KernelShape kernel_shape_in_use() const { return kernel_shape; }
  int contact_solver() const { return solver; }

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  enum Solver { ACOUSTIC = 0, EXACT = 1, MEAN = 2, TWO_SHOCK = 3, NO_MECHANICS = 4, ELASTIC = 5 };
  int strength() const { return strength_on; }

 protected:
  // the keywords as given (NOT_GIVEN: the default of the method, resolved in init_style)
  static constexpr int NOT_GIVEN = -1;
  int method_choice, solver_choice, continuity_choice, correction_choice, limiter_choice,
      work_choice, kernel_shape_choice, volume_choice, spacing_choice;
  double smoothing_choice, growth_choice, artificial_stress_choice;
  // in effect for this run
  int method;                    // METHOD_PAPER or METHOD_MUSCL
  int gas_scene;                 // every material is an ideal gas
  int limiter;                   // RiemannSPH::Limiter of the reconstruction (method muscl)
  int kernel_dim;                // 1, 2 or 3; 0 = domain dimension
  double growth;                 // room for the largest diameter to grow before the cutoff
                                 // is enlarged (core/neighbour_reach.h)
  double smoothing;              // h = smoothing * (D_i + D_j) / 2; 1 in the paper (48)
  double continuity_factor;      // the factor 2 of eq. (14)
  int continuity_mean;           // 1: standard continuity (6) with pair-mean velocities
  int solver;                    // contact solution: acoustic (10)-(11), exact, or pair means
  int dissipation_limited;       // solver acoustic for liquids: Zhang-Hu-Adams's limited P*
  double viscosity_quadratic;    // artificial viscosity (53) of solver mean: 20 in the paper
  double viscosity_linear;       //   and 0.5
  RiemannSPH::HeatModel heat;    // heat conduction: none, (40) or (46)
  int mechanics_on;              // 0: heat conduction alone, no forces or density rates
  int strength_on;               // some material has a shear modulus: elastic-plastic contacts
  int interface_slip;            // default for contacts of different materials: no shear (55)
  int plane_stress_on;           // 2D solids: thin plate, sigma^zz = 0 (P = S^zz)
  int transport_contact;         // particles move with the mean of their contact velocities
  int gradient_correction;       // renormalised kernel gradient (L = M^-1 per particle)
  int work_volume;               // method muscl fluids: core/gas_pair_terms.h work volume
  int volume_entropy;            // method muscl gases: entropy-weighted volumes (volume_weights.h)
  int kernel_sampling_on;    // method muscl gases in 2D/3D: spacing sparsest (kernel_sampling.h)
  double artificial_stress_epsilon;    // method muscl solids: epsilon of GMS (4.11), 0: off
  // walls: atom types whose pressure is extrapolated from the fluid (core/wall_pressure.h)
  std::string wall_types;         // as given ("" = none), resolved in init_style
  std::vector<char> type_wall;    // (ntypes+1): the type is a wall
  const double *fluid_gravity;    // fix gravity's acceleration vector (force/mass), or null
  // interface/pair: per pair of materials, slip (1) or bonded (0), overriding interface
  std::vector<std::pair<std::pair<std::string, std::string>, int>> interface_pairs;
  // the kernel of every pass: the cubic spline (47) (default) or Wendland C2 (core/kernel.h)
  RiemannSPH::KernelShape kernel_shape;
  std::vector<char> type_pair_slip;    // (ntypes+1)^2: free slip (55) between the two types
  // what the pair's own communication carries
  enum class CommPayload {
    VISCOUS_PRESSURE,     // solver mean: strain rate (reverse), viscous pressure (forward), 1
    DEVIATORIC_STRESS,    // strength: S (forward, 6), its rate and the rotation rate (reverse, 9)
    TRANSPORT_SUMS,       // transport contact: the sums of the contact corrections (reverse, 4)
    TENSILE_STRESS,       // method muscl solids: the artificial stress R (forward, 6)
    GRADIENTS,            // correction matrix and gradients (reverse sums, forward results)
    DENSITY,              // density summation: sum W (reverse, 1), rho (forward, 1)
    ENTROPY,              // volume entropy: A and the density of the weights (forward, 2)
    ENTROPY_RATE,         // volume entropy: dA/dt (reverse, 1)
    WALL_PRESSURE,        // walls: the sums (reverse, 15), the pressure and normal (forward, 4)
    KERNEL_FACTOR,        // spacing sparsest: a (forward, 1)
    SAMPLING              // spacing sparsest: the sampling sums (reverse, sampling_row_columns())
  };
  CommPayload comm_payload;
  int gradient_columns;    // columns of 'gradients' in use: 6 (correction) or GRADIENT_COLUMNS
  double cut_global;

  std::vector<RiemannSPH::Material> materials;
  std::vector<int> type_material;    // material index for each atom type (1-based)
  std::string materials_file;

  int nmax;
  // pressure, impedances, temperature and diameter of owned and ghost particles
  std::unique_ptr<SPHRiemannParticleStates> states;
  double *strain_rate;        // solver mean: (1/rho) d rho/dt of (6), for the viscosity (53)
  double **stress_rates;      // strength: dS/dt (A.4) and omega (A.6), STRESS_RATE_COLUMNS
  double **transport_sums;    // transport contact: sum w U* (3) and sum w (1)
  double **tensile_stress;    // artificial stress R (6, Voigt) of core/artificial_stress.h
  // correction gradient / method muscl: L of each particle (6, Voigt), then the corrected
  // gradients of rho (3, at 6), P (3, at 9) and the velocity (9, d v_a / d x_b at 12 + 3 a + b)
  static constexpr int GRADIENT_COLUMNS = 21;
  double **gradients;
  // method muscl's fluids: the pairs within their support as the gradient pass found them
  // (neighbour j, distance and kernel derivative; those of list entry ii
  // from supported_begin[ii]), which the pair loop eval<> then walks instead of the list
  struct SupportedPair {
    int j;
    double r, dw;
  };
  std::vector<SupportedPair> supported_pairs;
  std::vector<int> supported_begin;
  // volume entropy: each particle's entropy function A (column 0), its rate dA/dt of the last
  // force call (1) and the density its weights were taken at (2), kept with the atoms by an
  // internal fix STORE/ATOM; of owned and ghost particles: A and that density (2 columns),
  // dA/dE and the sums of dA/dt of the pair loop, the weights
  class FixStoreAtom *entropy_store;
  std::string entropy_store_id;
  int integrated_groupbit;    // the groups fix sph/riemann integrates: only they are weighted
  double **entropy_states;
  double *entropy_factor, *entropy_rate;
  std::vector<RiemannSPH::WeightedParticle> weighted;
  void prepare_volume_weights(int nall);
  void take_data_entropies();
  void prepare_entropy_rates(int nall);
  void keep_entropy_rates();
  RiemannSPH::PairVolumeWeights volume_weights_of(int i, int j) const
  {
    return RiemannSPH::volume_weights(weighted[i], weighted[j]);
  }
  // spacing sparsest (core/kernel_sampling.h): each particle's factor a on its diameter in
  // the kernel, kept with the atoms by an internal fix STORE/ATOM (0: not set, a = 1); of
  // owned and ghost particles: a, and the sampling sums of the density pass
  class FixStoreAtom *factor_store;
  double *kernel_factors;
  double **sampling_sums;
  int sampling_columns_allocated;    // columns of the rows of sampling_sums as allocated
  // the columns of a row of sampling_sums: 7 with the 2d kernel, 11 with the 3d one
  int sampling_row_columns() const;
  void share_kernel_factors(int nall);
  void take_data_kernel_factors();
  template <int DIM> void update_kernel_factors();
  bool keep_supported_pairs() const { return reconstruct() && mechanics_on && !strength_on; }
  // a 2d kernel in a 2d simulation (z = 0 for every atom): the passes that take x and y only
  bool in_plane() const;
  std::vector<double> type_shock_a, type_shock_b;    // two-shock solver: W(w) of each type
  std::vector<double> type_pressure_floor;           // lowest contact pressure of each type
  std::vector<double> type_gamma;                    // solver exact: gamma of each atom type
  std::vector<double> type_cv, type_lambda;          // heat: Cv and lambda of each atom type
  std::vector<double> type_shear;                    // strength: G of each atom type

  bool reconstruct() const
  {
    return method == METHOD_MUSCL && limiter != static_cast<int>(RiemannSPH::Limiter::NONE);
  }
  // the gradient pass computes the fields' gradients, not only L: for the reconstruction,
  // and for the velocity gradient that the elastic terms of method muscl are made of
  bool gradient_fields() const { return reconstruct() || solid_muscl(); }
  bool artificial_stress_on() const { return solid_muscl() && artificial_stress_epsilon > 0.0; }
  double **comm_array(int &columns) const;
  double *one_column_sums() const;
  void set_defaults();
  void resolve_method();
  void allocate();
  void read_materials(const std::string &file);
  void choose_skin(double dmax);
  void compute_particle_states(int nall);
  void apply_plane_stress();
  void grow_per_atom_arrays();
  template <int DIM, bool FIELDS, bool PLANAR, bool BODIES = false> void compute_gradients();
  // SAMPLED: spacing sparsest's sampling sums are taken in this pass
  template <int DIM, bool PLANAR, bool WEIGHTED> double sum_density(bool sampled);
  double *density_sums;    // density summation: sum_j W_ij of each particle
  bool walls_on() const { return !wall_types.empty(); }
  // fluids: the wall pass extrapolates the wall pressures; solids: each wall particle takes
  // the mirror image of the body particle in each of its pairs (no wall pass)
  bool fluid_walls() const { return walls_on() && !strength_on; }
  bool solid_walls() const { return walls_on() && strength_on; }
  // method muscl's solids: whether the slipping contact (or the wall) of particles i and j
  // along e would pull (core/solid_pair_terms.h); out of line, off the pair loops' hot path
  bool slip_contact_opens(int i, int j, bool wall_i, bool wall_j, double ex, double ey,
                          double ez) const;
  // the same of the two sides as the pair sees them (a wall side its mirror image)
  bool slip_contact_opens(const RiemannSPH::SolidParticle &side_i,
                          const RiemannSPH::SolidParticle &side_j, const RiemannSPH::Vec3 &e) const;
  // walls, per wall particle: the sums of (27) (2), its unit normal axis after the wall pass
  // (3, at 2; its pressure goes to 'pressure'), the moments of its wall neighbours (10)
  static constexpr int MOMENTS = 5;
  static constexpr int WALL_COLUMNS = MOMENTS + 10;
  double **wall_sums;
  void resolve_walls();
  template <int DIM> void extrapolate_wall_pressures();
  // the list checks (core/neighbour_reach.h): x at the last build (3, of owned and ghost
  // particles), the half-support at the force call before the last and at the last (2, of
  // each owned particle)
  static constexpr int LIST_STATE_COLUMNS = 5;
  double **list_state;
  bigint held_kernels = 0;    // the owned kernels hold_listed_reach held in this run
  void start_list_state();
  void hold_listed_reach(int nall);
  double moved_since_build(int i) const;
  void widen_box_across(double dmax, double reach);
  double growth_in_one_step(int i, double dt) const;
  void finish_list_state();
  template <int DIM> void compute_diameters(int nall);
  void coincident_atoms_error(int i, int j) const;
  template <int DIM> void compute_passes(int nall, bool viscous);
  template <int DIM, int NEWTON_PAIR, RiemannSPH::ContinuityForm CONTINUITY, int SOLVER,
            RiemannSPH::HeatModel HEAT, bool RECONSTRUCT, bool PLANAR = false>
  void eval();
  template <int DIM, int NEWTON_PAIR, RiemannSPH::ContinuityForm CONTINUITY, int SOLVER,
            bool RECONSTRUCT, bool PLANAR = false>
  void eval_heat_dispatch();
  template <int DIM> void eval_dispatch();
  template <int DIM, int SOLVER> void eval_continuity_dispatch(int newton);
  template <int DIM, int NEWTON_PAIR> void strain_rate_pass();
  template <int DIM> void add_artificial_viscosity();
};

}    // namespace LAMMPS_NS

#endif
