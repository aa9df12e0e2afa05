// Global sensitivity (problems/sensitivity.cpp) on functions whose answers are known.
#include "sensitivity.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace truckopt {
namespace {

// Ishigami and Homma (1990), a = 7, b = 0.1, x_i uniform on [-pi, pi]. Analytic indices
// (Saltelli et al., Global Sensitivity Analysis: The Primer, 2008, section 4.5):
// V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2, V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8,
// V13 = b^2 pi^8 (1/18 - 1/50), V3 = 0.
double ishigami(const std::vector<double>& u) {
  const double x1 = -M_PI + 2 * M_PI * u[0], x2 = -M_PI + 2 * M_PI * u[1], x3 = -M_PI + 2 * M_PI * u[2];
  return std::sin(x1) + 7 * std::sin(x2) * std::sin(x2) + 0.1 * std::pow(x3, 4) * std::sin(x1);
}

TEST(Sensitivity, SobolIndicesOfIshigamiWithinTwoHundredthsAtEightThousandSamples) {
  const double a = 7, b = 0.1, pi4 = std::pow(M_PI, 4), pi8 = std::pow(M_PI, 8);
  const double v = a * a / 8 + b * pi4 / 5 + b * b * pi8 / 18 + 0.5;
  const double v1 = 0.5 * std::pow(1 + b * pi4 / 5, 2), v2 = a * a / 8, v13 = b * b * pi8 * (1.0 / 18 - 1.0 / 50);
  const double first[] = {v1 / v, v2 / v, 0.0}, total[] = {(v1 + v13) / v, v2 / v, v13 / v};
  const SobolDesign d = saltelli_design(3, 8192, 0);  // 8192 (3 + 2) = 40960 evaluations
  std::vector<double> f;
  for (const auto& p : d.points) f.push_back(ishigami(p));
  const SobolIndices s = sobol_indices(d, f, 200, 1);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.first[i], first[i], 0.02) << "S_" << i + 1;
    EXPECT_NEAR(s.total[i], total[i], 0.02) << "S_T" << i + 1;
    EXPECT_LE(s.first_low[i], s.first[i]);
    EXPECT_GE(s.first_high[i], s.first[i]);
    EXPECT_LT(s.total_high[i] - s.total_low[i], 0.1);  // the intervals are informative
  }
  EXPECT_NEAR(s.variance, v, 0.05 * v);
}

// A linear function's elementary effects are its coefficients, exactly: mu* ranks the
// factors by |a_i| and sigma is zero.
TEST(Sensitivity, MorrisRanksALinearFunctionsFactorsByTheirCoefficients) {
  const std::vector<double> coefficient{0.5, -8.0, 2.0, 0.0, 4.0};
  const MorrisDesign d = morris_design(5, 10, 4, 7);
  ASSERT_EQ(d.points.size(), 10u * 6u);
  std::vector<double> f;
  for (const auto& p : d.points) {
    double y = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_GE(p[i], 0.0);
      EXPECT_LE(p[i], 1.0 + 1e-12);
      y += coefficient[i] * p[i];
    }
    f.push_back(y);
  }
  const MorrisIndices m = morris_indices(d, f);
  for (std::size_t i = 0; i < coefficient.size(); ++i) {
    EXPECT_NEAR(m.mu_star[i], std::abs(coefficient[i]), 1e-9);
    EXPECT_NEAR(m.mu[i], coefficient[i], 1e-9);
    EXPECT_NEAR(m.sigma[i], 0.0, 1e-9);
  }
  // mu* orders them: factor 2 (|-8|), 5 (4), 3 (2), 1 (0.5), 4 (0).
  std::vector<int> order{0, 1, 2, 3, 4};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return m.mu_star[a] > m.mu_star[b]; });
  EXPECT_EQ(order, (std::vector<int>{1, 4, 2, 0, 3}));
}

}  // namespace
}  // namespace truckopt
