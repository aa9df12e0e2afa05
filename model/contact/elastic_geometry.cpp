#include "contact/elastic_geometry.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace truckopt {
namespace {

// Relative lateral curvature below which a patch is conforming, outside Hertz's theory
// (worn treads on worn rails): it is taken at this floor, a relative radius of 1 m, so the
// normal stiffness stays finite and continuous. A semi-Hertzian method would do better.
constexpr double kMinimumLateralCurvature = 1.0;  // 1/m

// A minimum farther than this above the lowest carries no load: a Hertzian approach is
// below 0.2 mm for any wheel load up to 200 kN on the profiles here.
constexpr double kLoadableGap = 0.5e-3;  // m

// Whether two seeds' Newton iterations met at the same minimum.
bool has_patch_at(const WheelPatches& out, double y_w) {
  for (int k = 0; k < out.count; ++k)
    if (std::abs(out.patch[k].wheel_y - y_w) < 1e-7) return true;
  return false;
}

// Adds a patch, or replaces the highest one when the wheel has its kMaxPatchesPerWheel.
void keep_lowest(WheelPatches& out, const PatchGeometry& p) {
  if (out.count < kMaxPatchesPerWheel) {
    out.patch[out.count++] = p;
    return;
  }
  auto worst = std::max_element(out.patch.begin(), out.patch.end(),
                                [](const PatchGeometry& a, const PatchGeometry& b) { return a.gap < b.gap; });
  if (p.gap < worst->gap) *worst = p;
}

}  // namespace

bool ElasticContactOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = std::string("elastic contact: ") + m;
    return false;
  };
  if (!steel.IsValid()) return fail("Young's modulus must be positive and Poisson's ratio in [0, 0.5)");
  for (double v : {curve_spacing, table_step, table_half_range, scan_step, roll_step, roll_range, gap_window,
                   flange_tip_margin, fade_depth})
    if (!(std::isfinite(v) && v > 0.0)) return fail("spacings, ranges and margins must be positive");
  if (table_half_range / table_step > 1e5) return fail("more than 1e5 table rows on each side");
  return true;
}

void WheelRailSide::build() {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument(why);
  double best = -std::numeric_limits<double>::infinity();
  for (double y = wheel_.y_min(); y <= wheel_.y_max(); y += 0.25 * options_.curve_spacing) {
    const double r = wheel_.at(y).z;
    if (r > best) best = r, flange_tip_ = y;
  }
  const int half = static_cast<int>(std::ceil(options_.table_half_range / options_.table_step));
  const int roll_half = static_cast<int>(std::ceil(options_.roll_range / options_.roll_step));
  shifts_ = 2 * half;
  rolls_ = std::max(2 * roll_half, 1);
  auto roll_at = [&](int k) { return options_.roll_step * (k - roll_half); };
  std::vector<std::vector<PatchGeometry>> minima((2 * half + 1) * (rolls_ + 1));
  for (int k = 0; k <= rolls_; ++k)
    for (int j = 0; j <= 2 * half; ++j)
      minima[k * (2 * half + 1) + j] = scan(options_.table_step * (j - half), roll_at(k));
  std::vector<Row> rows(static_cast<std::size_t>(shifts_) * rolls_);
  std::vector<Seed> seeds;
  for (int k = 0; k < rolls_; ++k)
    for (int j = 0; j < shifts_; ++j) {
      Row& row = rows[static_cast<std::size_t>(k) * shifts_ + j];
      row.offset = static_cast<std::uint32_t>(seeds.size());
      for (int dk = 0; dk < 2; ++dk)
        for (int dj = 0; dj < 2; ++dj)
          for (const PatchGeometry& p : minima[(k + dk) * (2 * half + 1) + j + dj]) {
            const bool known = std::any_of(seeds.begin() + row.offset, seeds.end(), [&](const Seed& s) {
              return std::abs(s.wheel_y - p.wheel_y) < 2.0 * options_.table_step;
            });
            const double shift = options_.table_step * (j + dj - half);
            if (!known && row.count < kMaxSeeds) {
              seeds.push_back({p.wheel_y, p.gap, p.gap_roll, roll_at(k + dk), shift, p.per_shift, p.per_roll});
              ++row.count;
            }
          }
    }
  rows_ = StoredArray<Row>(std::move(rows));
  seeds_ = StoredArray<Seed>(std::move(seeds));
}

