#include "cli/sweep_plots.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "channels.hpp"
#include "curving_metrics.hpp"

namespace truckopt {
namespace {

// Tableau's ten: distinct on screen and in print.
const char* const kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
std::string colour(std::size_t i) { return kColours[i % 10]; }

// "ws1_peak_flange_force" -> ("wheelset 1", "peak flange force").
std::pair<std::string, std::string> split_wheelset(std::string name) {
  std::string who;
  if (name.size() > 4 && name.compare(0, 2, "ws") == 0 && name[3] == '_') {
    who = std::string("wheelset ") + name[2];
    name = name.substr(4);
  } else if (name.compare(0, 5, "truck") == 0 && name.size() > 6 && name[6] == '_') {
    who = std::string("truck ") + name[5];
    name = name.substr(7);
  }
  std::replace(name.begin(), name.end(), '_', ' ');
  for (std::size_t at; (at = name.find("aoa")) != std::string::npos;) name.replace(at, 3, "angle of attack");
  // The "flange force" channel is the lateral component of the wheel's normal force
  // (observation.hpp): on the tread it is the cone's share, not a flange's.
  for (const char* side : {"left", "right"})
    if (name == std::string("flange force ") + side) name = std::string("lateral normal force, ") + side + " wheel";
  return {who, name};
}

Shown in_engineering_units(const std::string& quantity, const std::string& si) {
  if (si == "N") return {quantity, "kN", 1e-3};
  if (si == "rad") return {quantity, "mrad", 1e3};
  if (si == "m" && quantity.find("lateral") != std::string::npos) return {quantity, "mm", 1e3};
  if (si == "N*m") return {quantity, "kN m", 1e-3};
  return {quantity, si, 1.0};
}

std::string axis_label(const Shown& s) { return s.unit.empty() ? s.quantity : s.quantity + " (" + s.unit + ")"; }

// The series of one metric: the points sharing the other keys' values, in sweep order.
struct Series {
  std::string title;
  std::vector<std::size_t> points;
};

// One series, or one per combination of the other keys when they vary independently of x.
std::vector<Series> series_over(const Sweep& s, std::size_t xk) {
  std::map<std::string, std::string> other_at_x;  // x value -> the others' values
  bool determined = true;
  const auto others = [&](const SweepPoint& p) {
    std::string o;
    for (std::size_t k = 0; k < p.settings.size(); ++k)
      if (k != xk) {
        const auto dot = p.settings[k].first.rfind('.');
        o += (o.empty() ? "" : ", ") + p.settings[k].first.substr(dot == std::string::npos ? 0 : dot + 1) + "=" +
             p.settings[k].second;
      }
    return o;
  };
  for (const SweepPoint& p : s.points) {
    const auto [at, fresh] = other_at_x.emplace(p.settings[xk].second, others(p));
    if (!fresh && at->second != others(p)) determined = false;
  }
  std::vector<Series> out;
  if (determined) {
    out.push_back({"", {}});
    for (std::size_t i = 0; i < s.points.size(); ++i) out.back().points.push_back(i);
    return out;
  }
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const std::string o = others(s.points[i]);
    auto it = std::find_if(out.begin(), out.end(), [&](const Series& x) { return x.title == o; });
    if (it == out.end()) {
      out.push_back({o, {}});
      it = out.end() - 1;
    }
    it->points.push_back(i);
  }
  return out;
}

// Groups of items with one unit each, in first-seen order.
template <class Item>
std::vector<std::vector<Item>> by_unit(const std::vector<Item>& items, const std::function<std::string(const Item&)>& unit) {
  std::vector<std::vector<Item>> groups;
  for (const Item& it : items) {
    auto g = std::find_if(groups.begin(), groups.end(), [&](const std::vector<Item>& x) { return unit(x[0]) == unit(it); });
    if (g == groups.end()) groups.push_back({it});
    else g->push_back(it);
  }
  return groups;
}

// A panel's y label: the quantity when its lines share one, else the unit's kind.
std::string panel_label(const std::vector<Shown>& shown) {
  for (const Shown& x : shown)
    if (x.quantity != shown[0].quantity) return "value" + (shown[0].unit.empty() ? "" : " (" + shown[0].unit + ")");
  return axis_label(shown[0]);
}

std::string multiplot_head(std::size_t panels) {
  if (panels < 2) return "";
  return fmt::format("set multiplot layout {},1\n", panels);
}

std::string metric_figure(const Sweep& s, const SweepPlot& p, const SweepPlotData& data, std::size_t n) {
  std::size_t xk = 0;
  while (s.keys[xk] != p.x) ++xk;
  bool numeric = true;
  std::string unit;  // the unit written after the x values, when they share one
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const std::string& v = s.points[i].settings[xk].second;
    numeric = numeric && leading_number(v);
    std::istringstream in(v);
    double x;
    std::string u;
    in >> x >> u;
    if (i == 0) unit = u;
    if (u != unit) unit.clear();
  }
  const std::vector<Series> series = series_over(s, xk);
  std::vector<std::string> values;  // the distinct x values, placed 0, 1, ... when not numbers
  for (const SweepPoint& pt : s.points)
    if (std::find(values.begin(), values.end(), pt.settings[xk].second) == values.end())
      values.push_back(pt.settings[xk].second);
  const auto place = [&](std::size_t i) {
    const std::string& v = s.points[i].settings[xk].second;
    return numeric ? *leading_number(v)
                   : static_cast<double>(std::find(values.begin(), values.end(), v) - values.begin());
  };
  const auto groups = by_unit<std::string>(p.y, [](const std::string& c) { return shown_metric(c).unit; });
  std::string g = fmt::format("set title '{}'\nset xlabel '{}{}'\n", s.name, p.x, numeric && !unit.empty() ? " (" + unit + ")" : "");
  g += numeric ? "set xtics autofreq\n" : "set xtics (";
  if (!numeric) {
    for (std::size_t i = 0; i < values.size(); ++i) g += fmt::format("{}'{}' {}", i ? ", " : "", values[i], i);
    g += ")\n";
  }
  g += multiplot_head(groups.size());
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    std::size_t line = 0;  // colours restart in each panel: a setting keeps its colour
    std::vector<Shown> shown;
    for (const std::string& c : groups[gi]) shown.push_back(shown_metric(c));
    g += fmt::format("set ylabel '{}'\n", panel_label(shown));
    std::string blocks, plot;
    for (std::size_t k = 0; k < groups[gi].size(); ++k) {
      const std::string& column = groups[gi][k];
      const auto& all = curving_metric_columns();
      const std::size_t col = static_cast<std::size_t>(std::find(all.begin(), all.end(), column) - all.begin());
      const auto [who, quantity] = split_wheelset(column.substr(0, column.rfind('_')));
      const std::string name = groups[gi].size() == 1 ? (who.empty() ? quantity : who + " " + quantity)
                               : shown[0].quantity == shown.back().quantity && !who.empty() ? who
                                                                                            : shown[k].quantity;
      for (const Series& se : series) {
        const std::string block = fmt::format("$p{}_{}_{}", n, gi, line);
        blocks += block + " << EOD\n";
        bool any_stopped = false;
        for (std::size_t i : se.points) {
          blocks += fmt::format("{:.10g},{:.10g},{}\n", place(i), data.metrics[i][col] * shown[k].factor, data.stopped[i] ? 1 : 0);
          any_stopped = any_stopped || data.stopped[i];
        }
        blocks += "EOD\n";
        const std::string title = se.title.empty() ? name : (name.empty() ? se.title : name + ", " + se.title);
        plot += fmt::format("{}{} using 1:($3 == 0 ? $2 : NaN) with linespoints lw 2 pt 7 lc rgb '{}' title '{}'",
                            plot.empty() ? "plot " : ", ", block, colour(line), title);
        if (any_stopped)
          plot += fmt::format(", {} using 1:($3 == 1 ? $2 : NaN) with points pt 6 ps 2 lc rgb '{}' "
                              "title '{} (run stopped early: peaks up to the stop)'",
                              block, colour(line), title);
        ++line;
      }
    }
    g += blocks + plot + "\n";
    if (groups.size() > 1) g += "set title ''\n";
  }
  if (groups.size() > 1) g += "unset multiplot\n";
  return g;
}

