// The evaluation database and resuming from it (design/output/evaluation_db.cpp,
// problems/evaluation_store.cpp).
#include "output/evaluation_db.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include <sqlite3.h>

#include "nlopt_solver.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

// Counts its evaluations; optimum at (0.25, 0.6).
struct Bowl : Problem {
  mutable std::atomic<int> calls{0};
  std::vector<double> fitness(const std::vector<double>& x) const override {
    ++calls;
    return {(x[0] - 0.25) * (x[0] - 0.25) + 2 * (x[1] - 0.6) * (x[1] - 0.6)};
  }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override {
    return {{0, 0}, {1, 1}};
  }
};

std::string fresh_db(const testing::TempFolder& dir, const char* name) { return (dir / name).string(); }

TEST(EvaluationDatabase, KeepsEveryEvaluationExactlyAcrossReopening) {
  const testing::TempFolder dir;
  const std::string path = fresh_db(dir, "truckopt_eval_a.db");
  {
    EvaluationDatabase db(path);
    db.record({{0.1, 1.0 / 3.0}, {42.0, -1e-300}, 0.5, {}});
  }
  EvaluationDatabase db(path);
  EXPECT_EQ(db.size(), 1u);
  const auto e = db.find({0.1, 1.0 / 3.0});
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->fitness[0], 42.0);
  EXPECT_EQ(e->fitness[1], -1e-300);
  EXPECT_TRUE(e->outcome.empty());
  EXPECT_FALSE(db.find({0.1, 0.3333333333}).has_value());  // exact keys only
}

std::string test_db() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(::testing::TempDir()) / (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return (dir / "evaluations.db").string();
}

Outcome two_scenario_outcome() {
  Outcome o;
  o.scenarios.push_back({RunStatus::ok, "", 1234.5678901234567, 3.0e4 / 7.0, 0.1875});
  o.scenarios.push_back({RunStatus::left_contact_table, "left the contact table at t = 1.2 s", 0.1, 2.0, 0.0});
  o.critical_speed = CriticalSpeedOutcome{CriticalSpeed::Status::found, 31.25, 2.5, "lateral, truck hunting"};
  o.sustained_l_over_v = 0.1875;
  o.critical_speed_margin = 1.0 - 31.25 / 35.0;
  o.l_over_v_margin = 0.1875 / 0.3 - 1.0;
  return o;
}

TEST(EvaluationDatabase, KeepsEachOutcomeInColumnsBitForBit) {
  const std::string path = test_db();
  const Outcome o = two_scenario_outcome();
  {
    EvaluationDatabase db(path);
    db.record({{0.5, 0.25}, {1.5, 0.1}, 0.5, o});
  }
  EvaluationDatabase db(path);
  const auto e = db.find({0.5, 0.25});
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->outcome, o);
  EXPECT_EQ(e->outcome.scenarios[1].message, "left the contact table at t = 1.2 s");
}

TEST(EvaluationDatabase, ResumingADatabaseOfTheOldSchemaIsRefusedInOneLine) {
  const std::string path = test_db();
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw,
                         "CREATE TABLE evaluations (id INTEGER PRIMARY KEY, x TEXT UNIQUE NOT NULL,"
                         " fitness TEXT NOT NULL, wall_time_s REAL, details TEXT, finished TEXT);"
                         "INSERT INTO evaluations (x, fitness, details) VALUES ('0.5', '1', 'ok')",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  try {
    open_evaluations(std::filesystem::path(path).parent_path().string(), true);
    FAIL() << "an old database was accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("older truckopt"), std::string::npos) << what;
    EXPECT_NE(what.find("without --resume"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  // Without --resume the folder starts afresh.
  EXPECT_EQ(open_evaluations(std::filesystem::path(path).parent_path().string(), false)->size(), 0u);
}

TEST(EvaluationDatabase, ACachedProblemAnswersTheOutcomeItRecorded) {
  struct WithOutcome : Problem {
    mutable int calls = 0;
    std::vector<double> fitness(const std::vector<double>& x) const override { return {x[0] * 2}; }
    std::vector<double> fitness(const std::vector<double>& x, Outcome& o) const override {
      ++calls;
      o = two_scenario_outcome();
      return fitness(x);
    }
    std::pair<std::vector<double>, std::vector<double>> get_bounds() const override { return {{0}, {1}}; }
  } inner;
  const std::string path = test_db();
  {
    CachedProblem cached(inner, std::make_shared<EvaluationDatabase>(path));
    EXPECT_EQ(cached.batch_fitness({{0.25}, {0.75}}).size(), 2u);
  }
  CachedProblem cached(inner, std::make_shared<EvaluationDatabase>(path));
  const std::vector<Evaluation> again = cached.batch_fitness({{0.75}});
  EXPECT_EQ(inner.calls, 2);
  EXPECT_EQ(cached.reused(), 1);
  EXPECT_EQ(again[0].fitness, std::vector<double>{1.5});
  EXPECT_EQ(again[0].outcome, two_scenario_outcome());
}

TEST(EvaluationDatabase, AnInterruptedRunResumesToTheSameResult) {
  NloptOptions o;
  o.algorithm = NloptAlgorithm::cobyla;
  o.max_evaluations = 60;
  // The uninterrupted run.
  Bowl full_problem;
  const OptimizeResult full = minimize_nlopt(full_problem, {0.9, 0.1}, o);
  // An interrupted one: stopped after 25 evaluations (as a kill would), then resumed.
  const testing::TempFolder dir;
  const std::string path = fresh_db(dir, "truckopt_eval_b.db");
  {
    Bowl p;
    auto db = std::make_shared<EvaluationDatabase>(path);
    CachedProblem cached(p, db);
    NloptOptions first = o;
    first.max_evaluations = 25;
    minimize_nlopt(cached, {0.9, 0.1}, first);
    EXPECT_EQ(cached.computed(), 25);
  }
  Bowl p;
  auto db = std::make_shared<EvaluationDatabase>(path);
  CachedProblem cached(p, db);
  const OptimizeResult resumed = minimize_nlopt(cached, {0.9, 0.1}, o);
  EXPECT_EQ(cached.reused(), 25);                       // the finished evaluations reused
  EXPECT_EQ(p.calls.load(), full_problem.calls.load() - 25);
  EXPECT_EQ(resumed.x, full.x);                        // and the same answer, bit for bit
  EXPECT_EQ(resumed.f, full.f);
}

}  // namespace
}  // namespace truckopt
