/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.
   atom_style sph/riemann.
------------------------------------------------------------------------- */

#include "atom_vec_sph_riemann.h"
#include "sph_riemann_gather.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_store_atom.h"
#include "lammps.h"
#include "memory.h"
#include "modify.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
// names of the per-atom values for compute property/atom, in index order
const char *const property_names[] = {"rho",   "drho",  "esph",  "desph", "sxx",   "syy",
                                      "szz",   "sxy",   "sxz",   "syz",   "fsphx", "fsphy",
                                      "fsphz", "vestx", "vesty", "vestz"};
constexpr int nproperties = sizeof(property_names) / sizeof(property_names[0]);
}    // namespace

/* ---------------------------------------------------------------------- */

AtomVecSPHRiemann::AtomVecSPHRiemann(LAMMPS *lmp) :
    AtomVec(lmp), sdev(nullptr), fsph(nullptr), sdev_custom(-1), fsph_custom(-1)
{
  molecular = Atom::ATOMIC;
  mass_type = PER_ATOM;
  forceclearflag = 1;

  atom->rmass_flag = 1;
  atom->rho_flag = 1;
  atom->esph_flag = 1;
  atom->vest_flag = 1;
  atom->temperature_flag = 1;
  // radius: how far the particle reaches in the size-based neighbour list of pair
  // sph/riemann (set by the pair at every list build; not an input)
  atom->radius_flag = 1;

  add_field("sdev", &sdev, 6);
  add_field("fsph", &fsph, 3);

  // Forward communication carries what the pair loop reads of ghosts
  // (density, energy, velocity estimate); reverse communication carries
  // the pair rates.  sdev is carried with the atom (exchange, restart) but
  // not yet communicated: no fluid scene needs it.
  fields_grow = {"radius", "rmass",       "rho",  "drho", "esph",
                 "desph",  "temperature", "vest", "sdev", "fsph"};
  fields_copy = {"radius", "rmass",       "rho",  "drho", "esph",
                 "desph",  "temperature", "vest", "sdev", "fsph"};
  fields_comm = {"rho", "esph", "vest"};
  fields_comm_vel = {"rho", "esph", "vest"};
  fields_reverse = {"drho", "desph", "fsph"};
  fields_border = {"radius", "rmass", "rho", "esph", "vest"};
  fields_border_vel = {"radius", "rmass", "rho", "esph", "vest"};
  fields_exchange = {"radius", "rmass", "rho", "esph", "temperature", "vest", "sdev"};
  fields_restart = {"rmass", "rho", "esph", "temperature", "vest", "sdev"};
  fields_create = {"radius", "rmass",       "rho",  "drho", "esph",
                   "desph",  "temperature", "vest", "sdev", "fsph"};
  fields_data_atom = {"id", "type", "rho", "esph", "rmass", "x"};
  fields_data_vel = {"id", "v"};

  setup_fields();

  sdev_custom = alias_custom("sdev", 6);
  fsph_custom = alias_custom("fsph", 3);
}

/* ----------------------------------------------------------------------
   the custom entries must not free the AtomVec's arrays (Atom frees the
   custom arrays after deleting the AtomVec)
------------------------------------------------------------------------- */

AtomVecSPHRiemann::~AtomVecSPHRiemann()
{
  point_custom(sdev_custom, nullptr);
  point_custom(fsph_custom, nullptr);
}

/* ----------------------------------------------------------------------
   register NAME as an Atom custom per-atom array of COLS doubles (d2_NAME),
   reusing the entry a previous atom_style command made; its storage is the
   AtomVec's field (point_custom), so the array add_custom allocated goes
------------------------------------------------------------------------- */

int AtomVecSPHRiemann::alias_custom(const std::string &name, int cols)
{
  int flag = 0, found_cols = 0;
  int index = atom->find_custom(name.c_str(), flag, found_cols);
  if (index < 0) {
    index = atom->add_custom(name.c_str(), 1, cols, 0);
  } else if (flag != 1 || found_cols != cols) {
    error->all(FLERR,
               "atom_style {}: a custom per-atom property '{}' (fix property/atom) exists "
               "already; the style needs that name for its own field",
               style_name, name);
  }
  memory->destroy(atom->darray[index]);
  atom->darray[index] = nullptr;
  return index;
}

