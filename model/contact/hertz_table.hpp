// Hertz's three functions of the ellipse, tabulated for contact/hertz.cpp. The table is
// computed when the program is built (contact/hertz_table_main.cpp writes it as a source
// file), not at every start: the computation took 1.1 ms of each process, a twentieth of a
// default `truckopt simulate`.
#pragma once

#include <array>

namespace truckopt {

// The three functions of rho = B/A >= 1 that Hertz's solution needs.
struct HertzEllipse {
  double k;   // minor / major semi-axis
  double f1;  // ((K - E) / e^2)^(1/3): the cube root tabulated, one cbrt fewer a patch
  double f2;  // f1^(-1) K
};

// The functions on a uniform grid of t = ln(B/A), with their slopes in t, for cubic Hermite
// interpolation (relative error below 1e-10).
struct HertzNodes {
  static constexpr int kCount = 601;
  static constexpr double kMaxLogRatio = 11.512925464970229;  // ln 1e5
  std::array<HertzEllipse, kCount> value, slope;
};

// From the complete elliptic integrals (std::comp_ellint_1/2): each node's k by Newton on
// ln k from the previous node's. Run by the build, and by the test that checks its table.
HertzNodes compute_hertz_nodes();

// The table the build computed (hertz_table.cpp in the build folder).
extern const HertzNodes kHertzNodes;

// The ellipse of ratio rho = B/A by regula falsi (Illinois) on ln k, from no guess: the
// reference the table is checked against.
HertzEllipse solve_hertz_ellipse(double rho);

}  // namespace truckopt
