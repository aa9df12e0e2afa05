// Reusing a run folder (design/output/run_directory.cpp): a new run replaces an earlier
// run's files, --resume keeps them, and a folder truckopt did not make is refused. And its
// files: never under their names half-written.
#include "output/run_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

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

// A file written in pieces is under its name only once it is whole, replacing an earlier
// one; none is left of one never committed, under its name or another.
TEST(PendingFile, IsInPlaceOnlyWhenCommitted) {
  const testing::TempFolder dir;
  std::ofstream(dir / "front.csv") << "the earlier front\n";
  {
    PendingFile f((dir / "front.csv").string());
    f.append("a,b\n");
    f.append("1,2\n");
    EXPECT_EQ(read(dir / "front.csv"), "the earlier front\n");
    f.commit();
  }
  EXPECT_EQ(read(dir / "front.csv"), "a,b\n1,2\n");
  {
    PendingFile g((dir / "points.csv").string());
    g.append("half");
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"front.csv"});
}

TEST(PendingFile, ThatCannotBePutInPlaceSaysWhyAndLeavesNothing) {
  const testing::TempFolder dir;
  fs::create_directory(dir / "summary.json");  // a folder where the file goes
  PendingFile f((dir / "summary.json").string());
  f.append("{}");
  try {
    f.commit();
    FAIL() << "a file was renamed over a folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json: cannot put in place: "), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "summary.json.part"));
}

}  // namespace
}  // namespace truckopt
