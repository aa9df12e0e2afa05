// Linear stability (model/analysis/stability.cpp) against closed forms, and against the nonlinear
// model (model/analysis/hunting.cpp).
#include "analysis/stability.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "analysis/hunting.hpp"
#include "support/thesis_cars.hpp"

namespace truckopt {
namespace {

// Pure cone: r = r0 +- lambda y, constant contact angles, no roll: no gravitational
// stiffness, only the kinematics of the cone.
ContactTable cone(double r0, double lambda) {
  ContactTableData d;
  for (int i = -200; i <= 200; ++i) {
    const double y = 2.5e-4 * i;
    d.y.push_back(y);
    d.r_left.push_back(r0 + lambda * y);
    d.r_right.push_back(r0 - lambda * y);
    d.delta_left.push_back(0.05);
    d.delta_right.push_back(0.05);
    d.roll.push_back(0.0);
  }
  return ContactTable(d);
}

VehicleParams without_suspension(VehicleParams p) {
  for (ConnectionElement* e : {&p.primary_longitudinal, &p.primary_lateral, &p.secondary_lateral,
                               &p.secondary_vertical, &p.warp, &p.centreplate})
    *e = ConnectionElement{};
  p.interaxle_shear_stiffness = p.interaxle_bending_stiffness = 0.0;
  p.rail_lateral_stiffness = p.rail_lateral_damping = 0.0;
  return p;
}

// Frequencies (Hz) of the oscillatory modes whose description starts with `body`.
std::vector<double> frequencies_of(const std::vector<Mode>& ms, const std::string& body) {
  std::vector<double> f;
  for (const Mode& m : ms)
    if (m.frequency > 1e-3 && m.description.find(body) != std::string::npos) f.push_back(m.frequency);
  return f;
}

TEST(LinearStability, FreeConicalWheelsetHasKlingelsWavelength) {
  const testing::ThesisCase c = testing::baseline_case();
  const VehicleParams p = without_suspension(c.vehicle);
  const double r0 = 0.4572, lambda = 0.05, a = p.half_contact_spacing, V = 3.0;
  const FreightCar car = linearised_car(p, cone(r0, lambda), V, LinearisationOptions{});
  const std::vector<Mode> ms = modes(car, state_matrix(car));
  // Klingel: L = 2 pi sqrt(r0 a / lambda) = 16.45 m, f = V / L.
  const double expected = V / (2 * M_PI * std::sqrt(r0 * a / lambda));
  const std::vector<double> f = frequencies_of(ms, "wheelset");
  ASSERT_EQ(f.size(), 4u);  // one kinematic mode per free wheelset
  for (double fk : f) EXPECT_NEAR(fk, expected, 0.02 * expected);
}

TEST(LinearStability, RigidTwoAxleTruckHasTheRigidTruckWavelength) {
  const testing::ThesisCase c = testing::baseline_case();
  VehicleParams p = without_suspension(c.vehicle);
  // Wheelsets locked to a truck frame that cannot warp, the frame free of the carbody.
  p.primary_lateral.stiffness = 4e9;
  p.primary_longitudinal.stiffness = 4e9;
  p.warp.stiffness = 1e11;
  const double r0 = 0.4572, lambda = 0.05, a = p.half_contact_spacing, b = p.half_wheelbase, V = 3.0;
  const FreightCar car = linearised_car(p, cone(r0, lambda), V, LinearisationOptions{});
  const std::vector<Mode> ms = modes(car, state_matrix(car));
  // Rigid truck, kinematics without inertia: the lateral creep forces vanish (y' = V psi)
  // and the yaw creep moments balance, -(f11 b^2 + f33 a^2) psi'/V = f33 a lambda y / r0,
  // so L = 2 pi sqrt((r0 a / lambda)(1 + (f11/f33)(b/a)^2)) (Wickens), 23.9 m here.
  const double ratio = p.creep.lateral / p.creep.longitudinal;
  const double expected =
      V / (2 * M_PI * std::sqrt(r0 * a / lambda * (1 + ratio * b * b / (a * a))));
  std::vector<double> f;
  for (const Mode& m : ms)
    if (m.frequency > 1e-3 && m.frequency < 1.0) f.push_back(m.frequency);
  ASSERT_EQ(f.size(), 2u) << "one kinematic mode per truck";
  for (double fk : f) EXPECT_NEAR(fk, expected, 0.02 * expected);
}

TEST(LinearStability, CarbodyLateralAndRollOnTheSecondaryMatchAHandCalculation) {
  const testing::ThesisCase c = testing::baseline_case();
  VehicleParams p = c.vehicle;
  // Trucks and wheelsets a million times heavier: the carbody sways on fixed trucks.
  for (double* m : {&p.wheelset_mass, &p.wheelset_yaw_inertia, &p.wheelset_spin_inertia,
                    &p.sideframe_mass, &p.sideframe_yaw_inertia, &p.bolster_yaw_inertia})
    *m *= 1e6;
  p.secondary_lateral.damping = p.secondary_vertical.damping = 0.0;
  p.warp.damping = p.centreplate.damping = 0.0;
  p.friction_coefficient = 0.0;
  p.rail_lateral_stiffness = p.rail_lateral_damping = 0.0;
  const FreightCar car = linearised_car(p, ContactTable(c.contact_table), 15.0, LinearisationOptions{});
  const std::vector<Mode> ms = modes(car, state_matrix(car));
  // Hand calculation on (y_C, phi_C): four lateral springs k_SY at the bolster (h_T below
  // the hinge), four vertical springs k_SZ at +-d, and the carbody's weight overturning on
  // them, m_C g h_C.
  const double mC = p.carbody_mass, mB = p.bolster_mass, hT = p.hinge_height, hC = p.carbody_cg_height;
  const double ky = p.secondary_lateral.stiffness, kz = p.secondary_vertical.stiffness, d = p.half_sideframe_spacing;
  Eigen::Matrix2d M, K;
  M << mC + 2 * mB, mC * (hT - hC) + 2 * mB * hT, mC * (hT - hC) + 2 * mB * hT,
      p.carbody_roll_inertia + 2 * p.bolster_roll_inertia + mC * (hT - hC) * (hT - hC) + 2 * mB * hT * hT;
  K << 4 * ky, 4 * ky * hT, 4 * ky * hT, 4 * ky * hT * hT + 4 * d * d * kz - mC * 9.80665 * hC;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(K, M);
  const double f1 = std::sqrt(es.eigenvalues()[0]) / (2 * M_PI), f2 = std::sqrt(es.eigenvalues()[1]) / (2 * M_PI);
  std::vector<double> f = frequencies_of(ms, "carbody lateral");
  const std::vector<double> fr = frequencies_of(ms, "carbody roll");
  f.insert(f.end(), fr.begin(), fr.end());
  auto near = [&](double target) {
    for (double x : f)
      if (std::abs(x - target) < 0.01 * target) return true;
    return false;
  };
  EXPECT_TRUE(near(f1)) << "lower sway " << f1 << " Hz";
  EXPECT_TRUE(near(f2)) << "upper sway " << f2 << " Hz";
}

Eigen::MatrixXd jacobian(const FreightCar& car, const std::vector<int>& states) {
  Workspace ws = car.make_workspace();
  const State x0 = car.centred_equilibrium(ws);
  const int n = static_cast<int>(states.size());
  Eigen::MatrixXd J(n, n);
  State fp, fm;
  for (int j = 0; j < n; ++j) {
    const double h = 1e-7;
    State xp = x0, xm = x0;
    xp[states[j]] += h;
    xm[states[j]] -= h;
    car.derivatives(0.0, xp, fp, ws);
    car.derivatives(0.0, xm, fm, ws);
    for (int i = 0; i < n; ++i) J(i, j) = (fp[states[i]] - fm[states[i]]) / (2 * h);
  }
  return J;
}

TEST(LinearStability, LinearisationMatchesTheJacobianOfTheNonlinearModel) {
  testing::ThesisCase c = testing::baseline_case();
  // Saturation bends the creep law even at the centred state (the treads' spin creepage
  // already loads the contacts), by 1 - 0.98: with a very large friction coefficient the
  // nonlinear model's slopes are the linear ones.
  c.vehicle.friction_coefficient = 1e6;
  const ContactTable table(c.contact_table);
  TrackLayout tangent;
  tangent.tangent_length = 1e9;
  RunConditions run;
  run.speed = 20.0;
  const FreightCar nonlinear(c.vehicle, Track(tangent), std::make_shared<const ContactTable>(table), run);
  const FreightCar linear = linearised_car(c.vehicle, table, 20.0, LinearisationOptions{});
  const StateMatrix lin = state_matrix(linear);
  const Eigen::MatrixXd fd = jacobian(nonlinear, lin.states);
  EXPECT_LT((lin.A - fd).norm(), 1e-4 * fd.norm());
  // With the real friction coefficient they differ by the saturation only. The lead
  // wheelset's lateral creep damping, d y''/d y' = -2 f11 / (V m_W) scaled by the
  // saturation's slope at the tread's spin-creep load (x = f12 xi_SP / (mu N) = 0.05):
  // between 0.1 and 5 % smaller.
  c.vehicle.friction_coefficient = 0.5;
  const FreightCar nonlinear_mu(c.vehicle, Track(tangent), std::make_shared<const ContactTable>(table), run);
  const Eigen::MatrixXd fd_mu = jacobian(nonlinear_mu, lin.states);
  const int k = static_cast<int>(std::find(lin.states.begin(), lin.states.end(), layout::kWsLateralRate) - lin.states.begin());
  const double ratio = fd_mu(k, k) / lin.A(k, k);
  EXPECT_GT(ratio, 0.95);
  EXPECT_LT(ratio, 0.999);
}

TEST(LinearStability, LinearAndNonlinearCriticalSpeedsAgreeOnAConicalProfile) {
  const testing::ThesisCase c = testing::baseline_case();
  const ContactTable table = cone(0.4572, 0.05);
  std::vector<double> speeds;
  for (int i = 0; i <= 10; ++i) speeds.push_back(10.0 + 6.0 * i);
  const LinearCriticalSpeed l = linear_critical_speed(c.vehicle, table, LinearisationOptions{}, speeds);
  ASSERT_EQ(l.status, LinearCriticalSpeed::Status::found);
  HuntingOptions o;
  o.disturbance = 0.002;
  o.limit_cycle_amplitude = 1e-4;
  o.duration = 8.0;
  o.tolerance = 0.25;
  // Just below the linear critical speed a small disturbance dies out; just above it grows.
  const auto shared = std::make_shared<const ContactTable>(table);
  EXPECT_FALSE(hunting_run(c.vehicle, shared, 0.95 * l.speed, o).limit_cycle);
  EXPECT_TRUE(hunting_run(c.vehicle, shared, 1.05 * l.speed, o).limit_cycle);
}

// Thesis section 2.7: its model, with the nonlinearities removed (no Coulomb friction: the
// viscous car; a conical profile; a disturbance small enough to keep the creep forces far
// below saturation) and a softer primary as on the LIMRV vehicle, hunted at the speed its
// eigenvalues predicted. DECIDED: the LIMRV's own values (Hadden [13]) are not given; the
// primary here is a tenth of Table 1's in both directions.
TEST(LinearStability, TheThesisLimrvCheckLinearAndEmpiricalCriticalSpeedsAgree) {
  testing::ThesisCase c = testing::baseline_case();
  c.vehicle.primary_lateral.stiffness /= 10;
  c.vehicle.primary_longitudinal.stiffness /= 10;
  const ContactTable table = cone(0.4572, 0.05);
  std::vector<double> speeds;
  for (int i = 0; i <= 12; ++i) speeds.push_back(5.0 + 5.0 * i);
  const LinearCriticalSpeed l = linear_critical_speed(c.vehicle, table, LinearisationOptions{}, speeds);
  ASSERT_EQ(l.status, LinearCriticalSpeed::Status::found);
  HuntingOptions o;
  o.disturbance = 5e-4;
  o.limit_cycle_amplitude = 2e-5;
  const auto shared = std::make_shared<const ContactTable>(table);
  const HuntingRun below = hunting_run(c.vehicle, shared, 0.97 * l.speed, o);
  const HuntingRun above = hunting_run(c.vehicle, shared, 1.03 * l.speed, o);
  EXPECT_FALSE(below.limit_cycle) << l.speed << " m/s: amplitude below " << below.amplitude;
  EXPECT_TRUE(above.limit_cycle) << l.speed << " m/s: amplitude above " << above.amplitude;
}

// Walking speed: the disturbance's kinematic oscillation takes some 10 s a cycle at 2 m/s,
// so windows of 2 s saw part of a cycle and then the next part and called it sustained (the
// baseline "hunted" at 2 m/s on a 2:60:30 scan). Windows of 50 m of track hold whole cycles.
TEST(Hunting, ABaselineRunAtWalkingSpeedIsNoLimitCycle) {
  const testing::ThesisCase c = testing::baseline_case();
  const auto table = std::make_shared<const ContactTable>(c.contact_table);
  HuntingOptions o;
  for (double v : {1.0, 2.0, 4.0}) {
    const HuntingRun h = hunting_run(c.vehicle, table, v, o);
    EXPECT_EQ(h.status, RunStatus::ok) << v;
    EXPECT_FALSE(h.limit_cycle) << v << " m/s: amplitude " << h.amplitude;
  }
  // With time windows alone (a window of 1 m of track is never the longer) the same run
  // at 2 m/s is called a limit cycle: the distance is what makes the verdict sound.
  o.window_distance = 1.0;
  EXPECT_TRUE(hunting_run(c.vehicle, table, 2.0, o).limit_cycle);
}

}  // namespace
}  // namespace truckopt

