// truckopt compare (design/cli/compare_command.cpp): two runs side by side, and a folder
// that is no simulate run refused in one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/cli.hpp"
#include "support/files.hpp"

#ifdef TRUCKOPT_EXE
namespace truckopt {
namespace {

TEST(CompareCommand, TwoRunsSideBySideInOneTableAndAnOverlay) {
  const testing::TempFolder dir;
  const std::string a = (dir / "a").string(), b = (dir / "b").string();
  ASSERT_EQ(testing::run_cli("simulate --no-figures --out " + a, dir).exit_code, 0);
  ASSERT_EQ(testing::run_cli("simulate radial --no-figures --out " + b, dir).exit_code, 0);
  const testing::CliResult r = testing::run_cli("compare " + a + " " + b + " --out " + (dir / "c").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = testing::read_text(dir / "c" / "compare.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "quantity," + a + "," + b);
  // The radial truck steers: its lead wheelset's peak angle of attack is the smaller.
  const auto value = [&](const std::string& quantity, int run) {
    std::istringstream in(csv.substr(csv.find(quantity)));
    std::string line;
    std::getline(in, line);
    std::stringstream cells(line);
    std::string cell;
    for (int k = 0; k <= run; ++k) std::getline(cells, cell, ',');
    return std::stod(cell);
  };
  EXPECT_LT(value("wheelset 1: peak angle of attack (mrad)", 2), value("wheelset 1: peak angle of attack (mrad)", 1));
  EXPECT_TRUE(std::filesystem::exists(dir / "c" / "report.html"));
}

TEST(CompareCommand, AFolderThatIsNoSimulateRunIsRefusedInOneLine) {
  const testing::TempFolder dir;
  std::filesystem::create_directories(dir / "empty");
  const testing::CliResult r =
      testing::run_cli("compare " + (dir / "empty").string() + " " + (dir / "empty").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no summary.json (expected a run folder of truckopt simulate)"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

}  // namespace
}  // namespace truckopt
#endif
