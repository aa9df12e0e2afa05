// Linear stability on tangent track (thesis section 2.7): the model with creep saturation,
// Coulomb friction and profile nonlinearity removed, linearised about the centred
// equilibrium into dx/dt = A x; its eigenvalues across speed give the linear critical
// speed, where the first mode's real part crosses zero.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "contact/contact_table.hpp"
#include "contact/elastic_wheelset.hpp"
#include "freight_car.hpp"

namespace truckopt {

struct LinearisationOptions {
  // The contact table becomes linear: its slopes at the centre, or a cone of the table's
  // equivalent conicity at `conicity_amplitude` (contact-angle and roll slopes kept).
  enum class Profile { table_slopes, equivalent_conicity } profile = Profile::table_slopes;
  double conicity_amplitude = 3e-3;  // m
  // Coulomb elements become viscous by harmonic balance at a reference amplitude of their
  // relative velocity, c = 4 F0 / (pi v): the friction's first harmonic when it slides
  // throughout a cycle. Translational 0.05 m/s and rotational 0.01 rad/s are the velocity
  // amplitudes of 5 mm and 1 mrad at 1.6 Hz, a freight truck's hunting. The result is
  // capped at the band's own slope F0/band (the element while it sticks).
  double friction_velocity = 0.05;           // m/s
  double friction_angular_velocity = 0.01;   // rad/s
  bool IsValid(std::string* why) const;
};

// The linearised car of `params` on `table` at `speed` on tangent track.
FreightCar linearised_car(const VehicleParams& params, const ContactTable& table, double speed,
                          const LinearisationOptions& options);

// A = df/dx at the car's centred equilibrium by central differences, over the states that
// move (rigid or quasi-static rails' states, which never change, are left out).
// The car as the rigid table's analyses (linear and nonlinear critical speed) take it: the
// patch creep convention has no patch on the table, so it becomes Kalker's coefficients of
// the elastic contact's centred patches (the reference at zero shift, both wheels at the
// static load), summed over the left wheel's loaded patches and scaled by eq. 2.5 to the
// table's N0 (the wheel_load convention). Any other convention is returned unchanged; the
// reduction factor is kept either way.
VehicleParams with_table_creep(const VehicleParams& p, const ContactTable& table,
                               const WheelRailSide* elastic);

struct StateMatrix {
  Eigen::MatrixXd A;
  std::vector<int> states;  // state index of each row
};
StateMatrix state_matrix(const FreightCar& car);

struct Mode {
  std::complex<double> eigenvalue;
  double frequency = 0.0;      // Hz
  double damping_ratio = 0.0;  // -Re / |lambda|
  std::string description;     // the bodies and motions that dominate it
};

// Eigenvalues with their modes, oscillatory and real, sorted by real part (least stable
// first). Each complex pair appears once (positive imaginary part).
std::vector<Mode> modes(const FreightCar& car, const StateMatrix& m);
// modes(car, m).front() from the eigenvalues and one eigenvector (inverse iteration): a
// third of the cost. `params` give the bodies' inertias that weigh the mode's shape.
Mode least_stable_mode(const VehicleParams& params, const StateMatrix& m);

// The state matrix's known dependence on speed on tangent track: creepages are relative
// velocities over V (creep damping ~ 1/V), the gyroscopic and kinematic coupling terms go
// with V, the suspension's with neither, so A(V) = A0 + V A1 + A2 / V exactly. Fitted from
// the state matrices at three speeds, it gives A at any speed for three additions instead
// of a hundred right-hand sides.
class SpeedDependentStateMatrix {
 public:
  // The state matrices at v_low, sqrt(v_low v_high) and v_high (0 < v_low < v_high).
  SpeedDependentStateMatrix(const VehicleParams& params, const ContactTable& table,
                            const LinearisationOptions& options, double v_low, double v_high);
  Eigen::MatrixXd at(double speed) const { return a0_ + speed * a1_ + a2_ / speed; }
  Eigen::MatrixXd derivative(double speed) const { return a1_ - a2_ / (speed * speed); }  // dA/dV
  const std::vector<int>& states() const { return states_; }

 private:
  Eigen::MatrixXd a0_, a1_, a2_;
  std::vector<int> states_;
};

// The largest real part among A's eigenvalues (the rigid modes at |lambda| < 1e-9 left
// out, as modes() does), from the eigenvalues alone: half the cost of the modes.
double least_stable_real_part(const Eigen::MatrixXd& A);

struct LinearCriticalSpeed {
  enum class Status { found, stable_in_range, unstable_at_lowest_speed } status;
  double speed = 0.0;  // m/s, when found
  Mode mode;           // the mode that crosses (or the least stable at the range's end)
  struct Sample {
    double speed;
    std::vector<Mode> modes;
  };
  std::vector<Sample> scan;  // the speeds scanned with their modes (root loci), when asked
  int eigen_solutions = 0;   // eigenvalue problems solved (scan and search)
};

// Scans `speeds` (ascending) for the first sign change of the least stable mode's real
// part, from the eigenvalues of A(V) alone, then finds the crossing in that interval: by
// Newton's method on the real part of the mode least stable at the interval's top (its
// eigenvalue's derivative in V from its left and right eigenvectors), accepted when all
// modes are stable `tolerance` / 2 below it; else by regula falsi (Illinois) to
// `tolerance` (m/s). The crossing mode's shape is computed
// once, at the end; the modes at every scanned speed only with `scan_modes`.
LinearCriticalSpeed linear_critical_speed(const VehicleParams& params, const ContactTable& table,
                                          const LinearisationOptions& options,
                                          const std::vector<double>& speeds,
                                          double tolerance = 1e-3, bool scan_modes = false);

}  // namespace truckopt