namespace truckopt {
namespace {

// A(V) = A0 + V A1 + A2 / V from three speeds gives the state matrix at any other speed:
// the baseline, the Coulomb car (its friction made viscous) and the radial truck, each
// at speeds between and beyond the fitted ones, against the matrix formed directly.
TEST(LinearStability, TheStateMatrixIsAffineInSpeedAndItsReciprocal) {
  const ContactTable table(testing::new_freight_wheel_table(), testing::kNewFreightWheelFlangeAngle);
  for (const VehicleParams& p : {testing::baseline_vehicle(), testing::coulomb_vehicle(), testing::radial_vehicle()}) {
    const SpeedDependentStateMatrix A(p, table, LinearisationOptions{}, 5.0, 60.0);
    for (double v : {7.3, 23.7, 41.0, 75.0}) {
      const StateMatrix direct = state_matrix(linearised_car(p, table, v, LinearisationOptions{}));
      ASSERT_EQ(direct.states, A.states());
      const double scale = direct.A.cwiseAbs().maxCoeff();
      EXPECT_LT((A.at(v) - direct.A).cwiseAbs().maxCoeff(), 1e-8 * scale) << v << " m/s";
    }
  }
}

// The search (eigenvalues of the fitted A(V), the Hopf point) against the plain one: modes
// of the directly formed matrix at each speed, bisected to 1e-4 m/s. The issue asks for
// agreement within 0.05 m/s; both resolve far finer.
TEST(LinearStability, TheFastSearchFindsTheCrossingOfTheDirectBisection) {
  const ContactTable table(testing::new_freight_wheel_table(), testing::kNewFreightWheelFlangeAngle);
  std::vector<double> speeds;
  for (int i = 0; i < 12; ++i) speeds.push_back(5.0 + 5.0 * i);
  for (const VehicleParams& p : {testing::baseline_vehicle(), testing::radial_vehicle()}) {
    auto growth = [&](double v) {
      const FreightCar car = linearised_car(p, table, v, LinearisationOptions{});
      return modes(car, state_matrix(car)).front().eigenvalue.real();
    };
    double lo = 0, hi = 0;
    for (std::size_t i = 1; i < speeds.size(); ++i)
      if (growth(speeds[i]) > 0) {
        lo = speeds[i - 1];
        hi = speeds[i];
        break;
      }
    ASSERT_GT(hi, 0.0);
    while (hi - lo > 1e-4) (growth(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
    const LinearCriticalSpeed fast = linear_critical_speed(p, table, LinearisationOptions{}, speeds);
    ASSERT_EQ(fast.status, LinearCriticalSpeed::Status::found);
    EXPECT_NEAR(fast.speed, 0.5 * (lo + hi), 2e-3);
    EXPECT_LT(fast.eigen_solutions, 25);
    EXPECT_TRUE(fast.scan.empty());
    // At the crossing: Newton's Hopf point, not regula falsi's bracket end (1e-3 m/s off,
    // where the real part is about 1e-3 1/s).
    EXPECT_NEAR(fast.mode.eigenvalue.real(), 0.0, 1e-6);
  }
}

// The least stable mode from the eigenvalues and one inverse iteration is the first of
// all the modes: the same eigenvalue, and the same shape to the percent it is told in.
TEST(LinearStability, TheLeastStableModeIsTheFirstOfAllTheModes) {
  const ContactTable table(testing::new_freight_wheel_table(), testing::kNewFreightWheelFlangeAngle);
  for (const VehicleParams& p : {testing::baseline_vehicle(), testing::coulomb_vehicle(), testing::radial_vehicle()}) {
    for (double v : {6.0, 16.7, 26.4, 45.0}) {
      const FreightCar car = linearised_car(p, table, v, LinearisationOptions{});
      const StateMatrix m = state_matrix(car);
      const Mode all = modes(car, m).front();
      const Mode one = least_stable_mode(p, m);
      EXPECT_EQ(one.eigenvalue, all.eigenvalue) << v << " m/s";
      EXPECT_EQ(one.description, all.description) << v << " m/s";
      EXPECT_EQ(one.frequency, all.frequency);
    }
  }
}

}  // namespace
}  // namespace truckopt
