// The geometry of elastic multi-point wheel/rail contact: each wheel against its own
// rail, every local minimum of the wheel-rail gap a candidate contact patch.
//
// One side (the left wheel on the left rail; the right side is the mirror image) is held
// as two curves resampled on uniform grids (uniform_curve.hpp): the wheel's rolling radius
// R(y_w) against the lateral position on the wheelset, and the rail's height z(y) against
// the lateral position in the track frame. For a wheelset whose centre stands at lateral
// position Y relative to the rail's reference (y_W minus the rail's lateral deflection),
// rolled by phi, with its axle at height zero, the vertical gap at wheel point y_w is
//
//   g(y_w) = y_w sin(phi) - R cos(phi) - z(Y + y_w cos(phi) + R sin(phi)),
//
// negative where the bodies overlap; lowering the axle to height zeta adds zeta. Its local
// minima in y_w are the patches. When the case is read, a table of the minima is made on a
// grid of Y (0.1 mm) and roll (5 mrad, +-20 mrad); in the derivative the minima of the four
// nodes around (Y, phi), carried to (Y, phi) at their rates d y_w / dY and d y_w / d phi,
// seed Newton's method on dg/dy_w = 0 at the actual Y and roll, so the patch positions are
// those of the exact profiles (to the resampling) and appear and vanish continuously
// as the gap function's shape changes. Allocation-free after construction.
#pragma once

#include <memory>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "contact/byte_stream.hpp"
#include "contact/hertz.hpp"
#include "contact/kalker_coefficients.hpp"
#include "contact/uniform_curve.hpp"

namespace truckopt {

inline constexpr int kMaxPatchesPerWheel = 3;

// One contact patch, in the frame of the left wheel (for the right wheel: its mirror
// image, so that angles and slopes are positive toward the flange on both sides).
struct PatchGeometry {
  double wheel_y = 0.0;         // y_w of the contact point on the wheel (wheelset frame), m
  double rail_y = 0.0;          // y of the contact point on the rail (rail reference), m
  double gap = 0.0;             // vertical gap with the axle at height zero, m
  double gap_roll = 0.0;        // d gap / d phi at fixed wheel point, m/rad
  double lateral = 0.0;         // contact point's lateral offset from the wheelset centre, m
  double height = 0.0;          // and its height below it (negative), m
  double rolling_radius = 0.0;  // R at the contact, m
  double angle = 0.0;           // of the contact plane to the track plane, rad (the rail's
                                // slope angle there)
  double rail_slope = 0.0;      // tan(angle)
  double wheel_angle = 0.0;     // the same in the wheelset frame (angle - phi), rad
  double per_shift = 0.0;       // d wheel_y / d shift of this minimum, -
  double per_roll = 0.0;        // d wheel_y / d phi, m/rad (how far it moves with the roll)
  // And, following the minimum as the roll changes at this shift: d rail_y / d phi (that
  // of lateral too), d height / d phi, d rolling_radius / d phi, to carry the patch to a
  // nearby roll to first order (elastic_wheelset.cpp, move_to_roll).
  double rail_y_per_roll = 0.0, height_per_roll = 0.0, radius_per_roll = 0.0;
  HertzShape hertz;             // semi-axes and compliance per unit load
  double hertz_stiffness = 0.0; // N = hertz_stiffness * (normal approach)^(3/2), times the
                                // fade-in weight (find only) when a neighbour's overlap
                                // joins its own
  double fade = 1.0;            // that weight
  KalkerCoefficients kalker;    // at the patch's a/b
};

struct WheelPatches {
  int count = 0;
  std::array<PatchGeometry, kMaxPatchesPerWheel> patch{};
};

struct ElasticContactOptions {
  ElasticConstants steel;          // E, nu of wheel and rail
  double curve_spacing = 1e-4;     // m, resampling of the profiles
  double table_step = 1e-4;        // m, rows of the minima (seeds only: Newton finds them)
  double table_half_range = 0.06;  // m, Y from -this to +this; beyond it the wheel has
                                   // left the rail (a physical end of the run)
  double scan_step = 2.5e-4;       // m, sampling of the gap when the table is made
  double roll_step = 5e-3;         // rad, and the table's rolls from -roll_range to
  double roll_range = 2e-2;        // +roll_range (a contact minimum moves with the roll,
                                   // several mm per 10 mrad on flat or worn treads)
  double gap_window = 2e-3;        // m; a minimum more than this above the lowest one
                                   // cannot carry load and is not followed
  double flange_tip_margin = 0.5e-3;  // m; a loaded patch within this (laterally) of the
                                      // flange tip means the flange has climbed
  double fade_depth = 2e-6;        // m; a minimum less deep than this below the barrier to
                                   // a neighbour shares its overlap: its stiffness is faded
                                   // in (elastic_geometry.cpp, fade_in)
  bool IsValid(std::string* why) const;
};

// Why a wheel's geometry could not be found.
enum class PatchSearch { ok, off_profile };

class WheelRailSide {
 public:
  // `wheel`, `rail`: the left wheel R(y_w) and the left rail z(y) (any curve type with
  // height, slope, curvature, y_min, y_max). Throws std::invalid_argument for invalid
  // options.
  template <class Wheel, class Rail>
  WheelRailSide(const Wheel& wheel, const Rail& rail, const ElasticContactOptions& o)
      : options_(o), wheel_(wheel, o.curve_spacing), rail_(rail, o.curve_spacing) {
    build();
  }

