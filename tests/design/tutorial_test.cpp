// docs/tutorial.md stays true: every ```sh block runs, in order, in an empty folder beside
// the repository's ../shared with truckopt on the PATH; every file an <!-- expect: ... -->
// line names exists afterwards; and what the prose says the runs show, they show.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/files.hpp"

#ifdef TRUCKOPT_EXE
namespace truckopt {
namespace {

namespace fs = std::filesystem;

// The value in compare.csv of `quantity` for run `run` (1-based).
double compared(const fs::path& csv, const std::string& quantity, int run) {
  std::istringstream in(testing::read_text(csv));
  for (std::string line; std::getline(in, line);)
    if (line.rfind(quantity + ",", 0) == 0) {
      std::stringstream cells(line);
      std::string cell;
      for (int k = 0; k <= run; ++k) std::getline(cells, cell, ',');
      return std::stod(cell);
    }
  ADD_FAILURE() << quantity << " not in " << csv;
  return NAN;
}

TEST(Tutorial, EveryCommandRuns) {
  const std::string text = testing::read_text("docs/tutorial.md");
  std::string script = "set -euo pipefail\n";
  std::vector<std::string> expected;
  std::istringstream in(text);
  bool in_block = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "```sh") in_block = true;
    else if (line == "```") in_block = false;
    else if (in_block) script += line + "\n";
    std::smatch m;
    if (std::regex_match(line, m, std::regex(R"(<!-- expect: (.*) -->)"))) {
      std::istringstream files(m[1].str());
      for (std::string f; files >> f;) expected.push_back(f);
    }
  }
  ASSERT_FALSE(expected.empty());

  // An empty folder with ../shared beside it, as the repository has.
  const testing::TempFolder dir;
  const fs::path work = dir / "work";
  fs::create_directories(work);
  if (fs::exists("../shared")) fs::create_directory_symlink(fs::absolute("../shared"), dir / "shared");
  else GTEST_SKIP() << "no ../shared (the profiles)";
  std::ofstream(dir / "tutorial.sh") << script;
  const std::string bin = fs::path(TRUCKOPT_EXE).parent_path().string();
  const std::string cmd = "cd '" + work.string() + "' && PATH='" + bin + "':\"$PATH\" bash '" +
                          (dir / "tutorial.sh").string() + "' > '" + (dir / "log.txt").string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << testing::read_text(dir / "log.txt");
  for (const std::string& f : expected) EXPECT_TRUE(fs::exists(work / f)) << f;

  // Section 3: on the worn pair the lead wheelset meets less force and wears more.
  const fs::path cmp = work / "new-against-worn" / "compare.csv";
  EXPECT_LT(compared(cmp, "wheelset 1: peak lateral normal force (kN)", 2),
            compared(cmp, "wheelset 1: peak lateral normal force (kN)", 1));
  EXPECT_GT(compared(cmp, "car: wear work (J)", 2), compared(cmp, "car: wear work (J)", 1));
  // Section 4: the warp breakout is determined, the lateral wedge's is not.
  const nlohmann::json fit = testing::read_json(work / "fit" / "fit.json");
  for (const auto& p : fit["parameters"]) {
    if (p["name"] == "T_W0") {
      EXPECT_TRUE(p["determined"].get<bool>());
    }
    if (p["name"] == "F_Y0") {
      EXPECT_FALSE(p["determined"].get<bool>());
    }
  }
}

}  // namespace
}  // namespace truckopt
#endif
