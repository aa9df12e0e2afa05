// Track geometry: tangent, transition spiral, constant-radius curve, exit spiral, tangent.
//
// Along each spiral the curvature and the superelevation follow the same quadratic
// fairing f(s) (thesis Fig. 2.16, SUBROUTINE CURVE): f rises as 2u^2/Ls^2 over the first
// half of the spiral and as 1 - 2(Ls-u)^2/Ls^2 over the second, so that f, f' are
// continuous and f'' is piecewise constant. The exit spiral mirrors the entry.
// Curvature is positive for a curve to the right (the thesis's convention).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace truckopt {

inline constexpr double kGravity = 9.80665;  // m/s^2, standard gravity

struct TrackLayout {
  double tangent_length = 0.0;  // m, from s = 0 to the start of the entry spiral
  double spiral_length = 0.0;   // m, each of entry and exit spirals; 0 means a step change
  double curve_length = 0.0;    // m, constant-radius body of the curve
  double curvature = 0.0;       // 1/m, of the body of the curve (positive: curving right)
  double superelevation = 0.0;  // rad, of the body of the curve (outer = left rail raised)

  bool IsValid(std::string* why) const;
};

// Geometry seen at one position s along the track centreline.
struct TrackPoint {
  double curvature = 0.0;                 // rho, 1/m
  double curvature_slope = 0.0;           // d rho/ds, 1/m^2
  double superelevation = 0.0;            // phi_SE, rad
  double superelevation_slope = 0.0;      // d phi_SE/ds, rad/m
  double superelevation_curvature = 0.0;  // d^2 phi_SE/ds^2, rad/m^2
  double heading = 0.0;                   // H(s) = -int rho ds, rad (0 on the first tangent)
  double heading_integral = 0.0;          // int H ds, m (lateral drift of the centreline)
};

class Track {
 public:
  explicit Track(TrackLayout layout);

  TrackPoint at(double s) const;
  const TrackLayout& layout() const { return layout_; }

  // Positions where the geometry changes piece (entry spiral start, mid, end, ...).
  std::vector<double> section_boundaries() const;

 private:
  // One polynomial piece of the fairing f(s) = sum c_k (s - start)^k, with the two
  // running integrals F1 = int f ds and F2 = int F1 ds.
  struct Piece {
    double start;
    std::array<double, 3> f;   // degree 2
    std::array<double, 4> f1;  // degree 3
    std::array<double, 5> f2;  // degree 4
  };
  const Piece& piece_at(double s) const;

  TrackLayout layout_;
  std::vector<Piece> pieces_;
};

// How the centreline at point a (distance `ahead` = s_a - s_b in front of point b) lies in
// the frame tangent to the centreline at b. Used to express one body's coordinates in a
// neighbour's frame (wheelset in truck, truck in carbody). Rates are for both points
// moving forward at `speed`.
struct RelativeCentreline {
  double heading;       // H(s_a) - H(s_b), rad
  double heading_rate;  // rad/s
  double offset;        // lateral position of a in b's tangent frame, m (the versine)
  double offset_rate;   // m/s
};
RelativeCentreline relative_centreline(const TrackPoint& a, const TrackPoint& b, double ahead,
                                       double speed);

// How a curve and a speed are specified (thesis section 2.4). The degree of curve D is the
// angle a 100 ft chord subtends (SUBROUTINE INITIAL): curvature 1/R = sin(D/2) / 50 ft.
double curvature_from_degree_of_curve(double degree_of_curve);  // rad -> 1/m
double degree_of_curve_from_curvature(double curvature);        // 1/m -> rad (pi at most)
// The small-angle balance phi_d = V^2 / (g R) - phi_SE (eq. 2.12): V^2 rho / g, the cant
// that balances speed V on curvature rho, rad. The cant deficiency is it minus the
// superelevation; the superelevation for a given cant deficiency is it minus that.
double equilibrium_cant(double speed, double curvature);
double cant_deficiency(double speed, double curvature, double superelevation);
// The speed at which `cant` (superelevation plus the cant deficiency allowed) balances
// curvature rho: sqrt(g cant / rho), m/s; 0 when rho or cant is not positive.
double balancing_speed(double curvature, double cant);
// The carbody centre's s at t = 0 so that the lead truck starts at s = 0
// (SUBROUTINE CURVE: DIS(1) = 0, DIS(2) = -L, DIS(3) = -2L), m.
double carbody_start_position(double half_truck_spacing);

}  // namespace truckopt
