/* -*- c++ -*- ----------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).

   Parser of the materials file format (see doc/materials.md):
     # comment
     NAME  EOS  key value [key value ...]
   one material per line.  Errors carry the line number.
------------------------------------------------------------------------- */

#ifndef RIEMANN_SPH_CORE_MATERIAL_FILE_H
#define RIEMANN_SPH_CORE_MATERIAL_FILE_H

#include "eos.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace RiemannSPH {

class MaterialFileError : public std::runtime_error {
 public:
  MaterialFileError(int line, const std::string &msg) : std::runtime_error(msg), line_number(line)
  {
  }
  int line_number;    // 1-based; 0 when the error is not tied to a line
};

// Parses the whole text of a materials file.  Throws MaterialFileError.
std::vector<Material> parse_materials(const std::string &text);

// Finds a material by name; returns -1 when absent.
int find_material(const std::vector<Material> &materials, const std::string &name);

}    // namespace RiemannSPH

#endif