void AtomVecSPHRiemann::point_custom(int index, double **array)
{
  if (index >= 0 && index < atom->ndarray && atom->daname[index]) atom->darray[index] = array;
}

/* ----------------------------------------------------------------------
   register a per-atom array with Atom; a second atom_style command would
   otherwise leave a stale entry pointing into the deleted AtomVec
------------------------------------------------------------------------- */

void AtomVecSPHRiemann::add_field(const std::string &name, double ***address, int cols)
{
  auto match =
      std::find_if(atom->peratom.begin(), atom->peratom.end(), [&name](const Atom::PerAtom &p) {
        return p.name == name;
      });
  if (match != atom->peratom.end()) {
    match->address = address;
    match->cols = cols;
  } else {
    atom->add_peratom(name, address, Atom::DOUBLE, cols);
  }
}

/* ---------------------------------------------------------------------- */

AtomVecSPHRiemann *AtomVecSPHRiemann::instance(LAMMPS *lmp)
{
  if (!lmp->atom->avec || !lmp->atom->atom_style) return nullptr;
  if (strcmp(lmp->atom->atom_style, style_name) != 0) return nullptr;
  return dynamic_cast<AtomVecSPHRiemann *>(lmp->atom->avec);
}

/* ---------------------------------------------------------------------- */

void AtomVecSPHRiemann::grow_pointers()
{
  rmass = atom->rmass;
  rho = atom->rho;
  drho = atom->drho;
  esph = atom->esph;
  desph = atom->desph;
  temperature = atom->temperature;
  vest = atom->vest;
  point_custom(sdev_custom, sdev);
  point_custom(fsph_custom, fsph);
}

/* ----------------------------------------------------------------------
   clear the pair rates starting at atom N; nbytes is for one double each
------------------------------------------------------------------------- */

void AtomVecSPHRiemann::force_clear(int n, size_t nbytes)
{
  memset(&drho[n], 0, nbytes);
  memset(&desph[n], 0, nbytes);
  memset(&fsph[n][0], 0, 3 * nbytes);
}

/* ----------------------------------------------------------------------
   create_atoms: mass and density are left at zero on purpose, so that a
   run without 'set ... mass' and 'set ... sph/rho' stops with an error
------------------------------------------------------------------------- */

void AtomVecSPHRiemann::create_atom_post(int ilocal)
{
  rmass[ilocal] = 0.0;
  rho[ilocal] = 0.0;
}

/* ----------------------------------------------------------------------
   Atoms line: id type rho esph mass x y z [ix iy iz]
     [# sph/riemann T sxx syy szz sxy sxz syz [A [a]]]
   The tail after '#' carries the temperature and the deviatoric stress, and
   for pair_style sph/riemann volume entropy the particle's entropy function
   A, for spacing sparsest its kernel factor a after A (0 where there is no
   A) (kept here by atom ID until the pair takes them): LAMMPS checks that every
   line has the word count of fields_data_atom (or 3 more), so optional
   columns can only follow a '#', which LAMMPS skips and passes on here;
   files without it (all earlier ones) read as before, with T = S = 0.  Any
   other comment after '#' is ignored.
------------------------------------------------------------------------- */

