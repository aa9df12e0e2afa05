// Creep forces: Kalker's linear theory with load scaling, saturated by the cubic law of
// Vermeulen and Johnson extended to spin (thesis eqs. 2.1-2.11, SUBROUTINE FCREEP).
#pragma once

namespace truckopt {

// Kalker's linear creep coefficients of one wheel at the nominal normal load N0.
struct CreepCoefficients {
  double lateral = 0.0;       // f11, N
  double lateral_spin = 0.0;  // f12, N m
  double spin = 0.0;          // f22, N m^2
  double longitudinal = 0.0;  // f33, N
};

// Creepages in the contact plane (thesis A.41-A.50).
struct Creepage {
  double longitudinal = 0.0;  // xi_X, -
  double lateral = 0.0;       // xi_Y, -
  double spin = 0.0;          // xi_SP, 1/m
};

// Creep forces on the wheel in the contact plane.
struct CreepForce {
  double longitudinal = 0.0;  // F_X', N
  double lateral = 0.0;       // F_Y', N
  double spin_moment = 0.0;   // M_Z', N m
};

// Coefficients at normal load N from those at N0 (eq. 2.5): f11, f33 ~ N^(2/3),
// f12 ~ N, f22 ~ N^(4/3), following the growth of the contact ellipse as N^(1/3).
CreepCoefficients scale_to_load(const CreepCoefficients& nominal, double normal_load,
                                double nominal_load);

// Linear creep forces (eqs. 2.1-2.3).
CreepForce kalker_linear(const CreepCoefficients& c, const Creepage& xi);

// Saturation coefficient epsilon of eq. 2.8 for a linear tangential force of magnitude
// f_linear under the adhesion limit mu*N: epsilon = (mu N / F)(x - x^2/3 + x^3/27) with
// x = F/(mu N) below 3 mu N, and mu N / F above. Continuous with its slope at 3 mu N.
double saturation_coefficient(double f_linear, double mu_normal);

// The same law in x = F/(mu N) directly, with d epsilon / d x (for analytic Jacobians).
double saturation_of_ratio(double x, double& slope);

// Saturated creep forces and spin moment (eqs. 2.9-2.11) at normal load N.
CreepForce saturated_creep(const CreepCoefficients& nominal, double nominal_load,
                           double friction_coefficient, double normal_load,
                           const Creepage& xi);

// Power dissipated in the contact per unit distance rolled (N): the "WORK" of
// SUBROUTINE WHFORCE, |F_X xi_X| + |F_Y xi_Y| + |M_Z xi_SP|.
double wear_number(const CreepForce& f, const Creepage& xi);

}  // namespace truckopt
