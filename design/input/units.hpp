// Physical quantities at the boundary: a YAML value is either a plain number in SI or a
// string "number unit" such as "38e6 lbf/ft", "2.46 ft", "76.6 slug" or "9318 ft-lb-sec/rad".
// Units multiply with '*' or '-' (the thesis writes "ft-lb"), divide with '/', and take
// powers as "^2" or a trailing digit ("ft2"). "lb" is the pound-force, as everywhere in the
// thesis; pound-mass is "lbm".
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

// Named dimensions used by the configuration.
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

std::string describe(Dimension d);  // e.g. "force (N)"

// Parses "value unit" (or a plain number) into SI. Throws std::invalid_argument with a
// message saying what was wrong; the caller adds file, line and key.
double parse_quantity(const std::string& text, Dimension expected);

}  // namespace truckopt
