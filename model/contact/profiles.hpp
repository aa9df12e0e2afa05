// The analytic profiles of a new North American freight wheel (1:20 taper) and a new rail
// head, as exact curves for the rigid-contact solver (rigid_contact.hpp): height(y),
// slope(y) and curvature(y) in closed form, so the contact geometry they give is exact.
//
// Both are given for the LEFT side; the right side is their mirror image. The wheel is
// its rolling radius R against the lateral position y_w on the wheelset (from the
// wheelset centre, positive left); the rail the height z of its surface above the top of
// rail against the lateral position y in the track frame (from the track centre, positive
// left). Dimensions and their sources: design/catalog/baseline.yaml, model/README.md.
#pragma once

namespace truckopt {

// A 1:20 cone, a circular throat tangent to it and to a straight flange flank, and a flat
// flange top.
struct NewWheelShape {
  double tape_line_radius = 0.4572;     // r0, m (36 in wheel)
  double tape_line_position = 0.742;    // y_w of the tape line, m
  double taper = 0.05;                  // tread slope, 1:20
  double flange_angle = 1.3089969;      // flank angle to the axle, rad (75 deg)
  double flange_height = 0.0254;        // flank top above the tape-line radius, m
  double throat_radius = 0.01905;       // m (3/4 in)
  double flank_position = 0.0299;       // u where the flank line crosses r0, m (inboard
                                        // distance from the tape line)
  double field_width = 0.09;            // tread extends this far outboard of the tape line
};

// A crown arc blended into a gauge-corner arc that ends, vertical, at the gauge face; the
// field side mirrors the gauge side about the rail centreline.
struct NewRailShape {
  double gauge_face_position = 0.71755;  // y of the gauge face (half the track gauge), m
  double head_width = 0.07461;           // m (2 15/16 in)
  double crown_radius = 0.254;           // m (10 in)
  double corner_radius = 0.0127;         // m (1/2 in)
};

class NewWheelProfile {
 public:
  explicit NewWheelProfile(const NewWheelShape& s);
  double height(double y_w) const;     // rolling radius R, m
  double slope(double y_w) const;      // dR/dy_w
  double curvature(double y_w) const;  // d2R/dy_w2
  double y_min() const { return y_lo_; }
  double y_max() const { return y_hi_; }
  const NewWheelShape& shape() const { return s_; }

 private:
  // In u = tape_line_position - y_w (inboard distance from the tape line): cone
  // R = r0 + taper u up to u1, throat arc (centre cu, cr) to u2, flank to the top at u3.
  NewWheelShape s_;
  double tan_flank_, cu_, cr_, u1_, u2_, u3_, y_lo_, y_hi_;
};

class NewRailProfile {
 public:
  explicit NewRailProfile(const NewRailShape& s);
  double height(double y) const;
  double slope(double y) const;
  double curvature(double y) const;
  double y_min() const { return s_.gauge_face_position; }
  double y_max() const { return s_.gauge_face_position + s_.head_width; }

 private:
  NewRailShape s_;
  double centre_, corner_z_, tangent_;  // rail centreline, corner-arc centre height, and
                                        // distance from the centreline of the tangent point
};

// Position of a wheel's flank (horizontal distance inboard of the tape line at which the
// flank line reaches the tape-line radius) that leaves `clearance` between the flank and
// the gauge face at `gauge_depth` below the top of rail when the wheelset is centred and
// its tape line stands on the top of rail.
double flank_position_for_clearance(const NewWheelShape& wheel, const NewRailShape& rail,
                                    double clearance, double gauge_depth);

}  // namespace truckopt
