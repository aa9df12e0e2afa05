#include "contact/creep.hpp"

#include <cmath>

namespace truckopt {

CreepCoefficients scale_to_load(const CreepCoefficients& nominal, double normal_load,
                                double nominal_load) {
  const double q = normal_load > 0.0 ? normal_load / nominal_load : 0.0;
  const double q13 = std::cbrt(q);
  const double q23 = q13 * q13;
  CreepCoefficients c;
  c.lateral = nominal.lateral * q23;
  c.longitudinal = nominal.longitudinal * q23;
  c.lateral_spin = nominal.lateral_spin * q;
  c.spin = nominal.spin * q * q13;
  return c;
}

CreepForce kalker_linear(const CreepCoefficients& c, const Creepage& xi) {
  CreepForce f;
  f.longitudinal = -c.longitudinal * xi.longitudinal;
  f.lateral = -c.lateral * xi.lateral - c.lateral_spin * xi.spin;
  f.spin_moment = c.lateral_spin * xi.lateral - c.spin * xi.spin;
  return f;
}

double saturation_coefficient(double f_linear, double mu_normal) {
  if (!(mu_normal > 0.0)) return 0.0;  // no adhesion available: no creep force
  double slope;
  return saturation_of_ratio(f_linear / mu_normal, slope);
}

double saturation_of_ratio(double x, double& slope) {
  // (x - x^2/3 + x^3/27)/x below 3, written to stay exact as x -> 0.
  if (x >= 3.0) {
    slope = -1.0 / (x * x);
    return 1.0 / x;
  }
  slope = -1.0 / 3.0 + 2.0 * x / 27.0;
  return 1.0 - x / 3.0 + x * x / 27.0;
}

CreepForce saturated_creep(const CreepCoefficients& nominal, double nominal_load,
                           double friction_coefficient, double normal_load,
                           const Creepage& xi) {
  CreepForce f = kalker_linear(scale_to_load(nominal, normal_load, nominal_load), xi);
  // Forces of 1e5 N cannot overflow the squares; std::hypot's care costs a third of
  // this function.
  const double magnitude = std::sqrt(f.longitudinal * f.longitudinal + f.lateral * f.lateral);
  const double eps = saturation_coefficient(magnitude, friction_coefficient * normal_load);
  f.longitudinal *= eps;
  f.lateral *= eps;
  f.spin_moment *= eps;
  return f;
}

double wear_number(const CreepForce& f, const Creepage& xi) {
  return std::abs(f.longitudinal * xi.longitudinal) + std::abs(f.lateral * xi.lateral) +
         std::abs(f.spin_moment * xi.spin);
}

}  // namespace truckopt
