// Wheel/rail contact geometry as a function of the wheelset's lateral excursion relative
// to the rails (thesis section 2.2.1, SUBROUTINE CONTACT).
//
// The table holds, on a uniform grid of lateral excursion y (positive to the left), the
// rolling radii and contact angles of both wheels and the wheelset roll angle. Contact
// angles are measured in the wheelset frame, positive when the contact normal on the
// rail points toward the track centre (so both are positive on the flanges); the angle of
// the left normal to the track plane is delta_L + phi, of the right delta_R - phi
// (thesis A.18-A.19). It is interpolated by monotone cubic Hermite splines, so radii,
// angles and roll are continuous with continuous slopes in y wherever the data are.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace truckopt {

// Geometry of one wheel's contact at a given excursion.
struct WheelContact {
  double rolling_radius = 0.0;  // m
  double contact_angle = 0.0;   // rad, wheelset frame
};

// Geometry of both contacts, with the roll angle and its derivatives in y.
struct ContactGeometry {
  WheelContact left, right;
  double roll = 0.0;          // phi_W, rad
  double roll_slope = 0.0;    // d phi / dy, rad/m
  double roll_curvature = 0.0;  // d^2 phi / dy^2, rad/m^2
};

// Raw columns of a contact table, as generated or read from a file.
struct ContactTableData {
  std::vector<double> y;            // m, strictly increasing and uniformly spaced
  std::vector<double> r_left, r_right;          // m
  std::vector<double> delta_left, delta_right;  // rad
  std::vector<double> roll;                     // rad
  std::string source;  // where the table came from, for reports

  bool IsValid(std::string* why) const;
};

// A table as bytes and back, for a cache on disk; false for bytes that are not a valid table.
std::string to_bytes(const ContactTableData& d);
bool from_bytes(std::string_view bytes, ContactTableData& d);

class ContactTable {
 public:
  // Contact angle above which a wheel is said to be "on the flange": the contact point
  // has left the tread and lies in the throat (the flange root) or on the flank. 15
  // degrees is five times the 1:20 taper (2.9 degrees) and above the tread slopes of worn
  // hollow treads, while a new wheel's contact jumps from the tread straight to about 20
  // degrees in the throat.
  static constexpr double kDefaultFlangeAngle = 0.2617993877991494;  // 15 deg

  explicit ContactTable(ContactTableData data, double flange_angle = kDefaultFlangeAngle);

  // Geometry at excursion y; returns false (and leaves `out` untouched) outside the table.
  bool evaluate(double y, ContactGeometry& out) const;
  // Both contacts evaluated from one wheel's own effective excursion, as the thesis does
  // with flexible rails (SUBROUTINE WHGEOM): the left wheel at y_left = y_W - y_railL and
  // the right wheel at y_right = y_W - y_railR; the roll is the mean of the two.
  bool evaluate(double y_left, double y_right, ContactGeometry& out) const;

  double y_min() const { return data_.y.front(); }
  double y_max() const { return data_.y.back(); }
  double nominal_rolling_radius() const { return nominal_radius_; }
  double nominal_contact_angle() const { return nominal_angle_; }
  double flange_angle() const { return flange_angle_; }
  // Smallest excursion (toward each side) at which that side's wheel is on the flange;
  // +inf / -inf when it never is within the table.
  double flange_onset_left() const { return flange_onset_left_; }
  double flange_onset_right() const { return flange_onset_right_; }
  bool on_flange(const WheelContact& c) const { return c.contact_angle >= flange_angle_; }

  const ContactTableData& data() const { return data_; }

 private:
  struct Hermite {  // values and monotone slopes on the uniform grid
    std::vector<double> v, m;
  };
  static Hermite make_hermite(const std::vector<double>& v, double h);
  // Index of the cell holding y and the local coordinate t in [0, 1].
  bool locate(double y, int& cell, double& t) const;
  double value(const Hermite& f, int cell, double t) const;
  void value_slope_curvature(const Hermite& f, int cell, double t, double& v, double& dv,
                             double& d2v) const;

  ContactTableData data_;
  double h_ = 0.0;
  Hermite r_left_, r_right_, delta_left_, delta_right_, roll_;
  double nominal_radius_ = 0.0, nominal_angle_ = 0.0;
  double flange_angle_ = kDefaultFlangeAngle;
  double flange_onset_left_ = 0.0, flange_onset_right_ = 0.0;
};

}  // namespace truckopt
