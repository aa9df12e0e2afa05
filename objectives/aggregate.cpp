#include "aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace truckopt {

double weighted_sum(const std::vector<double>& v, const std::vector<double>& w) {
  if (v.size() != w.size()) throw std::invalid_argument("weighted_sum: sizes differ");
  double s = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) s += v[i] * w[i];
  return s;
}

double weighted_mean(const std::vector<double>& v, const std::vector<double>& w) {
  double total = 0.0;
  for (double x : w) total += x;
  if (!(total > 0.0)) throw std::invalid_argument("weighted_mean: the weights sum to zero");
  return weighted_sum(v, w) / total;
}

double worst_case(const std::vector<double>& v) {
  if (v.empty()) throw std::invalid_argument("worst_case: no values");
  return *std::max_element(v.begin(), v.end());
}

double ks_max(const std::vector<double>& v, double rho) {
  if (v.empty() || !(rho > 0)) throw std::invalid_argument("ks_max: no values or rho <= 0");
  const double g = worst_case(v);
  double s = 0.0;
  for (double x : v) s += std::exp(rho * (x - g));
  return g + std::log(s) / rho;
}

double weighted_percentile(const std::vector<double>& v, const std::vector<double>& w, double percent) {
  if (v.size() != w.size()) throw std::invalid_argument("weighted_percentile: sizes differ");
  if (!(percent >= 0 && percent <= 100)) throw std::invalid_argument("weighted_percentile: percent outside 0..100");
  std::vector<std::pair<double, double>> sorted;  // (value, weight), positive weights only
  double total = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (w[i] > 0) {
      sorted.emplace_back(v[i], w[i]);
      total += w[i];
    }
  if (sorted.empty()) throw std::invalid_argument("weighted_percentile: the weights sum to zero");
  std::sort(sorted.begin(), sorted.end());
  const double q = percent / 100.0;
  double below = 0.0, previous_middle = 0.0, previous_value = sorted.front().first;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double middle = (below + 0.5 * sorted[i].second) / total;
    if (q <= middle) {
      if (i == 0) return sorted[i].first;
      const double t = (q - previous_middle) / (middle - previous_middle);
      return previous_value + t * (sorted[i].first - previous_value);
    }
    below += sorted[i].second;
    previous_middle = middle;
    previous_value = sorted[i].first;
  }
  return sorted.back().first;
}

}  // namespace truckopt