bool WheelRailSide::gap_at(double shift, double c, double s, double y_w, GapPoint& out) const {
  const CurvePoint w = wheel_.at(y_w);
  const double y = shift + y_w * c + w.z * s;
  if (!rail_.contains(y)) return false;
  const CurvePoint r = rail_.at(y);
  const double dy = c + w.dz * s;
  out.g = (y_w * s - w.z * c) - r.z;
  out.dg = (s - w.dz * c) - r.dz * dy;
  out.d2g = -w.d2z * c - r.d2z * dy * dy - r.dz * w.d2z * s;
  return true;
}

WheelRailSide::Refined WheelRailSide::refine(double shift, double c, double s, double lo, double hi, double& y_w,
                                             const Paths* paths) const {
  lo = std::max(lo, wheel_.y_min());
  hi = std::min(hi, wheel_.y_max());
  for (int it = 0; it < 12; ++it) {
    GapPoint q;
    if (!gap_at(shift, c, s, y_w, q)) return Refined::none;
    if (!(q.d2g > 0.0)) return Refined::none;  // not a minimum's basin
    const double step = -q.dg / q.d2g;
    y_w += std::clamp(step, -1e-3, 1e-3);
    if (!(y_w > lo && y_w < hi)) return Refined::none;
    // Newton's error after a step of 1e-8 m is of order 1e-16 m times g'''/g'', a few
    // 1e-13 m on curvature radii down to a millimetre.
    if (std::abs(step) < 1e-8) return Refined::minimum;
    // A seed carried millimetres from its minimum (near a minimum's end, where its rates
    // grow without bound) walks back in clamped steps, a third of the searches' Newton
    // steps on the radial curve entry; most such walks join an earlier one.
    if (paths && paths->contain(y_w)) return Refined::followed;
  }
  return Refined::none;
}

double WheelRailSide::barrier(double shift, double c, double s, double y_a, double y_b, double clear) const {
  // Samples from the middle outward, done as soon as one clears `clear`; else Newton on
  // dg/dy_w = 0 from the highest, where the gap is concave: the exact maximum, so that
  // the fade-in weights are continuous in shift and roll.
  constexpr int kSamples = 9;
  double best_y = 0.5 * (y_a + y_b), best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kSamples; ++i) {
    const int k = kSamples / 2 + (i % 2 ? -(i + 1) / 2 : i / 2);  // 4, 3, 5, 2, 6, ...
    const double y = y_a + (y_b - y_a) * (k + 1) / (kSamples + 1);
    GapPoint q;
    if (!gap_at(shift, c, s, y, q) || !(q.g > best)) continue;
    best = q.g, best_y = y;
    if (best >= clear) return std::numeric_limits<double>::infinity();
  }
  double y = best_y;
  for (int it = 0; it < 20; ++it) {
    GapPoint q;
    if (!gap_at(shift, c, s, y, q) || !(q.d2g < 0.0)) break;
    const double step = -q.dg / q.d2g;
    const double next = std::clamp(y + step, y_a, y_b);
    if (!(next > y_a && next < y_b)) break;
    y = next;
    if (std::abs(step) < 1e-9) {
      GapPoint top;
      if (gap_at(shift, c, s, y, top)) return top.g;
      break;
    }
  }
  return best;  // the samples' best where Newton cannot settle (not met on the profiles here)
}

