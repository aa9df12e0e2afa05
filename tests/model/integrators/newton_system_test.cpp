// The reduced Newton system against a dense solve of the whole matrix
// (model/integrators/newton_system.cpp), and the stiff integrator using it on a
// mechanical system with known solution.
#include "integrators/newton_system.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "integrators/bdf.hpp"

namespace truckopt {
namespace {

// A Jacobian of n states with the pairs' position rows e_v, `alone` states decoupled (row
// and column zero off the diagonal) and random couplings elsewhere.
Eigen::MatrixXd structured_jacobian(int n, const std::vector<KinematicPair>& pairs,
                                    const std::vector<int>& alone, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  Eigen::MatrixXd J(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) J(i, j) = u(rng);
  for (int z : alone) {
    const double d = J(z, z);
    J.row(z).setZero();
    J.col(z).setZero();
    J(z, z) = d;
  }
  for (const auto& [q, v] : pairs) {
    J.row(q).setZero();
    J(q, v) = 1.0;
  }
  return J;
}

Eigen::VectorXd dense_solution(const Eigen::MatrixXd& J, double gamma, const Eigen::VectorXd& b) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(J.rows(), J.cols()) - gamma * J;
  return A.fullPivLu().solve(b);
}

// The system's solution of (I - gamma J) x = b for the Jacobian it was last given, relative
// to a dense solve of the whole matrix; infinity when it would not factorise.
double relative_error(NewtonSystem& system, const Eigen::MatrixXd& J, double gamma, const Eigen::VectorXd& b) {
  system.form(gamma);
  if (!system.factorise()) return std::numeric_limits<double>::infinity();
  Eigen::VectorXd x = b;
  system.solve(x.data());
  const Eigen::VectorXd expected = dense_solution(J, gamma, b);
  return (x - expected).norm() / expected.norm();
}

const std::vector<KinematicPair> kPairs = {{0, 3}, {1, 4}, {6, 8}, {9, 2}};

TEST(NewtonSystem, SolvesAsTheWholeMatrixDoes) {
  const int n = 12;
  const std::vector<int> alone = {5, 11};
  NewtonSystem system(n, kPairs);
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Eigen::MatrixXd J = structured_jacobian(n, kPairs, alone, seed);
    ASSERT_TRUE(system.set_jacobian(J));
    EXPECT_EQ(system.reduced_size(), n - 4 - 2);
    for (double gamma : {1e-5, 1e-3, 0.02}) {
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0).array() * (1.0 + seed);
      EXPECT_LT(relative_error(system, J, gamma, b), 1e-11) << "seed " << seed << ", gamma " << gamma;
    }
  }
}

TEST(NewtonSystem, UsesTheExactRowsOfThePositions) {
  // A difference-quotient Jacobian has 1 + rounding at (q, v): the exact 1 is used.
  const int n = 12;
  NewtonSystem system(n, kPairs);
  Eigen::MatrixXd J = structured_jacobian(n, kPairs, {}, 7);
  const Eigen::MatrixXd exact = J;
  for (const auto& [q, v] : kPairs) J(q, v) = 1.0 + 3e-9;
  ASSERT_TRUE(system.set_jacobian(J));
  EXPECT_LT(relative_error(system, exact, 0.01, Eigen::VectorXd::Ones(n)), 1e-12);
}

TEST(NewtonSystem, StatesCoupledOneWayAreNotAlone) {
  // A column of zeros alone does not decouple a state whose derivative reads others.
  const int n = 12;
  NewtonSystem system(n, kPairs);
  Eigen::MatrixXd J = structured_jacobian(n, kPairs, {5}, 3);
  J(5, 7) = 2.0;  // state 5's derivative depends on state 7; no one depends on state 5
  ASSERT_TRUE(system.set_jacobian(J));
  EXPECT_EQ(system.reduced_size(), n - 4);
  EXPECT_LT(relative_error(system, J, 0.05, Eigen::VectorXd::LinSpaced(n, 1.0, 3.0)), 1e-11);
}

