#include "contact/placement.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "contact/contact_geometry_error.hpp"

namespace truckopt {

bool WheelsetPlacement::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  for (double v : {track_gauge, gauge_depth, rail_cant, back_to_back, tape_circle_distance,
                   nominal_rolling_radius})
    if (!std::isfinite(v)) return fail("every dimension must be a finite number");
  if (!(track_gauge > 0 && back_to_back > 0 && back_to_back < track_gauge))
    return fail("need 0 < back_to_back < track_gauge");
  if (!(gauge_depth >= 0 && tape_circle_distance > 0 && nominal_rolling_radius > 0))
    return fail("gauge_depth, tape_circle_distance and nominal_rolling_radius must be positive");
  if (!(std::abs(rail_cant) < 0.2)) return fail("rail_cant must be below 0.2 rad");
  return true;
}

WheelsetPlacement WheelsetPlacement::north_american_freight() {
  constexpr double in = 0.0254;
  return {56.5 * in, 0.625 * in, std::atan(1.0 / 40.0), 53.0 * in, 2.75 * in, 18.0 * in};
}

WheelsetPlacement WheelsetPlacement::manchester_benchmark() {
  return {1.435, 0.014, std::atan(1.0 / 40.0), 1.360, 0.070, 0.460};
}

namespace {

Profile from_points(std::vector<double> y, std::vector<double> z, const std::string& name) {
  if (y.size() > 1 && y.front() > y.back()) {
    std::reverse(y.begin(), y.end());
    std::reverse(z.begin(), z.end());
  }
  return Profile(std::move(y), std::move(z), name);
}

// The stretch of points [lo, hi] around index `at` along which y runs one way (strictly)
// and z stays above `floor`.
void monotone_stretch(const std::vector<double>& y, const std::vector<double>& z,
                      std::size_t at, double floor, std::size_t& lo, std::size_t& hi) {
  const auto dir = [&](std::size_t a, std::size_t b) { return y[b] > y[a] ? 1 : y[b] < y[a] ? -1 : 0; };
  const int sense = at + 1 < y.size() ? dir(at, at + 1) : dir(at - 1, at);
  lo = hi = at;
  while (lo > 0 && dir(lo - 1, lo) == sense && z[lo - 1] > floor) --lo;
  while (hi + 1 < y.size() && dir(hi, hi + 1) == sense && z[hi + 1] > floor) ++hi;
}

}  // namespace

Profile place_wheel(const ProfilePoints& wheel, const WheelsetPlacement& p,
                    std::optional<double> flange_back_y) {
  std::string why;
  if (!p.IsValid(&why)) throw ContactGeometryError("placement: " + why);
  if (wheel.y.size() < Profile::kMinPoints || wheel.y.size() != wheel.z.size())
    throw ContactGeometryError(wheel.name + ": too few points");
  // Lowest point = flange tip; the tread and flange are the monotone stretch through it.
  const std::size_t tip = std::min_element(wheel.z.begin(), wheel.z.end()) - wheel.z.begin();
  std::size_t lo, hi;
  monotone_stretch(wheel.y, wheel.z, tip, -1e300, lo, hi);
  std::vector<double> y(wheel.y.begin() + lo, wheel.y.begin() + hi + 1);
  std::vector<double> z(wheel.z.begin() + lo, wheel.z.begin() + hi + 1);
  const Profile raw = from_points(y, z, wheel.name);
  const std::size_t t = std::min_element(raw.z().begin(), raw.z().end()) - raw.z().begin();
  const std::vector<double>& ry = raw.y();
  // The flange is the end of the profile nearer its lowest point.
  const bool flange_low = (ry[t] - ry.front()) < (ry.back() - ry[t]);
  const double back = flange_back_y ? *flange_back_y : flange_low ? ry.front() : ry.back();
  const double toward_tread = flange_low ? 1.0 : -1.0;
  const double tape = back + toward_tread * p.tape_circle_distance;
  if (tape < ry.front() || tape > ry.back())
    throw ContactGeometryError(wheel.name + ": the tape circle lies outside the profile");
  const double z_tape = raw.height(tape);
  std::vector<double> yw, R;
  for (std::size_t i = 0; i < ry.size(); ++i) {
    const bool past_tip = flange_low ? i < t : i > t;
    if (past_tip) continue;  // the flange's back face
    yw.push_back(0.5 * p.back_to_back + toward_tread * (ry[i] - back));
    R.push_back(p.nominal_rolling_radius + z_tape - raw.z()[i]);
  }
  return from_points(std::move(yw), std::move(R), wheel.name + " (placed)");
}

Profile place_rail(const ProfilePoints& rail, GaugeSide gauge_side, const WheelsetPlacement& p) {
  std::string why;
  if (!p.IsValid(&why)) throw ContactGeometryError("placement: " + why);
  if (rail.y.size() < Profile::kMinPoints || rail.y.size() != rail.z.size())
    throw ContactGeometryError(rail.name + ": too few points");
  // The left rail's gauge face looks toward -y; the cant turns its top toward the centre
  // (counter-clockwise in the (y, z) plane).
  const double flip = gauge_side == GaugeSide::negative_y ? 1.0 : -1.0;
  const double c = std::cos(p.rail_cant), s = std::sin(p.rail_cant);
  std::vector<double> y(rail.y.size()), z(rail.z.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double yi = flip * rail.y[i];
    y[i] = c * yi - s * rail.z[i];
    z[i] = s * yi + c * rail.z[i];
  }
  const std::size_t top = std::max_element(z.begin(), z.end()) - z.begin();
  const double z_top = z[top];
  std::size_t lo, hi;
  monotone_stretch(y, z, top, z_top - p.gauge_depth - 0.010, lo, hi);
  const Profile head = from_points(std::vector<double>(y.begin() + lo, y.begin() + hi + 1),
                                   std::vector<double>(z.begin() + lo, z.begin() + hi + 1), rail.name);
  // Gauge point: walking from the top toward -y, where the surface drops to gauge_depth
  // below the top. Along the outline itself, so that a vertical face (which the head's
  // height function cannot hold) still gives its position.
  const double level = z_top - p.gauge_depth;
  const bool gauge_at_start = y[lo] < y[hi];  // does the outline reach -y first at `lo`?
  double y_gauge = 0.0;
  bool found = false;
  for (std::size_t k = top; !found;) {
    const std::size_t next = gauge_at_start ? (k == 0 ? k : k - 1) : (k + 1 < y.size() ? k + 1 : k);
    if (next == k) break;
    if (z[next] <= level) {
      const double f = (z[k] - level) / (z[k] - z[next]);
      y_gauge = y[k] + f * (y[next] - y[k]);
      found = true;
    }
    k = next;
  }
  if (!found) throw ContactGeometryError(rail.name + ": the gauge face does not reach the gauge depth");
  return head.shifted(0.5 * p.track_gauge - y_gauge, -z_top);
}

}  // namespace truckopt
