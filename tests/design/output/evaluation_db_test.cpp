// The evaluation database and resuming from it (design/output/evaluation_db.cpp,
// problems/evaluation_store.cpp).
#include "output/evaluation_db.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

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
    db.record({{0.1, 1.0 / 3.0}, {42.0, -1e-300}, 0.5, "one scenario"});
  }
  EvaluationDatabase db(path);
  EXPECT_EQ(db.size(), 1u);
  const auto f = db.find({0.1, 1.0 / 3.0});
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ((*f)[0], 42.0);
  EXPECT_EQ((*f)[1], -1e-300);
  EXPECT_FALSE(db.find({0.1, 0.3333333333}).has_value());  // exact keys only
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