void AtomVecSPHRiemann::data_atom(double *coord, imageint imagetmp,
                                  const std::vector<std::string> &values, std::string &extract)
{
  AtomVec::data_atom(coord, imagetmp, values, extract);    // calls data_atom_post
  const int ilocal = atom->nlocal - 1;
  std::size_t k = 0;
  while (k < values.size() && values[k][0] != '#') k++;
  if (k + 1 >= values.size() || values[k] != "#" || values[k + 1] != style_name) return;
  const std::size_t first = k + 2;
  const std::size_t count = values.size() - first;
  if (count < 7 || count > 9)
    error->one(FLERR,
               "Atoms section of data file: atom {}: '# {}' must be followed by 7 values "
               "(temperature sxx syy szz sxy sxz syz), 8 (and the entropy function A) or 9 (and "
               "the kernel factor a), not {}",
               atom->tag[ilocal], style_name, count);
  double tail[9];
  for (std::size_t m = 0; m < count; m++) {
    const std::string &word = values[first + m];
    if (!utils::is_double(word))
      error->one(FLERR, "Atoms section of data file: atom {}: '{}' after '# {}' is not a number",
                 atom->tag[ilocal], word, style_name);
    tail[m] = utils::numeric(FLERR, word, false, lmp);
    // A > 0 (or 0 for none before a kernel factor), a >= 1
    const bool bad = (m == 7 && !(tail[m] > 0.0 || (count == 9 && tail[m] == 0.0))) ||
        (m == 8 && !(tail[m] >= 1.0));
    if (!std::isfinite(tail[m]) || bad)
      error->one(FLERR, "Atoms section of data file: atom {} has {} {}", atom->tag[ilocal],
                 m == 0       ? "temperature"
                     : m < 7  ? "deviatoric stress"
                     : m == 7 ? "entropy function A"
                              : "kernel factor a (at least 1)",
                 word);
  }
  temperature[ilocal] = tail[0];
  for (int m = 0; m < 6; m++) sdev[ilocal][m] = tail[1 + m];
  if (count >= 8 && tail[7] > 0.0) data_entropy[atom->tag[ilocal]] = tail[7];
  if (count == 9) data_kernel_factor[atom->tag[ilocal]] = tail[8];
}

/* ---------------------------------------------------------------------- */

void AtomVecSPHRiemann::data_atom_post(int ilocal)
{
  if (!(rmass[ilocal] > 0.0) || !std::isfinite(rmass[ilocal]))
    error->one(FLERR,
               "Atoms section of data file: atom {} has mass {}; atom_style {} needs mass > 0",
               atom->tag[ilocal], rmass[ilocal], style_name);
  if (!(rho[ilocal] > 0.0) || !std::isfinite(rho[ilocal]))
    error->one(FLERR,
               "Atoms section of data file: atom {} has density {}; atom_style {} needs rho > 0",
               atom->tag[ilocal], rho[ilocal], style_name);
  if (!std::isfinite(esph[ilocal]))
    error->one(FLERR, "Atoms section of data file: atom {} has internal energy {}",
               atom->tag[ilocal], esph[ilocal]);
  vest[ilocal][0] = vest[ilocal][1] = vest[ilocal][2] = 0.0;
  drho[ilocal] = desph[ilocal] = 0.0;
  for (int k = 0; k < 6; k++) sdev[ilocal][k] = 0.0;
  for (int k = 0; k < 3; k++) fsph[ilocal][k] = 0.0;
  temperature[ilocal] = 0.0;
}

/* ---------------------------------------------------------------------- */

int AtomVecSPHRiemann::property_atom(const std::string &name)
{
  for (int k = 0; k < nproperties; k++)
    if (name == property_names[k]) return k;
  return -1;
}

/* ---------------------------------------------------------------------- */

void AtomVecSPHRiemann::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  auto value = [&](int i) -> double {
    switch (index) {
      case 0:
        return rho[i];
      case 1:
        return drho[i];
      case 2:
        return esph[i];
      case 3:
        return desph[i];
      case 4:
      case 5:
      case 6:
      case 7:
      case 8:
      case 9:
        return sdev[i][index - 4];
      case 10:
      case 11:
      case 12:
        return fsph[i][index - 10];
      case 13:
      case 14:
      case 15:
        return vest[i][index - 13];
      default:
        return 0.0;
    }
  };
  for (int i = 0, n = 0; i < nlocal; i++, n += nvalues)
    buf[n] = (mask[i] & groupbit) ? value(i) : 0.0;
}

