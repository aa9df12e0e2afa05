#include "contact/profiles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace truckopt {

NewWheelProfile::NewWheelProfile(const NewWheelShape& s) : s_(s) {
  if (!(s.taper > 0 && s.flange_angle > std::atan(s.taper) && s.flange_angle < 1.55 &&
        s.throat_radius > 0 && s.flange_height > 0))
    throw std::invalid_argument("new wheel: implausible dimensions");
  tan_flank_ = std::tan(s.flange_angle);
  // Fillet of the cone R = r0 + k1 u and the flank R = a2 + k2 u by a circle of radius rt
  // on their R > side (the throat is concave toward the rail): its centre lies rt above
  // both lines.
  const double r0 = s.tape_line_radius, k1 = s.taper, k2 = tan_flank_, rt = s.throat_radius;
  const double a2 = r0 - k2 * s.flank_position;
  const double n1 = std::sqrt(1 + k1 * k1), n2 = std::sqrt(1 + k2 * k2);
  cu_ = (r0 - a2 + rt * (n1 - n2)) / (k2 - k1);
  cr_ = r0 + k1 * cu_ + rt * n1;
  u1_ = cu_ + rt * k1 / n1;  // feet of the perpendiculars from the centre
  u2_ = cu_ + rt * k2 / n2;
  u3_ = s.flank_position + s.flange_height / k2;
  if (!(u1_ > -s.field_width && u2_ < u3_))
    throw std::invalid_argument("new wheel: throat radius too large for the flange");
  y_lo_ = s.tape_line_position - (u3_ + 0.005);
  y_hi_ = s.tape_line_position + s.field_width;
}

double NewWheelProfile::height(double y_w) const {
  const double u = s_.tape_line_position - y_w, rt = s_.throat_radius;
  if (u <= u1_) return s_.tape_line_radius + s_.taper * u;
  if (u <= u2_) return cr_ - std::sqrt(std::max(0.0, rt * rt - (u - cu_) * (u - cu_)));
  if (u <= u3_) return s_.tape_line_radius + tan_flank_ * (u - s_.flank_position);
  return s_.tape_line_radius + s_.flange_height;
}

double NewWheelProfile::slope(double y_w) const {  // dR/dy_w = -dR/du
  const double u = s_.tape_line_position - y_w, rt = s_.throat_radius;
  if (u <= u1_) return -s_.taper;
  if (u <= u2_) return -(u - cu_) / std::sqrt(std::max(1e-300, rt * rt - (u - cu_) * (u - cu_)));
  if (u <= u3_) return -tan_flank_;
  return 0.0;
}

double NewWheelProfile::curvature(double y_w) const {  // d2R/dy_w2 = d2R/du2
  const double u = s_.tape_line_position - y_w, rt = s_.throat_radius;
  if (u <= u1_ || u > u2_) return 0.0;
  const double q = std::max(1e-300, rt * rt - (u - cu_) * (u - cu_));
  return rt * rt / (q * std::sqrt(q));
}

NewRailProfile::NewRailProfile(const NewRailShape& s) : s_(s) {
  const double half = 0.5 * s.head_width, Rc = s.crown_radius, Rg = s.corner_radius;
  if (!(Rg > 0 && Rg < half && Rg < Rc)) throw std::invalid_argument("new rail: corner radius");
  centre_ = s.gauge_face_position + half;
  // Corner centre Rg from the face, internally tangent to the crown (centre (yc, -Rc));
  // the tangent point lies on the line of the two centres.
  corner_z_ = -Rc + std::sqrt((Rc - Rg) * (Rc - Rg) - (half - Rg) * (half - Rg));
  tangent_ = (half - Rg) * Rc / (Rc - Rg);
}

// e = distance from the rail centreline (the field side mirrors the gauge side).
double NewRailProfile::height(double y) const {
  const double e = std::abs(y - centre_), Rc = s_.crown_radius, Rg = s_.corner_radius;
  if (e <= tangent_) return -Rc + std::sqrt(Rc * Rc - e * e);
  const double du = 0.5 * s_.head_width - Rg - e;  // from the corner centre
  return corner_z_ + std::sqrt(std::max(0.0, Rg * Rg - du * du));
}

double NewRailProfile::slope(double y) const {
  const double d = y - centre_, e = std::abs(d), sign = d < 0 ? -1.0 : 1.0;
  const double Rc = s_.crown_radius, Rg = s_.corner_radius;
  double de;  // dz/de
  if (e <= tangent_) {
    de = -e / std::sqrt(Rc * Rc - e * e);
  } else {
    const double du = 0.5 * s_.head_width - Rg - e;
    de = du / std::sqrt(std::max(1e-300, Rg * Rg - du * du));
  }
  return sign * de;
}

double NewRailProfile::curvature(double y) const {
  const double e = std::abs(y - centre_), Rc = s_.crown_radius, Rg = s_.corner_radius;
  if (e <= tangent_) {
    const double q = Rc * Rc - e * e;
    return -Rc * Rc / (q * std::sqrt(q));
  }
  const double du = 0.5 * s_.head_width - Rg - e;
  const double q = std::max(1e-300, Rg * Rg - du * du);
  return -Rg * Rg / (q * std::sqrt(q));
}

double flank_position_for_clearance(const NewWheelShape& wheel, const NewRailShape& rail,
                                    double clearance, double gauge_depth) {
  // Flank point at radius r0 + gauge_depth must stand at y = gauge face - clearance.
  const double y_flank = rail.gauge_face_position - clearance;
  const double u_at_depth = wheel.tape_line_position - y_flank;
  return u_at_depth - gauge_depth / std::tan(wheel.flange_angle);
}

}  // namespace truckopt
