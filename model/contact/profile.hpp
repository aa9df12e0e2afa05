// A measured or designed wheel or rail profile: the planar cross-section curve as a height
// function z(y), interpolated by a natural cubic spline (C2, zero second derivative at the
// two end points) through the given points.
//
// Frame and units: SI metres; y lateral, z positive UP; y strictly increasing. Which side
// of y is the flange or the gauge face is the caller's business (design/input/profile_io.hpp
// says what the readers give).
//
// Outside [y_min, y_max] the profile continues as the straight line tangent at the end
// point (height and slope from the end point, curvature 0). With a natural spline this
// extension is still C2, so a contact search that steps a little past the data sees no
// kink; it is not data, and a caller that must stay on the data checks y_min()/y_max().
//
// Immutable after construction; all queries are const, allocation-free and thread-safe.
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace truckopt {

// The points cannot make a profile. point() is the 1-based index of the offending point,
// or 0 when the problem is not one point's (too few points, size mismatch).
class ProfileError : public std::invalid_argument {
 public:
  ProfileError(const std::string& what, std::size_t point)
      : std::invalid_argument(what), point_(point) {}
  std::size_t point() const { return point_; }

 private:
  std::size_t point_;
};

class Profile {
 public:
  static constexpr std::size_t kMinPoints = 4;

  // Throws ProfileError: fewer than kMinPoints points, y and z of different sizes, a
  // non-finite coordinate, y not strictly increasing (the first offending point), or a
  // spline that overflows.
  Profile(std::vector<double> y, std::vector<double> z, std::string name);

  // Builds a profile from an analytic shape f(y), m -> m, sampled from y0 to y1 (both
  // included) at a spacing no larger than `spacing`.
  static Profile sample(const std::function<double(double)>& f, double y0, double y1,
                        double spacing, std::string name);

  double height(double y) const;     // z(y), m
  double slope(double y) const;      // dz/dy
  double curvature(double y) const;  // d2z/dy2, 1/m (0 outside the data)

  double y_min() const { return y_.front(); }
  double y_max() const { return y_.back(); }
  const std::string& name() const { return name_; }
  const std::vector<double>& y() const { return y_; }  // the points, as given
  const std::vector<double>& z() const { return z_; }

  // New profiles from transformed points (the spline is rebuilt from the points).
  Profile mirrored() const;                        // y -> -y (order reversed)
  Profile shifted(double dy, double dz) const;     // y + dy, z + dz
  // Points rotated by `angle` (rad) counter-clockwise in the (y, z) plane about the
  // origin. If the rotated y all decrease (|angle| near pi) the order is reversed; if they
  // neither all increase nor all decrease, throws ProfileError (no longer a height function).
  Profile rotated(double angle) const;

 private:
  // Index i of the segment [y_i, y_{i+1}] holding y (clamped to the first/last segment).
  std::size_t segment(double y) const;

  std::vector<double> y_, z_;
  std::vector<double> m_;  // second derivatives z'' at the points (m_[0] = m_[n-1] = 0)
  std::string name_;
};

}  // namespace truckopt
