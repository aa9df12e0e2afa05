// Natural cubic spline through the profile points (model/contact/profile.hpp).
//
// Equations: with h_i = y_{i+1} - y_i and M_i = z''(y_i), continuity of z' at the interior
// points gives  h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
//             = 6 [(z_{i+1} - z_i)/h_i - (z_i - z_{i-1})/h_{i-1}],   M_0 = M_{n-1} = 0
// (de Boor, A Practical Guide to Splines, ch. IV). The system is strictly diagonally
// dominant, so elimination without pivoting (Thomas algorithm) is stable.
#include "contact/profile.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace truckopt {
namespace {

std::string describe_point(const std::string& name, std::size_t index, double y, double z) {
  std::ostringstream s;
  s.precision(10);
  s << "profile '" << name << "': point " << index << " (y = " << y << " m, z = " << z << " m)";
  return s.str();
}

// First index (0-based) i >= 1 with y[i] <= y[i-1], or y.size() when strictly increasing.
std::size_t first_non_increasing(const std::vector<double>& y) {
  for (std::size_t i = 1; i < y.size(); ++i)
    if (!(y[i] > y[i - 1])) return i;
  return y.size();
}

bool strictly_decreasing(const std::vector<double>& y) {
  for (std::size_t i = 1; i < y.size(); ++i)
    if (!(y[i] < y[i - 1])) return false;
  return true;
}

}  // namespace

Profile::Profile(std::vector<double> y, std::vector<double> z, std::string name)
    : y_(std::move(y)), z_(std::move(z)), name_(std::move(name)) {
  if (y_.size() != z_.size())
    throw ProfileError("profile '" + name_ + "': " + std::to_string(y_.size()) + " y values but " +
                           std::to_string(z_.size()) + " z values",
                       0);
  const std::size_t n = y_.size();
  if (n < kMinPoints)
    throw ProfileError("profile '" + name_ + "': " + std::to_string(n) + " points, at least " +
                           std::to_string(kMinPoints) + " are needed for a cubic spline",
                       0);
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(y_[i]) || !std::isfinite(z_[i]))
      throw ProfileError(describe_point(name_, i + 1, y_[i], z_[i]) + ": coordinate is not finite",
                         i + 1);
  const std::size_t bad = first_non_increasing(y_);
  if (bad < n)
    throw ProfileError(describe_point(name_, bad + 1, y_[bad], z_[bad]) +
                           ": y must increase (the profile must be a height function: no "
                           "overhang or self-crossing); the previous point has y = " +
                           std::to_string(y_[bad - 1]) + " m",
                       bad + 1);

  // Thomas algorithm on the interior unknowns M_1 .. M_{n-2}.
  m_.assign(n, 0.0);
  std::vector<double> diag(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = y_[i] - y_[i - 1], h1 = y_[i + 1] - y_[i];
    diag[i] = 2.0 * (h0 + h1);
    rhs[i] = 6.0 * ((z_[i + 1] - z_[i]) / h1 - (z_[i] - z_[i - 1]) / h0);
  }
  for (std::size_t i = 2; i + 1 < n; ++i) {
    const double lower = y_[i] - y_[i - 1];  // h_{i-1}, also the upper entry of row i-1
    const double factor = lower / diag[i - 1];
    diag[i] -= factor * lower;
    rhs[i] -= factor * rhs[i - 1];
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    const double upper = y_[i + 1] - y_[i];
    m_[i] = (rhs[i] - upper * m_[i + 1]) / diag[i];
  }
  // Finite points can still overflow the spline: spacings near 1e-300 or spans near 1e308.
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(m_[i]))
      throw ProfileError(describe_point(name_, i + 1, y_[i], z_[i]) +
                             ": the spline through the points overflows (points too close together "
                             "or too far apart)",
                         i + 1);
}

