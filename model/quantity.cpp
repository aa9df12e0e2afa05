#include "quantity.hpp"

#include <cmath>
#include <sstream>

namespace truckopt {

bool Domain::contains(double x) const {
  switch (kind) {
    case Kind::any: return true;
    case Kind::positive: return x > 0.0;
    case Kind::non_negative: return x >= 0.0;
    case Kind::range: return x >= lower && x <= upper;
  }
  return false;
}

std::string Domain::describe() const {
  switch (kind) {
    case Kind::any: return "any value";
    case Kind::positive: return "positive";
    case Kind::non_negative: return "non-negative";
    case Kind::range: {
      std::ostringstream s;
      s.precision(17);
      s << "from " << lower << " to " << upper;
      return s.str();
    }
  }
  return "?";
}

std::string si_unit(Dimension d) {
  // Newtons where a force is part of it (kg m s^-2), as the thesis writes its parameters.
  std::string u;
  int mass = d.mass, length = d.length, time = d.time;
  const auto power = [](const char* symbol, int n) {
    return std::string(symbol) + (n == 1 ? "" : "^" + std::to_string(n));
  };
  if (mass == 1 && time < 0 && length >= -1) {
    u = "N";
    mass = 0;
    length -= 1;
    time += 2;
  } else if (mass > 0) {
    u = power("kg", mass);
  }
  if (length > 0) u += (u.empty() ? "" : "*") + power("m", length);
  if (time > 0) u += (u.empty() ? "" : "*") + power("s", time);
  std::string below;
  if (length < 0) below += power("m", -length);
  if (time < 0) below += (below.empty() ? "" : "*") + power("s", -time);
  if (!below.empty()) u += (u.empty() ? "1" : "") + std::string("/") + below;
  return u;
}

std::string Domain::describe_plausible(Dimension d) const {
  std::ostringstream s;
  s.precision(6);
  const std::string unit = si_unit(d).empty() ? "" : " " + si_unit(d);
  if (std::isinf(plausible_lower))
    s << "at most " << plausible_upper << unit;
  else if (std::isinf(plausible_upper))
    s << "at least " << plausible_lower << unit;
  else
    s << "from " << plausible_lower << " to " << plausible_upper << unit;
  return s.str();
}

std::string Domain::requirement(double x, Dimension d) const {
  return contains(x) ? "must be " + describe_plausible(d) : requirement();
}

std::string Domain::requirement() const {
  switch (kind) {
    case Kind::non_negative: return "must not be negative";
    case Kind::any:
    case Kind::positive:
    case Kind::range: return "must be " + describe();
  }
  return "?";
}

}  // namespace truckopt
