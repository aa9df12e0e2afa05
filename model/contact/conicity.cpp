#include "contact/conicity.hpp"

#include <cmath>

namespace truckopt {

std::optional<double> equivalent_conicity(const ContactTable& table, double amplitude) {
  if (!(amplitude > 0.0) || amplitude > table.y_max() || -amplitude < table.y_min())
    return std::nullopt;
  // (1/pi) int_0^2pi Delta r(A sin t) sin t dt by the composite trapezoidal rule, which is
  // spectrally accurate for a smooth periodic integrand and robust at contact jumps.
  constexpr int kPoints = 720;
  double sum = 0.0;
  for (int k = 0; k < kPoints; ++k) {
    const double t = 2.0 * M_PI * k / kPoints;
    ContactGeometry g;
    if (!table.evaluate(amplitude * std::sin(t), g)) return std::nullopt;
    sum += (g.left.rolling_radius - g.right.rolling_radius) * std::sin(t);
  }
  const double first_harmonic = 2.0 * sum / kPoints;  // (1/pi) * (2 pi / N) * sum
  return first_harmonic / (2.0 * amplitude);
}

}  // namespace truckopt
