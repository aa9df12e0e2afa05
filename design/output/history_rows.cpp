#include "output/history_rows.hpp"

#include <string>

#include "channels.hpp"

namespace truckopt {

namespace {

// Each loaded patch of the sample, wheelset by wheelset, left wheel first.
template <class Patch>
void for_each_loaded_patch(const Observation& o, Patch patch) {
  for (int i = 0; i < kWheelsetCount; ++i)
    for (int side = 0; side < 2; ++side) {
      const WheelObservation& w = side == 0 ? o.wheelset[i].left : o.wheelset[i].right;
      for (int k = 0; k < w.patch_count; ++k)
        if (w.patches[k].normal > 0.0) patch(i, side, k, w.patches[k]);
    }
}

}  // namespace

CsvText timeseries_text(std::size_t samples) {
  std::string header = "time_s,distance_m";
  for (const Channel& c : channels()) header += "," + c.column();
  // Fields print as at most 14 characters (-1.234567e+00,).
  return CsvText(header + "\n", header.size() + samples * (channels().size() + 2) * 14);
}

void add_timeseries_row(const Observation& o, CsvText& csv) {
  csv.fixed(o.time, 6).fixed(o.distance, 6);
  for (const Channel& c : channels()) csv.scientific(c.value(o), 6);
  csv.end_row();
}

CsvText patches_text(std::size_t rows) {
  return CsvText(
      "time_s,wheelset,wheel,patch,normal_N,contact_angle_rad,wheel_y_m,rail_y_m,rolling_radius_m,approach_m,"
      "creep_longitudinal_N,creep_lateral_N,spin_moment_Nm,wear_number_N\n",
      rows * 170);  // a row prints as about 150-165 characters
}

std::size_t patches_rows_of(const Observation& o) {
  std::size_t rows = 0;
  for_each_loaded_patch(o, [&](int, int, int, const PatchObservation&) { ++rows; });
  return rows;
}

void add_patches_rows(const Observation& o, CsvText& csv) {
  static const char* const kWheelset[] = {"1", "2", "3", "4"};
  static const char* const kPatch[] = {"0", "1", "2", "3"};
  static_assert(kWheelsetCount == 4 && kMaxPatches <= 4);
  for_each_loaded_patch(o, [&](int i, int side, int k, const PatchObservation& p) {
    csv.fixed(o.time, 6).field(kWheelset[i]).field(side == 0 ? "left" : "right").field(kPatch[k]);
    csv.scientific(p.normal, 9);
    for (double v : {p.contact_angle, p.wheel_y, p.rail_y, p.rolling_radius, p.approach, p.creep_longitudinal,
                     p.creep_lateral, p.spin_moment, p.wear_number})
      csv.scientific(v, 6);
    csv.end_row();
  });
}

}  // namespace truckopt
