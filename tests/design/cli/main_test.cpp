// The truckopt executable's top level (design/cli/main.cpp): every refusal, from CLI11 or a
// command, is one line on stderr with exit code 2, and no output folder is made.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli.hpp"

#ifdef TRUCKOPT_EXE
namespace truckopt {
namespace {

void expect_one_line_refusal(const std::string& args, const std::string& expected) {
  SCOPED_TRACE(args);
  const testing::TempFolder dir;
  const std::string out = (dir / "out").string();
  const testing::CliResult r = testing::run_cli(args + " --out " + out, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("std::"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Main, ADeviceAsACaseIsRefusedInOneLine) {
  expect_one_line_refusal("stability /dev/zero", "truckopt: /dev/zero: not a regular file");
}

TEST(Main, ABillionStabilitySpeedsAreRefusedBeforeAnyWork) {
  expect_one_line_refusal("stability --speeds 1:2:1e9", "--speeds '1:2:1e9': n '1e9': expected a whole number from 2 to 10000");
}

TEST(Main, AFractionalSeedIsRefusedNotTruncated) {
  expect_one_line_refusal("synth --channels ws1_aoa --seed 2.5", "--seed '2.5': expected a whole number from 0 to 4294967295");
}

TEST(Main, AnRk4StepOfAPicosecondIsRefusedByTheStepLimit) {
  expect_one_line_refusal("simulate --integrator rk4 --dt 1e-12", "more than the limit of 10000000 a run");
}

TEST(Main, AYamlKeyThatIsAMappingIsRefusedNotAborted) {
  const testing::TempFolder dir;
  const std::string path = (dir / "key.yaml").string();
  std::ofstream(path) << "{a: 1}: 2\n";
  expect_one_line_refusal("simulate " + path, path + ":1:1: key at the top level: expected a plain key, got a mapping");
}

TEST(Main, ANonFiniteNumericOptionNamesTheOptionValueAndWhatWasExpected) {
  // CLI11 read inf, nan and 1e999 into the double and the run went on with them.
  expect_one_line_refusal("contact --wheel w.prw --rail r.prr --cant inf",
                          "--cant 'inf': expected a number in SI (from -0.1 to 0.1)");
  expect_one_line_refusal("contact --wheel w.prw --rail r.prr --step 1e999", "--step '1e999': expected a number in SI");
  expect_one_line_refusal("contact --wheel w.prw --rail r.prr --gauge nan", "--gauge 'nan': expected a number in SI");
  expect_one_line_refusal("contact --wheel w.prw --rail r.prr --half-range abc", "--half-range 'abc': expected");
  expect_one_line_refusal("simulate --integrator rk4 --dt inf", "--dt 'inf': expected a time step in seconds");
  expect_one_line_refusal("synth --channels ws1_aoa --every -inf", "--every '-inf': expected a sample interval");
}

// A finite value a case file would refuse is refused from the option that stands for it.
TEST(Main, AContactOptionIsCheckedAgainstItsCaseKeysPlausibleRange) {
  expect_one_line_refusal("contact --wheel w.prw --rail r.prr --cant 1e308",
                          "--cant '1e308': must be from -0.1 to 0.1 (as contact.placement.rail_cant in a case)");
  expect_one_line_refusal("contact --wheel w.prw --rail r.prr --step 1e-300",
                          "--step '1e-300': must be from 1e-06 to 0.002 m (as contact.grid.table_step in a case)");
}

TEST(Main, AWordThatIsNoCommandIsNamedWithTheClosestCommand) {
  // CLI11 said only "A subcommand is required".
  expect_one_line_refusal("simulat", "'simulat' is not a command (did you mean 'simulate'?) (expected one of simulate,");
}

TEST(Main, ACommandLineErrorIsOneLine) {
  expect_one_line_refusal("simulate --dt abc", "--dt 'abc': expected a time step in seconds");
}

}  // namespace
}  // namespace truckopt
#endif
