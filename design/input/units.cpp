#include "input/units.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>

namespace truckopt {
namespace {

struct Unit {
  double factor;  // to SI
  Dimension dim;
};

constexpr double kPoundForce = 4.4482216152605;  // N, exact by definition of lbf
constexpr double kPoundMass = 0.45359237;      // kg, exact
constexpr double kSlug = kPoundForce / kFoot;  // kg: 1 lbf accelerates 1 slug at 1 ft/s^2

const std::map<std::string, Unit>& units() {
  static const std::map<std::string, Unit> u = {
      {"m", {1.0, dim::length}},      {"mm", {1e-3, dim::length}},
      {"cm", {1e-2, dim::length}},    {"km", {1e3, dim::length}},
      {"in", {kInch, dim::length}},   {"ft", {kFoot, dim::length}},
      {"kg", {1.0, dim::mass}},       {"t", {1e3, dim::mass}},
      {"slug", {kSlug, dim::mass}},   {"slugs", {kSlug, dim::mass}},
      {"lbm", {kPoundMass, dim::mass}},
      {"s", {1.0, dim::time}},        {"sec", {1.0, dim::time}},
      {"ms", {1e-3, dim::time}},      {"min", {60.0, dim::time}},
      {"h", {3600.0, dim::time}},
      {"N", {1.0, dim::force}},       {"kN", {1e3, dim::force}},
      {"Pa", {1.0, dim::pressure}},   {"MPa", {1e6, dim::pressure}},
      {"GPa", {1e9, dim::pressure}},  {"psi", {kPoundForce / (kInch * kInch), dim::pressure}},
      {"MN", {1e6, dim::force}},      {"lbf", {kPoundForce, dim::force}},
      {"lb", {kPoundForce, dim::force}}, {"kip", {1e3 * kPoundForce, dim::force}},
      {"rad", {1.0, dim::none}},      {"mrad", {1e-3, dim::none}},
      {"deg", {kPi / 180.0, dim::none}},
      {"mph", {1609.344 / 3600.0, dim::speed}},
      {"kph", {1.0 / 3.6, dim::speed}},
  };
  return u;
}

// One factor such as "ft", "ft2", "ft^2".
Unit parse_factor(const std::string& f) {
  std::string name = f;
  int power = 1;
  const auto caret = f.find('^');
  if (caret != std::string::npos) {
    name = f.substr(0, caret);
    const std::string p = f.substr(caret + 1);
    char* end = nullptr;
    const long read = std::strtol(p.c_str(), &end, 10);
    // Units of mechanics need powers of a few; a power of billions overflowed the dimension's
    // exponents (the fuzzer's "Pa^4554249058164262685").
    // No sign reaches here: '-' separates factors (ft-lb), '/' divides.
    constexpr long kMaxPower = 9;
    if (p.empty() || *end != '\0' || read < 0 || read > kMaxPower)
      throw std::invalid_argument("bad power in unit '" + f + "' (expected a whole power up to " +
                                  std::to_string(kMaxPower) + ")");
    power = static_cast<int>(read);
  } else if (!f.empty() && std::isdigit(static_cast<unsigned char>(f.back()))) {
    power = f.back() - '0';
    name = f.substr(0, f.size() - 1);
  }
  const auto it = units().find(name);
  if (it == units().end()) throw std::invalid_argument("unknown unit '" + name + "'");
  Unit u{std::pow(it->second.factor, power),
         {it->second.dim.mass * power, it->second.dim.length * power, it->second.dim.time * power}};
  return u;
}

}  // namespace

std::string describe(Dimension d) {
  struct Named {
    Dimension d;
    const char* text;
  };
  static const Named names[] = {
      {dim::none, "a number or angle (rad, deg)"},
      {dim::length, "a length (m, mm, in, ft)"},
      {dim::time, "a time (s, ms)"},
      {dim::mass, "a mass (kg, slug, lbm)"},
      {dim::inertia, "a moment of inertia (kg*m^2, slug*ft^2)"},
      {dim::speed, "a speed (m/s, ft/s, mph, kph)"},
      {dim::acceleration, "an acceleration (m/s^2, ft/s^2)"},
      {dim::force, "a force (N, kN, lbf)"},
      {dim::moment, "a moment or rotational stiffness (N*m, ft*lbf, ft-lb/rad)"},
      {dim::moment_length, "a spin creep coefficient (N*m^2, ft^2*lbf)"},
      {dim::stiffness, "a stiffness (N/m, lbf/ft)"},
      {dim::damping, "a damping (N*s/m, lbf*s/ft)"},
      {dim::rotational_damping, "a rotational damping (N*m*s/rad, ft-lb-sec/rad)"},
      {dim::angular_rate, "an angular rate (rad/s, deg/s)"},
  };
  for (const Named& n : names)
    if (n.d == d) return n.text;
  return "M^" + std::to_string(d.mass) + " L^" + std::to_string(d.length) + " T^" +
         std::to_string(d.time);
}

double parse_quantity(const std::string& text, Dimension expected) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin) throw std::invalid_argument("expected a number, got '" + text + "'");
  // strtod also reads C's hexadecimal numbers (0x10, 0x1p3); a case file's are decimal.
  if (std::string(begin, static_cast<const char*>(end)).find_first_of("xX") != std::string::npos)
    throw std::invalid_argument("expected a decimal number, got '" + text + "'");
  if (!std::isfinite(value)) throw std::invalid_argument("value is not finite: '" + text + "'");
  std::string unit(end);
  unit.erase(0, unit.find_first_not_of(" \t"));
  unit.erase(unit.find_last_not_of(" \t") + 1);
  if (unit.empty()) return value;  // plain number: SI
  double factor = 1.0;
  Dimension d;
  int sign = +1;  // +1 numerator, -1 after '/'
  std::string token;
  auto flush = [&]() {
    if (token.empty()) throw std::invalid_argument("malformed unit '" + unit + "'");
    const Unit u = parse_factor(token);
    factor *= sign > 0 ? u.factor : 1.0 / u.factor;
    d.mass += sign * u.dim.mass;
    d.length += sign * u.dim.length;
    d.time += sign * u.dim.time;
    token.clear();
  };
  for (char ch : unit) {
    if (ch == '*' || ch == '-' || ch == '.' || ch == ' ') {
      if (!token.empty()) flush();
    } else if (ch == '/') {
      flush();
      sign = -1;
    } else {
      token += ch;
    }
  }
  flush();
  if (d != expected)
    throw std::invalid_argument("unit '" + unit + "' is not " + describe(expected));
  return value * factor;
}

}  // namespace truckopt
