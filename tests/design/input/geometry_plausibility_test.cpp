// Tests of design/input/geometry_plausibility.cpp: geometry in the wrong length unit and a
// wheel without a flange are refused before a contact table is built (both once gave a
// table, and a simulation, silently wrong), while every real profile still loads.
#include "input/geometry_plausibility.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "input/config_error.hpp"
#include "input/contact_table_io.hpp"
#include "input/profile_io.hpp"
#include "input/profile_table.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

namespace fs = std::filesystem;
const fs::path kProfiles = "../shared/data/profiles";

// The message of building `wheel` on UIC60 (manchester placement), "" if it builds.
std::string refusal(const std::string& wheel) {
  ProfilePair pair;
  pair.wheel_file = wheel;
  pair.rail_file = (kProfiles / "MBench_UIC60_v3.prr").string();
  pair.placement = placement_preset("manchester");
  pair.options.step = 0.5e-3;
  pair.options.max_shift = 0.01;
  try {
    build_profile_table(pair);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file.string();
}

TEST(ProfilePlausibility, EveryRealProfileHasAWheelsOrARailsSize) {
  if (!fs::exists(kProfiles)) GTEST_SKIP() << "no ../shared/data/profiles here";
  int files = 0;
  for (const auto& e : fs::directory_iterator(kProfiles)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".prw" && ext != ".prr") continue;
    SCOPED_TRACE(e.path().string());
    SimpackReadOptions opt;
    opt.drop_receding_points = true;
    const ProfileFile f = read_simpack_profile(e.path().string(), opt);
    EXPECT_NO_THROW(check_profile_size(f.profile.y(), f.profile.z(), e.path().string()));
    ++files;
  }
  EXPECT_GE(files, 5);
  // Both real wheels have their flange.
  EXPECT_EQ(refusal((kProfiles / "MBench_S1002_v3.prw").string()), "");
  EXPECT_EQ(refusal((kProfiles / "worn_high_mileage.prw").string()), "");
}

// S1002 in mm with units.len.f = 1 would be a wheel 130 m wide.
TEST(ProfilePlausibility, AWheelInMillimetresDeclaredAsMetresIsRefused) {
  if (!fs::exists(kProfiles)) GTEST_SKIP() << "no ../shared/data/profiles here";
  const testing::TempFolder dir;
  std::ifstream in(kProfiles / "MBench_S1002_v3.prw");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("units.len.f");
  ASSERT_NE(at, std::string::npos);
  const auto eq = text.find('=', at), end = text.find('!', eq);
  text.replace(eq + 1, end - eq - 1, " 1 ");
  const std::string m = refusal(write(dir / "s1002.prw", text));
  EXPECT_NE(m.find("the profile is 129.613 m wide"), std::string::npos) << m;
  EXPECT_NE(m.find("looks like millimetres"), std::string::npos) << m;
}

// A tapered tread with no flange rises only its taper's 3.5 mm toward the flange back.
TEST(ProfilePlausibility, AWheelWithoutAFlangeIsRefused) {
  if (!fs::exists(kProfiles)) GTEST_SKIP() << "no ../shared/data/profiles here";
  const testing::TempFolder dir;
  std::string csv = "y_mm,z_mm\n";
  for (int y = 0; y <= 135; y += 5) csv += std::to_string(y) + "," + std::to_string(0.05 * y) + "\n";
  const std::string m = refusal(write(dir / "tread.csv", csv));
  EXPECT_NE(m.find("no flange: the wheel rises 3.5 mm above its tape circle"), std::string::npos) << m;
}

TEST(ContactTablePlausibility, AnExcursionColumnInMillimetresIsRefusedByLine) {
  const testing::TempFolder dir;
  std::string csv = "y_m,r_left_m,r_right_m,delta_left_rad,delta_right_rad,roll_rad\n";
  for (int i = -10; i <= 10; ++i)
    csv += std::to_string(i) + ",0.4572,0.4572,0.05,0.05,0\n";  // y in mm, radii in m
  const std::string path = write(dir / "table.csv", csv);
  try {
    read_contact_table_csv(path);
    FAIL() << "a table whose excursions span 20 m was accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path + ":2: excursion y_m = -10 m"), std::string::npos) << m;
    EXPECT_NE(m.find("looks like millimetres"), std::string::npos) << m;
  }
}

TEST(ContactTablePlausibility, ARadiusInMillimetresIsRefused) {
  EXPECT_THROW(check_contact_table_row(0.0, 457.2, 457.2, 0.05, 0.05, "t.csv", 3), ConfigError);
  EXPECT_THROW(check_contact_table_row(0.0, 0.4572, 0.4572, 2.86, 2.86, "t.csv", 3), ConfigError);  // degrees
  EXPECT_NO_THROW(check_contact_table_row(0.02, 0.4582, 0.4562, 0.05, 0.05, "t.csv", 3));
}

}  // namespace
}  // namespace truckopt
