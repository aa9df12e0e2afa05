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

const StudyParts kStudy = {{"base case", "vehicle:\n  mass: 1000\n"},
                            {"scenarios", "'new' weight 1\n'worn' weight 1\n"},
                            {"scenario 'new'", "run:\n  speed: 20\n"},
                            {"scenario 'worn'", "run:\n  speed: 20\n"},
                            {"design space", "k_S path 10000..1e+07 log\n"},
                            {"objective", "metric: wear_work\n"}};

// The one-line message that opening `path` for `identity` throws, or "" when it opens.
std::string refusal(const std::string& path, const StudyParts& identity) {
  try {
    EvaluationDatabase db(path, identity);
    return "";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

TEST(EvaluationDatabase, RecordsItsStudysIdentityAndResumesTheSameStudy) {
  const testing::TempFolder dir;
  const std::string path = fresh_db(dir, "evaluations.db");
  {
    EvaluationDatabase db(path, kStudy);
    db.record({{0.5, 0.25}, {1.5}, 0.5, {}});
  }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(raw, "SELECT part, canonical, digest FROM study WHERE position > 0 ORDER BY position", -1, &st, nullptr),
            SQLITE_OK);
  std::size_t rows = 0;
  for (; sqlite3_step(st) == SQLITE_ROW; ++rows) {
    ASSERT_LT(rows, kStudy.size());
    EXPECT_EQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)), kStudy[rows].first);
    EXPECT_EQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 1)), kStudy[rows].second);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(sqlite3_column_text(st, 2))).size(), 16u);
  }
  sqlite3_finalize(st);
  sqlite3_close(raw);
  EXPECT_EQ(rows, kStudy.size());
  EXPECT_EQ(refusal(path, kStudy), "");
  EXPECT_EQ(EvaluationDatabase(path, kStudy).size(), 1u);
}

TEST(EvaluationDatabase, AResumeOfAnotherStudyIsRefusedNamingWhatChanged) {
  const testing::TempFolder dir;
  const std::string path = fresh_db(dir, "evaluations.db");
  EvaluationDatabase(path, kStudy).record({{0.5}, {1.5}, 0.5, {}});
  StudyParts bounds = kStudy;
  bounds[4].second = "k_S path 20000..1e+07 log\n";
  const std::string b = refusal(path, bounds);
  EXPECT_NE(b.find(path + " was written for another study: its design space differs "
                          "('k_S path 10000..1e+07 log' then, 'k_S path 20000..1e+07 log' now)"),
            std::string::npos)
      << b;
  EXPECT_NE(b.find("run again without --resume to start afresh"), std::string::npos) << b;
  EXPECT_EQ(b.find('\n'), std::string::npos) << b;
  StudyParts worn = kStudy;
  worn[3].second = "run:\n  speed: 25\n";
  EXPECT_NE(refusal(path, worn).find("its scenario 'worn' differs ('speed: 20' then, 'speed: 25' now)"),
            std::string::npos)
      << refusal(path, worn);
  StudyParts fewer(kStudy.begin(), kStudy.end() - 1);
  EXPECT_NE(refusal(path, fewer).find("its objective is not part of this study"), std::string::npos);
  EXPECT_NE(refusal(path, {}).find("written for another study"), std::string::npos);
  EXPECT_EQ(refusal(path, kStudy), "");  // the refusals changed nothing
}

// A database of one evaluation (with outcomes) whose row is then edited by `sql`.
std::string edited(const testing::TempFolder& dir, const char* sql) {
  const std::string path = fresh_db(dir, "evaluations.db");
  std::filesystem::remove(path);
  Outcome o;
  o.scenarios.push_back({RunStatus::ok, "", 1234.5, 3.0e4, 0.1875});
  o.critical_speed = CriticalSpeedOutcome{CriticalSpeed::Status::found, 31.25, 2.5, "lateral"};
  EvaluationDatabase(path, kStudy).record({{0.5, 0.25}, {1.5}, 0.5, o});
  sqlite3* raw = nullptr;
  EXPECT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(raw, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sql;
  sqlite3_close(raw);
  return refusal(path, kStudy);
}

TEST(EvaluationDatabase, ADamagedRowIsRefusedNamingItsRowAndColumn) {
  const testing::TempFolder dir;
  EXPECT_EQ(edited(dir, "SELECT 1"), "");  // the unedited database opens
  const std::pair<const char*, const char*> cases[] = {
      {"UPDATE evaluations SET fitness = 'nan'", "row 1 of evaluations, column fitness: 'nan' is not a list"},
      {"UPDATE evaluations SET fitness = '-1e300'", "row 1 of evaluations, column fitness: '-1e300' is not a list"},
      {"UPDATE evaluations SET fitness = '1.5,'", "column fitness: '1.5,' is not a list"},
      {"UPDATE evaluations SET x = '0.5,abc'", "row 1 of evaluations, column x:"},
      {"UPDATE evaluations SET fitness = X'3132'", "column fitness: expected text, found a blob"},
      {"UPDATE evaluations SET wall_time_s = 'fast'", "column wall_time_s: expected a number, found text 'fast'"},
      {"UPDATE evaluations SET wall_time_s = -1", "column wall_time_s: a negative wall time"},
      {"UPDATE evaluations SET critical_speed_m_s = 1e999", "column critical_speed_m_s: inf is not a finite number"},
      {"UPDATE evaluations SET critical_speed_status = 'fast'", "unknown critical-speed status 'fast'"},
      {"UPDATE scenario_outcomes SET total_wear_work_J = 'lots'",
       "row 1 of scenario_outcomes, column total_wear_work_J: expected a number, found text 'lots'"},
      {"UPDATE scenario_outcomes SET peak_flange_force_N = -1e300",
       "column peak_flange_force_N: -1e+300 is not a finite number below 1e100"},
      {"UPDATE scenario_outcomes SET scenario = 'first'", "column scenario: expected a whole number"},
      {"UPDATE scenario_outcomes SET evaluation = 7", "column evaluation: a scenario outcome of no evaluation"},
      {"DELETE FROM study", "holds evaluations but no study identity"},
  };
  for (const auto& [sql, expected] : cases) {
    const std::string what = edited(dir, sql);
    EXPECT_NE(what.find(expected), std::string::npos) << sql << ": " << what;
    EXPECT_NE(what.find("damaged or was edited"), std::string::npos) << sql << ": " << what;
    EXPECT_NE(what.find("without --resume to start afresh"), std::string::npos) << sql << ": " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << sql << ": " << what;
  }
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
    open_evaluations(std::filesystem::path(path).parent_path().string(), true, {});
    FAIL() << "an old database was accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("older truckopt"), std::string::npos) << what;
    EXPECT_NE(what.find("without --resume"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  // Without --resume the folder starts afresh.
  EXPECT_EQ(open_evaluations(std::filesystem::path(path).parent_path().string(), false, {})->size(), 0u);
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
