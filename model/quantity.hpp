// What a physical quantity is, independent of how it is written: its SI dimension
// (exponents of mass, length and time; angles are dimensionless) and its physical domain
// (positive, non-negative, a closed range, or any value). Parameter descriptors carry
// both (vehicle_parameters.hpp); input readers convert units against the dimension
// (design/input/units.hpp) and check values and design bounds against the domain.
#pragma once

#include <string>

namespace truckopt {

// Exponents of mass, length and time; angles are dimensionless (rad = 1).
struct Dimension {
  int mass = 0, length = 0, time = 0;
  bool operator==(const Dimension& o) const {
    return mass == o.mass && length == o.length && time == o.time;
  }
  bool operator!=(const Dimension& o) const { return !(*this == o); }
};

// Named dimensions of the model's parameters and settings.
namespace dim {
inline constexpr Dimension none{0, 0, 0};           // ratios, angles
inline constexpr Dimension length{0, 1, 0};
inline constexpr Dimension time{0, 0, 1};
inline constexpr Dimension mass{1, 0, 0};
inline constexpr Dimension inertia{1, 2, 0};        // kg m^2
inline constexpr Dimension speed{0, 1, -1};
inline constexpr Dimension force{1, 1, -2};         // N
inline constexpr Dimension moment{1, 2, -2};        // N m (also N m/rad)
inline constexpr Dimension moment_length{1, 3, -2}; // N m^2 (spin creep coefficient)
inline constexpr Dimension stiffness{1, 0, -2};     // N/m
inline constexpr Dimension damping{1, 0, -1};       // N s/m
inline constexpr Dimension rotational_damping{1, 2, -1};  // N m s/rad
inline constexpr Dimension angular_rate{0, 0, -1};  // rad/s
}  // namespace dim

// The values a quantity may physically take. NaN lies in no domain but `any`.
struct Domain {
  enum class Kind { any, positive, non_negative, range };
  Kind kind = Kind::any;
  double lower = 0.0, upper = 0.0;  // range only: [lower, upper], SI

  static const Domain any, positive, non_negative;
  static constexpr Domain range(double lower, double upper) { return {Kind::range, lower, upper}; }

  bool contains(double x) const;
  // "positive", "non-negative", "from 0 to 1", "any value".
  std::string describe() const;
  // What a value outside says: "must be positive", "must not be negative",
  // "must be from 0 to 1".
  std::string requirement() const;

  bool operator==(const Domain& o) const {
    return kind == o.kind && (kind != Kind::range || (lower == o.lower && upper == o.upper));
  }
  bool operator!=(const Domain& o) const { return !(*this == o); }
};
inline constexpr Domain Domain::any{Domain::Kind::any, 0.0, 0.0};
inline constexpr Domain Domain::positive{Domain::Kind::positive, 0.0, 0.0};
inline constexpr Domain Domain::non_negative{Domain::Kind::non_negative, 0.0, 0.0};

}  // namespace truckopt
