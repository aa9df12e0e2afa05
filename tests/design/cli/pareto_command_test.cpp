// truckopt pareto (design/cli/pareto_command.cpp): a small trade-off end to end, its knee.yaml
// reproducing the front's numbers, --resume reusing the database, and bad studies refused.
#include "support/files.hpp"
#include "cli/pareto_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/simulate_command.hpp"

namespace truckopt {
namespace {

using testing::read_json;
using testing::read_text;

namespace fs = std::filesystem;

double simulated_wear(const std::string& file, const fs::path& out, const std::vector<std::string>& set = {}) {
  SimulateArgs sim;
  sim.file = file;
  sim.overrides = set;
  sim.out = out.string();
  sim.no_figures = true;
  EXPECT_EQ(run_simulate(sim), 0);
  return read_json(out / "summary.json")["total_wear_work_J"].get<double>();
}

TEST(ParetoCommand, FrontKneeAndResume) {
  const testing::TempFolder dir;
  ParetoArgs a;
  a.study = "tests/data/pareto_small.yaml";
  a.out = (dir / "run").string();
  a.no_figures = true;
  ASSERT_EQ(run_pareto(a), 0);
  const nlohmann::json s = read_json(dir / "run" / "summary.json");
  EXPECT_EQ(s["evaluations"]["asked"].get<int>(), 8 * 3);
  EXPECT_EQ(s["hypervolume_per_generation"].size(), 3u);
  // The archive's front only grows: its hypervolume never falls.
  const auto& hv = s["hypervolume_per_generation"];
  for (std::size_t g = 1; g < hv.size(); ++g) EXPECT_GE(hv[g].get<double>(), hv[g - 1].get<double>());
  EXPECT_GT(s["hypervolume"].get<double>(), 0.0);
  // front.csv: a header and one row per non-dominated design.
  const std::string front = read_text(dir / "run" / "front.csv");
  EXPECT_EQ(front.substr(0, front.find('\n')), "k_S_N_per_m,k_PX_N_per_m,critical_speed_m_s,wear_work_ratio");  // design values in SI, named so
  EXPECT_EQ(std::count(front.begin(), front.end(), '\n'), s["front_size"].get<long>() + 1);
  ASSERT_EQ(s["marked"].size(), 1u);
  EXPECT_EQ(s["marked"][0]["name"], "conventional truck");
  for (const char* f : {"knee.yaml", "best_critical_speed.yaml", "best_wear_work.yaml", "evaluations.db"})
    EXPECT_TRUE(fs::exists(dir / "run" / f)) << f;

  // knee.yaml, run by `truckopt simulate`, gives the knee's wear work: its ratio to the
  // base design's (the radial case on the same scenario) is the front's.
  const double knee = simulated_wear((dir / "run" / "knee.yaml").string(), dir / "knee");
  const double base = simulated_wear("design/catalog/radial.yaml", dir / "base", {"run.integrator=rk4", "run.duration=2 s"});
  EXPECT_NEAR(knee / base, s["knee"]["objectives"]["wear_work_ratio"].get<double>(), 1e-9);

  a.resume = true;
  ASSERT_EQ(run_pareto(a), 0);
  const nlohmann::json r = read_json(dir / "run" / "summary.json");
  EXPECT_EQ(r["evaluations"]["computed"].get<int>(), 0);
  EXPECT_EQ(read_text(dir / "run" / "front.csv"), front);

  // With figures: each named design is a label of its own (a front of one design, whose
  // labels were once plotted from named.csv by thirds, crashed gnuplot 5.4).
  a.no_figures = false;
  ASSERT_EQ(run_pareto(a), 0);
  for (const char* f : {"front.png", "hypervolume.png"}) EXPECT_TRUE(fs::exists(dir / "run" / f)) << f;
  const std::string script = read_text(dir / "run" / "plots.gp");
  EXPECT_NE(script.find("set label \"knee"), std::string::npos) << script;
  EXPECT_EQ(script.find("with labels left"), std::string::npos) << script;
}

TEST(ParetoCommand, RefusesBadStudiesWithExitCode2) {
  const testing::TempFolder dir;
  const std::string good = read_text("tests/data/pareto_small.yaml");
  const std::vector<std::pair<std::string, std::string>> edits = {
      {"objectives: [critical_speed, wear_work]", "objectives: [critical_speed]"},
      {"objectives: [critical_speed, wear_work]", "objectives: [critical_speed, comfort]"},
      {"objectives: [critical_speed, wear_work]", "objectives: [wear_work, wear_work]"},
      {"algorithm: nsga2", "algorithm: simplex"},
      {"population: 8", "population: 10"},  // NSGA-II: a multiple of 4
      {"wear_work: 3}", "peak_flange_force: 3}"},  // no reference for wear_work
      {"seed: 3,", "seed: 3, sead: 4,"},  // unknown key
  };
  for (const auto& [from, to] : edits) {
    std::string text = good;
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
    const std::string study = (dir / "study.yaml").string();
    std::ofstream(study) << text;
    ParetoArgs a;
    a.study = study;
    a.out = (dir / "run").string();
    a.no_figures = true;
    EXPECT_EQ(run_pareto(a), 2) << to;
  }
}

}  // namespace
}  // namespace truckopt
