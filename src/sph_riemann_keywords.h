/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS.

   The keyword parsing that pair_style sph/riemann and fix sph/riemann share:
   a value among named choices, and a number within bounds, each refused
   with an error that names the command, the keyword, the value and what
   is allowed.
------------------------------------------------------------------------- */

#ifndef LMP_SPH_RIEMANN_KEYWORDS_H
#define LMP_SPH_RIEMANN_KEYWORDS_H

#include <limits>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace RiemannSPHKeywords {

// The index of VALUE among CHOICES; otherwise an error "COMMAND: KEY must be a, b or c,
// not 'VALUE'" (COMMAND as LAMMPS names it in errors: "Pair style sph/riemann").  The
// callers' choice lists are in the order of the enums they index.
int choice(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const std::string &key,
           const std::string &value, const std::vector<std::string> &choices);

// The bounds of a number: lo < x (or lo <= x with lo_closed), x < hi (or <= with hi_closed);
// an infinite bound is none
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  bool lo_closed = false;
  double hi = std::numeric_limits<double>::infinity();
  bool hi_closed = false;
  std::string describe() const;    // "> 0", ">= 1", "in (0, 1]", "in [0.5, 3]"
};

// VALUE as a number (LAMMPS's utils::numeric) within BOUNDS; otherwise an error "COMMAND:
// WHAT must be DESCRIPTION, not VALUE" (WHAT: the keyword, or its name in words)
double number(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const std::string &what,
              const std::string &value, const Bounds &bounds);

inline Bounds positive()
{
  return {0.0, false};
}
inline Bounds at_least(double lo)
{
  return {lo, true};
}
inline Bounds between(double lo, bool lo_closed, double hi, bool hi_closed)
{
  return {lo, lo_closed, hi, hi_closed};
}

}    // namespace RiemannSPHKeywords

#endif
