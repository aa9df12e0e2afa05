#include "sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include <boost/random/sobol.hpp>

namespace truckopt {

MorrisDesign morris_design(int k, int trajectories, int levels, std::uint64_t seed) {
  if (k < 1 || trajectories < 2 || levels < 2 || levels % 2)
    throw std::invalid_argument("morris: needs a factor, two trajectories and an even number of levels");
  MorrisDesign d;
  d.factors = k;
  d.trajectories = trajectories;
  d.levels = levels;
  d.delta = levels / (2.0 * (levels - 1));
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> level(0, levels - 1);
  for (int t = 0; t < trajectories; ++t) {
    std::vector<double> x(static_cast<std::size_t>(k));
    for (double& xi : x) xi = level(rng) / double(levels - 1);
    std::vector<int> order(static_cast<std::size_t>(k));
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    d.points.push_back(x);
    for (int i : order) {
      // Up by delta where the grid allows, else down: every step stays in the box.
      const double s = x[static_cast<std::size_t>(i)] + d.delta <= 1.0 + 1e-12 ? d.delta : -d.delta;
      x[static_cast<std::size_t>(i)] += s;
      d.points.push_back(x);
      d.moved.push_back(i);
      d.step.push_back(s);
    }
  }
  return d;
}

MorrisIndices morris_indices(const MorrisDesign& d, const std::vector<double>& f) {
  if (f.size() != d.points.size()) throw std::invalid_argument("morris: an output per point");
  const std::size_t k = static_cast<std::size_t>(d.factors);
  std::vector<std::vector<double>> effects(k);
  for (int t = 0; t < d.trajectories; ++t)
    for (std::size_t s = 0; s < k; ++s) {
      const std::size_t at = static_cast<std::size_t>(t) * (k + 1) + s, step = static_cast<std::size_t>(t) * k + s;
      if (std::isfinite(f[at]) && std::isfinite(f[at + 1]))  // a failed design leaves its effects out
        effects[static_cast<std::size_t>(d.moved[step])].push_back((f[at + 1] - f[at]) / d.step[step]);
    }
  MorrisIndices m;
  for (const std::vector<double>& e : effects) {
    const double n = static_cast<double>(e.size());
    if (e.empty()) {
      m.mu.push_back(NAN), m.mu_star.push_back(NAN), m.sigma.push_back(NAN);
      continue;
    }
    double mean = 0, abs_mean = 0;
    for (double x : e) mean += x / n, abs_mean += std::abs(x) / n;
    double ss = 0;
    for (double x : e) ss += (x - mean) * (x - mean);
    m.mu.push_back(mean);
    m.mu_star.push_back(abs_mean);
    m.sigma.push_back(e.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0);
  }
  return m;
}

SobolDesign saltelli_design(int k, int n, std::uint64_t seed) {
  if (k < 1 || n < 2) throw std::invalid_argument("sobol: needs a factor and two samples");
  SobolDesign d;
  d.factors = k;
  d.samples = n;
  boost::random::sobol gen(static_cast<std::size_t>(2 * k));
  gen.seed(seed + 1);  // past the point at the origin (and `seed` more)
  std::vector<std::vector<double>> a, b;
  for (int j = 0; j < n; ++j) {
    std::vector<double> row(static_cast<std::size_t>(2 * k));
    for (double& x : row) x = std::ldexp(static_cast<double>(gen()), -64);
    a.emplace_back(row.begin(), row.begin() + k);
    b.emplace_back(row.begin() + k, row.end());
  }
  d.points = a;
  d.points.insert(d.points.end(), b.begin(), b.end());
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < n; ++j) {
      std::vector<double> ab = a[static_cast<std::size_t>(j)];
      ab[static_cast<std::size_t>(i)] = b[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
      d.points.push_back(ab);
    }
  return d;
}

namespace {

// The Jansen estimators over the rows `rows` (indices into 0..N-1, repeats allowed).
void estimate(const SobolDesign& d, const std::vector<double>& f, const std::vector<std::size_t>& rows,
              std::vector<double>& first, std::vector<double>& total, double& variance) {
  const std::size_t n = static_cast<std::size_t>(d.samples), k = static_cast<std::size_t>(d.factors);
  const double m = static_cast<double>(rows.size());
  double mean = 0;
  for (std::size_t j : rows) mean += (f[j] + f[n + j]) / (2 * m);
  double v = 0;
  for (std::size_t j : rows) v += ((f[j] - mean) * (f[j] - mean) + (f[n + j] - mean) * (f[n + j] - mean)) / (2 * m);
  variance = v;
  first.assign(k, NAN);
  total.assign(k, NAN);
  if (!(v > 0)) return;
  for (std::size_t i = 0; i < k; ++i) {
    double sb = 0, sa = 0;
    for (std::size_t j : rows) {
      const double ab = f[(2 + i) * n + j];
      sb += (f[n + j] - ab) * (f[n + j] - ab);
      sa += (f[j] - ab) * (f[j] - ab);
    }
    first[i] = 1.0 - sb / (2 * m * v);
    total[i] = sa / (2 * m * v);
  }
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

SobolIndices sobol_indices(const SobolDesign& d, const std::vector<double>& f, int bootstrap, std::uint64_t seed) {
  if (f.size() != d.points.size()) throw std::invalid_argument("sobol: an output per point");
  const std::size_t n = static_cast<std::size_t>(d.samples), k = static_cast<std::size_t>(d.factors);
  // The rows whose every point ran (a failed design is NaN): the estimators need all k + 2.
  std::vector<std::size_t> all;
  for (std::size_t j = 0; j < n; ++j) {
    bool whole = true;
    for (std::size_t m = 0; m < k + 2; ++m) whole = whole && std::isfinite(f[m * n + j]);
    if (whole) all.push_back(j);
  }
  SobolIndices s;
  s.rows = all.size();
  if (all.size() < 2) {
    s.first.assign(k, NAN), s.total.assign(k, NAN), s.first_low.assign(k, NAN), s.first_high.assign(k, NAN);
    s.total_low.assign(k, NAN), s.total_high.assign(k, NAN);
    return s;
  }
  estimate(d, f, all, s.first, s.total, s.variance);
  std::vector<std::vector<double>> firsts(k), totals(k);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, all.size() - 1);
  std::vector<std::size_t> rows(all.size());
  for (int b = 0; b < bootstrap; ++b) {
    for (std::size_t& r : rows) r = all[pick(rng)];
    std::vector<double> fi, ti;
    double v;
    estimate(d, f, rows, fi, ti, v);
    for (std::size_t i = 0; i < k; ++i) firsts[i].push_back(fi[i]), totals[i].push_back(ti[i]);
  }
  for (std::size_t i = 0; i < k; ++i) {
    const bool have = bootstrap > 1 && std::isfinite(s.first[i]);
    s.first_low.push_back(have ? percentile(firsts[i], 0.025) : NAN);
    s.first_high.push_back(have ? percentile(firsts[i], 0.975) : NAN);
    s.total_low.push_back(have ? percentile(totals[i], 0.025) : NAN);
    s.total_high.push_back(have ? percentile(totals[i], 0.975) : NAN);
  }
  return s;
}

}  // namespace truckopt
