// Tests of design/input/contact_table_io.cpp: the contact table CSV that `truckopt contact`
// writes reads back as the table a case can name, and bad files are refused by line.
#include "input/contact_table_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "input/config_error.hpp"
#include "support/cases.hpp"

namespace truckopt {
namespace {

namespace fs = std::filesystem;

// A fresh folder of this test's own.
fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / (std::string(info->test_suite_name()) + "_" + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

TEST(ContactTableIo, AWrittenTableReadsBackToItsDigits) {
  RigidContactTable t;
  t.data = testing::catalog_case("baseline").contact_table;
  t.points.resize(t.data.y.size());
  const Profile flat({-0.1, 0.0, 0.1, 0.2}, {0.0, 0.0, 0.0, 0.0}, "flat");
  const ProfileTable written{t, flat, flat, 0.0};
  const fs::path file = write(test_dir() / "contact_table.csv", contact_table_csv(written));
  const ContactTableData back = read_contact_table_csv(file.string());
  const ContactTableData& d = t.data;
  ASSERT_EQ(back.y.size(), d.y.size());
  for (std::size_t i = 0; i < d.y.size(); ++i) {
    EXPECT_NEAR(back.y[i], d.y[i], 1e-7 * std::abs(d.y[i]) + 1e-300);  // 8 digits
    EXPECT_NEAR(back.r_left[i], d.r_left[i], 1e-10 * d.r_left[i]);     // 11 digits
    EXPECT_NEAR(back.r_right[i], d.r_right[i], 1e-10 * d.r_right[i]);
    EXPECT_NEAR(back.delta_left[i], d.delta_left[i], 1e-10 * std::abs(d.delta_left[i]) + 1e-300);
    EXPECT_NEAR(back.delta_right[i], d.delta_right[i], 1e-10 * std::abs(d.delta_right[i]) + 1e-300);
    EXPECT_NEAR(back.roll[i], d.roll[i], 1e-10 * std::abs(d.roll[i]) + 1e-300);
  }
  EXPECT_EQ(back.source, file.string());
}

TEST(ContactTableIo, RefusesAFileWithoutTheHeaderOrWithATextCell) {
  const fs::path dir = test_dir();
  const fs::path no_header = write(dir / "no_header.csv", "# a comment\n0,0.4,0.4,0,0,0\n");
  try {
    read_contact_table_csv(no_header.string());
    FAIL() << "a table without its header was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), no_header.string() + ":2: expected a header starting with y_m");
  }
  const fs::path text = write(dir / "text.csv", "y_m,r_left_m,r_right_m,delta_left_rad,delta_right_rad,roll_rad\n"
                                                "0,0.4,wide,0,0,0\n");
  try {
    read_contact_table_csv(text.string());
    FAIL() << "a text cell was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), text.string() + ":2: column 3 is not a number: 'wide'");
  }
  EXPECT_THROW(read_contact_table_csv((dir / "absent.csv").string()), ConfigError);
}

}  // namespace
}  // namespace truckopt
