// Multi-objective search (problems/pagmo_solver.cpp) on ZDT1 written as one of our
// Problems, against the hypervolume of its true front: each algorithm reaches 98 % of it
// (measured at 99.5 % NSGA-II, 99.3 % MOEA/D, 99.8 % NSPSO with population 40, 120
// generations, seed 1).
#include "pagmo_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>

namespace truckopt {
namespace {

// ZDT1 (Zitzler, Deb and Thiele 2000) with n = 10: f1 = x1, f2 = g (1 - sqrt(f1/g)),
// g = 1 + 9 sum_{i>1} x_i / (n - 1); the true front is f2 = 1 - sqrt(f1) at g = 1.
struct Zdt1 : Problem {
  std::vector<double> fitness(const std::vector<double>& x) const override {
    double s = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i) s += x[i];
    const double g = 1.0 + 9.0 * s / double(x.size() - 1);
    return {x[0], g * (1.0 - std::sqrt(x[0] / g))};
  }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override {
    return {std::vector<double>(10, 0.0), std::vector<double>(10, 1.0)};
  }
  std::size_t get_nobj() const override { return 2; }
};

// Hypervolume of the true front against (1.1, 1.1): the area it dominates,
// int_0^1 (1.1 - (1 - sqrt x)) dx + 0.1 * 1.1 = 0.1 + 2/3 + 0.11.
constexpr double kTrueHypervolume = 0.1 + 2.0 / 3.0 + 0.11;

TEST(ParetoFront, Nsga2ReachesMostOfZdt1sTrueHypervolume) {
  MultiObjectiveOptions o;
  o.population = 40;
  o.generations = 120;
  const ParetoFront f = pareto_front(Zdt1{}, o, {1.1, 1.1});
  ASSERT_FALSE(f.f.empty());
  EXPECT_GT(f.hypervolume.back(), 0.98 * kTrueHypervolume);
  EXPECT_LE(f.hypervolume.back(), kTrueHypervolume + 1e-9);
  EXPECT_GE(f.hypervolume.back(), f.hypervolume.front());  // it improved
  EXPECT_EQ(f.hypervolume.size(), 121u);  // the initial population, then each generation
  // NSGA-II evaluates the initial population and one offspring population per generation.
  EXPECT_EQ(f.evaluations, 40L * 121L);
  // The front points lie near the true front f2 = 1 - sqrt(f1).
  for (const auto& p : f.f) EXPECT_LT(p[1] - (1.0 - std::sqrt(p[0])), 0.1);
  // The same seed gives the same front.
  const ParetoFront again = pareto_front(Zdt1{}, o, {1.1, 1.1});
  EXPECT_EQ(again.hypervolume.back(), f.hypervolume.back());
}

TEST(ParetoFront, MoeadRunsThroughTheSameMachinery) {
  MultiObjectiveOptions o;
  o.algorithm = MultiObjectiveAlgorithm::moead;
  o.population = 40;
  o.generations = 120;
  const ParetoFront f = pareto_front(Zdt1{}, o, {1.1, 1.1});
  ASSERT_FALSE(f.f.empty());
  EXPECT_GT(f.hypervolume.back(), 0.98 * kTrueHypervolume);
  EXPECT_EQ(f.evaluations, 40L * 121L);  // one offspring per subproblem and generation
}

TEST(ParetoFront, NspsoRunsThroughTheSameMachinery) {
  MultiObjectiveOptions o;
  o.algorithm = MultiObjectiveAlgorithm::nspso;
  o.population = 40;
  o.generations = 120;
  const ParetoFront f = pareto_front(Zdt1{}, o, {1.1, 1.1});
  ASSERT_FALSE(f.f.empty());
  EXPECT_GT(f.hypervolume.back(), 0.98 * kTrueHypervolume);
  EXPECT_EQ(f.evaluations, 40L * 121L);
}

// ZDT1 that counts its batches: the generations of NSGA-II and NSPSO must arrive whole.
struct CountingZdt1 : Zdt1 {
  mutable std::vector<std::size_t> batches;
  std::vector<Evaluation> batch_fitness(const std::vector<std::vector<double>>& xs,
                                        const EvaluationFinished& finished) const override {
    batches.push_back(xs.size());
    return Problem::batch_fitness(xs, finished);
  }
};

TEST(ParetoFront, EachGenerationIsOneBatch) {
  for (MultiObjectiveAlgorithm a : {MultiObjectiveAlgorithm::nsga2, MultiObjectiveAlgorithm::nspso}) {
    MultiObjectiveOptions o;
    o.algorithm = a;
    o.population = 12;
    o.generations = 5;
    CountingZdt1 p;
    std::vector<unsigned> seen;
    pareto_front(p, o, {1.1, 1.1}, [&](unsigned g, double, long) { seen.push_back(g); });
    EXPECT_EQ(p.batches, std::vector<std::size_t>(6, 12)) << to_string(a);
    EXPECT_EQ(seen, (std::vector<unsigned>{0, 1, 2, 3, 4, 5})) << to_string(a);
  }
}

// A constraint becomes a penalty: f1 + f2 >= 1.2 (g = 1.2 - f1 - f2 <= 0) cuts the
// front's knee away, so no reported point may violate it by much.
struct ConstrainedZdt1 : Zdt1 {
  std::vector<double> fitness(const std::vector<double>& x) const override {
    std::vector<double> f = Zdt1::fitness(x);
    f.push_back(1.2 - f[0] - f[1]);
    return f;
  }
  std::size_t get_nic() const override { return 1; }
};

TEST(ParetoFront, ConstraintsArePenalised) {
  MultiObjectiveOptions o;
  o.population = 24;
  o.generations = 60;
  const ParetoFront f = pareto_front(ConstrainedZdt1{}, o, {1.1, 1.1});
  ASSERT_FALSE(f.f.empty());
  for (const auto& p : f.f) EXPECT_GT(p[0] + p[1], 1.2 - 0.02);
}

TEST(ParetoFront, NonDominatedAndHypervolume) {
  const std::vector<std::vector<double>> f{{1, 3}, {2, 2}, {2, 2}, {3, 3}, {3, 1}};
  EXPECT_EQ(non_dominated(f), (std::vector<std::size_t>{0, 1, 4}));
  // Staircase of (1,3), (2,2), (3,1) up to (4,4): 3 + 2 + 1.
  EXPECT_DOUBLE_EQ(hypervolume({{1, 3}, {2, 2}, {3, 1}}, {4, 4}), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume({{5, 1}}, {4, 4}), 0.0);  // outside the reference box
}

TEST(ParetoFront, TheKneeIsNearestTheIdealPointInScaledObjectives) {
  // Scaled over the front to [0, 1]: (0, 1), (0.25, 0.2), (0.5, 0.1), (1, 0). The second is
  // nearest (0, 0): 0.0625 + 0.04 = 0.1025 against 0.26 for the third.
  const std::vector<std::vector<double>> f{{0, 10}, {1, 2}, {2, 1}, {4, 0}};
  EXPECT_EQ(knee(f), 1u);
  // An objective with no spread counts nothing: the knee follows the other one.
  EXPECT_EQ(knee({{3, 5}, {3, 1}, {3, 2}}), 1u);
}

TEST(ParetoFront, ExtremesAreTheLowestInEachObjectiveFirstOnATie) {
  const std::vector<std::vector<double>> f{{2, 1}, {0, 3}, {0, 2}, {5, 1}};
  EXPECT_EQ(extreme(f, 0), 1u);
  EXPECT_EQ(extreme(f, 1), 0u);
}

TEST(MultiObjectiveOptions, IsValidRefusesPopulationsTheAlgorithmCannotUse) {
  MultiObjectiveOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.population = 10;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "pareto: NSGA-II needs a population that is a multiple of 4, at least 8");
  o.algorithm = MultiObjectiveAlgorithm::moead;
  EXPECT_TRUE(o.IsValid(&why));
  o.population = 2;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "pareto: the population needs at least 3 designs");
}

