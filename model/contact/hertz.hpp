// Hertz's theory of elliptic contact between two elastic bodies (K.L. Johnson, Contact
// Mechanics, 1985, section 4.2, eqs. 4.36-4.39): semi-axes, approach and normal stiffness
// of a patch from the principal relative curvatures at the contact and the materials'
// elastic constants.
//
// With A <= B the halves of the principal relative curvatures (A + B = (1/R1' + 1/R1'' +
// 1/R2' + 1/R2'')/2, the axes of the two bodies aligned as they are in wheel/rail contact),
// the ellipse has its major semi-axis along the direction of A. Its eccentricity e follows
// from B/A = ((1/k^2) E(e) - K(e)) / (K(e) - E(e)), k = minor/major = sqrt(1 - e^2), with
// K, E the complete elliptic integrals, and then, at normal load N,
//   major^3 = 3 N (K - E) / (2 pi A E* e^2),   approach = A major^2 e^2 K / (K - E),
// where 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2. The three functions of B/A are tabulated
// when the program is built (hertz_table.hpp) on a fine logarithmic grid and interpolated
// by cubic Hermite splines, so a patch's constants cost a few multiplications.
#pragma once

namespace truckopt {

// Elastic constants of wheel and rail (the same steel).
struct ElasticConstants {
  double youngs_modulus = 0.0;  // E, Pa
  double poisson_ratio = 0.0;   // nu
  // E* = E / (2 (1 - nu^2)) for two bodies of the same material, Pa.
  double contact_modulus() const { return youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio)); }
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  bool IsValid() const { return youngs_modulus > 0.0 && poisson_ratio >= 0.0 && poisson_ratio < 0.5; }
};

// A patch's shape per unit load: semi-axes grow as N^(1/3), the approach as N^(2/3).
struct HertzShape {
  double rolling_axis = 0.0;  // a / N^(1/3): semi-axis along the rolling direction, m N^-1/3
  double lateral_axis = 0.0;  // b / N^(1/3): semi-axis across it, m N^-1/3
  double compliance = 0.0;    // approach / N^(2/3), m N^-2/3
  // N = stiffness_constant * approach^(3/2), N m^-3/2.
  double stiffness_constant() const;
};

// The shape for relative curvatures (1/m, each the sum of the two bodies' curvatures in
// that direction, convex positive) along the rolling direction and across it. Both must be
// positive (a conforming or concave pair has no Hertz solution; the caller decides).
HertzShape hertz_shape(double rolling_curvature, double lateral_curvature, const ElasticConstants& m);

// The same by solving the elliptic-integral equations afresh (regula falsi on ln k, std::
// comp_ellint_1/2): the reference the table is checked against, and for reports.
HertzShape hertz_shape_exact(double rolling_curvature, double lateral_curvature, const ElasticConstants& m);

}  // namespace truckopt
