#include "contact/contact_table.hpp"

#include "contact/byte_stream.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace truckopt {

bool ContactTableData::IsValid(std::string* why) const {
  auto fail = [&](const std::string& msg) {
    if (why) *why = msg;
    return false;
  };
  const std::size_t n = y.size();
  if (n < 4) return fail("contact table needs at least 4 rows");
  for (const auto* col : {&r_left, &r_right, &delta_left, &delta_right, &roll})
    if (col->size() != n) return fail("contact table columns differ in length");
  const double h = (y.back() - y.front()) / double(n - 1);
  if (!(h > 0.0) || !std::isfinite(h)) return fail("contact table excursions must increase");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(y[i]) || !(std::abs(y[i] - (y.front() + h * double(i))) <= 1e-6 * h))
      return fail("contact table excursions must be uniformly spaced (row " +
                  std::to_string(i + 1) + ")");
    for (const auto* col : {&r_left, &r_right, &delta_left, &delta_right, &roll})
      if (!std::isfinite((*col)[i]))
        return fail("contact table has a non-finite value in row " + std::to_string(i + 1));
    if (i > 0)  // the interpolant's slopes must be finite too (a step near 1e-300 overflows)
      for (const auto* col : {&r_left, &r_right, &delta_left, &delta_right, &roll})
        if (!std::isfinite(((*col)[i] - (*col)[i - 1]) / h))
          return fail("contact table changes too steeply for its step between rows " +
                      std::to_string(i) + " and " + std::to_string(i + 1));
    if (!(r_left[i] > 0.0 && r_right[i] > 0.0))
      return fail("contact table rolling radius must be positive (row " +
                  std::to_string(i + 1) + ")");
  }
  if (y.front() >= 0.0 || y.back() <= 0.0)
    return fail("contact table must span the centred position y = 0");
  return true;
}

ContactTable::Hermite ContactTable::make_hermite(const std::vector<double>& v, double h) {
  // Fritsch-Carlson monotone slopes: no overshoot at the jumps of two-point contact.
  const std::size_t n = v.size();
  std::vector<double> d(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) d[i] = (v[i + 1] - v[i]) / h;
  Hermite f;
  f.v = v;
  f.m.resize(n);
  f.m[0] = d[0];
  f.m[n - 1] = d[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (d[i - 1] * d[i] <= 0.0) {
      f.m[i] = 0.0;
    } else {  // harmonic mean keeps the interpolant monotone
      f.m[i] = 2.0 * d[i - 1] * d[i] / (d[i - 1] + d[i]);
    }
  }
  return f;
}

ContactTable::ContactTable(ContactTableData data, double flange_angle)
    : data_(std::move(data)), flange_angle_(flange_angle) {
  std::string why;
  if (!data_.IsValid(&why)) throw std::invalid_argument(why);
  const std::size_t n = data_.y.size();
  h_ = (data_.y.back() - data_.y.front()) / double(n - 1);
  r_left_ = make_hermite(data_.r_left, h_);
  r_right_ = make_hermite(data_.r_right, h_);
  delta_left_ = make_hermite(data_.delta_left, h_);
  delta_right_ = make_hermite(data_.delta_right, h_);
  roll_ = make_hermite(data_.roll, h_);

  ContactGeometry g0;
  evaluate(0.0, g0);
  nominal_radius_ = 0.5 * (g0.left.rolling_radius + g0.right.rolling_radius);
  nominal_angle_ = 0.5 * (g0.left.contact_angle + g0.right.contact_angle);

  flange_onset_left_ = std::numeric_limits<double>::infinity();
  flange_onset_right_ = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {  // left flange is reached moving left (y > 0)
    if (data_.y[i] > 0.0 && data_.delta_left[i] >= flange_angle_) {
      flange_onset_left_ = data_.y[i];
      break;
    }
  }
  for (std::size_t i = n; i-- > 0;) {
    if (data_.y[i] < 0.0 && data_.delta_right[i] >= flange_angle_) {
      flange_onset_right_ = data_.y[i];
      break;
    }
  }
}

bool ContactTable::locate(double y, int& cell, double& t) const {
  if (!(y >= data_.y.front() && y <= data_.y.back())) return false;
  const double x = (y - data_.y.front()) / h_;
  cell = std::min(static_cast<int>(x), static_cast<int>(data_.y.size()) - 2);
  t = x - cell;
  return true;
}

double ContactTable::value(const Hermite& f, int i, double t) const {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * f.v[i] + (t3 - 2 * t2 + t) * h_ * f.m[i] +
         (-2 * t3 + 3 * t2) * f.v[i + 1] + (t3 - t2) * h_ * f.m[i + 1];
}

void ContactTable::value_slope_curvature(const Hermite& f, int i, double t, double& v,
                                         double& dv, double& d2v) const {
  const double t2 = t * t;
  v = value(f, i, t);
  dv = ((6 * t2 - 6 * t) * f.v[i] + (3 * t2 - 4 * t + 1) * h_ * f.m[i] +
        (-6 * t2 + 6 * t) * f.v[i + 1] + (3 * t2 - 2 * t) * h_ * f.m[i + 1]) /
       h_;
  d2v = ((12 * t - 6) * f.v[i] + (6 * t - 4) * h_ * f.m[i] + (-12 * t + 6) * f.v[i + 1] +
         (6 * t - 2) * h_ * f.m[i + 1]) /
        (h_ * h_);
}

bool ContactTable::evaluate(double y, ContactGeometry& out) const { return evaluate(y, y, out); }

bool ContactTable::evaluate(double y_left, double y_right, ContactGeometry& out) const {
  int il, ir;
  double tl, tr;
  if (!locate(y_left, il, tl) || !locate(y_right, ir, tr)) return false;
  out.left.rolling_radius = value(r_left_, il, tl);
  out.left.contact_angle = value(delta_left_, il, tl);
  out.right.rolling_radius = value(r_right_, ir, tr);
  out.right.contact_angle = value(delta_right_, ir, tr);
  double pl, dpl, d2pl, pr, dpr, d2pr;
  value_slope_curvature(roll_, il, tl, pl, dpl, d2pl);
  value_slope_curvature(roll_, ir, tr, pr, dpr, d2pr);
  out.roll = 0.5 * (pl + pr);
  out.roll_slope = 0.5 * (dpl + dpr);
  out.roll_curvature = 0.5 * (d2pl + d2pr);
  return true;
}

}  // namespace truckopt

namespace truckopt {

std::string to_bytes(const ContactTableData& d) {
  ByteWriter out;
  for (const std::vector<double>* v : {&d.y, &d.r_left, &d.r_right, &d.delta_left, &d.delta_right, &d.roll}) out.put(*v);
  out.put(d.source);
  return out.bytes();
}

bool from_bytes(std::string_view bytes, ContactTableData& d) {
  ByteReader in(bytes);
  for (std::vector<double>* v : {&d.y, &d.r_left, &d.r_right, &d.delta_left, &d.delta_right, &d.roll})
    if (!in.get(*v)) return false;
  return in.get(d.source) && in.done() && d.IsValid(nullptr);
}

}  // namespace truckopt