/* ----------------------------------------------------------------------
   write_data, on every rank: the Atoms values of fields_data_atom, and on
   rank 0 the temperature and deviator of every atom that has one (not
   zero), and its entropy function A where pair_style sph/riemann volume
   entropy keeps one and its kernel factor a where spacing sparsest has
   enlarged it, for the '# sph/riemann' tail of its line (the buffer
   of write_data has room for fields_data_atom only)
------------------------------------------------------------------------- */

void AtomVecSPHRiemann::pack_data(double **buf)
{
  AtomVec::pack_data(buf);
  const int nlocal = atom->nlocal;
  auto *store = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(entropy_store_id));
  const double *const *entropy = store ? store->astore : nullptr;
  auto *factors = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(kernel_factor_store_id));
  // per atom: its ID, the count of its values (7, 8 or 9) and the values
  std::vector<double> mine;
  for (int i = 0; i < nlocal; i++) {
    // A and a read from a data file that no pair has taken yet, else the pair's
    const auto stashed = data_entropy.find(atom->tag[i]);
    const double a = stashed != data_entropy.end() ? stashed->second
        : entropy                                  ? entropy[i][0]
                                                   : 0.0;
    const auto stashed_factor = data_kernel_factor.find(atom->tag[i]);
    const double factor = stashed_factor != data_kernel_factor.end() ? stashed_factor->second
        : factors                                                    ? factors->vstore[i]
                                                                     : 0.0;
    const bool has_entropy = a > 0.0, has_factor = factor > 1.0;
    bool any = has_entropy || has_factor || temperature[i] != 0.0;
    for (int m = 0; m < 6; m++) any = any || sdev[i][m] != 0.0;
    if (!any) continue;
    mine.push_back(ubuf(atom->tag[i]).d);
    mine.push_back(has_factor ? 9.0 : has_entropy ? 8.0 : 7.0);
    mine.push_back(temperature[i]);
    for (int m = 0; m < 6; m++) mine.push_back(sdev[i][m]);
    if (has_entropy || has_factor) mine.push_back(a);
    if (has_factor) mine.push_back(factor);
  }
  const std::vector<double> all = RiemannSPHGather::gather_values(world, mine, 0);
  data_tail.clear();
  if (comm->me == 0)
    for (std::size_t n = 0; n < all.size();) {
      const auto values = static_cast<int>(all[n + 1]);
      data_tail[static_cast<tagint>(ubuf(all[n]).i)].assign(&all[n + 2], &all[n + 2 + values]);
      n += 2 + values;
    }
}

/* ----------------------------------------------------------------------
   write_data packs the velocities after the atoms: the tails are written
------------------------------------------------------------------------- */

void AtomVecSPHRiemann::pack_vel(double **buf)
{
  data_tail.clear();
  AtomVec::pack_vel(buf);
}

/* ----------------------------------------------------------------------
   Atoms section of write_data: like AtomVec::write_data, but every double
   in the shortest form that reads back exactly (AtomVec prints 16 digits),
   so that write_data -> read_data round-trips bit for bit.  The fields are
   fields_data_atom: id type rho esph mass x y z, then the image flags, then
   for atoms with a temperature or deviator '# sph/riemann T sxx syy szz sxy sxz syz', and
   A after them where the atom has an entropy function.
------------------------------------------------------------------------- */

void AtomVecSPHRiemann::write_data(FILE *fp, int n, double **buf)
{
  for (int i = 0; i < n; i++) {
    const tagint id = ubuf(buf[i][0]).i;
    utils::print(fp, "{} {}", id, ubuf(buf[i][1]).i);
    utils::print(fp, " {} {} {} {} {} {}", buf[i][2], buf[i][3], buf[i][4], buf[i][5], buf[i][6],
                 buf[i][7]);
    utils::print(fp, " {} {} {}", ubuf(buf[i][8]).i, ubuf(buf[i][9]).i, ubuf(buf[i][10]).i);
    const auto tail = data_tail.find(id);
    if (tail != data_tail.end()) {
      utils::print(fp, " # {}", style_name);
      for (double value : tail->second) utils::print(fp, " {}", value);
    }
    fputs("\n", fp);
  }
}