// pagmo's own ZDT1-3 (30 variables) through the same machinery, against the hypervolume
// of each true front sampled finely: f1 in [0, 1], g = 1.
double true_zdt_hypervolume(unsigned id, const std::vector<double>& reference) {
  std::vector<std::vector<double>> front;
  for (int i = 0; i <= 20000; ++i) {
    const double f1 = i / 20000.0;
    const double f2 = id == 1 ? 1 - std::sqrt(f1) : id == 2 ? 1 - f1 * f1
                                                        : 1 - std::sqrt(f1) - f1 * std::sin(10 * M_PI * f1);
    front.push_back({f1, f2});
  }
  std::vector<std::vector<double>> nd;
  for (std::size_t i : non_dominated(front)) nd.push_back(front[i]);
  return hypervolume(nd, reference);
}

TEST(ParetoFront, PagmosZdtProblemsReach95PercentOfTheTrueHypervolume) {
  for (MultiObjectiveAlgorithm a :
       {MultiObjectiveAlgorithm::nsga2, MultiObjectiveAlgorithm::moead, MultiObjectiveAlgorithm::nspso}) {
    for (unsigned id : {1u, 2u, 3u}) {
      const auto p = zdt_problem(id, 30);
      MultiObjectiveOptions o;
      o.algorithm = a;
      o.population = 60;
      o.generations = 200;
      const std::vector<double> ref{1.1, 1.1};
      const ParetoFront f = pareto_front(*p, o, ref);
      const double truth = true_zdt_hypervolume(id, ref);
      EXPECT_GT(f.hypervolume.back(), 0.95 * truth) << to_string(a) << " ZDT" << id;
      EXPECT_LE(f.hypervolume.back(), truth * (1 + 1e-6)) << to_string(a) << " ZDT" << id;
      std::cout << to_string(a) << " ZDT" << id << ": " << f.hypervolume.back() / truth << " of the true hypervolume\n";
    }
  }
  EXPECT_NEAR(true_zdt_hypervolume(1, {1.1, 1.1}), kTrueHypervolume, 1e-4);  // the sampling
}

