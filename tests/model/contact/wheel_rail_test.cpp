// Tests of model/contact/wheel_rail.cpp: creepages (thesis A.41-A.50), creep forces resolved into
// the track frame (A.26-A.37) and normal forces from the vertical and roll equations
// (A.14, A.15 solved as A.20, A.21), the joint solution of SUBROUTINE WHFORCE.
//
// Hand calculation used throughout, for a wheelset with equal geometry on both sides
// (r_L = r_R = r, delta_L = delta_R = delta, roll 0, so gamma_L = gamma_R = delta) and no
// creep forces entering the vertical or roll equations:
//   denominator D = 2a - r tan(delta) - r tan(delta) = 2 (a - r tan delta)
//   N_L cos(delta) = (M + F_z (a - r tan delta)) / D = F_z/2 + M / (2 (a - r tan delta))
//   N_R cos(delta) = (F_z (a - r tan delta) - M) / D = F_z/2 - M / (2 (a - r tan delta))
// so N_L cos + N_R cos = F_z and N_L - N_R = M / ((a - r tan delta) cos delta), and the
// lateral components -N_L sin(delta) + N_R sin(delta) = -(N_L - N_R) sin(delta).
#include "contact/wheel_rail.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace truckopt {
namespace {

constexpr double kR0 = 0.4572;     // m
constexpr double kA = 0.75;        // m, half contact spacing
constexpr double kDelta = 0.05;    // rad
constexpr double kN0 = 80e3;       // N, nominal wheel load
constexpr double kMu = 0.3;
constexpr double kW = 160e3;       // N, vertical load on the wheelset
constexpr double kMass = 1200.0;   // kg
constexpr double kSpeed = 20.0;    // m/s

// f12 = 0 unless a test wants it: the spin creepage of a coned wheel (xi_SP = -+ sin(delta)
// / r0 even in pure rolling, A.44/A.48) then makes no lateral force, and the normal forces
// follow the creep-free hand calculation above exactly.
WheelRailParams params(double f12 = 0.0) {
  WheelRailParams p;
  p.creep.lateral = 8e6;
  p.creep.lateral_spin = f12;
  p.creep.spin = 50.0;
  p.creep.longitudinal = 9e6;
  p.nominal_wheel_load = kN0;
  p.friction_coefficient = kMu;
  p.half_contact_spacing = kA;
  p.nominal_rolling_radius = kR0;
  return p;
}

ContactGeometry centred_geometry() {
  ContactGeometry g;
  g.left.rolling_radius = kR0;
  g.right.rolling_radius = kR0;
  g.left.contact_angle = kDelta;
  g.right.contact_angle = kDelta;
  return g;
}

WheelsetMotion rolling() {
  WheelsetMotion m;
  m.speed = kSpeed;
  return m;
}

WheelsetLoads loads() {
  WheelsetLoads l;
  l.mass = kMass;
  l.roll_inertia = 700.0;
  l.vertical_load = kW;
  return l;
}

double a_minus_r_tan() { return kA - kR0 * std::tan(kDelta); }

TEST(WheelsetContactCentred, NormalForcesAreEqualAndCarryTheVerticalLoad) {
  // M = 0: N cos(delta) = W/2 = 80 kN on each wheel, N = 80e3 / cos(0.05) = 80100.08 N.
  const WheelsetContact c = solve_wheelset_contact(centred_geometry(), rolling(), loads(), params());
  EXPECT_TRUE(c.converged);
  EXPECT_FALSE(c.wheel_lift);
  EXPECT_NEAR(c.left.normal, kW / 2 / std::cos(kDelta), 1e-6);
  EXPECT_NEAR(c.right.normal, kW / 2 / std::cos(kDelta), 1e-6);
  EXPECT_NEAR(c.left.normal * std::cos(kDelta) + c.right.normal * std::cos(kDelta), kW, 1e-6);
  EXPECT_NEAR(c.left.nz + c.right.nz, kW, 1e-6);
  // Flange-force components cancel: -N_L sin + N_R sin = 0.
  EXPECT_NEAR(c.left.ny, -c.right.ny, 1e-9);
  EXPECT_NEAR(c.left.ny, -kW / 2 * std::tan(kDelta), 1e-6);
  EXPECT_NEAR(c.left.contact_angle_track, kDelta, 1e-15);
  EXPECT_NEAR(c.right.contact_angle_track, kDelta, 1e-15);
}

TEST(WheelsetContactCentred, PureRollingHasNoLongitudinalOrLateralCreepage) {
  // xi_X = 1 + a rho - r/r0 - ... = 1 - 1 = 0; xi_Y = sec(delta)(y_dot/V - psi + ...) = 0;
  // xi_SP = -+ sin(delta)/r0 (A.44, A.48): -0.109 1/m left, +0.109 1/m right.
  const WheelsetContact c = solve_wheelset_contact(centred_geometry(), rolling(), loads(), params());
  EXPECT_NEAR(c.left.creepage.longitudinal, 0.0, 1e-15);
  EXPECT_NEAR(c.left.creepage.lateral, 0.0, 1e-15);
  EXPECT_NEAR(c.left.creepage.spin, -std::sin(kDelta) / kR0, 1e-14);
  EXPECT_NEAR(c.right.creepage.spin, std::sin(kDelta) / kR0, 1e-14);
  EXPECT_NEAR(c.left.fy + c.right.fy, 0.0, 1e-9);
  EXPECT_NEAR(c.left.fx + c.right.fx, 0.0, 1e-9);
}

TEST(WheelsetContactCentred, SpinCreepMomentsGiveTheAxleSpinMomentOfA17) {
  // With f12 = 0 the spin moment is unsaturated (|F| = 0, eps = 1):
  // M_Z' = -f22 (N/N0)^(4/3) xi_SP, so M_LZ' = +f22 q^(4/3) sin(delta)/r0 = -M_RZ'.
  // A.30, A.36: M_LY = -M_LZ' sin(delta), M_RY = M_RZ' sin(delta); with F_X = 0, A.17 gives
  // spin moment = M_LY + M_RY = -2 f22 q^(4/3) sin^2(delta)/r0; yaw moment (A.16)
  // M_LZ + M_RZ = (M_LZ' + M_RZ') cos(delta) = 0.
  const WheelsetContact c = solve_wheelset_contact(centred_geometry(), rolling(), loads(), params());
  const double q = (kW / 2 / std::cos(kDelta)) / kN0;
  const double m_lz = 50.0 * std::pow(q, 4.0 / 3.0) * std::sin(kDelta) / kR0;
  EXPECT_NEAR(c.left.creep.spin_moment, m_lz, 1e-9);
  EXPECT_NEAR(c.right.creep.spin_moment, -m_lz, 1e-9);
  EXPECT_NEAR(c.spin_moment, -2.0 * m_lz * std::sin(kDelta), 1e-9);
  EXPECT_NEAR(c.yaw_moment, 0.0, 1e-9);
}

TEST(WheelsetContactCentred, LateralForceAloneAcceleratesTheWheelset) {
  // The normal forces' lateral components cancel, so y_ddot = F / m = 600 / 1200 = 0.5.
  WheelsetLoads l = loads();
  l.lateral_force = 600.0;
  const WheelsetContact c = solve_wheelset_contact(centred_geometry(), rolling(), l, params());
  EXPECT_TRUE(c.converged);
  EXPECT_NEAR(c.lateral_accel, 0.5, 1e-12);
  EXPECT_NEAR(c.left.normal, c.right.normal, 1e-6);
}

TEST(WheelsetContactCentred, SpinCoefficientLateralForcesCancelBetweenWheels) {
  // With f12 != 0 the opposite spin creepages give opposite lateral creep forces
  // (-f12 xi_SP); by symmetry the wheels still share the load equally and y_ddot = 0.
  const WheelsetContact c =
      solve_wheelset_contact(centred_geometry(), rolling(), loads(), params(1.5e4));
  EXPECT_TRUE(c.converged);
  EXPECT_GT(std::abs(c.left.fy), 1.0);  // the forces exist ...
  EXPECT_NEAR(c.left.fy, -c.right.fy, 1e-8);  // ... and cancel
  EXPECT_NEAR(c.left.normal, c.right.normal, 1e-6);
  EXPECT_NEAR(c.lateral_accel, 0.0, 1e-10);
  // They have vertical components F_LZ = F_LY' sin, F_RZ = -F_RY' sin, equal here, so the
  // normal forces carry W minus their sum: 2 N cos(delta) = W - F_LZ - F_RZ.
  EXPECT_NEAR(c.left.nz + c.right.nz, kW - c.left.fz - c.right.fz, 1e-6);
  EXPECT_NEAR(c.left.fz, c.right.fz, 1e-9);
}

TEST(WheelsetContactRollMoment, TransfersLoadAsA20AndA21) {
  // M = 5000 N m: N_L - N_R = M / ((a - r tan delta) cos delta)
  //   = 5000 / ((0.75 - 0.4572 tan 0.05) cos 0.05) = 6885 N; N_L cos + N_R cos = W.
  WheelsetLoads l = loads();
  l.roll_moment = 5000.0;
  const WheelsetContact c = solve_wheelset_contact(centred_geometry(), rolling(), l, params());
  EXPECT_TRUE(c.converged);
  const double dn = 5000.0 / (a_minus_r_tan() * std::cos(kDelta));
  EXPECT_NEAR(c.left.normal - c.right.normal, dn, 1e-6);
  EXPECT_NEAR((c.left.normal + c.right.normal) * std::cos(kDelta), kW, 1e-6);
  // A.21 alone: N_L cos = W/2 + M / (2 (a - r tan)).
  EXPECT_NEAR(c.left.normal * std::cos(kDelta), kW / 2 + 5000.0 / (2 * a_minus_r_tan()), 1e-6);
  // Unequal normals leave a net lateral normal force -(N_L - N_R) sin(delta) (A.22).
  EXPECT_NEAR(c.lateral_accel, -dn * std::sin(kDelta) / kMass, 1e-9);
}

TEST(WheelsetContactRollMoment, RollInertiaCouplesTheLateralAcceleration) {
  // Roll moment I phi' y_ddot (roll_accel_offset = 0). With D = N_L - N_R:
  //   D = I phi' y_ddot / ((a - r tan) cos)  =: k y_ddot,  y_ddot = (F - D sin) / m
  //   => D = k F / (m + k sin),  y_ddot = F / (m + k sin).
  WheelsetLoads l = loads();
  l.lateral_force = 20e3;
  l.roll_slope = 0.0667;
  const WheelsetContact c = solve_wheelset_contact(centred_geometry(), rolling(), l, params());
  EXPECT_TRUE(c.converged);
  const double k = l.roll_inertia * l.roll_slope / (a_minus_r_tan() * std::cos(kDelta));
  const double s = std::sin(kDelta);
  EXPECT_NEAR(c.left.normal - c.right.normal, k * 20e3 / (kMass + k * s), 1e-6);
  EXPECT_NEAR(c.lateral_accel, 20e3 / (kMass + k * s), 1e-9);
}

TEST(WheelsetContactRollMoment, FlagsWheelLiftWhenTheRollMomentUnloadsAWheel) {
  // N_R cos = (W (a - r tan) - M) / D < 0 once M > W (a - r tan) = 160e3 * 0.72712 = 116 kN m.
  const double m_lift = kW * a_minus_r_tan();
  WheelsetLoads l = loads();
  l.roll_moment = 0.8 * m_lift;
  const WheelsetContact ok = solve_wheelset_contact(centred_geometry(), rolling(), l, params());
  EXPECT_FALSE(ok.wheel_lift);
  EXPECT_GT(ok.right.normal, 0.0);
  l.roll_moment = 1.5 * m_lift;
  const WheelsetContact lift = solve_wheelset_contact(centred_geometry(), rolling(), l, params());
  EXPECT_TRUE(lift.wheel_lift);
  EXPECT_LT(lift.right.normal, 0.0);
  // The hand value of the (fictitious) negative load: N_R cos = W/2 - 1.5 W/2 = -W/4.
  EXPECT_NEAR(lift.right.normal * std::cos(kDelta), -kW / 4, 1e-6);
  // Mirror: a negative moment lifts the left wheel.
  l.roll_moment = -1.5 * m_lift;
  const WheelsetContact lift_l = solve_wheelset_contact(centred_geometry(), rolling(), l, params());
  EXPECT_TRUE(lift_l.wheel_lift);
  EXPECT_LT(lift_l.left.normal, 0.0);
}

// Cubic saturation law of eq. 2.8: saturated / linear magnitude.
double epsilon(double f, double mun) {
  const double x = f / mun;
  return x < 3.0 ? 1.0 - x / 3.0 + x * x / 27.0 : 1.0 / x;
}

TEST(WheelsetContactCreep, LateralCreepageGivesTheSaturatedKalkerForce) {
  // y_dot / V = 1e-3: xi_Y = 1e-3 / cos(delta) on both wheels (A.49, A.50). With f12 = 0,
  // F_Y' = -eps f11 (N/N0)^(2/3) xi_Y, eps from eq. 2.8 with |F| = f11 (N/N0)^(2/3) xi_Y
  // (F_X' = 0) and mu N, at the solved N of each wheel.
  WheelsetMotion m = rolling();
  m.lateral_rate = 1e-3 * kSpeed;
  const WheelsetContact c = solve_wheelset_contact(centred_geometry(), m, loads(), params());
  EXPECT_TRUE(c.converged);
  const double xi = 1e-3 / std::cos(kDelta);
  for (const WheelForces* w : {&c.left, &c.right}) {
    EXPECT_NEAR(w->creepage.lateral, xi, 1e-15);
    const double f_lin = 8e6 * std::pow(w->normal / kN0, 2.0 / 3.0) * xi;
    const double expected = -epsilon(f_lin, kMu * w->normal) * f_lin;
    EXPECT_NEAR(w->creep.lateral, expected, 1e-6);
    EXPECT_LT(w->creep.lateral, 0.0);  // opposes the leftward slip
    EXPECT_LT(epsilon(f_lin, kMu * w->normal), 0.95);  // saturation really acts here
    // A.27, A.33 at zero yaw: F_Y = F_Y' cos(delta).
    EXPECT_NEAR(w->fy, w->creep.lateral * std::cos(kDelta), 1e-9);
  }
  // A.28, A.34: F_LZ = F_LY' sin(delta), F_RZ = -F_RY' sin(delta).
  EXPECT_NEAR(c.left.fz, c.left.creep.lateral * std::sin(kDelta), 1e-9);
  EXPECT_NEAR(c.right.fz, -c.right.creep.lateral * std::sin(kDelta), 1e-9);
}

TEST(WheelsetContactCreep, NormalForcesSatisfyA20AndA21WithTheCreepForces) {
  // With creep forces, M* = -a (F_LZ - F_RZ) - r_R F_RY - r_L F_LY (yaw 0: no M_X) and
  // F_z* = W - F_LZ - F_RZ; the solved normals must satisfy A.20/A.21 with the solved
  // creep forces, and the lateral equation A.13 with the solved y_ddot.
  WheelsetMotion m = rolling();
  m.lateral_rate = 1e-3 * kSpeed;
  WheelsetLoads l = loads();
  l.lateral_force = 3000.0;
  const WheelsetContact c = solve_wheelset_contact(centred_geometry(), m, l, params());
  ASSERT_TRUE(c.converged);
  const double t = std::tan(kDelta);
  const double m_star = -kA * (c.left.fz - c.right.fz) - kR0 * c.right.fy - kR0 * c.left.fy;
  const double fz_star = kW - c.left.fz - c.right.fz;
  const double D = 2 * kA - 2 * kR0 * t;
  EXPECT_NEAR(c.left.normal * std::cos(kDelta), (m_star + fz_star * (kA - kR0 * t)) / D, 1e-5);
  EXPECT_NEAR(c.right.normal * std::cos(kDelta), (fz_star * (kA - kR0 * t) - m_star) / D, 1e-5);
  EXPECT_NEAR(kMass * c.lateral_accel,
              l.lateral_force + c.left.lateral() + c.right.lateral(), 1e-6);
  // Both creep forces point right (F_LY' = F_RY' = F' < 0): F_LZ = F' sin, F_RZ = -F' sin,
  // so M* = -(F_LY' + F_RY')(a sin(delta) + r cos(delta)) > 0 and, by A.20/A.21,
  // N_L - N_R = 2 M* / (D cos(delta)) > 0.
  EXPECT_GT(m_star, 0.0);
  EXPECT_GT(c.left.normal, c.right.normal);
}

TEST(WheelsetContactCreep, LargeCreepageSaturatesAtMuN) {
  // y_dot / V = 0.05: |F_lin| = 8e6 * 0.05 = 4e5 N >> 3 mu N = 72 kN: full sliding,
  // |F'| = mu N on each wheel.
  WheelsetMotion m = rolling();
  m.lateral_rate = 0.05 * kSpeed;
  const WheelsetContact c = solve_wheelset_contact(centred_geometry(), m, loads(), params());
  EXPECT_TRUE(c.converged);
  for (const WheelForces* w : {&c.left, &c.right}) {
    EXPECT_NEAR(std::hypot(w->creep.longitudinal, w->creep.lateral), kMu * w->normal,
                1e-8 * w->normal);
    EXPECT_LT(w->creep.lateral, 0.0);
  }
}

TEST(WheelsetContactCreep, GeneralStateIsConsistentWithTheThesisEquations) {
  // An asymmetric state (different radii and angles, roll, yaw, all rates, curvature,
  // f12 != 0) checked equation by equation from the solver's own outputs:
  // creepages A.41-A.50 computed here, creep forces = eq. 2.9-2.11 at the solved N,
  // resolution A.26-A.37, normals A.20/A.21, lateral A.13, yaw A.16, spin A.17.
  ContactGeometry g;
  g.left.rolling_radius = 0.4610;
  g.right.rolling_radius = 0.4541;
  g.left.contact_angle = 0.35;
  g.right.contact_angle = 0.04;
  g.roll = 0.004;
  WheelsetMotion m;
  m.speed = kSpeed;
  m.lateral_rate = 0.01;
  m.yaw = 2e-3;
  m.yaw_rate = 5e-3;
  m.spin_rate = 0.3;
  m.roll_rate = 1e-3;
  m.curvature = 1.0 / 300.0;
  WheelsetLoads l = loads();
  l.lateral_force = 25e3;  // roughly balances the flange force
  l.roll_moment = 2000.0;
  l.roll_slope = 0.5;
  l.roll_accel_offset = 0.2;
  const WheelRailParams p = params(1.5e4);
  const WheelsetContact c = solve_wheelset_contact(g, m, l, p);
  ASSERT_TRUE(c.converged);
  ASSERT_FALSE(c.wheel_lift);

  const double V = kSpeed, rl = g.left.rolling_radius, rr = g.right.rolling_radius;
  const double dl = g.left.contact_angle, dr = g.right.contact_angle;
  // Creepages, SUBROUTINE WHFORCE (CLX, CRX, CLY, CRY, CLSP, CRSP).
  const double xlx = 1 + kA * m.curvature - rl / kR0 - kA * m.yaw_rate / V - rl * m.spin_rate / V;
  const double xrx = 1 - kA * m.curvature - rr / kR0 + kA * m.yaw_rate / V - rr * m.spin_rate / V;
  const double xly = (m.lateral_rate / V - m.yaw + rl * m.roll_rate / V) / std::cos(dl);
  const double xry = (m.lateral_rate / V - m.yaw + rr * m.roll_rate / V) / std::cos(dr);
  const double xlsp = -std::sin(dl) * (1 / kR0 + m.spin_rate / V) +
                      std::cos(dl) * (m.yaw_rate / V - m.curvature);
  const double xrsp = std::sin(dr) * (1 / kR0 + m.spin_rate / V) +
                      std::cos(dr) * (m.yaw_rate / V - m.curvature);
  EXPECT_NEAR(c.left.creepage.longitudinal, xlx, 1e-15);
  EXPECT_NEAR(c.right.creepage.longitudinal, xrx, 1e-15);
  EXPECT_NEAR(c.left.creepage.lateral, xly, 1e-15);
  EXPECT_NEAR(c.right.creepage.lateral, xry, 1e-15);
  EXPECT_NEAR(c.left.creepage.spin, xlsp, 1e-14);
  EXPECT_NEAR(c.right.creepage.spin, xrsp, 1e-14);

  // Creep forces at the solved normal loads, eqs. 2.5, 2.8-2.11 written out here.
  auto creep = [&](double n, double cx, double cy, double csp) {
    const double q = n / kN0;
    const double f11 = 8e6 * std::cbrt(q * q), f33 = 9e6 * std::cbrt(q * q);
    const double f12 = 1.5e4 * q, f22 = 50.0 * q * std::cbrt(q);
    CreepForce f{-f33 * cx, -f11 * cy - f12 * csp, f12 * cy - f22 * csp};
    const double e = epsilon(std::hypot(f.longitudinal, f.lateral), kMu * n);
    f.longitudinal *= e;
    f.lateral *= e;
    f.spin_moment *= e;
    return f;
  };
  const CreepForce fl = creep(c.left.normal, xlx, xly, xlsp);
  const CreepForce fr = creep(c.right.normal, xrx, xry, xrsp);
  EXPECT_NEAR(c.left.creep.longitudinal, fl.longitudinal, 1e-6);
  EXPECT_NEAR(c.left.creep.lateral, fl.lateral, 1e-6);
  EXPECT_NEAR(c.left.creep.spin_moment, fl.spin_moment, 1e-8);
  EXPECT_NEAR(c.right.creep.longitudinal, fr.longitudinal, 1e-6);
  EXPECT_NEAR(c.right.creep.lateral, fr.lateral, 1e-6);
  EXPECT_NEAR(c.right.creep.spin_moment, fr.spin_moment, 1e-8);

  // Resolution in the track frame, gamma_L = delta_L + phi, gamma_R = delta_R - phi.
  const double gl = dl + g.roll, gr = dr - g.roll, psi = m.yaw;
  EXPECT_NEAR(c.left.contact_angle_track, gl, 1e-15);
  EXPECT_NEAR(c.right.contact_angle_track, gr, 1e-15);
  EXPECT_NEAR(c.left.fx, fl.longitudinal - fl.lateral * psi * std::cos(gl), 1e-6);   // A.26
  EXPECT_NEAR(c.left.fy, fl.longitudinal * psi + fl.lateral * std::cos(gl), 1e-6);   // A.27
  EXPECT_NEAR(c.left.fz, fl.lateral * std::sin(gl), 1e-6);                           // A.28
  EXPECT_NEAR(c.left.mx, fl.spin_moment * psi * std::sin(gl), 1e-8);                 // A.29
  EXPECT_NEAR(c.left.my, -fl.spin_moment * std::sin(gl), 1e-8);                      // A.30
  EXPECT_NEAR(c.left.mz, fl.spin_moment * std::cos(gl), 1e-8);                       // A.31
  EXPECT_NEAR(c.right.fx, fr.longitudinal - fr.lateral * psi * std::cos(gr), 1e-6);  // A.32
  EXPECT_NEAR(c.right.fy, fr.longitudinal * psi + fr.lateral * std::cos(gr), 1e-6);  // A.33
  EXPECT_NEAR(c.right.fz, -fr.lateral * std::sin(gr), 1e-6);                         // A.34
  EXPECT_NEAR(c.right.mx, -fr.spin_moment * psi * std::sin(gr), 1e-8);               // A.35
  EXPECT_NEAR(c.right.my, fr.spin_moment * std::sin(gr), 1e-8);                      // A.36
  EXPECT_NEAR(c.right.mz, fr.spin_moment * std::cos(gr), 1e-8);                      // A.37
  // Normal force components, A.18/A.19.
  EXPECT_NEAR(c.left.ny, -c.left.normal * std::sin(gl), 1e-6);
  EXPECT_NEAR(c.left.nz, c.left.normal * std::cos(gl), 1e-6);
  EXPECT_NEAR(c.right.ny, c.right.normal * std::sin(gr), 1e-6);
  EXPECT_NEAR(c.right.nz, c.right.normal * std::cos(gr), 1e-6);

  // A.20 / A.21 with M* including the roll inertia I (phi' y_ddot + offset) and the
  // creep-force moments about the wheelset centre (A.15).
  const double roll_accel = l.roll_slope * c.lateral_accel + l.roll_accel_offset;
  const double m_star = l.roll_inertia * roll_accel + l.roll_moment -
                        kA * (c.left.fz - c.right.fz) - rr * c.right.fy - rl * c.left.fy -
                        c.left.mx - c.right.mx;
  const double fz_star = l.vertical_load - c.left.fz - c.right.fz;
  const double tl = std::tan(gl), tr = std::tan(gr);
  const double D = 2 * kA - rr * tr - rl * tl;
  EXPECT_NEAR(c.left.normal * std::cos(gl), (m_star + fz_star * (kA - rr * tr)) / D, 1e-4);
  EXPECT_NEAR(c.right.normal * std::cos(gr), (-m_star + fz_star * (kA - rl * tl)) / D, 1e-4);
  // A.13: m y_ddot = F_susp... + F_RY + F_LY + N_RY + N_LY.
  EXPECT_NEAR(kMass * c.lateral_accel, l.lateral_force + c.left.lateral() + c.right.lateral(),
              1e-5);
  // A.16 (rail-force part) and A.17.
  EXPECT_NEAR(c.yaw_moment,
              kA * (c.right.fx - c.left.fx) +
                  kA * psi * (c.right.fy - c.left.fy + c.right.ny - c.left.ny) + c.left.mz +
                  c.right.mz,
              1e-6);
  EXPECT_NEAR(c.spin_moment, -rr * c.right.fx - rl * c.left.fx + c.left.my + c.right.my, 1e-6);
  // Wear number: the WORK of WHFORCE, per wheel.
  EXPECT_NEAR(c.left.wear_number,
              std::abs(fl.longitudinal * xlx) + std::abs(fl.lateral * xly) +
                  std::abs(fl.spin_moment * xlsp),
              1e-6);
  // The left wheel is near its flange (delta 0.35): it carries the larger lateral push.
  EXPECT_LT(c.left.ny, 0.0);
}

}  // namespace
}  // namespace truckopt