TEST(NewtonSystem, RefusesASingularMatrix) {
  const int n = 12;
  NewtonSystem system(n, kPairs);
  Eigen::MatrixXd J = structured_jacobian(n, kPairs, {5}, 4);
  J(5, 5) = 100.0;  // 1 - gamma J_55 = 0 at gamma = 0.01
  ASSERT_TRUE(system.set_jacobian(J));
  system.form(0.01);
  EXPECT_FALSE(system.factorise());
  system.form(0.02);
  EXPECT_TRUE(system.factorise());
}

TEST(NewtonSystem, RefusesASingularReducedMatrix) {
  NewtonSystem system(2, {});
  Eigen::MatrixXd J(2, 2);
  J << 1.0, 1.0, 0.0, 0.5;  // I - J has a zero first column
  ASSERT_TRUE(system.set_jacobian(J));
  system.form(1.0);
  EXPECT_FALSE(system.factorise());
  system.form(0.5);
  EXPECT_TRUE(system.factorise());
}

TEST(NewtonSystem, ARateIsNeverSolvedAlone) {
  // State 3 (a rate) with its row and column zero but for its position's row.
  const int n = 12;
  NewtonSystem system(n, kPairs);
  Eigen::MatrixXd J = structured_jacobian(n, kPairs, {3, 5}, 5);
  ASSERT_TRUE(system.set_jacobian(J));
  EXPECT_EQ(system.reduced_size(), n - 4 - 1);
  EXPECT_LT(relative_error(system, J, 0.03, Eigen::VectorXd::LinSpaced(n, -2.0, 1.0)), 1e-11);
}

TEST(NewtonSystem, FollowsThePartitionFromOneJacobianToTheNext) {
  // A friction element that starts to stick: its state leaves the ones solved alone.
  const int n = 12;
  NewtonSystem system(n, kPairs);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 0.5, 4.0);
  for (const std::vector<int>& alone : {std::vector<int>{5, 11}, std::vector<int>{}, std::vector<int>{7}}) {
    const Eigen::MatrixXd J = structured_jacobian(n, kPairs, alone, 11);
    ASSERT_TRUE(system.set_jacobian(J));
    EXPECT_EQ(system.reduced_size(), n - 4 - static_cast<int>(alone.size()));
    EXPECT_LT(relative_error(system, J, 0.02, b), 1e-11) << alone.size() << " alone";
  }
}

TEST(NewtonSystem, SolvesADiagonalSystemWithNoMatrixLeft) {
  NewtonSystem system(3, {});
  const Eigen::MatrixXd J = Eigen::Vector3d(-2.0, 0.0, 5.0).asDiagonal();
  ASSERT_TRUE(system.set_jacobian(J));
  EXPECT_EQ(system.reduced_size(), 0);
  system.form(0.1);
  ASSERT_TRUE(system.factorise());
  double x[3] = {1.2, -3.0, 1.0};
  system.solve(x);
  EXPECT_DOUBLE_EQ(x[0], 1.2 / 1.2);
  EXPECT_DOUBLE_EQ(x[1], -3.0);
  EXPECT_DOUBLE_EQ(x[2], 1.0 / 0.5);
}

TEST(NewtonSystem, RefusesAJacobianWhosePositionRowIsNotItsRate) {
  const int n = 12;
  NewtonSystem system(n, kPairs);
  Eigen::MatrixXd J = structured_jacobian(n, kPairs, {}, 2);
  J(6, 8) = 1.5;  // state 6's derivative is not state 8's value
  EXPECT_FALSE(system.set_jacobian(J));
  J(6, 8) = 1.0;
  J(6, 5) = 1e-3;  // nor when it reads another state too
  EXPECT_FALSE(system.set_jacobian(J));
  J(6, 5) = 0.0;
  EXPECT_TRUE(system.set_jacobian(J));
}

TEST(NewtonSystem, RefusesPairsItCannotUse) {
  EXPECT_THROW(NewtonSystem(4, {{0, 4}}), std::invalid_argument);
  EXPECT_THROW(NewtonSystem(4, {{1, 1}}), std::invalid_argument);
  EXPECT_THROW(NewtonSystem(4, {{0, 1}, {1, 2}}), std::invalid_argument);
  EXPECT_NO_THROW(NewtonSystem(4, {{0, 2}, {1, 3}}));
}

