// Elastic multi-point contact of one wheelset (the model `contact: {model: elastic}`):
// Hertzian patches at the minima of each wheel's gap to its own rail
// (elastic_geometry.hpp), normal forces from their penetrations, Kalker's coefficients
// from each patch's semi-axes at its own load, the thesis's cubic saturation per patch.
//
// The wheelset's vertical position and roll are quasi-static, as in the thesis (it
// neglects the wheelset's vertical inertia): they follow from the equilibrium of the
// patch forces with the loads the wheelset carries. It is found in two stages:
//
//  1. the reference (phase 2 of the derivative): the roll phi_ref and axle height at which
//     each wheel carries the static wheel load, with its slope d phi / dy_W (implicit
//     differentiation), the patches carried along their minima to that roll to first
//     order, and searched again at it where that would carry one farther than 1 um, so
//     that the result does not depend on where the search started (to 2e-8 m of contact
//     point). This is the roll the suspension sees; in the limit of stiff contact
//     it is the rigid contact's roll, and the load transfer of the dynamic stage changes it
//     only by the difference of the two wheels' Hertzian approaches over the track gauge
//     (about 1e-5 rad);
//  2. the dynamic equilibrium (phase 4): axle height, roll and lateral acceleration change
//     from the reference so that the patches' normal and creep forces balance the vertical
//     load, the roll moment and close the lateral
//     equation, by Newton's method from the creep-free reference at every call, to 1e-11,
//     with the exact Jacobian (every force depends on the unknowns through the patches'
//     penetrations alone). The roll's inertia is left out with the vertical one: the
//     patches' roll stiffness (~5e8 N m/rad against I_WX = 608 kg m^2) puts the roll at
//     140 Hz, far above the model's modes; kept, I_WX phi' y_ddot of a flange-root impact
//     (y_ddot ~ 1e2 m/s^2) left no height and roll with both wheels loaded.
#pragma once

#include <optional>

#include "contact/elastic_geometry.hpp"
#include "contact/wheel_rail.hpp"

namespace truckopt {

// Stage 1's result: the patches of both wheels (each in its own left-wheel frame, their
// gaps moved to the reference roll) and the reference position.
struct ElasticWheelsetGeometry {
  WheelPatches left, right;
  double roll = 0.0;         // phi_ref, rad
  double roll_slope = 0.0;   // d phi_ref / dy_W, rad/m
  double axle_height = 0.0;  // zeta_ref: the axle's height above the rails' reference, m
};

// Stage 1 at shifts y_W - y_rail of the wheelset centre relative to each rail, with
// `wheel_load` (N, vertical) on each wheel; `roll_guess` (rad) starts the search. Returns
// off_profile when a wheel has left the profile data.
PatchSearch elastic_reference(const WheelRailSide& side, double shift_left, double shift_right,
                              double wheel_load, double roll_guess, ElasticWheelsetGeometry& out);

struct ElasticWheelRailParams {
  double friction_coefficient = 0.0;    // mu
  double nominal_rolling_radius = 0.0;  // r0, m (the axle's nominal spin V / r0)
  double shear_modulus = 0.0;           // G, Pa
  bool saturate = true;                 // false: Kalker's linear law (linear analysis)
  double creep_reduction = 1.0;         // on Kalker's coefficients at the patch
  // Coefficients at unit n = N^(1/3) that replace Kalker's at the patch (the wheel_load and
  // thesis creep conventions: Table 1 scaled as eq. 2.5), already reduced.
  std::optional<CreepCoefficients> table_creep;
  double flange_tip = 0.0;              // y_w of the wheel's flange tip, m
  double flange_tip_margin = 0.0;       // m
};

// Stage 2 (loads.roll_inertia, roll_slope and roll_accel_offset serve the rigid table only);
// the result's left and right hold the sums over each wheel's patches and the patches
// themselves.
WheelsetContact solve_elastic_wheelset(const ElasticWheelsetGeometry& g, const WheelsetMotion& m,
                                       const WheelsetLoads& loads, const ElasticWheelRailParams& p);

}  // namespace truckopt
