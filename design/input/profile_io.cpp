// Profile file readers (design/input/profile_io.hpp).
#include "input/config_error.hpp"
#include "input/input_limits.hpp"
#include "input/profile_io.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

namespace truckopt {
namespace {

using Kind = ProfileFile::Kind;

// A profile point and the file line it came from, carried through every processing step
// so that an error about the point can name the line.
struct Point {
  double y, z;
  int line;
};

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split_whitespace(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// Locale-independent full-token parse; accepts a leading '+' (SIMPACK writes "+1.0e+03").
std::optional<double> parse_number(const std::string& token) {
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (begin != end && *begin == '+') ++begin;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || begin == end) return std::nullopt;
  return value;
}

std::string format_m(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v << " m";
  return s.str();
}

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw ProfileFormatError(path_ + ":" + std::to_string(line) + ": " + what);
  }

  double number(int line, const std::string& token, const std::string& what) const {
    const auto v = parse_number(token);
    if (!v) fail(line, "expected a number for " + what + ", found '" + token + "'");
    if (!std::isfinite(*v)) fail(line, "expected a finite number for " + what + ", found '" + token + "'");
    return *v;
  }

  std::ifstream open() const {
    std::ifstream in(path_);
    if (!in) throw ProfileFormatError(path_ + ": cannot open");
    try {
      check_input_file(path_);  // not /dev/zero, not over the size limit
    } catch (const ConfigError& e) {
      throw ProfileFormatError(e.what());
    }
    return in;
  }

  // The last step shared by all formats: order by increasing y, build the spline.
  // `end_line` is named when the problem is the whole point list (too few points).
  ProfileFile finish(std::vector<Point> points, int end_line, Kind kind, std::string comment,
                     std::size_t dropped) const {
    const bool decreasing =
        points.size() >= 2 &&
        std::adjacent_find(points.begin(), points.end(), [](const Point& a, const Point& b) {
          return !(b.y < a.y);
        }) == points.end();
    if (decreasing) std::reverse(points.begin(), points.end());
    check_y_order(points);

    std::vector<double> y, z;
    for (const Point& p : points) {
      y.push_back(p.y);
      z.push_back(p.z);
    }
    try {
      Profile profile(std::move(y), std::move(z), std::filesystem::path(path_).filename().string());
      return ProfileFile{std::move(profile), kind, std::move(comment), dropped};
    } catch (const ProfileError& e) {
      fail(e.point() == 0 ? end_line : points[e.point() - 1].line, e.what());
    }
  }

 private:
  // Names the first point, in file order, that does not continue the overall y direction
  // of the file (set by its first and last points). Called after a wholly decreasing list
  // has been reversed, so anything left here is a real overhang, wall or zig-zag.
  void check_y_order(const std::vector<Point>& points) const {
    if (points.size() < 2) return;  // the Profile constructor reports the count
    std::vector<Point> in_file = points;
    std::sort(in_file.begin(), in_file.end(),
              [](const Point& a, const Point& b) { return a.line < b.line; });
    const double direction = (in_file.back().y < in_file.front().y) ? -1.0 : 1.0;
    for (std::size_t i = 1; i < in_file.size(); ++i) {
      const Point& p = in_file[i];
      const Point& q = in_file[i - 1];
      if (!(direction * (p.y - q.y) > 0.0))
        fail(p.line, "point at y = " + format_m(p.y) + ", z = " + format_m(p.z) +
                         " (after processing, z up) does not continue the y order of the point at "
                         "line " + std::to_string(q.line) + " (y = " + format_m(q.y) +
                         "): y must increase (the profile must be a height function: no "
                         "overhang or self-crossing)");
    }
  }

  std::string path_;
};

// ---- SIMPACK .prw / .prr -------------------------------------------------------------------

// Removes a '!' comment, leaving any '!' inside a quoted string alone.
std::string strip_comment(const std::string& line) {
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\'') quoted = !quoted;
    if (line[i] == '!' && !quoted) return line.substr(0, i);
  }
  return line;
}