std::string history_figure(const Sweep& s, const SweepPlot& p) {
  const auto groups = by_unit<std::string>(p.history, [](const std::string& c) { return find_channel(c)->unit; });
  std::string g = fmt::format("set title '{}'\nset xlabel 'time (s)'\n", s.name) + multiplot_head(groups.size());
  const bool many_points = s.points.size() > 1;
  for (const auto& group : groups) {
    std::vector<Shown> shown;
    for (const std::string& c : group) shown.push_back(shown_channel(c, find_channel(c)->unit));
    g += fmt::format("set ylabel '{}'\n", panel_label(shown));
    std::string plot;
    const bool keyed_twice = many_points && group.size() > 1;  // colour: point, dash: channel
    for (std::size_t k = 0; k < group.size(); ++k)
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        const std::string title = keyed_twice ? "" : many_points ? s.points[i].label() : group[k];
        plot += fmt::format("{}'history-{}.csv' using 1:(column({})*{:g}) with lines lw 2 lc rgb '{}' dt {} {}",
                            plot.empty() ? "plot " : ", ", group[k], i + 2, shown[k].factor,
                            colour(many_points ? i : k), keyed_twice ? k + 1 : 1,
                            title.empty() ? std::string("notitle") : "title '" + title + "'");
      }
    if (keyed_twice) {  // each point and each channel named once
      for (std::size_t i = 0; i < s.points.size(); ++i)
        plot += fmt::format(", NaN with lines lw 2 lc rgb '{}' title '{}'", colour(i), s.points[i].label());
      for (std::size_t k = 0; k < group.size(); ++k)
        plot += fmt::format(", NaN with lines lw 2 lc rgb 'black' dt {} title '{}'", k + 1, group[k]);
    }
    g += plot + "\n";
    if (groups.size() > 1) g += "set title ''\n";
  }
  if (groups.size() > 1) g += "unset multiplot\n";
  return g;
}

