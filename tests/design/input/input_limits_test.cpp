// The limits on work and input files (design/input/input_limits.cpp).
#include "input/input_limits.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>

#include "input/case.hpp"
#include "input/config_error.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(WholeNumberOption, AcceptsAWholeNumberInRange) {
  EXPECT_EQ(parse_whole_number("--seed", "0", 0, kMaxSeed), 0);
  EXPECT_EQ(parse_whole_number("--seed", "4294967295", 0, kMaxSeed), 4294967295LL);
  EXPECT_EQ(parse_whole_number("--speeds n", "12", 2, 100), 12);
  EXPECT_EQ(parse_whole_number("--speeds n", "1e2", 2, 100), 100);
}

TEST(WholeNumberOption, RefusesFractionsOverflowNegativesAndTextNamingTheOption) {
  for (const char* bad : {"2.5", "1e30", "-1", "99999999999999999999", "x", "", " 3", "3 ", "nan", "inf"})
    EXPECT_EQ(refusal([&] { parse_whole_number("--seed", bad, 0, kMaxSeed); }),
              std::string("--seed '") + bad + "': expected a whole number from 0 to 4294967295")
        << bad;
}

TEST(RunSize, AcceptsTheCatalogsRunsAndRefusesTooManyStepsOrSamples) {
  CurveEntryCase c;
  c.simulation.duration = 6.0;
  c.simulation.output_interval = 0.01;
  c.simulation.integrator = IntegratorKind::rk4;
  c.simulation.rk4_step = 1e-3;
  EXPECT_EQ(refusal([&] { check_run_size(c, "case.yaml:1:1"); }), "");
  c.simulation.rk4_step = 1e-12;
  EXPECT_NE(refusal([&] { check_run_size(c, "case.yaml:1:1"); }).find("more than the limit of 10000000 a run"),
            std::string::npos);
  // The stiff integrator's steps are not known beforehand; its output samples are.
  c.simulation.integrator = IntegratorKind::bdf;
  EXPECT_EQ(refusal([&] { check_run_size(c, "case.yaml:1:1"); }), "");
  c.simulation.duration = 1e5;
  EXPECT_EQ(refusal([&] { check_run_size(c, "case.yaml:1:1"); }).rfind("case.yaml:1:1: key 'run.duration': ", 0), 0u);
}

TEST(InputFile, ReadsARegularFileWhole) {
  const testing::TempFolder dir;
  std::ofstream(dir / "a.yaml") << "name: x\n";
  EXPECT_EQ(read_input_file((dir / "a.yaml").string()), "name: x\n");
}

TEST(InputFile, RefusesAMissingFileAFolderAndADevice) {
  const testing::TempFolder dir;
  const std::string missing = (dir / "none.yaml").string();
  EXPECT_EQ(refusal([&] { read_input_file(missing); }), missing + ": cannot open file");
  EXPECT_EQ(refusal([&] { read_input_file(dir.path().string()); }),
            dir.path().string() + ": not a regular file (expected a text file)");
  if (std::filesystem::exists("/dev/zero")) {
    EXPECT_EQ(refusal([&] { check_input_file("/dev/zero"); }), "/dev/zero: not a regular file (expected a text file)");
  }
}

TEST(InputFile, RefusesAFileOverTheLimitByItsSize) {
  const testing::TempFolder dir;
  const std::filesystem::path big = dir / "big.csv";
  std::ofstream(big).close();
  std::filesystem::resize_file(big, kMaxInputFileBytes + 1);  // sparse: no 16 MiB written
  EXPECT_NE(refusal([&] { read_input_file(big.string()); }).find("more than the limit of 16 MiB"), std::string::npos);
  std::filesystem::resize_file(big, kMaxInputFileBytes);
  EXPECT_EQ(read_input_file(big.string()).size(), kMaxInputFileBytes);
}

}  // namespace
}  // namespace truckopt
