/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   fix sph/riemann: time integration of the contact-Riemann SPH equations
   with the paper's explicit scheme (B.11)-(B.17) or kick-drift-kick.
   See doc/fix_sph_riemann.md.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_SPH_RIEMANN_H
#define LMP_FIX_SPH_RIEMANN_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixSPHRiemann : public Fix {
 public:
  FixSPHRiemann(class LAMMPS *, int, char **);
  ~FixSPHRiemann() override;

  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void initial_integrate(int) override;
  void pre_force(int) override {}
  void post_integrate() override;
  void final_integrate() override;
  void end_of_step() override;
  void reset_dt() override;
  double compute_scalar() override;

  // global restart: the scheme and whether a KDK prediction is stored
  void write_restart(FILE *) override;
  void restart(char *) override;

  // per-atom state of the KDK scheme (migrates with the atoms, restarts)
  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 protected:
  static constexpr double BIG = 1.0e300;    // no time step limit / no extent yet
  enum Scheme { EULER = 0, KDK = 1 };
  int scheme;
  int scheme_given;    // scheme keyword given (else: kdk for method muscl, euler for paper)
  int kdk_storage;     // 'stored' allocated, with its callbacks and restart data
  void allocate_kdk_storage();
  void free_kdk_storage();
  double beta;         // Courant factor of (B.17)
  int beta_given;      // beta set by keyword (else the default of the scheme)
  double beta_heat;    // Courant factor of the thermal step (41)
  int beta_heat_given;
  int from_temperature;               // set E = Cv T at the first setup
  int energy_set_from_temperature;    // done
  int adapt;                          // set the time step by (B.17) every step
  int energy_paper;                   // 1: E += dt dE/dt as printed; 0: energy-consistent update
  double dtmax;                       // upper bound on the adaptive time step (0 = none)
  double tstop;                       // adaptive steps land exactly on this time (0 = none)
  double reach_wanted;    // > 0: the pair's cutoff is enlarged for this diameter at the next build
  int have_prediction;    // KDK: 'stored' holds the predicted state of the last force call
  // KDK: [0] density, [1] energy, [2-7] deviatoric stress (half step or prediction)
  static constexpr int STORED_COLUMNS = 8;
  double **stored;
  class PairSPHRiemann *pair;
  class AtomVecSPHRiemann *avec;    // looked up once: kick and update_stress run per atom

  void kick(int, double);
  void stable_timestep_set();
  void set_timestep(double stable_dt);
  double stable_timestep();
  double local_stable_timestep();
  void swap_stored();
  void velocities_of_other_fixes();
  void swap_stored(int i);
  void store_state(int i);
  void check_state(int i);
  void check_initial_state();
  void check_particle_spacing();
  void check_kernel_dimension();
  std::vector<char> type_ideal_gas;    // per atom type: the material is an ideal gas
  // per atom type: a solid of method muscl with the 2D or 3D kernel, whose particles' sound
  // speeds (B.17) takes times sqrt(lambda_max(L_i)) (core/correction_stiffness.h)
  std::vector<char> type_corrected_solid;
  int negative_energy_warned;    // solver mean: a negative gas energy was reported
  void update_temperature(int i);
  void update_stress(int i, double dt);
  void set_initial_stress();
  std::vector<std::string> stress_variables;    // keyword stress: atom-style variables
  int stress_set;
};

}    // namespace LAMMPS_NS

#endif
