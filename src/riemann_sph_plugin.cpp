/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS: plugin registration.

   PLUGIN registers pair, fix and compute styles; atom styles it does not
   know, so the atom style is inserted into Atom::avec_map directly.  PLUGIN
   also keeps one process-wide list of loaded plugins and skips the
   registration for a second LAMMPS instance in the same process (Python
   users create several); the styles are therefore also inserted into this
   instance's own style maps.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "atom.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "version.h"

#include "atom_vec_sph_riemann.h"
#include "compute_sph_riemann_atom.h"
#include "fix_sph_riemann.h"
#include "pair_sph_riemann.h"

using namespace LAMMPS_NS;

static Pair *pair_sph_riemann_creator(LAMMPS *lmp)
{
  return new PairSPHRiemann(lmp);
}

static Fix *fix_sph_riemann_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixSPHRiemann(lmp, argc, argv);
}

static Compute *compute_sph_riemann_atom_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeSPHRiemannAtom(lmp, argc, argv);
}

static AtomVec *atom_vec_sph_riemann_creator(LAMMPS *lmp)
{
  return new AtomVecSPHRiemann(lmp);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto lammps = static_cast<LAMMPS *>(lmp);
  auto register_style = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;

  (*lammps->atom->avec_map)[AtomVecSPHRiemann::style_name] = &atom_vec_sph_riemann_creator;

  plugin.version = LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "sph/riemann";
  plugin.info = "contact-Riemann SPH pair style (Parshikov & Medin 2002)";
  plugin.author = "riemann-sph developers";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_sph_riemann_creator;
  plugin.handle = handle;
  (*register_style)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "sph/riemann";
  plugin.info = "contact-Riemann SPH integrator (Parshikov & Medin 2002)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_sph_riemann_creator;
  (*register_style)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "sph/riemann/atom";
  plugin.info = "per-particle pressure, sound speed and diameter of sph/riemann particles";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_sph_riemann_atom_creator;
  (*register_style)(&plugin, lmp);

  (*lammps->force->pair_map)["sph/riemann"] = &pair_sph_riemann_creator;
  (*lammps->modify->fix_map)["sph/riemann"] = &fix_sph_riemann_creator;
  (*lammps->modify->compute_map)["sph/riemann/atom"] = &compute_sph_riemann_atom_creator;
}