Profile Profile::sample(const std::function<double(double)>& f, double y0, double y1,
                        double spacing, std::string name) {
  // Guards against a spacing so fine that the point list would exhaust memory.
  constexpr double kMaxPoints = 1e8;
  if (!std::isfinite(y0) || !std::isfinite(y1) || !(y1 > y0))
    throw ProfileError("profile '" + name + "': sample range must have finite y0 < y1", 0);
  if (!std::isfinite(spacing) || !(spacing > 0.0))
    throw ProfileError("profile '" + name + "': sample spacing must be a positive number", 0);
  const double intervals = std::ceil((y1 - y0) / spacing);
  if (intervals + 1 > kMaxPoints)
    throw ProfileError("profile '" + name + "': sample spacing gives more than 1e8 points", 0);
  const std::size_t n = std::max<std::size_t>(kMinPoints, static_cast<std::size_t>(intervals) + 1);
  std::vector<double> y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Computed from the ends, not accumulated, so that y1 is hit exactly.
    y[i] = (i + 1 == n) ? y1 : y0 + (y1 - y0) * static_cast<double>(i) / static_cast<double>(n - 1);
    z[i] = f(y[i]);
  }
  return Profile(std::move(y), std::move(z), std::move(name));
}

std::size_t Profile::segment(double y) const {
  const auto it = std::upper_bound(y_.begin(), y_.end(), y);
  const std::size_t i = (it == y_.begin()) ? 0 : static_cast<std::size_t>(it - y_.begin()) - 1;
  return std::min(i, y_.size() - 2);
}

double Profile::height(double y) const {
  if (y < y_.front()) return z_.front() + slope(y_.front()) * (y - y_.front());
  if (y > y_.back()) return z_.back() + slope(y_.back()) * (y - y_.back());
  const std::size_t i = segment(y);
  const double h = y_[i + 1] - y_[i], t = y - y_[i];
  const double chord = (z_[i + 1] - z_[i]) / h;
  const double slope0 = chord - h * (2.0 * m_[i] + m_[i + 1]) / 6.0;
  return z_[i] + t * (slope0 + t * (m_[i] / 2.0 + t * (m_[i + 1] - m_[i]) / (6.0 * h)));
}

double Profile::slope(double y) const {
  const double yc = std::clamp(y, y_.front(), y_.back());  // constant outside: linear extension
  const std::size_t i = segment(yc);
  const double h = y_[i + 1] - y_[i], t = yc - y_[i];
  const double chord = (z_[i + 1] - z_[i]) / h;
  const double slope0 = chord - h * (2.0 * m_[i] + m_[i + 1]) / 6.0;
  return slope0 + t * (m_[i] + t * (m_[i + 1] - m_[i]) / (2.0 * h));
}

double Profile::curvature(double y) const {
  if (y < y_.front() || y > y_.back()) return 0.0;
  const std::size_t i = segment(y);
  const double h = y_[i + 1] - y_[i];
  return m_[i] + (y - y_[i]) * (m_[i + 1] - m_[i]) / h;
}

Profile Profile::mirrored() const {
  std::vector<double> y(y_.rbegin(), y_.rend()), z(z_.rbegin(), z_.rend());
  for (double& v : y) v = -v;
  return Profile(std::move(y), std::move(z), name_);
}

Profile Profile::shifted(double dy, double dz) const {
  std::vector<double> y = y_, z = z_;
  for (double& v : y) v += dy;
  for (double& v : z) v += dz;
  return Profile(std::move(y), std::move(z), name_);
}

Profile Profile::rotated(double angle) const {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<double> y(y_.size()), z(z_.size());
  for (std::size_t i = 0; i < y_.size(); ++i) {
    y[i] = c * y_[i] - s * z_[i];
    z[i] = s * y_[i] + c * z_[i];
  }
  if (strictly_decreasing(y)) {
    std::reverse(y.begin(), y.end());
    std::reverse(z.begin(), z.end());
  }
  return Profile(std::move(y), std::move(z), name_);  // throws if no longer a height function
}

}  // namespace truckopt
