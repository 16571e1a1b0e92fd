/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   atom_style sph/riemann: particles of the contact-Riemann SPH method of
   Parshikov & Medin (2002).  See doc/atom_style_sph_riemann.md.
------------------------------------------------------------------------- */

#ifndef LMP_ATOM_VEC_SPH_RIEMANN_H
#define LMP_ATOM_VEC_SPH_RIEMANN_H

#include "atom_vec.h"

#include <unordered_map>
#include <vector>

namespace LAMMPS_NS {

class AtomVecSPHRiemann : public AtomVec {
 public:
  static constexpr const char *style_name = "sph/riemann";

  AtomVecSPHRiemann(class LAMMPS *);
  ~AtomVecSPHRiemann() override;

  void grow_pointers() override;
  void force_clear(int, size_t) override;
  void create_atom_post(int) override;
  void data_atom(double *, imageint, const std::vector<std::string> &, std::string &) override;
  void data_atom_post(int) override;
  void pack_data(double **) override;
  void pack_vel(double **) override;
  int property_atom(const std::string &) override;
  void pack_property_atom(int, double *, int, int) override;
  void write_data(FILE *, int, double **) override;

  // per-atom fields that LAMMPS's Atom class does not have
  double **sdev;    // deviatoric stress S: xx, yy, zz, xy, xz, yz (tension positive)
  double **fsph;    // force of pair sph/riemann alone (for the energy-consistent update)

  // the atom style of this LAMMPS instance, or nullptr when it is another one
  static AtomVecSPHRiemann *instance(class LAMMPS *);

  // pair_style sph/riemann volume entropy: the ID of its fix STORE/ATOM (the entropy
  // function A of each particle in column 0), and the A values that read_data found in the
  // '# sph/riemann' tails of this rank's Atoms lines, by atom ID, until the pair takes them
  static constexpr const char *entropy_store_id = "SPH_RIEMANN_ENTROPY";
  std::unordered_map<tagint, double> data_entropy;
  // pair_style sph/riemann spacing sparsest: the same for each particle's kernel factor a
  // (its store's one value; the tail's ninth value, after A or 0 where there is none)
  static constexpr const char *kernel_factor_store_id = "SPH_RIEMANN_KERNEL_FACTOR";
  std::unordered_map<tagint, double> data_kernel_factor;

 private:
  double *rmass, *rho, *drho, *esph, *desph, *temperature;
  double **vest;
  void add_field(const std::string &name, double ***address, int cols);

  // sdev and fsph are also Atom custom arrays d2_sdev, d2_fsph (set, dump custom,
  // extract_atom): the custom entries point at the AtomVec's own arrays
  int sdev_custom, fsph_custom;
  int alias_custom(const std::string &name, int cols);
  void point_custom(int index, double **array);

  // write_data: the temperature and deviator (and entropy function) of the atoms that carry
  // one, by atom ID, gathered on rank 0 for the '# sph/riemann' tail of their Atoms lines
  std::unordered_map<tagint, std::vector<double>> data_tail;
};

}    // namespace LAMMPS_NS

#endif
