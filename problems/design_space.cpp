#include "design_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace truckopt {

bool DesignVariable::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = "design variable '" + name + "': " + m;
    return false;
  };
  if (!parameter) return fail("sets no parameter");
  if (!(lower < upper)) return fail("needs lower < upper");
  if (!parameter->domain.contains(lower) || !parameter->domain.contains(upper))
    return fail("bounds outside the physical domain of " + parameter->path() + " (" +
                parameter->domain.describe() + ")");
  if (log_scale && !(lower > 0)) return fail("log scaling needs a positive lower bound");
  if (!(baseline >= lower && baseline <= upper)) return fail("baseline outside the bounds");
  return true;
}

double DesignVariable::to_unit(double v) const {
  if (log_scale) return (std::log(v) - std::log(lower)) / (std::log(upper) - std::log(lower));
  return (v - lower) / (upper - lower);
}

double DesignVariable::from_unit(double u) const {
  // Solvers may step a round-off outside (NLopt's BOBYQA); the bounds come back exactly.
  if (!(u > 0.0)) return lower;
  if (!(u < 1.0)) return upper;
  const double v = log_scale ? std::exp(std::log(lower) + u * (std::log(upper) - std::log(lower)))
                             : lower + u * (upper - lower);
  return std::clamp(v, lower, upper);
}

DesignSpace::DesignSpace(std::vector<DesignVariable> variables) : vars_(std::move(variables)) {
  if (vars_.empty()) throw std::invalid_argument("design space: no variables");
  for (const DesignVariable& v : vars_) {
    std::string why;
    if (!v.IsValid(&why)) throw std::invalid_argument(why);
  }
}

VehicleParams DesignSpace::apply(const VehicleParams& base, const std::vector<double>& unit) const {
  if (unit.size() != vars_.size()) throw std::invalid_argument("design space: wrong dimension");
  return with_values(base, values(unit));
}

VehicleParams DesignSpace::with_values(const VehicleParams& base, const std::vector<double>& values) const {
  if (values.size() != vars_.size()) throw std::invalid_argument("design space: wrong dimension");
  VehicleParams p = base;
  for (std::size_t i = 0; i < vars_.size(); ++i) vars_[i].parameter->set(p, values[i]);
  return p;
}

std::vector<double> DesignSpace::baseline_unit() const {
  std::vector<double> u;
  for (const DesignVariable& v : vars_) u.push_back(v.to_unit(v.baseline));
  return u;
}

std::vector<double> DesignSpace::values(const std::vector<double>& unit) const {
  std::vector<double> out;
  for (std::size_t i = 0; i < vars_.size(); ++i) out.push_back(vars_[i].from_unit(unit[i]));
  return out;
}

}  // namespace truckopt
