// Rigid contact against closed forms (model/contact/rigid_contact.hpp): a circular wheel on a
// circular rail, and a cone on a circular rail, where the contact follows from tangency.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "contact/rigid_contact.hpp"

namespace truckopt {
namespace {

// Lower arc of a circle of radius rho centred at (yc, zc), as a height function, or the
// upper arc (rail) when `upper`.
struct Arc {
  double yc, zc, rho;
  bool upper;
  double lo, hi;
  double root(double y) const { return std::sqrt(rho * rho - (y - yc) * (y - yc)); }
  double height(double y) const { return upper ? zc + root(y) : zc - root(y); }
  double slope(double y) const { return (upper ? -1 : 1) * (y - yc) / root(y); }
  double curvature(double y) const {
    const double q = root(y);
    return (upper ? -1 : 1) * rho * rho / (q * q * q);
  }
  double y_min() const { return lo; }
  double y_max() const { return hi; }
};

// The wheel given as rolling radius R(y_w) = -z_w(y_w): a convex tread circle of radius
// rho_w whose lowest point is at (y0, -r0) in the wheelset frame.
struct WheelArc {
  double y0, r0, rho;
  double lo, hi;
  double root(double y) const { return std::sqrt(rho * rho - (y - y0) * (y - y0)); }
  double height(double y) const { return r0 - rho + root(y); }
  double slope(double y) const { return -(y - y0) / root(y); }
  double curvature(double y) const {
    const double q = root(y);
    return -rho * rho / (q * q * q);
  }
  double y_min() const { return lo; }
  double y_max() const { return hi; }
};

struct Cone {
  double y0, r0, taper, lo, hi;
  double height(double y) const { return r0 - taper * (y - y0); }
  double slope(double) const { return -taper; }
  double curvature(double) const { return 0.0; }
  double y_min() const { return lo; }
  double y_max() const { return hi; }
};

// Rotation of (y, z) by roll phi (left side up).
void rotate(double phi, double y, double z, double& yo, double& zo) {
  yo = y * std::cos(phi) - z * std::sin(phi);
  zo = y * std::sin(phi) + z * std::cos(phi);
}

// Solves two tangency conditions f_L(Z, phi) = f_R(Z, phi) = 0 by Newton (test-only).
void solve2(const std::function<void(double, double, double&, double&)>& f, double& Z,
            double& phi) {
  for (int it = 0; it < 50; ++it) {
    double a, b, a1, b1, a2, b2;
    f(Z, phi, a, b);
    const double h = 1e-8;
    f(Z + h, phi, a1, b1);
    f(Z, phi + h, a2, b2);
    const double j11 = (a1 - a) / h, j21 = (b1 - b) / h, j12 = (a2 - a) / h, j22 = (b2 - b) / h;
    const double det = j11 * j22 - j12 * j21;
    const double dZ = (-a * j22 + b * j12) / det, dp = (-b * j11 + a * j21) / det;
    Z += dZ;
    phi += dp;
    if (std::abs(dZ) + std::abs(dp) < 1e-15) break;
  }
}

TEST(RigidContactExact, CircularWheelOnCircularRailMatchesTangency) {
  const double y0 = 0.75, r0 = 0.45, rho_w = 0.30, yr = 0.755, rho_r = 0.15;
  const WheelArc wheel{y0, r0, rho_w, y0 - 0.04, y0 + 0.04};
  const Arc rail{yr, -rho_r, rho_r, true, yr - 0.035, yr + 0.035};
  for (double shift : {0.0, 0.002, -0.0035, 0.006}) {
    // Wheel circle centre in the wheelset frame: (+-y0, rho_w - r0); rail centres
    // (+-yr, -rho_r). Tangency: distance of the centres = rho_w + rho_r on both sides.
    auto centre = [&](double side, double Z, double phi, double& y, double& z) {
      rotate(phi, side * y0, rho_w - r0, y, z);
      y += shift;
      z += Z;
    };
    auto f = [&](double Z, double phi, double& fl, double& fr) {
      double y, z;
      centre(+1, Z, phi, y, z);
      fl = std::hypot(y - yr, z + rho_r) - (rho_w + rho_r);
      centre(-1, Z, phi, y, z);
      fr = std::hypot(y + yr, z + rho_r) - (rho_w + rho_r);
    };
    double Z = r0, phi = 0.0;
    solve2(f, Z, phi);
    // Left contact on the line of centres; its normal angle and wheelset-frame position.
    double cy, cz;
    centre(+1, Z, phi, cy, cz);
    const double ny = (cy - yr) / (rho_w + rho_r), nz = (cz + rho_r) / (rho_w + rho_r);
    const double py = yr + rho_r * ny - shift, pz = -rho_r + rho_r * nz - Z;
    double wy, wz;
    rotate(-phi, py, pz, wy, wz);
    const double delta_left = std::atan2(-ny, nz) - phi;

    const auto p = solve_rigid_contact_at(wheel, rail, shift, 0.0, 0.05);
    ASSERT_TRUE(p.has_value()) << shift;
    EXPECT_NEAR(p->roll, phi, 1e-9) << shift;
    EXPECT_NEAR(p->lift, Z, 1e-9) << shift;
    EXPECT_NEAR(p->left.rolling_radius, -wz, 1e-9) << shift;
    EXPECT_NEAR(p->y_w_left, wy, 1e-9) << shift;
    EXPECT_NEAR(p->left.contact_angle, delta_left, 1e-9) << shift;
  }
}

TEST(RigidContactExact, ConeOnCircularRailTouchesWhereTheRailHasTheConeSlope) {
  const double y0 = 0.75, r0 = 0.45, taper = 0.05, yr = 0.75, rho_r = 0.254;
  const Cone wheel{y0, r0, taper, y0 - 0.06, y0 + 0.06};
  const Arc rail{yr, -rho_r, rho_r, true, yr - 0.035, yr + 0.035};
  const double k = std::sqrt(1 + taper * taper);
  for (double shift : {0.0, 0.003, -0.005}) {
    // The cone surface z_w = -r0 + taper (y_w - y0) is a line; tangency: the rail centre
    // lies rho_r below it along its normal.
    auto f = [&](double Z, double phi, double& fl, double& fr) {
      for (double side : {+1.0, -1.0}) {
        double py, pz, ny, nz;  // a point of the line and its upward normal, track frame
        rotate(phi, side * y0, -r0, py, pz);
        rotate(phi, -side * taper / k, 1 / k, ny, nz);
        py += shift;
        pz += Z;
        const double d = (py - side * yr) * ny + (pz + rho_r) * nz - rho_r;
        (side > 0 ? fl : fr) = d;
      }
    };
    double Z = r0, phi = 0.0;
    solve2(f, Z, phi);
    double ny, nz;
    rotate(phi, -taper / k, 1 / k, ny, nz);
    const double py = yr + rho_r * ny - shift, pz = -rho_r + rho_r * nz - Z;
    double wy, wz;
    rotate(-phi, py, pz, wy, wz);

    const auto p = solve_rigid_contact_at(wheel, rail, shift, 0.0, 0.05);
    ASSERT_TRUE(p.has_value()) << shift;
    EXPECT_NEAR(p->left.contact_angle, std::atan(taper), 1e-12) << shift;
    EXPECT_NEAR(p->roll, phi, 1e-9) << shift;
    EXPECT_NEAR(p->lift, Z, 1e-9) << shift;
    EXPECT_NEAR(p->left.rolling_radius, -wz, 1e-9) << shift;
    EXPECT_NEAR(p->y_w_left, wy, 1e-9) << shift;
  }
}

TEST(RigidContactExact, MirroredShiftsGiveMirroredTables) {
  const double y0 = 0.75, r0 = 0.45;
  const WheelArc wheel{y0, r0, 0.3, y0 - 0.04, y0 + 0.04};
  const Arc rail{0.755, -0.15, 0.15, true, 0.72, 0.79};
  RigidContactOptions opt;
  opt.max_shift = 0.008;
  opt.step = 1e-4;
  opt.flange_top_margin = -1.0;  // no flange: the tread itself is the largest radius
  const RigidContactTable t = solve_rigid_contact(wheel, rail, opt);
  const std::size_t n = t.data.y.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = n - 1 - i;
    EXPECT_NEAR(t.data.y[i], -t.data.y[j], 1e-15);
    EXPECT_NEAR(t.data.r_left[i], t.data.r_right[j], 1e-12);
    EXPECT_NEAR(t.data.delta_left[i], t.data.delta_right[j], 1e-12);
    EXPECT_NEAR(t.data.roll[i], -t.data.roll[j], 1e-12);
  }
  // Smooth profiles, one contact each: no jumps, and the table is continuous.
  EXPECT_TRUE(t.jumps.empty());
  for (std::size_t i = 1; i < n; ++i)
    EXPECT_LT(std::abs(t.data.r_left[i] - t.data.r_left[i - 1]), 1e-4 * 0.5) << i;
}

}  // namespace
}  // namespace truckopt