std::string unquote(const std::string& value) {
  if (value.size() >= 2 && value.front() == '\'' && value.back() == '\'')
    return value.substr(1, value.size() - 2);
  return value;
}

enum class ValueType { number, flag, integer, text };

// The keys SIMPACK writes in a spline section, and what their values are.
const std::map<std::string, ValueType>& spline_keys() {
  static const std::map<std::string, ValueType> keys = {
      {"approx.smooth", ValueType::number}, {"file", ValueType::text},
      {"file.mtime", ValueType::integer},   {"comment", ValueType::text},
      {"type", ValueType::integer},         {"point.dist.min", ValueType::number},
      {"shift.y", ValueType::number},       {"shift.z", ValueType::number},
      {"rotate", ValueType::number},        {"bound.y.min", ValueType::number},
      {"bound.y.max", ValueType::number},   {"bound.z.min", ValueType::number},
      {"bound.z.max", ValueType::number},   {"mirror.y", ValueType::flag},
      {"mirror.z", ValueType::flag},        {"inversion", ValueType::flag},
      {"units.len", ValueType::text},       {"units.ang", ValueType::text},
      {"units.len.f", ValueType::number},   {"units.ang.f", ValueType::number},
  };
  return keys;
}

const std::map<std::string, ValueType>& header_keys() {
  static const std::map<std::string, ValueType> keys = {{"version", ValueType::integer},
                                                        {"type", ValueType::flag}};
  return keys;
}

struct SimpackFile {
  std::map<std::string, double> numbers;  // spline-section numeric keys
  std::map<std::string, int> key_lines;   // where each spline key was set
  std::string comment;
  std::optional<int> header_type;  // 0 rail, 1 wheel
  int header_type_line = 0;
  std::vector<Point> points;
  int point_end_line = 0;
  int spline_end_line = 0;

  double get(const std::string& key, double fallback) const {
    const auto it = numbers.find(key);
    return it == numbers.end() ? fallback : it->second;
  }
};

