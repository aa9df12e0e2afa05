// Hertz's ellipse from the complete elliptic integrals: the table's nodes (computed when
// the program is built, contact/hertz_table_main.cpp) and the reference solution.
#include "contact/hertz_table.hpp"

#include <algorithm>
#include <cmath>

#include "illinois.hpp"
#include "quantity.hpp"

namespace truckopt {
namespace {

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

}  // namespace

HertzEllipse solve_hertz_ellipse(double rho) {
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

HertzNodes compute_hertz_nodes() {
  HertzNodes nodes;
  const double h = HertzNodes::kMaxLogRatio / (HertzNodes::kCount - 1);
  double x = 0.0, dx_dt = 0.0;  // ln k at the previous node, and its slope in t
  for (int i = 0; i < HertzNodes::kCount; ++i) {
    const double t = h * i;
    x = std::min(x + h * dx_dt, 0.0);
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
    nodes.value[i] = {k, f1, f2};
    nodes.slope[i] = {k * dx_dt, f1 * f.dP / (3.0 * f.P) * dm_dt, f2 * (f.dK / f.K - f.dP / (3.0 * f.P)) * dm_dt};
  }
  return nodes;
}

}  // namespace truckopt
