#include "contact/hertz.hpp"

#include "contact/hertz_table.hpp"
#include "quantity.hpp"

#include <algorithm>
#include <cmath>

namespace truckopt {
namespace {

// The ellipse of ratio rho = B/A from the build's table (hertz_table.hpp). Ratios beyond
// 1e5 (an almost line-like patch) are taken at 1e5.
HertzEllipse tabulated(double rho) {
  const HertzNodes& n = kHertzNodes;
  constexpr double h = HertzNodes::kMaxLogRatio / (HertzNodes::kCount - 1);
  const double log_rho = std::log(rho);
  // NaN (a non-finite state's patch) reads as a circle, never as an index out of range.
  const double t = log_rho >= 0.0 ? std::min(log_rho, HertzNodes::kMaxLogRatio) : 0.0;
  const int i = std::min(static_cast<int>(t / h), HertzNodes::kCount - 2);
  const double s = t / h - i;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  auto f = [&](double HertzEllipse::*m) {
    return h00 * n.value[i].*m + h10 * h * n.slope[i].*m + h01 * n.value[i + 1].*m + h11 * h * n.slope[i + 1].*m;
  };
  return {f(&HertzEllipse::k), f(&HertzEllipse::f1), f(&HertzEllipse::f2)};
}

HertzShape shape(double rolling_curvature, double lateral_curvature, const ElasticConstants& m,
                 const HertzEllipse& el) {
  // A: the smaller half curvature; the major axis lies along its direction.
  const double A = 0.5 * std::min(rolling_curvature, lateral_curvature);
  const double q = 3.0 / (2.0 * kPi * m.contact_modulus());
  const double scale = std::cbrt(q / A);  // major = (q f1^3 / A)^(1/3), compliance = (q^2 A)^(1/3) f2
  const double major = scale * el.f1;
  const double minor = el.k * major;
  HertzShape s;
  const bool major_rolling = rolling_curvature <= lateral_curvature;
  s.rolling_axis = major_rolling ? major : minor;
  s.lateral_axis = major_rolling ? minor : major;
  s.compliance = q / scale * el.f2;
  return s;
}

double ratio(double rolling_curvature, double lateral_curvature) {
  return std::max(rolling_curvature, lateral_curvature) / std::min(rolling_curvature, lateral_curvature);
}

}  // namespace

double HertzShape::stiffness_constant() const { return 1.0 / (compliance * std::sqrt(compliance)); }

HertzShape hertz_shape(double rolling_curvature, double lateral_curvature, const ElasticConstants& m) {
  return shape(rolling_curvature, lateral_curvature, m, tabulated(ratio(rolling_curvature, lateral_curvature)));
}

HertzShape hertz_shape_exact(double rolling_curvature, double lateral_curvature,
                             const ElasticConstants& m) {
  return shape(rolling_curvature, lateral_curvature, m,
               solve_hertz_ellipse(ratio(rolling_curvature, lateral_curvature)));
}

}  // namespace truckopt