SimpackFile parse_simpack(const Reader& r, std::istream& in) {
  enum class Where { outside, header, spline, points, after };
  Where where = Where::outside;
  bool seen_header = false, seen_points = false;
  SimpackFile f;
  std::map<std::string, int> header_lines;
  int line_no = 0;

  const auto section_name = [](Where w) {
    switch (w) {
      case Where::header: return std::string("header");
      case Where::spline: return std::string("spline");
      case Where::points: return std::string("point");
      default: return std::string();
    }
  };

  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    const std::string line = trim(strip_comment(raw));
    if (line.empty()) continue;

    // Section markers.
    if (line == "header.begin" || line == "spline.begin" || line == "point.begin" ||
        line == "header.end" || line == "spline.end" || line == "point.end") {
      const std::string expected_end =
          where == Where::outside || where == Where::after ? "" : section_name(where) + ".end";
      if (line == "header.begin") {
        if (where != Where::outside || seen_header)
          r.fail(line_no, "unexpected 'header.begin' (one header section, before the spline section)");
        where = Where::header;
        seen_header = true;
      } else if (line == "spline.begin") {
        if (where != Where::outside)
          r.fail(line_no, where == Where::after ? "unexpected second 'spline.begin' (one spline per file)"
                                                : "expected '" + expected_end + "' before 'spline.begin'");
        where = Where::spline;
      } else if (line == "point.begin") {
        if (where != Where::spline || seen_points)
          r.fail(line_no, "unexpected 'point.begin' (one point block, inside the spline section)");
        where = Where::points;
        seen_points = true;
      } else if (line == "header.end" || line == "point.end") {
        const Where needed = line == "header.end" ? Where::header : Where::points;
        if (where != needed)
          r.fail(line_no, expected_end.empty() ? "unexpected '" + line + "'"
                                               : "expected '" + expected_end + "' before '" + line + "'");
        if (needed == Where::points) f.point_end_line = line_no;
        where = needed == Where::header ? Where::outside : Where::spline;
      } else {  // spline.end
        if (where != Where::spline)
          r.fail(line_no, expected_end.empty() ? "unexpected 'spline.end'"
                                               : "expected '" + expected_end + "' before 'spline.end'");
        if (!seen_points)
          r.fail(line_no, "expected a 'point.begin' ... 'point.end' block before 'spline.end'");
        f.spline_end_line = line_no;
        where = Where::after;
      }
      continue;
    }

    if (where == Where::points) {
      const auto words = split_whitespace(line);
      if (words.size() != 2 && words.size() != 3)
        r.fail(line_no, "expected a profile point 'y z' or 'y z weight', found '" + line + "'");
      // The third column is a smoothing weight, which an interpolating spline does not use.
      for (std::size_t i = 2; i < words.size(); ++i) r.number(line_no, words[i], "the point weight");
      f.points.push_back({r.number(line_no, words[0], "y"),
                          r.number(line_no, words[1], "z"), line_no});
      continue;
    }

    const auto eq = line.find('=');
    if (eq == std::string::npos || (where != Where::header && where != Where::spline))
      r.fail(line_no, where == Where::after
                          ? "expected nothing after 'spline.end', found '" + line + "'"
                          : "expected 'key = value' inside a header or spline section, or a "
                            "section marker, found '" + line + "'");
    const std::string key = trim(line.substr(0, eq));
    const std::string value = trim(line.substr(eq + 1));
    const bool in_header = where == Where::header;
    const auto& known = in_header ? header_keys() : spline_keys();
    const auto it = known.find(key);
    if (it == known.end())
      r.fail(line_no, "unknown key '" + key + "' in the " + section_name(where) + " section");
    auto& lines = in_header ? header_lines : f.key_lines;
    if (lines.count(key))
      r.fail(line_no, "key '" + key + "' given twice (first at line " + std::to_string(lines[key]) + ")");
    lines[key] = line_no;
    if (value.empty()) r.fail(line_no, "expected a value for key '" + key + "'");

    if (it->second == ValueType::text) {
      if (key == "comment") f.comment = unquote(value);
      continue;  // file names and unit names are informational (units.len.f is the factor)
    }
    const double v = r.number(line_no, value, "key '" + key + "'");
    if (it->second != ValueType::number && v != std::floor(v))
      r.fail(line_no, "expected an integer for key '" + key + "', found '" + value + "'");
    if (it->second == ValueType::flag && v != 0.0 && v != 1.0)
      r.fail(line_no, "expected 0 or 1 for key '" + key + "', found '" + value + "'");
    if (in_header) {
      if (key == "type") {
        f.header_type = static_cast<int>(v);
        f.header_type_line = line_no;
      }
    } else {
      f.numbers[key] = v;
    }
  }

  if (where != Where::after) {
    const std::string what =
        where == Where::outside ? (seen_header ? "expected a 'spline.begin' section"
                                               : "expected a SIMPACK profile (header and spline sections)")
                                : "expected '" + section_name(where) + ".end'";
    r.fail(std::max(line_no, 1), what + " before the end of the file");
  }
  return f;
}

// Checks values that SIMPACK accepts but this reader cannot honour, before any processing.
void check_settings(const Reader& r, const SimpackFile& f) {
  const auto line_of = [&](const std::string& key) {
    const auto it = f.key_lines.find(key);
    return it == f.key_lines.end() ? f.spline_end_line : it->second;
  };
  if (f.get("approx.smooth", 0.0) != 0.0)
    r.fail(line_of("approx.smooth"),
           "expected approx.smooth = 0: truckopt interpolates the points, it has no smoothing spline");
  if (!f.numbers.count("units.len.f"))
    r.fail(f.spline_end_line,
           "expected the key units.len.f in the spline section (length unit factor: 1000 when "
           "the points are in mm, 1 in m)");
  if (!(f.get("units.len.f", 0.0) > 0.0))
    r.fail(line_of("units.len.f"), "expected a positive units.len.f");
  if (f.get("rotate", 0.0) != 0.0 && !f.numbers.count("units.ang.f"))
    r.fail(line_of("rotate"),
           "expected the key units.ang.f with a nonzero rotate (angle unit factor: 1 for rad)");
  if (f.numbers.count("units.ang.f") && !(f.get("units.ang.f", 0.0) > 0.0))
    r.fail(line_of("units.ang.f"), "expected a positive units.ang.f");
  if (f.get("point.dist.min", 0.0) < 0.0)
    r.fail(line_of("point.dist.min"), "expected point.dist.min >= 0");
}

