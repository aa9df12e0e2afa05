// NLopt adapter (problems/nlopt_solver.cpp) on test problems of the same interface as the
// design problems, with known optima.
#include "ipopt_solver.hpp"
#include "nlopt_solver.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

namespace truckopt {
namespace {

// f = sum (x_i - c_i)^2 over [0, 1]^3 with c = (0.3, 0.7, 1.4): the optimum is c clipped
// to the box, (0.3, 0.7, 1), f = 0.16.
struct BoundedQuadratic : Problem {
  std::vector<double> fitness(const std::vector<double>& x) const override {
    const double c[3] = {0.3, 0.7, 1.4};
    double f = 0.0;
    for (int i = 0; i < 3; ++i) f += (x[i] - c[i]) * (x[i] - c[i]);
    return {f};
  }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override {
    return {{0, 0, 0}, {1, 1, 1}};
  }
};

// Hock-Schittkowski problem 21: min 0.01 x1^2 + x2^2 - 100 subject to 10 x1 - x2 >= 10,
// 2 <= x1 <= 50, -50 <= x2 <= 50; optimum x* = (2, 0), f* = -99.96 (Hock and Schittkowski,
// "Test Examples for Nonlinear Programming Codes", 1981).
struct Hs21 : Problem {
  std::vector<double> fitness(const std::vector<double>& x) const override {
    return {0.01 * x[0] * x[0] + x[1] * x[1] - 100.0, 10.0 - (10.0 * x[0] - x[1])};
  }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override {
    return {{2, -50}, {50, 50}};
  }
  std::size_t get_nic() const override { return 1; }
};

class NloptOnBoundedQuadratic : public ::testing::TestWithParam<NloptAlgorithm> {};

TEST_P(NloptOnBoundedQuadratic, FindsTheClippedMinimum) {
  NloptOptions o;
  o.algorithm = GetParam();
  const bool local = o.algorithm == NloptAlgorithm::bobyqa || o.algorithm == NloptAlgorithm::cobyla ||
                     o.algorithm == NloptAlgorithm::sbplx || o.algorithm == NloptAlgorithm::mlsl;
  o.max_evaluations = local ? 4000 : 20000;
  const OptimizeResult r = minimize_nlopt(BoundedQuadratic{}, {0.5, 0.5, 0.5}, o);
  // Local methods to 1e-4; the global ones stop on the evaluation budget: 1e-2.
  const double tol = local ? 1e-4 : 1e-2;
  ASSERT_EQ(r.x.size(), 3u) << r.status.message;
  EXPECT_NEAR(r.x[0], 0.3, tol) << to_string(o.algorithm);
  EXPECT_NEAR(r.x[1], 0.7, tol) << to_string(o.algorithm);
  EXPECT_NEAR(r.x[2], 1.0, tol) << to_string(o.algorithm);
  EXPECT_NEAR(r.f, 0.16, 10 * tol) << to_string(o.algorithm);
  EXPECT_GT(r.evaluations, 0);
}

TEST(NloptStatus, AnEvaluationBudgetSpentIsAnEnumWithNloptsCode) {
  NloptOptions o;
  o.max_evaluations = 5;
  const OptimizeResult r = minimize_nlopt(BoundedQuadratic{}, {0.5, 0.5, 0.5}, o);
  EXPECT_EQ(r.status.termination, SolverStatus::Termination::evaluation_limit);
  EXPECT_EQ(r.status.code, 5);  // NLOPT_MAXEVAL_REACHED
  EXPECT_EQ(r.status.message, "nlopt code 5");
  EXPECT_TRUE(r.status.ok());
  o.max_evaluations = 4000;
  EXPECT_EQ(minimize_nlopt(BoundedQuadratic{}, {0.5, 0.5, 0.5}, o).status.termination,
            SolverStatus::Termination::converged);
}

TEST(NloptOptions, IsValidRefusesNoEvaluationsAndIsCheckedBeforeSolving) {
  NloptOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.max_evaluations = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_evaluations"), std::string::npos) << why;
  EXPECT_THROW(minimize_nlopt(BoundedQuadratic{}, {0.5, 0.5, 0.5}, o), std::invalid_argument);
  IpoptOptions io;
  EXPECT_TRUE(io.IsValid(&why)) << why;
  io.difference_step = 0.0;
  EXPECT_FALSE(io.IsValid(&why));
  EXPECT_THROW(minimize_ipopt(BoundedQuadratic{}, {0.5, 0.5, 0.5}, io), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, NloptOnBoundedQuadratic,
                         ::testing::Values(NloptAlgorithm::bobyqa, NloptAlgorithm::cobyla,
                                           NloptAlgorithm::sbplx, NloptAlgorithm::direct_l,
                                           NloptAlgorithm::crs2, NloptAlgorithm::isres,
                                           NloptAlgorithm::mlsl),
                         // Named by the algorithm ("direct_l"), not by its bytes.
                         [](const ::testing::TestParamInfo<NloptAlgorithm>& info) {
                           std::string name = to_string(info.param);
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(NloptConstrained, CobylaAndIsresSolveHs21) {
  for (NloptAlgorithm a : {NloptAlgorithm::cobyla, NloptAlgorithm::isres}) {
    NloptOptions o;
    o.algorithm = a;
    o.max_evaluations = a == NloptAlgorithm::isres ? 20000 : 2000;
    const OptimizeResult r = minimize_nlopt(Hs21{}, {10.0, 5.0}, o);
    EXPECT_TRUE(r.feasible) << to_string(a) << " " << r.status.message;
    EXPECT_NEAR(r.f, -99.96, a == NloptAlgorithm::isres ? 0.05 : 1e-4) << to_string(a);
    EXPECT_NEAR(r.x[0], 2.0, a == NloptAlgorithm::isres ? 0.1 : 1e-4) << to_string(a);
  }
}

TEST(NloptConstrained, PenaltyMethodsStayFeasibleOnHs21) {
  NloptOptions o;  // BOBYQA on f + penalty * max(0, g)^2
  o.max_evaluations = 2000;
  o.penalty = 1e6;
  const OptimizeResult r = minimize_nlopt(Hs21{}, {10.0, 5.0}, o);
  EXPECT_NEAR(r.f, -99.96, 1e-2);
}

// BoundedQuadratic that counts its batches: Ipopt's 2n difference probes come as one.
struct CountingQuadratic : BoundedQuadratic {
  mutable std::vector<std::size_t> batches;
  std::vector<Evaluation> batch_fitness(const std::vector<std::vector<double>>& xs,
                                        const EvaluationFinished& finished) const override {
    batches.push_back(xs.size());
    return Problem::batch_fitness(xs, finished);
  }
};

// Ipopt on the same problems, with the gradients differenced here.
TEST(Ipopt, FindsTheBoundedQuadraticsClippedMinimum) {
  IpoptOptions o;
  const CountingQuadratic q;
  const OptimizeResult r = minimize_ipopt(q, {0.5, 0.5, 0.5}, o);
  ASSERT_FALSE(q.batches.empty());
  for (std::size_t b : q.batches) EXPECT_EQ(b, 6u);
  ASSERT_EQ(r.x.size(), 3u) << r.status.message;
  EXPECT_NEAR(r.x[0], 0.3, 1e-4);
  EXPECT_NEAR(r.x[1], 0.7, 1e-4);
  EXPECT_NEAR(r.x[2], 1.0, 1e-4);
  EXPECT_NEAR(r.f, 0.16, 1e-6);
}

TEST(Ipopt, SolvesHs21) {
  IpoptOptions o;
  o.difference_step = 1e-6;
  const OptimizeResult r = minimize_ipopt(Hs21{}, {10.0, 5.0}, o);
  EXPECT_TRUE(r.feasible) << r.status.message;
  EXPECT_NEAR(r.f, -99.96, 1e-4) << r.status.message;
  EXPECT_NEAR(r.x[0], 2.0, 1e-4);
  EXPECT_NEAR(r.x[1], 0.0, 1e-3);
}

// A problem whose evaluation store fails at its `fail_at`-th evaluation (a full disk, say).
template <class Base>
struct FailingStore : Base {
  explicit FailingStore(int fail_at) : fail_at(fail_at) {}
  int fail_at;
  mutable int calls = 0;
  std::vector<double> fitness(const std::vector<double>& x) const override {
    if (++calls == fail_at) throw std::runtime_error("evaluations.db: database or disk is full");
    return Base::fitness(x);
  }
};

// Runs `minimize` on `p`: it must end with the problem's own exception, not a result, and
// ask nothing after it.
template <class Minimize, class P>
void expect_the_failure(Minimize minimize, const P& p, const std::string& what) {
  try {
    minimize(p);
    ADD_FAILURE() << what << ": returned";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "evaluations.db: database or disk is full") << what;
  }
  EXPECT_EQ(p.calls, p.fail_at) << what << ": evaluations after the failure";
}

// What the problem throws ends the optimisation with its own message, not a solver status:
// NLopt's C++ interface kept only "nlopt failure" and Ipopt a status, and the run went on
// to report a result.
TEST(SolverFailure, WhatAProblemThrowsUnderNloptReachesTheCaller) {
  for (NloptAlgorithm a : {NloptAlgorithm::bobyqa, NloptAlgorithm::cobyla, NloptAlgorithm::sbplx,
                           NloptAlgorithm::direct_l, NloptAlgorithm::crs2, NloptAlgorithm::isres,
                           NloptAlgorithm::mlsl})
    for (int fail_at : {1, 5, 30}) {  // MLSL: its sampling, then its local BOBYQA
      NloptOptions o;
      o.algorithm = a;
      const std::string what = std::string(to_string(a)) + " failing at " + std::to_string(fail_at);
      expect_the_failure([&](const auto& p) { minimize_nlopt(p, {0.5, 0.5, 0.5}, o); },
                         FailingStore<BoundedQuadratic>(fail_at), what);
    }
  // The constraint's callback too (COBYLA and ISRES ask it after the objective).
  for (NloptAlgorithm a : {NloptAlgorithm::cobyla, NloptAlgorithm::isres}) {
    NloptOptions o;
    o.algorithm = a;
    expect_the_failure([&](const auto& p) { minimize_nlopt(p, {10.0, 5.0}, o); }, FailingStore<Hs21>(7),
                       std::string(to_string(a)) + " on Hs21");
  }
}

TEST(SolverFailure, WhatAProblemThrowsUnderIpoptReachesTheCaller) {
  // At the first point (the objective's callback), among the first difference probes (a
  // batch) and later on.
  for (int fail_at : {1, 5, 30})
    expect_the_failure([](const auto& p) { minimize_ipopt(p, {0.5, 0.5, 0.5}, IpoptOptions{}); },
                       FailingStore<BoundedQuadratic>(fail_at), "failing at " + std::to_string(fail_at));
  expect_the_failure([](const auto& p) { minimize_ipopt(p, {10.0, 5.0}, IpoptOptions{}); }, FailingStore<Hs21>(9),
                     "Hs21");
}

}  // namespace
}  // namespace truckopt