// Multi-Hertz contact takes each minimum of the gap as a patch of its own. On conformal
// worn profiles a minimum can be born, or vanish, inside the overlap it shares with a
// neighbour (the gap between them a few micrometres higher than at either), and its Hertz
// load would jump from zero to kilonewtons, the neighbour's fall by as much (the worn pair
// on 7.5 degrees: 16.9 kN moved 3.3 mm across the tread within 2e-8 m of shift, the
// spin's equation jumped 30 rad/s^2 and the stiff integrator left the solution). A
// semi-Hertzian method would treat the joined overlap as one patch; here each minimum's
// stiffness is weighted by how deep it lies below the barrier S to each neighbour:
//
//   w_i *= smoothstep(d_i / (fade_depth * smoothstep(d_j / fade_depth)))
//
// with d = S - gap for the patches on either side of the barrier (those reachable without
// crossing a higher one; d_j that of the lowest across it). A minimum born at the barrier
// (d_i = 0) enters with weight 0 and its neighbour keeps weight 1 (d_j / 0); apart by more
// than fade_depth, both weigh 1. fade_depth (2 um, model/README.md for why) is a
// regularisation, not a property of steel: the worn-pair results hold from 1 to 50 um.
void WheelRailSide::fade_in(double shift, double c, double s, WheelPatches& P) const {
  if (P.count < 2) return;
  auto smoothstep = [](double x) { return x >= 1.0 ? 1.0 : x <= 0.0 ? 0.0 : x * x * (3.0 - 2.0 * x); };
  auto fade = [&](double d, double scale) { return scale > 0.0 ? smoothstep(d / scale) : 1.0; };
  const double p0 = options_.fade_depth;
  // A barrier fade_depth above both its minima fades nothing (every factor it gives is 1,
  // and it bounds no reachable set that matters): taken as infinite, found by a sample.
  std::array<double, kMaxPatchesPerWheel> top{};
  bool any = false;
  for (int j = 0; j + 1 < P.count; ++j) {
    const PatchGeometry &a = P.patch[j], &b = P.patch[j + 1];
    top[j] = barrier(shift, c, s, a.wheel_y, b.wheel_y, std::max(a.gap, b.gap) + p0);
    any = any || std::isfinite(top[j]);
  }
  if (!any) return;
  std::array<double, kMaxPatchesPerWheel> w{};
  w.fill(1.0);
  for (int j = 0; j + 1 < P.count; ++j) {
    const double S = top[j];
    if (!std::isfinite(S)) continue;
    int first = j, last = j + 1;  // the patches reachable from barrier j on each side
    while (first > 0 && top[first - 1] <= S) --first;
    while (last + 1 < P.count && top[last] <= S) ++last;
    double left = P.patch[j].gap, right = P.patch[j + 1].gap;
    for (int i = first; i <= j; ++i) left = std::min(left, P.patch[i].gap);
    for (int i = j + 1; i <= last; ++i) right = std::min(right, P.patch[i].gap);
    const double left_scale = p0 * smoothstep((S - left) / p0), right_scale = p0 * smoothstep((S - right) / p0);
    for (int i = first; i <= j; ++i) w[i] *= fade(S - P.patch[i].gap, right_scale);
    for (int i = j + 1; i <= last; ++i) w[i] *= fade(S - P.patch[i].gap, left_scale);
  }
  for (int i = 0; i < P.count; ++i) {
    P.patch[i].hertz_stiffness *= w[i];
    P.patch[i].fade = w[i];
  }
}

bool WheelRailSide::describe(double shift, double roll, double c, double s, double y_w, PatchGeometry& p) const {
  if (!wheel_.contains(y_w)) return false;
  const CurvePoint w = wheel_.at(y_w);
  const double y = shift + y_w * c + w.z * s;
  if (!rail_.contains(y)) return false;
  const CurvePoint r = rail_.at(y);
  p.wheel_y = y_w;
  p.rail_y = y;
  p.lateral = y_w * c + w.z * s;
  p.height = y_w * s - w.z * c;
  p.gap = p.height - r.z;
  p.gap_roll = p.lateral - r.dz * (-y_w * s + w.z * c);
  p.rolling_radius = w.z;
  p.angle = std::atan(r.dz);
  p.rail_slope = r.dz;
  p.wheel_angle = p.angle - roll;
  // How the minimum moves: implicit differentiation of dg/dy_w = 0, with
  // dg/dy_w = sin(phi) - R' cos(phi) - z'(y) (cos(phi) + R' sin(phi)).
  const double dy = c + w.dz * s, dy_roll = -y_w * s + w.z * c;  // d y / d y_w, d y / d phi
  const double g_yy = -w.d2z * c - r.d2z * dy * dy - r.dz * w.d2z * s;
  if (g_yy > 0.0) {
    p.per_shift = r.d2z * dy / g_yy;
    p.per_roll = -((c + w.dz * s) - r.d2z * dy_roll * dy - r.dz * (-s + w.dz * c)) / g_yy;
  }
  p.rail_y_per_roll = dy * p.per_roll + dy_roll;
  p.height_per_roll = (s - w.dz * c) * p.per_roll + p.lateral;
  p.radius_per_roll = w.dz * p.per_roll;
  // Principal relative curvatures: along the rolling direction the wheel's normal
  // curvature cos(delta)/R (Meusnier) against the straight rail; across it the convexity of
  // both profiles (the wheel's R'' > 0 in a throat is concave).
  const double rolling = std::cos(p.wheel_angle) / w.z;
  const double ww = 1.0 + w.dz * w.dz, rr = 1.0 + r.dz * r.dz;
  const double wheel_convexity = -w.d2z / (ww * std::sqrt(ww));
  const double rail_convexity = -r.d2z / (rr * std::sqrt(rr));
  const double lateral = std::max(wheel_convexity + rail_convexity, kMinimumLateralCurvature);
  p.hertz = hertz_shape(rolling, lateral, options_.steel);
  p.hertz_stiffness = p.hertz.stiffness_constant();
  p.kalker = kalker_coefficients(p.hertz.rolling_axis / p.hertz.lateral_axis, options_.steel.poisson_ratio);
  return true;
}

