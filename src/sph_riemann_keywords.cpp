/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   The keyword parsing that pair_style sph/riemann and fix sph/riemann
   share (sph_riemann_keywords.h).
------------------------------------------------------------------------- */

#include "sph_riemann_keywords.h"

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <cmath>

using namespace LAMMPS_NS;

int RiemannSPHKeywords::choice(LAMMPS *lmp, const std::string &command, const std::string &key,
                               const std::string &value, const std::vector<std::string> &choices)
{
  for (std::size_t k = 0; k < choices.size(); k++)
    if (value == choices[k]) return static_cast<int>(k);
  std::string list;
  for (std::size_t k = 0; k < choices.size(); k++)
    list += (k == 0 ? "" : (k + 1 == choices.size() ? " or " : ", ")) + choices[k];
  lmp->error->all(FLERR, "{}: {} must be {}, not '{}'", command, key, list, value);
  return -1;
}

std::string RiemannSPHKeywords::Bounds::describe() const
{
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return fmt::format("in {}{}, {}{}", lo_closed ? "[" : "(", lo, hi, hi_closed ? "]" : ")");
  if (has_lo) return fmt::format("{} {}", lo_closed ? ">=" : ">", lo);
  if (has_hi) return fmt::format("{} {}", hi_closed ? "<=" : "<", hi);
  return "a number";
}

double RiemannSPHKeywords::number(LAMMPS *lmp, const std::string &command, const std::string &what,
                                  const std::string &value, const Bounds &bounds)
{
  const double x = utils::numeric(FLERR, value, false, lmp);
  const bool above = bounds.lo_closed ? x >= bounds.lo : x > bounds.lo;
  const bool below = bounds.hi_closed ? x <= bounds.hi : x < bounds.hi;
  if (!(above && below))
    lmp->error->all(FLERR, "{}: {} must be {}, not {}", command, what, bounds.describe(), value);
  return x;
}