// A stiff damped oscillator x'' + c x' + k x = 0 (states x, v; x' = v), with a third state
// that stays zero (z' = 0, read by nothing): the integrator with the pair and without it.
struct Oscillator {
  static constexpr double k = 4.0e4, c = 2.0e3;  // overdamped: roots -20.2 and -1979.8
  static bool rhs(double, const double* x, double* dx, void*) {
    dx[0] = x[1];
    dx[1] = -k * x[0] - c * x[1];
    dx[2] = 0.0;
    return true;
  }
};

TEST(NewtonSystem, TheIntegratorFollowsAStiffOscillatorWithThePair) {
  using O = Oscillator;
  const double d = std::sqrt(O::c * O::c - 4.0 * O::k), s1 = 0.5 * (-O::c + d), s2 = 0.5 * (-O::c - d);
  // x(0) = 1, v(0) = 0: x = (s2 e^{s1 t} - s1 e^{s2 t}) / (s2 - s1).
  auto exact = [&](double t) { return (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s2 - s1); };
  std::vector<IntegratorStats> runs;
  for (bool paired : {false, true}) {
    BdfOptions o;
    o.relative_tolerance = 1e-7;
    o.absolute_tolerance = {1e-10, 1e-8, 1e-10};
    o.max_step = 0.05;
    if (paired) o.kinematic_pairs = {{0, 1}};
    Bdf bdf(3, o);
    bdf.set_rhs(&O::rhs, nullptr);
    const double x0[3] = {1.0, 0.0, 0.0};
    ASSERT_TRUE(bdf.start(0.0, x0));
    while (bdf.t() < 0.1) ASSERT_NE(bdf.step(0.1), Bdf::Outcome::failed) << bdf.message();
    EXPECT_NEAR(bdf.x()[0], exact(0.1), 1e-6) << (paired ? "paired" : "unpaired");
    while (bdf.t() < 2.0) ASSERT_NE(bdf.step(2.0), Bdf::Outcome::failed) << bdf.message();
    EXPECT_EQ(bdf.x()[2], 0.0);
    IntegratorStats stats;
    bdf.add_stats(stats);
    // RK4 is stable below h = 2.785 / 1979.8 s: at least 1,422 steps to t = 2 s.
    EXPECT_LT(stats.accepted_steps, 700) << (paired ? "paired" : "unpaired");
    runs.push_back(stats);
  }
  // The same Newton matrix solved two ways: a wrong one (a term of the reduction left out)
  // would converge more slowly, reject steps and re-form Jacobians.
  EXPECT_EQ(runs[1].jacobians, runs[0].jacobians);
  EXPECT_NEAR(static_cast<double>(runs[1].accepted_steps), static_cast<double>(runs[0].accepted_steps),
              0.02 * static_cast<double>(runs[0].accepted_steps));
  EXPECT_LE(runs[1].rejected_steps, runs[0].rejected_steps + 1);
}

TEST(NewtonSystem, TheIntegratorStopsOnAPairDeclaredWrongly) {
  BdfOptions o;
  o.absolute_tolerance = {1e-10, 1e-8, 1e-10};
  o.kinematic_pairs = {{1, 0}};  // v' is not x
  Bdf bdf(3, o);
  bdf.set_rhs(&Oscillator::rhs, nullptr);
  const double x0[3] = {1.0, 0.0, 0.0};
  ASSERT_TRUE(bdf.start(0.0, x0));
  Bdf::Outcome outcome = Bdf::Outcome::step;
  for (int k = 0; k < 10 && outcome != Bdf::Outcome::failed; ++k) outcome = bdf.step(1.0);
  EXPECT_EQ(outcome, Bdf::Outcome::failed);
  EXPECT_NE(std::string(bdf.message()).find("kinematic pair"), std::string::npos) << bdf.message();
}

}  // namespace
}  // namespace truckopt