bool WheelRailSide::search_near(double shift, double roll, double reach, double& y_w) const {
  constexpr int kSamples = 201;
  const double c = std::cos(roll), s = std::sin(roll);
  const double lo = std::max(y_w - reach, wheel_.y_min()), hi = std::min(y_w + reach, wheel_.y_max());
  const double h = (hi - lo) / (kSamples - 1);
  double g[kSamples];
  for (int i = 0; i < kSamples; ++i) {
    GapPoint q;
    g[i] = gap_at(shift, c, s, lo + h * i, q) ? q.g : std::numeric_limits<double>::infinity();
  }
  int best = -1;
  for (int i = 1; i + 1 < kSamples; ++i)
    if (g[i] <= g[i - 1] && g[i] < g[i + 1] && std::isfinite(g[i - 1]) && std::isfinite(g[i + 1]) &&
        (best < 0 || g[i] < g[best]))
      best = i;
  if (best < 0) return false;
  y_w = lo + h * best;
  return refine(shift, c, s, y_w - h, y_w + h, y_w) == Refined::minimum;
}

std::vector<PatchGeometry> WheelRailSide::scan(double shift, double roll) const {
  const double c = std::cos(roll), s = std::sin(roll);
  const double lo = wheel_.y_min(), hi = wheel_.y_max();
  const int n = std::max(2, static_cast<int>(std::ceil((hi - lo) / options_.scan_step)));
  const double h = (hi - lo) / n;
  std::vector<double> g(n + 1, std::numeric_limits<double>::infinity());
  for (int i = 0; i <= n; ++i) {
    GapPoint q;
    if (gap_at(shift, c, s, lo + h * i, q)) g[i] = q.g;
  }
  std::vector<PatchGeometry> out;
  for (int i = 1; i < n; ++i) {
    if (!(std::isfinite(g[i - 1]) && std::isfinite(g[i + 1]) && g[i] <= g[i - 1] && g[i] < g[i + 1])) continue;
    double y_w = lo + h * i;
    if (refine(shift, c, s, lo + h * (i - 1), lo + h * (i + 1), y_w) != Refined::minimum) continue;
    PatchGeometry p;
    if (describe(shift, roll, c, s, y_w, p)) out.push_back(p);
  }
  return out;
}

