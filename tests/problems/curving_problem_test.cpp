// The curving design problem (problems/curving_problem.cpp) driven by an NLopt method.
#include "curving_problem.hpp"

#include <gtest/gtest.h>

#include "input/case_reader.hpp"
#include "input/case_schema.hpp"
#include "nlopt_solver.hpp"
#include "support/cases.hpp"

namespace truckopt {
namespace {

std::shared_ptr<CurvingProblemSetup> radial_setup() {
  const CurveEntryCase c = testing::catalog_case("radial");
  auto var = [&](const char* name, const char* path, double lo, double hi) {
    const VehicleParameter& parameter = vehicle_parameter(path);
    return DesignVariable{name, path, lo, hi, true, parameter.get(c.vehicle), &parameter};
  };
  auto s = std::make_shared<CurvingProblemSetup>(
      c.vehicle,
      DesignSpace({var("k_S", "vehicle.interaxle.shear_stiffness", 1e5, 1e8),
                   var("k_B", "vehicle.interaxle.bending_stiffness", 1e5, 1e8)}),
      std::vector<Scenario>{});
  Scenario sc;
  sc.name = "2.5 deg entry";
  sc.track = c.track;
  sc.run = c.run;
  sc.simulation = c.simulation;
  sc.simulation.duration = 2.0;  // the lead truck's spiral and first flange contact
  sc.simulation.integrator = IntegratorKind::rk4;
  sc.contact = std::make_shared<const ContactTable>(c.contact_table);
  s->scenarios.push_back(sc);
  s->stability_table = sc.contact;
  return s;
}

TEST(CurvingProblem, BaselineScoresOneAndBobyqaImprovesIt) {
  const auto setup = radial_setup();
  const CurvingProblem problem(setup, false);
  const std::vector<double> x0 = setup->space.baseline_unit();
  EXPECT_NEAR(problem.fitness(x0)[0], 1.0, 1e-12);  // the metric is scaled by the baseline's
  NloptOptions o;
  o.max_evaluations = 16;
  const OptimizeResult r = minimize_nlopt(problem, x0, o);
  EXPECT_TRUE(r.feasible);
  EXPECT_LT(r.f, 0.99) << "wear work should fall by more than 1 %";
  // The best point's fitness is reproducible: the same design gives the same number.
  EXPECT_DOUBLE_EQ(problem.fitness(r.x)[0], r.f);
}

TEST(CurvingProblem, CriticalSpeedBecomesAConstraint) {
  auto setup = radial_setup();
  setup->target_speed = 30.0;
  setup->stability.v_low = 10.0;
  setup->stability.v_high = 60.0;
  const CurvingProblem problem(setup, true);
  const std::vector<double> f = problem.fitness(setup->space.baseline_unit());
  ASSERT_EQ(f.size(), 2u);
  EXPECT_LE(f[1], 1.0);  // 1 - v_c / v_target
}

TEST(CurvingProblem, SustainedLOverVBecomesAConstraint) {
  auto setup = radial_setup();
  setup->l_over_v_limit = 0.1;  // the radial truck's entry holds about 0.19: violated
  const CurvingProblem problem(setup, true);
  EXPECT_EQ(problem.get_nic(), 1u);
  const std::vector<double> f = problem.fitness(setup->space.baseline_unit());
  ASSERT_EQ(f.size(), 2u);
  EXPECT_GT(f[1], 0.0);
  EXPECT_LT(f[1], 2.0);
}

}  // namespace
}  // namespace truckopt
