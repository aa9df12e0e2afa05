#include "contact/hertz.hpp"
#include "quantity.hpp"

#include "illinois.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace truckopt {
namespace {


// The three functions of rho = B/A >= 1 that Hertz's solution needs.
struct Ellipse {
  double k;    // minor / major semi-axis
  double f1;   // ((K - E) / e^2)^(1/3): the cube root tabulated, one cbrt fewer a patch
  double f2;   // f1^(-1) K
};

// Hertz's functions of k = minor/major at m = e^2 = 1 - k^2, with their derivatives in m:
//   P = (K - E)/m,  Q = (E/k^2 - K)/m,  so B/A = Q/P;
//   dK/dm = (E - k^2 K)/(2 m k^2),  dE/dm = (E - K)/(2 m)  (Abramowitz & Stegun 17.3.43-44),
//   dP/dm = (E/(2 k^2) - P)/m,  dQ/dm = (E/k^4 - K/(2 k^2) - Q)/m.
// Where m is tiny the differences cancel, and the series K = pi/2 (1 + m/4 + 9 m^2/64),
// E = pi/2 (1 - m/4 - 3 m^2/64) stand in.
struct Functions {
  double P, Q, K;     // (K - E)/m, (E/k^2 - K)/m, K
  double dP, dQ, dK;  // their derivatives in m
};

Functions functions(double k) {
  const double m = 1.0 - k * k;
  if (m < 1e-5)
    return {0.5 * kPi * (0.5 + 12.0 * m / 64.0), 0.5 * kPi * (0.5 + 36.0 * m / 64.0),
            0.5 * kPi * (1.0 + m / 4.0 + 9.0 * m * m / 64.0), 0.5 * kPi * 12.0 / 64.0,
            0.5 * kPi * 36.0 / 64.0, 0.5 * kPi * (0.25 + 18.0 * m / 64.0)};
  const double e = std::sqrt(m), k2 = k * k;
  const double K = std::comp_ellint_1(e), E = std::comp_ellint_2(e);
  const double P = (K - E) / m, Q = (E / k2 - K) / m;
  return {P, Q, K, (E / (2.0 * k2) - P) / m, (E / (k2 * k2) - K / (2.0 * k2) - Q) / m,
          (E - k2 * K) / (2.0 * m * k2)};
}

// d ln(B/A) / d ln k, negative everywhere (dm/d ln k = -2 k^2).
double ratio_slope(double k, const Functions& f) { return -2.0 * k * k * (f.dQ / f.Q - f.dP / f.P); }

// The ellipse of ratio rho = B/A by regula falsi (Illinois) on ln k: the reference,
// from no guess.
Ellipse solve_ellipse(double rho) {
  // B/A = Q/P falls smoothly from infinity at k -> 0 to 1 at k = 1.
  auto excess = [&](double x) {
    const Functions f = functions(std::exp(x));
    return std::log(f.Q / f.P) - std::log(rho);
  };
  const double lo = std::log(1e-7), hi = 0.0, f_hi = -std::log(rho);
  // f_hi = 0: a circle.
  const Bracket x = f_hi == 0.0 ? Bracket{hi, hi} : illinois(excess, lo, hi, excess(lo), f_hi, 1e-15, 1e-15, 200);
  const double k = std::exp(0.5 * (x.lo + x.hi));
  const Functions f = functions(k);
  const double f1 = std::cbrt(f.P);
  return {k, f1, f.K / f1};
}

// The functions on a uniform grid of t = ln(B/A), interpolated by cubic Hermite splines
// with their exact slopes (relative error below 1e-10). Each node's k is found by Newton on
// ln k from the previous node's, a few passes where the reference takes dozens: the table
// is built at every start.
class HertzTable {
 public:
  static constexpr int kNodes = 601;
  static constexpr double kMaxLogRatio = 11.512925464970229;  // ln 1e5

  HertzTable() {
    h_ = kMaxLogRatio / (kNodes - 1);
    double x = 0.0, dx_dt = 0.0;  // ln k at the previous node, and its slope in t
    for (int i = 0; i < kNodes; ++i) {
      const double t = h_ * i;
      x = std::min(x + h_ * dx_dt, 0.0);
      Functions f = functions(std::exp(x));
      for (int pass = 0; pass < 50 && i > 0; ++pass) {
        const double step = (std::log(f.Q / f.P) - t) / ratio_slope(std::exp(x), f);
        x = std::min(x - step, 0.0);
        f = functions(std::exp(x));
        if (std::abs(step) < 1e-14) break;
      }
      const double k = std::exp(x);
      dx_dt = 1.0 / ratio_slope(k, f);
      const double dm_dt = -2.0 * k * k * dx_dt;
      const double f1 = std::cbrt(f.P), f2 = f.K / f1;
      node_[i] = {k, f1, f2};
      slope_[i] = {k * dx_dt, f1 * f.dP / (3.0 * f.P) * dm_dt, f2 * (f.dK / f.K - f.dP / (3.0 * f.P)) * dm_dt};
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
  return shape(rolling_curvature, lateral_curvature, m, table().at(ratio(rolling_curvature, lateral_curvature)));
}

HertzShape hertz_shape_exact(double rolling_curvature, double lateral_curvature,
                             const ElasticConstants& m) {
  return shape(rolling_curvature, lateral_curvature, m,
               solve_ellipse(ratio(rolling_curvature, lateral_curvature)));
}

}  // namespace truckopt