PatchSearch WheelRailSide::find(double shift, double roll, WheelPatches& out) const {
  out.count = 0;
  const double u = shift / options_.table_step + 0.5 * shifts_;
  if (!(u >= 0.0 && u < shifts_) || !std::isfinite(roll)) return PatchSearch::off_profile;
  // Rolls beyond the table take its last nodes' seeds (and the local search behind them).
  const double v = std::clamp(roll / options_.roll_step + 0.5 * rolls_, 0.0, rolls_ - 1e-9);
  const Row& row = rows_[static_cast<std::size_t>(v) * shifts_ + static_cast<std::size_t>(u)];
  const Seed* seeds = seeds_.data() + row.offset;
  // The seeds' gaps at this roll, to first order; far-away minima carry no load.
  auto estimate = [&](const Seed& seed) { return seed.gap + seed.gap_roll * (roll - seed.roll); };
  const double c = std::cos(roll), s = std::sin(roll);
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < row.count; ++k) lowest = std::min(lowest, estimate(seeds[k]));
  // Seeds whose Newton iteration failed although they may carry load: searched for below.
  std::array<double, 12> lost{};
  int lost_count = 0;
  const double reach = 4.0 * options_.table_step + 3e-3;  // how far a minimum can have moved
  // Seeds of the four nodes that lie on the path of an earlier seed's Newton iteration
  // lead to the same minimum: not refined again.
  Paths paths;
  for (int k = 0; k < row.count; ++k) {
    const Seed& seed = seeds[k];
    if (estimate(seed) > lowest + options_.gap_window) continue;
    // The seed carried to this shift and roll (at most `reach`: near a minimum's end its
    // rates grow without bound).
    const double moved = std::clamp(seed.per_shift * (shift - seed.shift) + seed.per_roll * (roll - seed.roll),
                                    -reach, reach);
    const double start = seed.wheel_y + moved;
    if (paths.contain(start)) continue;
    double y_w = start;
    const Refined refined = refine(shift, c, s, start - reach, start + reach, y_w, &paths);
    if (refined == Refined::none) {
      // Most often a seed whose minimum does not exist at this roll and shift; kept for
      // the local search if it could be within a penetration of the lowest.
      if (estimate(seed) < lowest + kLoadableGap) lost[lost_count++] = start;
      continue;
    }
    constexpr double kPathMargin = 0.3e-3;  // m
    paths.lo[paths.count] = std::min(start, y_w) - kPathMargin;
    paths.hi[paths.count++] = std::max(start, y_w) + kPathMargin;
    if (refined == Refined::followed || has_patch_at(out, y_w)) continue;
    PatchGeometry p;
    if (describe(shift, roll, c, s, y_w, p)) keep_lowest(out, p);
  }
  // A loadable seed lost (conformal worn contact moves its minimum several millimetres with
  // a few mrad of roll; a minimum can vanish): the lowest minimum near it, if not found yet.
  for (int m = 0; m < lost_count; ++m) {
    double y_w = lost[m];
    if (!search_near(shift, roll, 25e-3, y_w)) continue;
    if (has_patch_at(out, y_w)) continue;
    PatchGeometry p;
    if (describe(shift, roll, c, s, y_w, p)) keep_lowest(out, p);
  }
  std::sort(out.patch.begin(), out.patch.begin() + out.count,
            [](const PatchGeometry& a, const PatchGeometry& b) { return a.wheel_y < b.wheel_y; });
  fade_in(shift, c, s, out);
  return out.count > 0 ? PatchSearch::ok : PatchSearch::off_profile;
}

}  // namespace truckopt

namespace truckopt {

std::string WheelRailSide::to_bytes() const {
  static_assert(std::is_trivially_copyable_v<ElasticContactOptions> && std::is_trivially_copyable_v<Seed>);
  ByteWriter out;
  out.put(options_);
  wheel_.write(out);
  rail_.write(out);
  out.put(rows_);
  out.put(seeds_);
  out.put(shifts_);
  out.put(rolls_);
  out.put(flange_tip_);
  return out.bytes();
}

std::shared_ptr<const WheelRailSide> WheelRailSide::from_bytes(SharedBytes bytes) {
  if (!bytes.keeper) bytes = SharedBytes::copy_of(std::string(bytes.view));  // nothing keeps them: a copy does
  std::shared_ptr<WheelRailSide> side(new WheelRailSide);
  ByteReader in(bytes.view);
  const bool read = in.get(side->options_) && side->wheel_.read(in) && side->rail_.read(in) &&
                    in.get_in_place(side->rows_) && in.get_in_place(side->seeds_) && in.get(side->shifts_) &&
                    in.get(side->rolls_) && in.get(side->flange_tip_);
  if (!read || !in.done() || side->shifts_ < 1 || side->rolls_ < 1 ||
      side->rows_.size() != static_cast<std::size_t>(side->shifts_) * static_cast<std::size_t>(side->rolls_))
    return nullptr;
  for (const Row& row : side->rows_)  // every row's seeds inside the table
    if (row.count < 0 || row.count > kMaxSeeds || row.offset + static_cast<std::size_t>(row.count) > side->seeds_.size())
      return nullptr;
  side->stored_ = std::move(bytes.keeper);
  return side;
}

}  // namespace truckopt
