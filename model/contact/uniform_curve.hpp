// A profile curve resampled on a uniform grid for the elastic contact search: the height,
// slope and curvature of any curve type (the analytic shapes of profiles.hpp, the splines
// of profile.hpp) at nodes h apart, joined by quintic Hermite polynomials. The result is
// twice continuously differentiable, its slope and curvature are the exact derivatives of
// its height, and a point costs one index computation instead of a search.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "contact/byte_stream.hpp"

namespace truckopt {

struct CurvePoint {
  double z, dz, d2z;
};

class UniformCurve {
 public:
  static constexpr double kMaxSlope = 19.08;  // tan(87 deg)
  UniformCurve() = default;
  template <class Curve>
  UniformCurve(const Curve& c, double spacing) : y0_(c.y_min()) {
    const double width = c.y_max() - c.y_min();
    const int cells = std::max(2, static_cast<int>(std::ceil(width / spacing)));
    h_ = width / cells;
    inv_h_ = 1.0 / h_;
    std::vector<CurvePoint> nodes(cells + 1);
    for (int i = 0; i <= cells; ++i) {
      const double y = std::min(y0_ + h_ * i, c.y_max());
      nodes[i] = {c.height(y), c.slope(y), c.curvature(y)};
      // A face steeper than 87 degrees (a rail's gauge face where its data end) is no
      // height function: its slope, held, would throw the polynomials centimetres off.
      if (std::abs(nodes[i].dz) > kMaxSlope) nodes[i] = {nodes[i].z, std::copysign(kMaxSlope, nodes[i].dz), 0.0};
    }
    cells_.resize(cells);
    for (int i = 0; i < cells; ++i) cells_[i] = hermite(nodes[i], nodes[i + 1], h_);
  }

  // Its cells as bytes and back (for a cache on disk); read() false on short or bad data.
  void write(ByteWriter& out) const {
    out.put(y0_);
    out.put(h_);
    out.put(cells_);
  }
  bool read(ByteReader& in) {
    if (!in.get(y0_) || !in.get(h_) || !in.get(cells_) || !(h_ > 0.0) || cells_.empty()) return false;
    inv_h_ = 1.0 / h_;
    return true;
  }

  double y_min() const { return y0_; }
  double y_max() const { return y0_ + h_ * static_cast<double>(cells_.size()); }
  bool contains(double y) const { return y >= y_min() && y <= y_max(); }  // false for NaN

  // Height and its two derivatives at y in [y_min, y_max] (clamped to it).
  CurvePoint at(double y) const {
    const double cells = static_cast<double>(cells_.size());
    const double u = std::clamp((y - y0_) / h_, 0.0, cells);
    const int i = std::min(static_cast<int>(u), static_cast<int>(cells_.size()) - 1);
    const double t = u - i;
    const Cell& c = cells_[i];
    CurvePoint p;
    p.z = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
    p.dz = (c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])))) * inv_h_;
    p.d2z = (2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]))) * inv_h_ * inv_h_;
    return p;
  }

 private:
  // The quintic of each cell in t = (y - y_i) / h, its coefficients of t^0 ... t^5 from the
  // Hermite data (value, h slope, h^2 curvature) at both ends: one Horner pass a point.
  using Cell = std::array<double, 6>;
  static Cell hermite(const CurvePoint& a, const CurvePoint& b, double h) {
    const double d = b.z - a.z, v0 = h * a.dz, v1 = h * b.dz, w0 = h * h * a.d2z, w1 = h * h * b.d2z;
    return {a.z,
            v0,
            0.5 * w0,
            10.0 * d - 6.0 * v0 - 4.0 * v1 - 1.5 * w0 + 0.5 * w1,
            -15.0 * d + 8.0 * v0 + 7.0 * v1 + 1.5 * w0 - w1,
            6.0 * d - 3.0 * v0 - 3.0 * v1 - 0.5 * w0 + 0.5 * w1};
  }
  double y0_ = 0.0, h_ = 1.0, inv_h_ = 1.0;
  std::vector<Cell> cells_;
};

}  // namespace truckopt