TEST(ParetoFront, RefusesAReferencePointOfTheWrongSize) {
  EXPECT_THROW(pareto_front(Zdt1{}, MultiObjectiveOptions{}, {1.1}), std::invalid_argument);
}

// Between a caller and its Problem lie the pagmo module's frames and libpagmo's, built
// against the shared C++ runtime, while the program (and this test) carries its own copy
// (cmake/archives_in_executables.cmake). What either side throws must reach the other whole
// and as its own type.
struct FitnessFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct FailingZdt1 : Zdt1 {
  std::vector<double> fitness(const std::vector<double>& x) const override {
    throw FitnessFailure("no fitness at x1 = " + std::to_string(x[0]));
  }
};

TEST(ParetoFront, AProblemsExceptionReachesTheCallerThroughPagmoAsItsOwnType) {
  MultiObjectiveOptions o;
  o.population = 8;
  o.generations = 1;
  try {
    pareto_front(FailingZdt1{}, o, {1.1, 1.1});
    ADD_FAILURE() << "pareto_front returned";
  } catch (const FitnessFailure& e) {
    EXPECT_EQ(std::string(e.what()).rfind("no fitness at x1 = ", 0), 0u) << e.what();
  }
}

// Bounds pagmo refuses (a lower above its upper): libpagmo's own std::invalid_argument.
struct InvertedZdt1 : Zdt1 {
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override {
    return {std::vector<double>(10, 1.0), std::vector<double>(10, 0.0)};
  }
};

TEST(ParetoFront, PagmosOwnRefusalReachesTheCallerAsInvalidArgument) {
  try {
    pareto_front(InvertedZdt1{}, MultiObjectiveOptions{}, {1.1, 1.1});
    ADD_FAILURE() << "pareto_front returned";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bound"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace truckopt
