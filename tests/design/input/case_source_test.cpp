// Tests of design/input/case_source.cpp: a case is a catalog name or a file, and every path
// in it is relative to the file that holds it (a catalog entry's to design/catalog), a
// path typed on the command line to the working directory (the tests run in the
// repository's root).
#include "input/case_source.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "input/case_reader.hpp"
#include "input/case_writer.hpp"
#include "input/catalog.hpp"
#include "input/study.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

namespace fs = std::filesystem;

const fs::path kProfiles = "../shared/data/profiles";

// The worn catalog case with its profiles_dir line set to `dir`.
std::string worn_with_profiles_dir(const std::string& dir) {
  return std::regex_replace(std::string(catalog_yaml("worn")), std::regex(R"(profiles_dir: "[^"]*")"),
                            "profiles_dir: \"" + dir + "\"");
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

TEST(CaseSource, ACatalogNameIsACaseAndAPathIsAFile) {
  EXPECT_TRUE(is_catalog_name("worn"));
  EXPECT_FALSE(is_catalog_name("./worn"));
  EXPECT_FALSE(is_catalog_name("worn.yaml"));
  EXPECT_EQ(load_case_document("radial").source, "radial");
  try {
    load_case_document("wron");
    FAIL() << "a mistyped name read";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no catalog case 'wron'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(did you mean 'worn'?)"), std::string::npos) << e.what();
  }
}

TEST(CaseSource, ProfilesAreFoundFromTheCaseFilesFolderNotTheWorkingDirectory) {
  if (!fs::exists(kProfiles)) GTEST_SKIP() << "no " << kProfiles;
  const testing::TempFolder dir;
  // Relative to the case file: found from here (the repository's root).
  const fs::path case_file = dir / "cases" / "worn.yaml";
  write(case_file, worn_with_profiles_dir(path_from((dir / "cases").string(), kProfiles.string())));
  const CurveEntryCase c = read_case(load_yaml_file(case_file.string()), case_file.string());
  EXPECT_TRUE(fs::equivalent(c.contact.profiles_dir, kProfiles));
  // Relative to the working directory, as a case once had it: not the case file's.
  const fs::path stale = dir / "cases" / "stale.yaml";
  write(stale, worn_with_profiles_dir(kProfiles.string()));
  EXPECT_THROW(read_case(load_yaml_file(stale.string()), stale.string()), ConfigError);
  // But the same path typed on the command line is the working directory's.
  const CurveEntryCase cli =
      read_case_from_cli(stale.string(), {"contact.profiles_dir=" + kProfiles.string()});
  EXPECT_TRUE(fs::equivalent(cli.contact.profiles_dir, kProfiles));
}

TEST(CaseSource, ACatalogEntryPrintedRunsFromAnyFolderAndAResolvedCaseFromItsOwn) {
  if (!fs::exists(kProfiles)) GTEST_SKIP() << "no " << kProfiles;
  const testing::TempFolder dir;
  // `truckopt catalog worn > worn.yaml` somewhere else; its comments kept.
  const std::string copy = catalog_text_to_copy("worn");
  EXPECT_NE(copy.find("# DECIDED"), std::string::npos);
  const fs::path file = dir / "elsewhere" / "worn.yaml";
  write(file, copy);
  const CurveEntryCase c = read_case(load_yaml_file(file.string()), file.string());
  EXPECT_TRUE(fs::equivalent(c.contact.profiles_dir, kProfiles));
  // The resolved case written into a run folder finds the same profiles from there, and
  // names them relative to it.
  const fs::path run = dir / "runs" / "one";
  fs::create_directories(run);
  const std::string resolved = resolved_yaml(c, run.string());
  EXPECT_NE(resolved.find("profiles_dir: " + path_from(run.string(), kProfiles.string()) + "\n"), std::string::npos);
  write(run / "config.resolved.yaml", resolved);
  const CurveEntryCase back =
      read_case(load_yaml_file((run / "config.resolved.yaml").string()), (run / "config.resolved.yaml").string());
  EXPECT_TRUE(fs::equivalent(back.contact.profiles_dir, kProfiles));
}

TEST(CaseSource, AStudysBaseFileIsInTheStudysFolder) {
  const testing::TempFolder dir;
  write(dir / "studies" / "car.yaml", catalog_yaml("radial"));
  write(dir / "studies" / "study.yaml",
        "base: car.yaml\nscenarios:\n  - {name: a}\n"
        "design:\n  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: \"1e5 lbf/ft\", upper: \"1e7 lbf/ft\"}\n");
  const Study s = read_study((dir / "studies" / "study.yaml").string(), {}, StudyKind::optimize);
  EXPECT_EQ(s.base_source, (dir / "studies" / "car.yaml").string());
}

TEST(CaseSource, PathsFromAFolderClimbOnlyWhereTheyShareOne) {
  EXPECT_EQ(path_from("/work/main/runs/a", "/work/shared/data"), "../../../shared/data");
  EXPECT_EQ(path_from("/tmp/run", "/work/shared/data"), "/work/shared/data");  // nothing shared
  EXPECT_EQ(resolve_path("design/catalog", "../../x.csv"), "x.csv");
  EXPECT_EQ(resolve_path("dir", "/abs/x.csv"), "/abs/x.csv");
  EXPECT_EQ(resolve_path("", "x.csv"), "x.csv");
  EXPECT_EQ(resolve_path("tests/data", "."), "tests/data");  // no trailing '/'
}

}  // namespace
}  // namespace truckopt
