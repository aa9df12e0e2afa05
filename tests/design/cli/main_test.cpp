// The truckopt executable's top level (design/cli/main.cpp): every refusal, from CLI11 or a
// command, is one line on stderr with exit code 2, and no output folder is made.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <iterator>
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
                          "--cant 'inf': expected a number or angle (rad, deg), from -0.1 to 0.1");
  expect_one_line_refusal("contact --wheel w.prw --rail r.prr --step 1e999",
                          "--step '1e999': value is not finite: '1e999' (expected a length (m, mm, in, ft), from 1e-06 "
                          "to 0.002 m)");
  expect_one_line_refusal("contact --wheel w.prw --rail r.prr --gauge nan", "--gauge 'nan': value is not finite");
  expect_one_line_refusal("contact --wheel w.prw --rail r.prr --half-range abc", "--half-range 'abc': expected");
  expect_one_line_refusal("simulate --integrator rk4 --dt inf", "--dt 'inf': value is not finite: 'inf' (expected a time step (s, ms))");
  expect_one_line_refusal("synth --channels ws1_aoa --every -inf", "--every '-inf': value is not finite");
  expect_one_line_refusal("simulate --integrator rk4 --dt '2 m'", "--dt '2 m'");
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

// A command named first is the only one main builds (design/cli/main.cpp): the program's
// help still lists all fifteen, and a command's help its own options.
std::string help_of(const std::string& args, const testing::TempFolder& dir) {
  const std::string file = (dir / "help.txt").string();
  const int status = std::system(("'" + std::string(TRUCKOPT_EXE) + "' " + args + " > '" + file + "' 2>&1").c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << args;
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(Main, TheHelpListsEveryCommandAndACommandsHelpItsOwnOptions) {
  const testing::TempFolder dir;
  const std::string all = help_of("--help", dir);
  for (const char* c : {"simulate", "regime", "contact", "stability", "optimize", "pareto", "study", "sensitivity",
                        "calibrate", "synth", "evaluate", "compare", "report", "reference", "catalog"})
    EXPECT_NE(all.find(std::string("\n  ") + c + " "), std::string::npos) << c << " in\n" << all;
  const std::string contact = help_of("contact --help", dir);
  EXPECT_NE(contact.find("--wheel-flange-back"), std::string::npos) << contact;
  EXPECT_NE(contact.find("--tape-distance"), std::string::npos) << contact;
  EXPECT_EQ(contact.find("--integrator"), std::string::npos) << contact;  // simulate's
}

TEST(Main, ACommandLineErrorIsOneLine) {
  expect_one_line_refusal("simulate --dt abc", "--dt 'abc': expected a number, got 'abc' (expected a time step (s, ms))");
}

// Options take units as the files do; a bare number where a unit matters is read in SI and
// says so once, when the run begins (a refusal stays one line).
TEST(Main, OptionsTakeUnitsAndABareNumberSaysWhichItAssumed) {
  const testing::TempFolder dir;
  const auto stability = [&](const std::string& speeds, const std::string& name) {
    const testing::CliResult r = testing::run_cli("stability --no-figures --speeds '" + speeds + "' --out " +
                                                      (dir / name).string(), dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return std::make_pair(testing::read_json(dir / name / "summary.json")["speed_range_mps"], r.err);
  };
  const auto [mph, mph_err] = stability("10 mph:50 mph:3", "mph");
  EXPECT_DOUBLE_EQ(mph[0].get<double>(), 10 * 0.44704);
  EXPECT_DOUBLE_EQ(mph[1].get<double>(), 50 * 0.44704);
  EXPECT_EQ(mph_err.find("note"), std::string::npos) << mph_err;
  const auto [si, si_err] = stability("5:25:3", "si");
  EXPECT_DOUBLE_EQ(si[1].get<double>(), 25.0);
  EXPECT_NE(si_err.find("truckopt: note: --speeds 5:25:3 has no unit: its speeds read in m/s (SI)"), std::string::npos)
      << si_err;

  const testing::CliResult bare =
      testing::run_cli("simulate --no-figures --set run.speed=20 --out " + (dir / "bare").string(), dir);
  EXPECT_EQ(bare.exit_code, 0) << bare.err;
  EXPECT_NE(bare.err.find("truckopt: note: --set run.speed=20 has no unit: read as 20 m/s (SI)"), std::string::npos)
      << bare.err;
  const testing::CliResult united =
      testing::run_cli("simulate --no-figures --set 'run.speed=40 mph' --out " + (dir / "united").string(), dir);
  EXPECT_EQ(united.exit_code, 0) << united.err;
  EXPECT_EQ(united.err.find("note"), std::string::npos) << united.err;
}

}  // namespace
}  // namespace truckopt
#endif

#ifdef TRUCKOPT_EXE
namespace truckopt {
namespace {

// `simulate worn` failed ("cannot open file") where a study's `base: worn` worked.
TEST(Main, EveryCommandThatTakesACaseTakesACatalogName) {
  const testing::TempFolder dir;
  for (const std::string command : {"simulate radial --no-figures", "stability radial --no-figures --speeds 10:40:4",
                                    "synth radial --channels ws1_aoa"}) {
    SCOPED_TRACE(command);
    const testing::CliResult r = testing::run_cli(command + " --out " + (dir / "run").string(), dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::filesystem::remove_all(dir / "run");
  }
  const testing::CliResult typo = testing::run_cli("simulate wron --out " + (dir / "run").string(), dir);
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("no catalog case 'wron'"), std::string::npos) << typo.err;
  EXPECT_NE(typo.err.find("(did you mean 'worn'?)"), std::string::npos) << typo.err;
}

}  // namespace
}  // namespace truckopt
#endif