Kind simpack_kind(const Reader& r, const SimpackFile& f, const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::optional<Kind> from_ext =
      ext == ".prw" ? std::optional<Kind>(Kind::wheel)
                    : ext == ".prr" ? std::optional<Kind>(Kind::rail) : std::nullopt;
  if (!f.header_type) return from_ext.value_or(Kind::unknown);
  const Kind from_header = *f.header_type == 1 ? Kind::wheel : Kind::rail;
  if (from_ext && *from_ext != from_header)
    r.fail(f.header_type_line, "header type = " + std::to_string(*f.header_type) + " (" +
                                   (from_header == Kind::wheel ? "wheel" : "rail") +
                                   ") contradicts the file extension '" + ext + "'");
  return from_header;
}

// Steps 1-7 of SIMPACK's processing (see profile_io.hpp), then z down -> z up.
std::vector<Point> process(const SimpackFile& f) {
  std::vector<Point> pts = f.points;

  const double dist_min = f.get("point.dist.min", 0.0);
  if (dist_min > 0.0 && !pts.empty()) {
    std::vector<Point> kept{pts.front()};
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (std::hypot(pts[i].y - kept.back().y, pts[i].z - kept.back().z) >= dist_min)
        kept.push_back(pts[i]);
    pts = std::move(kept);
  }

  const double shift_y = f.get("shift.y", 0.0), shift_z = f.get("shift.z", 0.0);
  for (Point& p : pts) {
    p.y += shift_y;
    p.z += shift_z;
  }

  const double angle = f.get("rotate", 0.0) / f.get("units.ang.f", 1.0);
  if (angle != 0.0) {
    const double c = std::cos(angle), s = std::sin(angle);
    for (Point& p : pts) p = {c * p.y - s * p.z, s * p.y + c * p.z, p.line};
  }

  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double y_lo = f.get("bound.y.min", -kInf), y_hi = f.get("bound.y.max", kInf);
  if (y_lo < y_hi)
    pts.erase(std::remove_if(pts.begin(), pts.end(),
                             [&](const Point& p) { return p.y < y_lo || p.y > y_hi; }),
              pts.end());
  const double z_lo = f.get("bound.z.min", -kInf), z_hi = f.get("bound.z.max", kInf);
  if (z_lo < z_hi)
    for (Point& p : pts) p.z = std::clamp(p.z, z_lo, z_hi);

  if (f.get("mirror.y", 0.0) == 1.0)
    for (Point& p : pts) p.y = -p.y;
  if (f.get("mirror.z", 0.0) == 1.0)
    for (Point& p : pts) p.z = -p.z;

  if (f.get("inversion", 0.0) == 1.0) std::reverse(pts.begin(), pts.end());

  const double per_metre = f.get("units.len.f", 1.0);
  for (Point& p : pts) {
    p.y /= per_metre;
    p.z = -p.z / per_metre;  // SIMPACK's z points down, truckopt's up
  }
  return pts;
}

