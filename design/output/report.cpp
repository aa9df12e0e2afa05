#include "output/report.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "channels.hpp"
#include "output/csv_text.hpp"
#include "output/history_rows.hpp"

namespace truckopt {

std::string timeseries_csv(const SimulationResult& r) {
  CsvText csv = timeseries_text(r.samples.size());
  for (const Observation& o : r.samples) add_timeseries_row(o, csv);
  return csv.take();
}

std::string patches_csv(const SimulationResult& r) {
  std::size_t rows = 0;
  for (const Observation& o : r.samples) rows += patches_rows_of(o);
  CsvText csv = patches_text(rows);
  for (const Observation& o : r.samples) add_patches_rows(o, csv);
  return csv.take();
}

std::string summary_json(const CurveEntryCase& c, const SimulationResult& r,
                         const CurvingSummary& s) {
  using nlohmann::json;
  json j;
  j["tool"] = tool_version();
  j["case"] = c.name;
  j["status"] = r.status == RunStatus::ok ? std::string("ok") : r.message;
  // A run that stopped (wheel lift, off the contact table, non-finite state) keeps its time
  // histories up to the stop; they are marked here as partial.
  j["time_histories"] = r.status == RunStatus::ok
                            ? std::string("complete")
                            : fmt::format("partial: to t = {:.6g} s of {:.6g} s ({})", r.sim_time,
                                          c.simulation.duration, to_string(r.status));
  j["sim_time_s"] = r.sim_time;
  j["wall_time_s"] = r.wall_time;
  j["rhs_evaluations"] = r.stats.rhs_evaluations;
  j["integrator"] = {{"name", to_string(c.simulation.integrator)},
                     {"accepted_steps", r.stats.accepted_steps},
                     {"rejected_steps", r.stats.rejected_steps},
                     {"restarts_at_events", r.stats.restarts},
                     {"jacobians", r.stats.jacobians},
                     {"event_evaluations", r.stats.event_evaluations},
                     {"smallest_step_s", r.stats.accepted_steps ? r.stats.smallest_step : 0.0},
                     {"largest_step_s", r.stats.largest_step}};
  j["normal_force_nonconverged_evaluations"] = r.normal_force_nonconverged;
  j["speed_mps"] = c.run.speed;
  j["curve"] = {{"radius_m", std::isfinite(c.curve.radius) ? json(c.curve.radius) : json(nullptr)},
                {"degree_of_curve_deg", c.curve.degree_of_curve * 180.0 / M_PI},
                {"superelevation_rad", c.curve.superelevation},
                {"cant_deficiency_rad", c.curve.cant_deficiency},
                {"balancing_speed_mps", c.curve.balancing_speed}};
  j["peak_flange_force_N"] = s.peak_flange_force;
  j["total_wear_work_J"] = s.total_wear_work;
  json ws = json::array();
  for (int i = 0; i < kWheelsetCount; ++i) {
    const WheelsetCurving& w = s.wheelsets[i];
    ws.push_back({{"wheelset", i + 1},
                  {"peak_flange_force_N", w.peak_flange_force},
                  {"peak_aoa_rad", w.peak_angle_of_attack},
                  {"peak_lv", w.peak_l_over_v},
                  {"wear_work_J", w.wear_work},
                  {"min_wheel_load_ratio", w.min_wheel_load_ratio},
                  {"first_flange_contact_s",
                   w.first_flange_contact ? json(*w.first_flange_contact) : json(nullptr)},
                  {"nadal_exceedance_time_s", w.nadal.time_above},
                  {"nadal_longest_exceedance_s", w.nadal.longest_time},
                  {"nadal_longest_exceedance_m", w.nadal.longest_distance},
                  {"nadal_exceeded_50ms", w.nadal.exceeded_window()},
                  {"nadal_exceeded_5ft", w.nadal.exceeded_distance()}});
  }
  j["wheelsets"] = ws;
  return j.dump(2) + "\n";
}

namespace {

// A tic step of 1, 2 or 5 times a power of ten near `rough`.
double nice_step(double rough) {
  const double p = std::pow(10.0, std::floor(std::log10(rough)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= rough) return m * p;
  return 10 * p;
}

// Where the lead wheelset stands, as distance travelled, when at route position `s`.
double lead_distance(const CurveEntryCase& c, double s) {
  return s - (c.run.carbody_start_position + c.vehicle.half_truck_spacing + c.vehicle.half_wheelbase);
}

// The marks every figure against distance carries: each section's start where the lead
// wheelset enters it (labelled with the section's kind), and where a stopped run stopped.
std::string distance_marks(const CurveEntryCase& c, const SimulationResult& r) {
  // The axis ends where the run ended (gnuplot does not clip arrows to the data).
  const bool stopped = r.status != RunStatus::ok && !r.samples.empty();
  const double travelled = stopped ? r.samples.back().distance : c.run.speed * c.simulation.duration;
  std::string marks = fmt::format("set xrange [0:{:.6g}]\n", travelled);
  double start = 0.0;
  const Track track = c.make_track();  // kept: its route is read by reference
  for (const TrackSection& section : track.route().sections) {
    const double d = lead_distance(c, start);
    start += section.length;
    if (!(d > 0.0 && d < travelled) || section.length <= 0.0) continue;
    marks += fmt::format("set arrow from {0:.6g}, graph 0 to {0:.6g}, graph 1 nohead dt 2 lc rgb 'gray50'\n"
                         "set label '{1}' at {0:.6g}, graph 0.96 left offset character 0.3,0 font ',9' "
                         "tc rgb 'gray30'\n",
                         d, to_string(section.kind));
  }
  if (stopped) {
    const double d = travelled;
    marks += fmt::format("set arrow from {0:.6g}, graph 0 to {0:.6g}, graph 1 nohead lw 2 lc rgb '#c00000'\n"
                         "set label 'run stopped: {1}' at {0:.6g}, graph 0.88 right offset character -0.3,0 "
                         "font ',9' tc rgb '#c00000'\n",
                         d, to_string(r.status));
  }
  return marks;
}

// "left (high) rail" in a route whose curves all turn right (its outer rail is the left),
// "left rail" where they turn both ways or there is no curve.
std::pair<std::string, std::string> rail_names(const CurveEntryCase& c) {
  bool right = false, left = false;
  const Track track = c.make_track();
  for (const TrackSection& s : track.route().sections)
    if (s.kind == TrackSection::Kind::curve) (s.curvature > 0 ? right : left) |= s.curvature != 0;
  if (right == left) return {"left rail", "right rail"};
  return right ? std::pair<std::string, std::string>{"left (high) rail", "right (low) rail"}
               : std::pair<std::string, std::string>{"left (low) rail", "right (high) rail"};
}

// A figure's data: the run's distance and the channels its curves read, as a gnuplot
// datablock with timeseries.csv's digits. gnuplot parses a whole row for every curve, and
// timeseries.csv has a hundred columns: when the figures' 22 curves read it, the default
// simulate with figures took 0.37 s; from these blocks it takes 0.25 s.
class FigureData {
 public:
  explicit FigureData(std::string name) : name_("$" + std::move(name)) {}
  const std::string& name() const { return name_; }
  // The block's column of channel `channel` (distance is column 1), added on first use.
  int column(const std::string& channel) {
    for (std::size_t k = 0; k < channels_.size(); ++k)
      if (channels_[k]->name == channel) return static_cast<int>(k) + 2;
    const Channel* c = find_channel(channel);
    if (!c) throw std::logic_error("no channel " + channel);
    channels_.push_back(c);
    return static_cast<int>(channels_.size()) + 1;
  }
  std::string block(const SimulationResult& r) const {
    CsvText csv(name_ + " << EOD\n", r.samples.size() * (channels_.size() + 1) * 14 + 64);
    for (const Observation& o : r.samples) {
      csv.fixed(o.distance, 6);
      for (const Channel* c : channels_) csv.scientific(c->value(o), 6);
      csv.end_row();
    }
    return csv.take() + "EOD\n";
  }

 private:
  std::string name_;
  std::vector<const Channel*> channels_;
};

// The lead wheelset's irregular rails and cross-level over its flange forces.
std::string track_response_script(const SimulationResult& r, const std::pair<std::string, std::string>& rails) {
  FigureData d("track_response");
  const int rail_left = d.column("ws1_irregular_rail_left"), rail_right = d.column("ws1_irregular_rail_right");
  const int cross_level = d.column("ws1_cross_level");
  const int flange_left = d.column("ws1_flange_force_left"), flange_right = d.column("ws1_flange_force_right");
  const std::string plots = fmt::format(
      "set terminal pngcairo size 900,800\nset key below\n"
      "set output 'track_response.png.part'\nset multiplot layout 2,1\n"
      "set ylabel 'rails under wheelset 1 (mm)'\n"
      "plot {0} using 1:(1000*column({1})) with lines lw 1.5 title '{2}, lateral', "
      "'' using 1:(1000*column({3})) with lines lw 1.5 title '{4}, lateral', "
      "'' using 1:(1000*column({5})) with lines lw 1.5 title 'cross-level'\n"
      "set ylabel 'wheelset 1 lateral normal force (kN)'\n"
      "plot {0} using 1:(column({6})/1000) with lines lw 1.5 title 'wheel on the {2}', "
      "'' using 1:(column({7})/1000) with lines lw 1.5 title 'wheel on the {4}'\n"
      "unset multiplot\nunset output\n",
      d.name(), rail_left, rails.first, rail_right, rails.second, cross_level, flange_left, flange_right);
  return d.block(r) + plots;
}

}  // namespace

bool write_figures(const RunDirectory& dir, const CurveEntryCase& c, const SimulationResult& r) {
  // Each figure: a curve a wheelset, of an expression in that wheelset's channels (given
  // their datablock columns by `column`, which takes the name after "wsK_").
  using Column = std::function<int(const std::string&)>;
  struct Plot {
    const char* file;
    const char* ylabel;
    std::function<std::string(const Column&)> expr;
  };
  // The larger of a wheel pair's values.
  auto larger = [](const Column& column, const char* left, const char* right, const char* scale) {
    const int l = column(left), r = column(right);  // in this order: the block's columns
    return fmt::format("(column({0})>column({1})?column({0}):column({1})){2}", l, r, scale);
  };
  // The "flange force" is the lateral component of a wheel's normal force toward the track
  // (observation.hpp): the flange's force once on the flange, but on the tread the cone's
  // share N sin(delta), about 1.4 kN on tangent: it is named for what it is.
  const Plot plots[] = {
      {"lateral_excursion.png", "wheelset lateral excursion (mm)",
       [](const Column& column) { return fmt::format("(1000*column({}))", column("lateral")); }},
      {"angle_of_attack.png", "angle of attack (mrad)",
       [](const Column& column) { return fmt::format("(1000*column({}))", column("aoa")); }},
      {"flange_force.png", "lateral normal force, larger wheel (kN)",
       [&](const Column& column) { return larger(column, "flange_force_left", "flange_force_right", "/1000"); }},
      {"l_over_v.png", "wheel L/V, larger wheel",
       [&](const Column& column) { return larger(column, "lv_left", "lv_right", ""); }},
      {"wear_number.png", "wear number (N = J/m)",
       [](const Column& column) { return fmt::format("(column({}))", column("wear_number")); }},
  };
  // Distance below, time above: at a constant speed one is the other scaled.
  std::string script = fmt::format(
      "set terminal pngcairo size 900,540\nset datafile separator ','\nset key outside right\nset grid\n"
      "set xlabel 'distance travelled (m); dashed: the lead wheelset enters a section'\nset x2label 'time (s)'\nset x2tics\nset xtics nomirror\n"
      "set link x2 via x/{0:.17g} inverse x*{0:.17g}\nset x2tics {1:g}\n",
      c.run.speed, nice_step(c.simulation.duration / 6));
  script += distance_marks(c, r);
  std::vector<std::string> files;
  for (const Plot& p : plots) {
    const std::string file = p.file;
    FigureData d(file.substr(0, file.find('.')));
    std::string curves;
    for (int k = 1; k <= kWheelsetCount; ++k) {
      const Column column = [&](const std::string& name) { return d.column("ws" + std::to_string(k) + "_" + name); };
      curves += fmt::format("{} using 1:{} with lines lw 1.5 title 'wheelset {}'{}", k == 1 ? d.name() : "''",
                            p.expr(column), k, k < kWheelsetCount ? ", " : "\n");
    }
    script += d.block(r) + fmt::format("set output '{}.part'\nset ylabel '{}'\nplot ", file, p.ylabel) + curves +
              "unset output\n";
    files.push_back(file);
  }
  script += track_response_script(r, rail_names(c));
  files.push_back("track_response.png");
  return dir.draw(script, files);
}

}  // namespace truckopt
