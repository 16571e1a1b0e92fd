// Materials file parser: valid files and every error with its line number.
#include "core/material_file.h"

#include <gtest/gtest.h>

using namespace RiemannSPH;

TEST(MaterialFile, ParsesAllEquationsOfState)
{
  const auto mats = parse_materials("# DATE: 2026-12-12 UNITS: si\n"
                                    "\n"
                                    "gas  ideal_gas gamma 3   # comment\n"
                                    "al   linear rho0 2700 K 73e9\n"
                                    "rubber linear_c0 C0 850 rho0 1200\n");
  ASSERT_EQ(mats.size(), 3u);
  EXPECT_EQ(mats[0].name, "gas");
  EXPECT_EQ(mats[0].eos, EosKind::IDEAL_GAS);
  EXPECT_DOUBLE_EQ(mats[0].gamma, 3.0);
  EXPECT_EQ(mats[1].eos, EosKind::LINEAR);
  EXPECT_DOUBLE_EQ(mats[1].bulk_modulus, 73e9);
  EXPECT_DOUBLE_EQ(mats[2].sound_speed0, 850.0);
  EXPECT_DOUBLE_EQ(mats[2].rho0, 1200.0);
  EXPECT_EQ(find_material(mats, "al"), 1);
  EXPECT_EQ(find_material(mats, "steel"), -1);
}

namespace {
int error_line(const std::string &text, const std::string &expect_in_message)
{
  try {
    parse_materials(text);
  } catch (MaterialFileError &e) {
    EXPECT_NE(std::string(e.what()).find(expect_in_message), std::string::npos) << e.what();
    return e.line_number;
  }
  ADD_FAILURE() << "no error for: " << text;
  return -1;
}
}    // namespace

TEST(MaterialFile, ErrorsNameTheLine)
{
  EXPECT_EQ(error_line("gas ideal_gas gamma 3\nbad plasma x 1\n", "unknown equation of state"), 2);
  EXPECT_EQ(error_line("\n\ngas ideal_gas gamma\n", "has no value"), 3);
  EXPECT_EQ(error_line("gas ideal_gas gamma abc\n", "not a number"), 1);
  EXPECT_EQ(error_line("gas ideal_gas gamma 1.0\n", "must be > 1"), 1);
  EXPECT_EQ(error_line("al linear rho0 2700\n", "lacks required key 'K'"), 1);
  EXPECT_EQ(error_line("al linear rho0 -2700 K 1\n", "must be > 0"), 1);
  EXPECT_EQ(error_line("al linear rho0 2700 K 1 Q 3\n", "not a parameter"), 1);
  EXPECT_EQ(error_line("a ideal_gas gamma 2\na ideal_gas gamma 3\n", "defined twice"), 2);
  EXPECT_EQ(error_line("a ideal_gas gamma 2 gamma 3\n", "given twice"), 1);
  EXPECT_EQ(error_line("lonely\n", "expected 'NAME EOS"), 1);
  EXPECT_EQ(error_line("# nothing\n", "defines no material"), 0);
}

TEST(MaterialFile, ThermalKeysAndNoEos)
{
  const auto mats = parse_materials("al linear rho0 2700 K 73e9 cv 880 lambda 209\n"
                                    "china none cv 920 lambda 1.68\n");
  EXPECT_DOUBLE_EQ(mats[0].heat_capacity, 880.0);
  EXPECT_DOUBLE_EQ(mats[0].conductivity, 209.0);
  EXPECT_TRUE(mats[0].has_thermal());
  EXPECT_EQ(mats[1].eos, EosKind::NONE);
  EXPECT_DOUBLE_EQ(mats[1].conductivity, 1.68);
  EXPECT_EQ(error_line("x none cv -1 lambda 1\n", "must be > 0"), 1);
  EXPECT_EQ(error_line("x none K 1\n", "not a parameter"), 1);
}

TEST(MaterialFile, StrengthKeys)
{
  const auto mats = parse_materials("al linear rho0 2700 K 73e9 G 23e9 Y0 0.3e9\n"
                                    "rubber linear_c0 rho0 1200 C0 850 G 0.22e6\n");
  EXPECT_DOUBLE_EQ(mats[0].shear_modulus, 23e9);
  EXPECT_DOUBLE_EQ(mats[0].yield_stress, 0.3e9);
  EXPECT_TRUE(mats[1].has_strength());
  EXPECT_EQ(mats[1].yield_stress, 0.0);
  EXPECT_EQ(error_line("gas ideal_gas gamma 1.4 G 1e9\n", "not a parameter"), 1);
  EXPECT_EQ(error_line("al linear rho0 2700 K 73e9 Y0 1e8\n", "no shear modulus G"), 1);
  EXPECT_EQ(error_line("al linear rho0 2700 K 73e9 G -1\n", "must be > 0"), 1);
  EXPECT_EQ(error_line("al linear rho0 2700 K 73e9 G 1e9 Y0 0\n", "must be > 0"), 1);
}
