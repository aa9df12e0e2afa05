// Reusing a run folder (design/output/run_directory.cpp): a new run replaces an earlier
// run's files, --resume keeps them, and a folder truckopt did not make is refused.
#include "output/run_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/simulate_command.hpp"
#include "input/config_error.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& f) {
  std::ifstream in(f);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(RunFolderReuse, ANewRunRemovesTheFilesOfAnEarlierRun) {
  const testing::TempFolder dir;
  const std::string folder = (dir / "run").string();
  RunDirectory(folder, "sweep").write("points.csv", "a\n");
  RunDirectory second(folder, "contact");
  EXPECT_FALSE(fs::exists(dir / "run" / "points.csv"));
  EXPECT_EQ(read(dir / "run" / kRunMarkerFile), "contact\n");
}

TEST(RunFolderReuse, AResumeKeepsTheFilesOfItsOwnCommandOnly) {
  const testing::TempFolder dir;
  const std::string folder = (dir / "run").string();
  RunDirectory(folder, "optimize").write("history.csv", "a\n");
  RunDirectory(folder, "optimize", FolderUse::resume);
  EXPECT_TRUE(fs::exists(dir / "run" / "history.csv"));
  EXPECT_THROW(RunDirectory(folder, "pareto", FolderUse::resume), ConfigError);
  EXPECT_TRUE(fs::exists(dir / "run" / "history.csv"));
}

TEST(RunFolderReuse, AFolderWithFilesTruckoptDidNotWriteIsRefusedAndLeftAlone) {
  const testing::TempFolder dir;
  std::ofstream(dir / "thesis-notes.txt") << "mine\n";
  try {
    RunDirectory d(dir.path().string(), "simulate");
    FAIL() << "a foreign folder was taken";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("thesis-notes.txt"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(dir / "thesis-notes.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(dir / kRunMarkerFile));
}

// The fault the rule closes: a figure of an earlier run into the same folder was embedded
// in the new run's report.
TEST(RunFolderReuse, ASimulationIntoAnEarlierRunsFolderReportsOnlyItsOwnFiles) {
  const testing::TempFolder dir;
  const fs::path folder = dir / "run";
  RunDirectory(folder.string(), "contact").write("contact_angle.png", "not a real figure");
  ::testing::internal::CaptureStdout();
  SimulateArgs a;
  a.out = folder.string();
  a.no_figures = true;
  EXPECT_EQ(run_simulate(a), 0);
  ::testing::internal::GetCapturedStdout();
  EXPECT_FALSE(fs::exists(folder / "contact_angle.png"));
  EXPECT_TRUE(fs::exists(folder / "summary.json"));
  EXPECT_EQ(read(folder / "report.html").find("contact_angle.png"), std::string::npos);
}

}  // namespace
}  // namespace truckopt
