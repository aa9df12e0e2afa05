#include "track.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace truckopt {

bool TrackLayout::IsValid(std::string* why) const {
  auto fail = [&](const char* msg) {
    if (why) *why = msg;
    return false;
  };
  if (!(tangent_length >= 0.0)) return fail("tangent_length must be >= 0");
  if (!(spiral_length >= 0.0)) return fail("spiral_length must be >= 0");
  if (!(curve_length >= 0.0)) return fail("curve_length must be >= 0");
  if (!std::isfinite(curvature)) return fail("curvature must be finite");
  if (!(std::abs(superelevation) < 0.2)) return fail("superelevation must be below 0.2 rad");
  return true;
}

namespace {

template <std::size_t N>
double horner(const std::array<double, N>& c, double u) {
  double v = 0.0;
  for (std::size_t k = N; k-- > 0;) v = v * u + c[k];
  return v;
}

}  // namespace

Track::Track(TrackLayout layout) : layout_(layout) {
  std::string why;
  if (!layout_.IsValid(&why)) throw std::invalid_argument("track: " + why);
  const double ls = layout_.spiral_length;
  const double s0 = layout_.tangent_length;
  const double s1 = s0 + ls;
  const double s2 = s1 + layout_.curve_length;
  // Fairing pieces as (start, c0, c1, c2) in the local variable u = s - start.
  std::vector<std::pair<double, std::array<double, 3>>> raw;
  raw.push_back({-1e300, {0.0, 0.0, 0.0}});
  if (ls > 0.0) {
    const double a = 2.0 / (ls * ls);
    raw.push_back({s0, {0.0, 0.0, a}});
    raw.push_back({s0 + 0.5 * ls, {0.5, 2.0 / ls, -a}});
  }
  raw.push_back({s1, {1.0, 0.0, 0.0}});
  if (ls > 0.0) {
    const double a = 2.0 / (ls * ls);
    raw.push_back({s2, {1.0, 0.0, -a}});
    raw.push_back({s2 + 0.5 * ls, {0.5, -2.0 / ls, a}});
  }
  raw.push_back({s2 + ls, {0.0, 0.0, 0.0}});

  // Integrate piece by piece; F1 and F2 are zero on the first tangent (s <= s0), which
  // is where the heading and lateral drift are referenced.
  double F1 = 0.0, F2 = 0.0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    Piece p;
    p.start = raw[i].first;
    p.f = raw[i].second;
    p.f1 = {F1, p.f[0], p.f[1] / 2.0, p.f[2] / 3.0};
    p.f2 = {F2, p.f1[0], p.f1[1] / 2.0, p.f1[2] / 3.0, p.f1[3] / 4.0};
    if (i == 0) {  // the initial tangent: f = F1 = F2 = 0 up to the first piece
      p.f1 = {0, 0, 0, 0};
      p.f2 = {0, 0, 0, 0, 0};
    }
    pieces_.push_back(p);
    if (i + 1 < raw.size()) {
      const double len = (i == 0) ? 0.0 : raw[i + 1].first - p.start;
      if (i > 0) {
        F1 = horner(p.f1, len);
        F2 = horner(p.f2, len);
      }
    }
  }
}

const Track::Piece& Track::piece_at(double s) const {
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                             [](double v, const Piece& p) { return v < p.start; });
  return *(it - 1);
}

TrackPoint Track::at(double s) const {
  const Piece& p = piece_at(s);
  const double u = (&p == &pieces_.front()) ? 0.0 : s - p.start;
  const double f = horner(p.f, u);
  const double df = p.f[1] + 2.0 * p.f[2] * u;
  const double d2f = 2.0 * p.f[2];
  const double rho = layout_.curvature;
  const double phi = layout_.superelevation;
  TrackPoint tp;
  tp.curvature = rho * f;
  tp.curvature_slope = rho * df;
  tp.superelevation = phi * f;
  tp.superelevation_slope = phi * df;
  tp.superelevation_curvature = phi * d2f;
  tp.heading = -rho * horner(p.f1, u);
  tp.heading_integral = -rho * horner(p.f2, u);
  return tp;
}

std::vector<double> Track::section_boundaries() const {
  std::vector<double> b;
  for (std::size_t i = 1; i < pieces_.size(); ++i) b.push_back(pieces_[i].start);
  return b;
}

RelativeCentreline relative_centreline(const TrackPoint& a, const TrackPoint& b, double ahead,
                                       double speed) {
  RelativeCentreline r;
  r.heading = a.heading - b.heading;
  r.heading_rate = -speed * (a.curvature - b.curvature);
  r.offset = a.heading_integral - b.heading_integral - b.heading * ahead;
  r.offset_rate = speed * (a.heading - b.heading + b.curvature * ahead);
  return r;
}

namespace {
constexpr double kFoot = 0.3048;  // m, exact
}  // namespace

double curvature_from_degree_of_curve(double degree_of_curve) {
  return std::sin(0.5 * degree_of_curve) / (50.0 * kFoot);
}

double degree_of_curve_from_curvature(double curvature) {
  return 2.0 * std::asin(std::min(1.0, 50.0 * kFoot * curvature));
}

double equilibrium_cant(double speed, double curvature) { return speed * speed * curvature / kGravity; }

double cant_deficiency(double speed, double curvature, double superelevation) {
  return equilibrium_cant(speed, curvature) - superelevation;
}

double balancing_speed(double curvature, double cant) {
  return curvature > 0 && cant > 0 ? std::sqrt(kGravity * cant / curvature) : 0.0;
}

double carbody_start_position(double half_truck_spacing) { return -half_truck_spacing; }

}  // namespace truckopt
