/* ----------------------------------------------------------------------
   Riemann SPH plugin for LAMMPS: physics core (no LAMMPS dependencies).
   Materials file parser.
------------------------------------------------------------------------- */

#include "material_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

namespace RiemannSPH {

namespace {

  struct EosSpec {
    EosKind kind;
    std::vector<std::string> required;
  };

  // keys any material may have: the thermal properties of heat conduction
  const std::vector<std::string> optional_keys = {"cv", "lambda"};
  // keys of the strength model, for the equations of state of solids
  const std::vector<std::string> strength_keys = {"G", "Y0"};

  const std::map<std::string, EosSpec> &eos_specs()
  {
    static const std::map<std::string, EosSpec> specs = {
        {"ideal_gas", {EosKind::IDEAL_GAS, {"gamma"}}},
        {"linear", {EosKind::LINEAR, {"rho0", "K"}}},
        {"linear_c0", {EosKind::LINEAR_C0, {"rho0", "C0"}}},
        {"mie_gruneisen", {EosKind::MIE_GRUNEISEN, {"rho0", "K", "Gamma", "Ca", "Sa"}}},
        {"none", {EosKind::NONE, {}}},
    };
    return specs;
  }

  double parse_number(const std::string &word, int line, const std::string &key)
  {
    char *end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (word.empty() || *end != '\0' || !std::isfinite(value))
      throw MaterialFileError(line, "value '" + word + "' of key '" + key + "' is not a number");
    return value;
  }

  Material parse_line(const std::vector<std::string> &words, int line)
  {
    if (words.size() < 2)
      throw MaterialFileError(line, "expected 'NAME EOS key value ...', got '" + words[0] + "'");
    Material mat;
    mat.name = words[0];
    const auto spec = eos_specs().find(words[1]);
    if (spec == eos_specs().end())
      throw MaterialFileError(line,
                              "unknown equation of state '" + words[1] + "' for material '" +
                                  mat.name +
                                  "' (known: ideal_gas, linear, linear_c0, mie_gruneisen, none)");
    mat.eos = spec->second.kind;
    if ((words.size() - 2) % 2 != 0)
      throw MaterialFileError(
          line, "key '" + words.back() + "' of material '" + mat.name + "' has no value");

    std::set<std::string> given;
    for (std::size_t k = 2; k < words.size(); k += 2) {
      const std::string &key = words[k];
      const bool allowed = std::find(spec->second.required.begin(), spec->second.required.end(),
                                     key) != spec->second.required.end() ||
          std::find(optional_keys.begin(), optional_keys.end(), key) != optional_keys.end() ||
          (spec->second.kind != EosKind::IDEAL_GAS && spec->second.kind != EosKind::NONE &&
           std::find(strength_keys.begin(), strength_keys.end(), key) != strength_keys.end());
      if (!allowed)
        throw MaterialFileError(line,
                                "key '" + key + "' is not a parameter of equation of state '" +
                                    words[1] + "' (material '" + mat.name + "')");
      if (!given.insert(key).second)
        throw MaterialFileError(line,
                                "key '" + key + "' given twice for material '" + mat.name + "'");
      const double value = parse_number(words[k + 1], line, key);
      if (key == "gamma") {
        if (!(value > 1.0))
          throw MaterialFileError(
              line, "gamma = " + words[k + 1] + " of material '" + mat.name + "' must be > 1");
        mat.gamma = value;
      } else {
        if (!(value > 0.0))
          throw MaterialFileError(
              line, key + " = " + words[k + 1] + " of material '" + mat.name + "' must be > 0");
        if (key == "rho0")
          mat.rho0 = value;
        else if (key == "K")
          mat.bulk_modulus = value;
        else if (key == "C0")
          mat.sound_speed0 = value;
        else if (key == "Gamma")
          mat.gruneisen = value;
        else if (key == "Ca")
          mat.hugoniot_c = value;
        else if (key == "Sa")
          mat.hugoniot_s = value;
        else if (key == "G")
          mat.shear_modulus = value;
        else if (key == "Y0")
          mat.yield_stress = value;
        else if (key == "cv")
          mat.heat_capacity = value;
        else if (key == "lambda")
          mat.conductivity = value;
      }
    }
    if (given.count("Y0") && !given.count("G"))
      throw MaterialFileError(
          line, "material '" + mat.name + "' has a yield stress Y0 but no shear modulus G");
    for (const auto &key : spec->second.required)
      if (!given.count(key))
        throw MaterialFileError(line,
                                "material '" + mat.name + "' (" + words[1] +
                                    ") lacks required key '" + key + "'");
    return mat;
  }

}    // namespace

std::vector<Material> parse_materials(const std::string &text)
{
  std::vector<Material> materials;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const auto hash = raw.find('#');
    if (hash != std::string::npos) raw.erase(hash);
    std::istringstream words_in(raw);
    std::vector<std::string> words;
    for (std::string w; words_in >> w;) words.push_back(w);
    if (words.empty()) continue;
    Material mat = parse_line(words, line);
    if (find_material(materials, mat.name) >= 0)
      throw MaterialFileError(line, "material '" + mat.name + "' defined twice");
    materials.push_back(mat);
  }
  if (materials.empty()) throw MaterialFileError(0, "file defines no material");
  return materials;
}

int find_material(const std::vector<Material> &materials, const std::string &name)
{
  for (std::size_t m = 0; m < materials.size(); ++m)
    if (materials[m].name == name) return static_cast<int>(m);
  return -1;
}

}    // namespace RiemannSPH