// SimpackReadOptions::drop_receding_points, on z-up points. Returns how many were dropped.
std::size_t drop_receding(std::vector<Point>& pts, Kind kind) {
  if (pts.size() < 2) return 0;
  const auto by_z = [](const Point& a, const Point& b) { return a.z < b.z; };
  const std::size_t anchor = static_cast<std::size_t>(
      (kind == Kind::rail ? std::max_element(pts.begin(), pts.end(), by_z)
                          : std::min_element(pts.begin(), pts.end(), by_z)) - pts.begin());
  // Outwards means increasing index; u = direction * y must then increase.
  const double direction = pts.back().y < pts.front().y ? -1.0 : 1.0;
  std::vector<bool> keep(pts.size(), false);
  keep[anchor] = true;
  double reach = direction * pts[anchor].y;
  for (std::size_t i = anchor + 1; i < pts.size(); ++i)
    if (direction * pts[i].y > reach) {
      keep[i] = true;
      reach = direction * pts[i].y;
    }
  reach = direction * pts[anchor].y;
  for (std::size_t i = anchor; i-- > 0;)
    if (direction * pts[i].y < reach) {
      keep[i] = true;
      reach = direction * pts[i].y;
    }
  std::vector<Point> kept;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (keep[i]) kept.push_back(pts[i]);
  const std::size_t dropped = pts.size() - kept.size();
  pts = std::move(kept);
  return dropped;
}

}  // namespace

ProfileFile read_simpack_profile(const std::string& path) {
  return read_simpack_profile(path, SimpackReadOptions{});
}

ProfileFile read_simpack_profile(const std::string& path, const SimpackReadOptions& options) {
  const Reader r(path);
  std::ifstream in = r.open();
  const SimpackFile f = parse_simpack(r, in);
  check_settings(r, f);
  const Kind kind = simpack_kind(r, f, path);
  std::vector<Point> pts = process(f);
  std::size_t dropped = 0;
  if (options.drop_receding_points) {
    if (kind == Kind::unknown)
      throw ProfileFormatError(path + ": drop_receding_points needs to know wheel or rail "
                                      "(header 'type' or a .prw/.prr extension)");
    dropped = drop_receding(pts, kind);
  }
  return r.finish(std::move(pts), f.point_end_line, kind, f.comment, dropped);
}

// ---- CSV -----------------------------------------------------------------------------------

ProfileFile read_csv_profile(const std::string& path) {
  const Reader r(path);
  std::ifstream in = r.open();
  std::optional<double> y_scale, z_scale;  // file units per metre
  std::vector<Point> pts;
  std::string comment;
  int line_no = 0;

  const auto split_comma = [](const std::string& s) {
    std::vector<std::string> fields;
    std::stringstream ss(s);
    for (std::string field; std::getline(ss, field, ',');) fields.push_back(trim(field));
    if (!s.empty() && s.back() == ',') fields.push_back("");
    return fields;
  };

  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      if (!comment.empty()) comment += '\n';
      comment += trim(line.substr(1));
      continue;
    }
    const auto fields = split_comma(line);
    if (!y_scale) {
      const auto unit = [](const std::string& name, const std::string& axis) -> std::optional<double> {
        if (name == axis + "_m") return 1.0;
        if (name == axis + "_mm") return 1000.0;
        return std::nullopt;
      };
      if (fields.size() == 2) {
        y_scale = unit(fields[0], "y");
        z_scale = unit(fields[1], "z");
      }
      if (fields.size() != 2 || !y_scale || !z_scale)
        r.fail(line_no, "expected the header 'y_m,z_m' or 'y_mm,z_mm', found '" + line + "'");
      continue;
    }
    if (fields.size() != 2)
      r.fail(line_no, "expected two numbers 'y,z', found '" + line + "'");
    pts.push_back({r.number(line_no, fields[0], "y") / *y_scale,
                   r.number(line_no, fields[1], "z") / *z_scale, line_no});
  }
  if (!y_scale) r.fail(std::max(line_no, 1), "expected the header 'y_m,z_m' or 'y_mm,z_mm'");
  return r.finish(std::move(pts), std::max(line_no, 1), Kind::unknown, comment, 0);
}

}  // namespace truckopt