std::string loop_figure(const Sweep& s, const SweepPlot& p) {
  const Channel &cx = *find_channel(p.loop[0]), &cy = *find_channel(p.loop[1]);
  const Shown x = shown_channel(p.loop[0], cx.unit), y = shown_channel(p.loop[1], cy.unit);
  const std::size_t n = s.points.size();
  std::string g = fmt::format("set title '{}'\nset xlabel '{}'\nset ylabel '{}'\n", s.name, axis_label(x), axis_label(y));
  std::string plot = "plot ";
  // The two histories side by side: the first file's point i is column i + 2, the second's
  // i + 3 + the number of points.
  for (std::size_t i = 0; i < n; ++i)
    plot += fmt::format("{}'< paste -d, history-{}.csv history-{}.csv' using (column({})*{:g}):(column({})*{:g}) "
                        "with lines lw 2 lc rgb '{}' title '{}'",
                        i ? ", " : "", p.loop[0], p.loop[1], i + 2, x.factor, i + 3 + n, y.factor, colour(i),
                        s.points[i].label());
  return g + plot + "\n";
}

}  // namespace

Shown shown_metric(const std::string& column) {
  // The column's last part is its unit (peak_flange_force_N), or part of its name
  // (peak_lv, min_wheel_load_ratio, nadal_exceeded_50ms).
  const auto cut = column.rfind('_');
  const std::string tail = column.substr(cut + 1);
  for (const char* si : {"N", "rad", "m", "J", "s"})
    if (tail == si) return in_engineering_units(split_wheelset(column.substr(0, cut)).second, si);
  const std::string quantity = split_wheelset(column).second;
  return {quantity == "peak lv" ? "peak L/V" : quantity, "", 1.0};
}

Shown shown_channel(const std::string& name, const std::string& si_unit) {
  return in_engineering_units(split_wheelset(name).second, si_unit == "N*m" ? "N*m" : si_unit);
}

std::string sweep_plots_script(const Sweep& s, const SweepPlotData& data, std::vector<std::string>& figures) {
  std::string g = "set terminal pngcairo size 900,560 noenhanced\nset datafile separator ','\n"
                  "set grid\nset key below\nset format x '%g'\n";
  for (std::size_t n = 0; n < s.plots.size(); ++n) {
    const SweepPlot& p = s.plots[n];
    const std::string figure = fmt::format("plot-{}.png", n + 1);
    figures.push_back(figure);
    std::size_t panels = 1;
    if (p.loop.empty())
      panels = by_unit<std::string>(p.history.empty() ? p.y : p.history, [&](const std::string& c) {
                 return p.history.empty() ? shown_metric(c).unit : find_channel(c)->unit;
               }).size();
    g += fmt::format("set terminal pngcairo size 900,{} noenhanced\nset output '{}.part'\n", 200 + 360 * panels, figure);
    g += !p.loop.empty() ? loop_figure(s, p) : !p.history.empty() ? history_figure(s, p) : metric_figure(s, p, data, n);
    g += "unset output\nset title ''\n";
  }
  return g;
}

}  // namespace truckopt