  // The patches of the left wheel at shift Y and roll phi (for the right wheel call with
  // -Y_R and -phi): at most kMaxPatchesPerWheel, the lowest first... in order of y_w.
  // off_profile when Y is beyond the table (the wheel has left its rail).
  PatchSearch find(double shift, double roll, WheelPatches& out) const;

  // y_w of the flange tip (the largest rolling radius).
  double flange_tip() const { return flange_tip_; }
  double max_shift() const { return options_.table_half_range; }
  const ElasticContactOptions& options() const { return options_; }
  const UniformCurve& wheel() const { return wheel_; }
  const UniformCurve& rail() const { return rail_; }

  // The built side as bytes and back, for a cache on disk (design/input/geometry_cache):
  // bytes of this build of the program only. nullptr for bytes it cannot read. The table
  // of minima (most of the bytes) is used where it lies in `bytes`, which the side keeps
  // (bytes without a keeper are copied first).
  std::string to_bytes() const;
  static std::shared_ptr<const WheelRailSide> from_bytes(SharedBytes bytes);

  // All local minima of the gap at (shift, roll) with gaps (for reports and tests; allocates).
  std::vector<PatchGeometry> scan(double shift, double roll) const;

 private:
  WheelRailSide() = default;
  // A minimum at a table node, with the rates at which it moves: the query carries it to
  // its own shift and roll to first order (on a crowned rail the tread contact moves some
  // 3.5 mm per 5 mrad of roll, farther than Newton's reach from an untransported seed).
  struct Seed {
    double wheel_y, gap, gap_roll, roll, shift;  // at the table node
    double per_shift, per_roll;                  // d wheel_y / d shift, d wheel_y / d roll
  };
  // A row's seeds: seeds_[offset, offset + count), at most kMaxSeeds (rows hold two or
  // three on the whole, so they are packed: the table is 1 MB, not 6.6).
  struct Row {
    std::uint32_t offset = 0;
    std::int32_t count = 0;
  };
  static constexpr int kMaxSeeds = 12;
  void build();
  // The gap and its first two derivatives in y_w at wheel point y_w (c, s: the roll's
  // cosine and sine); false when the point meets no rail data.
  struct GapPoint {
    double g, dg, d2g;
  };
  bool gap_at(double shift, double c, double s, double y_w, GapPoint& out) const;
  // The spans of wheel points that earlier Newton iterations of one search passed through,
  // from their start to their minimum (and a margin): an iteration that enters one goes on
  // to the same minimum.
  struct Paths {
    std::array<double, kMaxSeeds> lo{}, hi{};
    int count = 0;
    bool contain(double y) const {
      for (int m = 0; m < count; ++m)
        if (y > lo[m] && y < hi[m]) return true;
      return false;
    }
  };
  enum class Refined { minimum, none, followed };
  // Newton on dg/dy_w = 0 from y_w inside [lo, hi]: `none` if no minimum there,
  // `followed` as soon as an iterate enters one of `paths` (y_w is then that iterate).
  Refined refine(double shift, double c, double s, double lo, double hi, double& y_w,
                 const Paths* paths = nullptr) const;
  // The highest gap between two adjacent minima y_a < y_b (the barrier between them), or
  // infinity once a point between them is found at or above `clear`.
  double barrier(double shift, double c, double s, double y_a, double y_b, double clear) const;
  // Multiplies each patch's stiffness by its fade-in weight (see the .cpp).
  void fade_in(double shift, double c, double s, WheelPatches& P) const;
  // Where Newton fails (conformal worn contact moves its minimum several millimetres with
  // a few mrad of roll): the lowest local minimum of the sampled gap within `reach` of y_w.
  bool search_near(double shift, double roll, double reach, double& y_w) const;
  // The patch at a refined minimum y_w (c, s: the roll's cosine and sine); false when its
  // point is off either profile's data.
  bool describe(double shift, double roll, double c, double s, double y_w, PatchGeometry& p) const;

  ElasticContactOptions options_;
  UniformCurve wheel_, rail_;
  // rows_[k * shifts_ + j] holds the minima at shifts j, j + 1 and rolls k, k + 1: built,
  // or where they lie in the bytes read (which stored_ keeps).
  StoredArray<Row> rows_;
  StoredArray<Seed> seeds_;
  std::shared_ptr<const void> stored_;
  int shifts_ = 0, rolls_ = 0;
  double flange_tip_ = 0.0;
};

}  // namespace truckopt
