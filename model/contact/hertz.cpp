#include "contact/hertz.hpp"

#include "illinois.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace truckopt {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The three functions of rho = B/A >= 1 that Hertz's solution needs.
struct Ellipse {
  double k;    // minor / major semi-axis
  double f1;   // (K - E) / e^2
  double f2;   // f1^(-1/3) K
};

// (K - E)/e^2 and (E/k^2 - K)/e^2 at e^2 = 1 - k^2, by series where the differences cancel.
void differences(double k, double& k_minus_e, double& e_over_k2_minus_k, double& K) {
  const double e2 = 1.0 - k * k;
  if (e2 < 1e-5) {  // K = pi/2 (1 + e2/4 + 9 e2^2/64), E = pi/2 (1 - e2/4 - 3 e2^2/64)
    K = 0.5 * kPi * (1.0 + e2 / 4.0 + 9.0 * e2 * e2 / 64.0);
    k_minus_e = 0.5 * kPi * (0.5 + 12.0 * e2 / 64.0);
    e_over_k2_minus_k = 0.5 * kPi * (0.5 + 36.0 * e2 / 64.0);
    return;
  }
  const double e = std::sqrt(e2);
  K = std::comp_ellint_1(e);
  const double E = std::comp_ellint_2(e);
  k_minus_e = (K - E) / e2;
  e_over_k2_minus_k = (E / (k * k) - K) / e2;
}

Ellipse solve_ellipse(double rho) {
  // B/A = (E/k^2 - K)/(K - E) falls smoothly from infinity at k -> 0 to 1 at k = 1: its
  // logarithm against ln k is found by regula falsi (Illinois), a few passes where the
  // bisection took fifty (the Hertz table's 1,800 solutions were 30 ms of every start).
  auto excess = [&](double x) {
    double kme, ekk, K;
    differences(std::exp(x), kme, ekk, K);
    return std::log(ekk / kme) - std::log(rho);
  };
  const double lo = std::log(1e-7), hi = 0.0, f_hi = -std::log(rho);
  // f_hi = 0: a circle.
  const Bracket x = f_hi == 0.0 ? Bracket{hi, hi} : illinois(excess, lo, hi, excess(lo), f_hi, 1e-15, 1e-15, 200);
  const double k = std::exp(0.5 * (x.lo + x.hi));
  double kme, ekk, K;
  differences(k, kme, ekk, K);
  return {k, kme, std::cbrt(1.0 / kme) * K};
}

// The functions on a uniform grid of t = ln(B/A) with slopes by central differences of the
// exact solution, interpolated by cubic Hermite splines (relative error below 1e-7).
class HertzTable {
 public:
  static constexpr int kNodes = 601;
  static constexpr double kMaxLogRatio = 11.512925464970229;  // ln 1e5

  HertzTable() {
    h_ = kMaxLogRatio / (kNodes - 1);
    for (int i = 0; i < kNodes; ++i) {
      const double t = h_ * i;
      node_[i] = solve_ellipse(std::exp(t));
      const double d = 1e-4;
      const Ellipse up = solve_ellipse(std::exp(t + d));
      const Ellipse dn = solve_ellipse(std::exp(std::max(t - d, 0.0)));
      const double span = t + d - std::max(t - d, 0.0);
      slope_[i] = {(up.k - dn.k) / span, (up.f1 - dn.f1) / span, (up.f2 - dn.f2) / span};
    }
  }

  // Ratios beyond 1e5 (an almost line-like patch) are taken at 1e5.
  Ellipse at(double rho) const {
    const double log_rho = std::log(rho);
    // NaN (a non-finite state's patch) reads as a circle, never as an index out of range.
    const double t = log_rho >= 0.0 ? std::min(log_rho, kMaxLogRatio) : 0.0;
    const int i = std::min(static_cast<int>(t / h_), kNodes - 2);
    const double s = t / h_ - i;
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
    auto f = [&](double Ellipse::*m) {
      return h00 * node_[i].*m + h10 * h_ * slope_[i].*m + h01 * node_[i + 1].*m +
             h11 * h_ * slope_[i + 1].*m;
    };
    return {f(&Ellipse::k), f(&Ellipse::f1), f(&Ellipse::f2)};
  }

 private:
  double h_;
  std::array<Ellipse, kNodes> node_, slope_;
};

const HertzTable& table() {
  static const HertzTable t;
  return t;
}

HertzShape shape(double rolling_curvature, double lateral_curvature, const ElasticConstants& m,
                 const Ellipse& el) {
  // A: the smaller half curvature; the major axis lies along its direction.
  const double A = 0.5 * std::min(rolling_curvature, lateral_curvature);
  const double q = 3.0 / (2.0 * kPi * m.contact_modulus());
  const double major = std::cbrt(q * el.f1 / A);
  const double minor = el.k * major;
  HertzShape s;
  const bool major_rolling = rolling_curvature <= lateral_curvature;
  s.rolling_axis = major_rolling ? major : minor;
  s.lateral_axis = major_rolling ? minor : major;
  s.compliance = std::cbrt(q * q * A) * el.f2;
  return s;
}

double ratio(double rolling_curvature, double lateral_curvature) {
  return std::max(rolling_curvature, lateral_curvature) / std::min(rolling_curvature, lateral_curvature);
}

}  // namespace

double HertzShape::stiffness_constant() const { return 1.0 / (compliance * std::sqrt(compliance)); }

HertzShape hertz_shape(double rolling_curvature, double lateral_curvature, const ElasticConstants& m) {
  return shape(rolling_curvature, lateral_curvature, m, table().at(ratio(rolling_curvature, lateral_curvature)));
}

HertzShape hertz_shape_exact(double rolling_curvature, double lateral_curvature,
                             const ElasticConstants& m) {
  return shape(rolling_curvature, lateral_curvature, m,
               solve_ellipse(ratio(rolling_curvature, lateral_curvature)));
}

}  // namespace truckopt
