// Combining one objective over a scenario set: a weighted sum or mean, the worst case, a
// percentile, or the Kreisselmeier-Steinhauser smooth maximum for gradient-based solvers.
#pragma once

#include <vector>

namespace truckopt {

double weighted_sum(const std::vector<double>& values, const std::vector<double>& weights);
double weighted_mean(const std::vector<double>& values, const std::vector<double>& weights);
double worst_case(const std::vector<double>& values);
// KS(g; rho) = g_max + ln(sum_i exp(rho (g_i - g_max))) / rho: smooth in every g_i, and
// between g_max and g_max + ln(n)/rho. rho is in the units of 1/g: scale g to order one
// (e.g. divide by the baseline) and take rho = 50 for a 1.4 % bound with four scenarios.
double ks_max(const std::vector<double>& values, double rho);
// The value below which `percent` of the weight lies, the weights read as probabilities.
// Each value stands at the middle of its weight in the cumulative distribution (with equal
// weights the Hazen position (i - 1/2)/n, i = 1..n), the percentile interpolates linearly
// between neighbours, and beyond the first and last middles the extreme values hold: three
// equally likely seeds give their maximum for any percent above 83.3, since three samples
// say nothing of a tail beyond their largest. Zero-weight values take no part.
double weighted_percentile(const std::vector<double>& values, const std::vector<double>& weights,
                           double percent);

}  // namespace truckopt
