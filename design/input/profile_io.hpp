// Wheel and rail profile files -> truckopt::Profile (model/contact/profile.hpp).
//
// Every reader returns the profile in truckopt's frame: SI metres, z positive UP, points
// ordered by increasing y. A file whose points (after the format's own processing) run
// with decreasing y is reversed; one whose y goes back and forth is rejected, naming the
// line of the first point (in file order) that breaks the order.
//
// Bad input throws ProfileFormatError "FILE:LINE: what was expected" (LINE is 1-based; a
// file that cannot be opened gives "FILE: cannot open").
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "contact/profile.hpp"

namespace truckopt {

class ProfileFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ProfileFile {
  Profile profile;
  enum class Kind { wheel, rail, unknown } kind;
  std::string comment;             // the file's own description ('comment =' or '#' lines)
  std::size_t dropped_points = 0;  // removed by SimpackReadOptions::drop_receding_points
};

struct SimpackReadOptions {
  // Off by default: a profile with vertical or undercut sides is then an error.
  // On: keep only the part of the curve a mating body can touch from the contact side, as
  // CONTACT's filter_receding_order (eve70a/CONTACT, src/m_profile.f90) does: walk outwards
  // from the top of the rail (highest point) or the flange tip of the wheel (lowest point)
  // and drop every point whose y does not move further outwards than all points before it
  // (vertical walls keep their end nearest the anchor, undercuts are cut at the widest
  // point). Needs the kind (header 'type' or the .prw/.prr extension).
  bool drop_receding_points = false;
};

// SIMPACK spline point file (.prw wheel, .prr rail). Applies the file's processing keys in
// SIMPACK's order (numbered in the files' own comments, and so implemented in CONTACT's
// read_simpack_profile, src/m_profile.f90, and matlab/read_simpack.m):
//   1 point.dist.min  drop a point closer than this to the last point kept (0 = off)
//   2 shift.y, shift.z  added to the points (file length unit)
//   3 rotate  about the profile origin, (y,z) -> (c y - s z, s y + c z) in the file's
//             z-down frame, angle = rotate / units.ang.f rad
//   4 bound.y.min/max delete points with y outside; bound.z.min/max clip z into the range
//     (each pair applies only when min < max)
//   5 mirror.y: y -> -y;  mirror.z: z -> -z
//   6 inversion: reverse the order of the points
//   7 units.len.f: file lengths are metres * units.len.f (1000: mm); divide by it
// then converts SIMPACK's z-down to truckopt's z-up (z -> -z). Required keys: header
// 'type' (or the extension), units.len.f; approx.smooth must be 0 (interpolating spline).
ProfileFile read_simpack_profile(const std::string& path);
ProfileFile read_simpack_profile(const std::string& path, const SimpackReadOptions& options);

// Plain CSV: optional '#' comment lines, a header line 'y_m,z_m' or 'y_mm,z_mm' (each
// column's unit from its suffix), then lines of two numbers "y,z" with z UP. Kind unknown.
ProfileFile read_csv_profile(const std::string& path);

}  // namespace truckopt
