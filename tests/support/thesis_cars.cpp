// The catalog's thesis cars in plain C++ (see thesis_cars.hpp). Comments as in the YAML:
// where each value comes from, and why for every value the thesis does not give (DECIDED).
#include "support/thesis_cars.hpp"

#include <memory>

#include "contact/profiles.hpp"
#include "contact/rigid_contact.hpp"

namespace truckopt::testing {

VehicleParams baseline_vehicle() {
  VehicleParams p;
  // Wheelset.
  p.wheelset_mass = 76.6 * kSlug;                        // m_W, Table 1
  p.wheelset_spin_inertia = 53.1 * kSlugFootSquared;     // I_WY, Table 1
  p.wheelset_yaw_inertia = 448.5 * kSlugFootSquared;     // I_WZ, Table 1 (also the roll inertia, A.6)
  p.half_contact_spacing = 2.46 * kFoot;                 // a, Table 1
  // Truck.
  p.sideframe_mass = 24.0 * kSlug;                       // m_S, Table 1, each sideframe
  p.sideframe_yaw_inertia = 77.6 * kSlugFootSquared;     // I_SZ, Table 1
  p.bolster_mass = 36.1 * kSlug;                         // m_B, Table 1
  p.bolster_roll_inertia = 178.6 * kSlugFootSquared;     // I_BX, Table 1
  p.bolster_yaw_inertia = 178.6 * kSlugFootSquared;      // I_BZ, Table 1
  p.half_wheelbase = 2.8 * kFoot;                        // b, Table 1
  p.half_sideframe_spacing = 3.25 * kFoot;               // d, Table 1
  p.sideframe_cg_height = 0.824 * kFoot;                 // h_S, Table 1
  // DECIDED: the scan shows the four heights as ".824, .824, 2.994, 2.994" under garbled
  // symbols; read in the listing's order (HS, HB, HC, HT) the second is h_B. A bolster
  // centre of gravity 9.9 in above the axle fits a 36 in wheel and a centre plate about
  // 25 in above the rail.
  p.bolster_cg_height = 0.824 * kFoot;                   // h_B
  // Carbody.
  p.carbody_mass = 1102.0 * kSlug;                       // m_C, Table 1
  p.carbody_roll_inertia = 13000.0 * kSlugFootSquared;   // I_CX, Table 1
  p.carbody_yaw_inertia = 234000.0 * kSlugFootSquared;   // I_CZ, Table 1
  // DECIDED: h_C = 2.994 ft puts the empty hopper's centre of gravity 5.3 ft (64 in)
  // above the rail, usual for an empty covered hopper.
  p.carbody_cg_height = 2.994 * kFoot;                   // h_C, above the bolster
  // DECIDED: h_T = h_C: the hinge point is only the point whose lateral motion is the
  // state y_C; with h_T = h_C it is the carbody's centre of gravity.
  p.hinge_height = 2.994 * kFoot;                        // h_T, above the bolster
  p.half_truck_spacing = 18.6 * kFoot;                   // L, Table 1
  // Primary, per bearing; the three-piece truck's roller bearings.
  p.primary_longitudinal.stiffness = 38000000.0 * kPoundForcePerFoot;  // k_PX, Table 1
  p.primary_longitudinal.damping = 0.0 * kPoundForcePerFoot;           // d_PX, Table 1 (lbf*s/ft)
  p.primary_lateral.stiffness = 29000000.0 * kPoundForcePerFoot;       // k_PY, Table 1
  p.primary_lateral.damping = 0.0 * kPoundForcePerFoot;                // d_PY, Table 1 (lbf*s/ft)
  // Interaxle.
  p.interaxle_shear_stiffness = 0.0 * kPoundForcePerFoot;   // k_S, Table 1: conventional truck
  p.interaxle_bending_stiffness = 0.0 * kFootPoundForce;    // k_B, Table 1 (lbf*ft/rad)
  // Secondary: viscous.
  p.secondary_lateral.stiffness = 24000.0 * kPoundForcePerFoot;   // k_SY, Table 1, per side
  p.secondary_vertical.stiffness = 265800.0 * kPoundForcePerFoot; // k_SZ, Table 1, per side
  p.warp.stiffness = 4011000.0 * kFootPoundForce;                 // k_W, Table 1, per truck (lbf*ft/rad)
  p.centreplate.stiffness = 50.0 * kFootPoundForce;               // k_CP, Table 1, per truck (lbf*ft/rad)
  p.secondary_lateral.damping = 12645.0 * kPoundForcePerFoot;     // d_SY, Table 1 (lbf*s/ft)
  p.secondary_vertical.damping = 7587.0 * kPoundForcePerFoot;     // d_SZ, Table 1 (lbf*s/ft)
  p.warp.damping = 9318.0 * kFootPoundForce;                      // d_W, Table 1 (lbf*ft*s/rad)
  p.centreplate.damping = 2409.0 * kFootPoundForce;               // d_CP, Table 1 (lbf*ft*s/rad)
  // Wheel and rail.
  p.creep.lateral = 994670.0 * kPoundForce;         // f11, Table 1, per wheel
  p.creep.lateral_spin = 4607.0 * kFootPoundForce;  // f12, Table 1
  // DECIDED: f22 is lost in the scan. Kalker's theory (f11 = G c^2 C22, f33 = G c^2 C11,
  // f12 = G c^3 C23, f22 = G c^4 C33) with his Table E.3 at Poisson ratio 0.25: f33/f11
  // = 1.159 gives a/b = 0.716 (C22 = 3.301, C23 = 1.158, C33 = 1.479); f11 then gives
  // G c^2 = 301,333 lb and f12 gives c = 0.01321 ft (G = 82.7 GPa, steel: consistent).
  // f22 = G c^2 * c^2 * C33 = 77.7 ft^2 lb.
  p.creep.spin = 77.7 * kPoundForceFootSquared;     // f22
  p.creep.longitudinal = 1153000.0 * kPoundForce;   // f33, Table 1
  // DECIDED: mu is not given. 0.5 is dry rail, the value the FRA uses in its Nadal
  // limit (49 CFR 238 Appendix C); it is the conservative choice for flange forces.
  p.friction_coefficient = 0.5;
  // DECIDED (issue 18): the thesis program's creep level, N0 = the axle load.
  p.creep_convention = CreepConvention::thesis;
  p.creep_reduction = 1.0;
  // DECIDED: k_T, b_T are not given (Fig. 2.18 is lost). A wood-tie track deflects its
  // rail head about 0.16 in under a 20 kip flange load: 125 kip/in = 1.5e6 lbf/ft per
  // wheel. The damping gives a rail time constant b_T/k_T of 11 ms, in the range of
  // ballasted track models (about 240 kN s/m per rail seat group).
  p.rail_lateral_stiffness = 1500000.0 * kPoundForcePerFoot;  // k_T
  p.rail_lateral_damping = 16000.0 * kPoundForcePerFoot;      // b_T (lbf*s/ft)
  return p;
}

VehicleParams coulomb_vehicle() {
  VehicleParams p = baseline_vehicle();
  // The Coulomb-friction secondary of Table 2: friction wedges and centre plate as
  // breakout forces in parallel with springs, in place of Table 1's viscous equivalents.
  p.secondary_lateral = p.secondary_vertical = p.warp = p.centreplate = ConnectionElement{};
  p.secondary_lateral.stiffness = 61932.0 * kPoundForcePerFoot;   // k_SY, Table 2, per side
  p.secondary_vertical.stiffness = 257150.0 * kPoundForcePerFoot; // k_SZ, Table 2, per side
  // Table 2 prints the unit "LB/FT", but k_W is a torsional stiffness (Table 1: FT-LB/RAD).
  p.warp.stiffness = 3729000.0 * kFootPoundForce;                 // k_W, Table 2
  // DECIDED: Table 2 gives no k_CP and the listing reads none for ISUSP = 1 (FORTRAN
  // leaves it zero): the centre plate is friction only.
  p.centreplate.stiffness = 0.0 * kFootPoundForce;
  p.secondary_lateral.breakout = 3669.0 * kPoundForce;            // F_Y0, Table 2, per side
  p.secondary_vertical.breakout = 3500.0 * kPoundForce;           // F_Z0, Table 2, per side
  p.warp.breakout = 4687.0 * kFootPoundForce;                     // T_W0, Table 2
  p.centreplate.breakout = 606.0 * kFootPoundForce;               // T_CP0, Table 2
  // DECIDED: the band widths DEL1-DEL4 of Fig. 2.14b are not given. Each makes the
  // friction element, while sticking, a damper of breakout/band, several times the
  // viscous equivalent of Table 1 (lateral 5.8x, vertical 23x, warp 50x, centre plate
  // 25x), so that stick is stiff against slip; and the rate breakout/(band x inertia
  // moved) stays below about 1/DT1 so that the thesis's RK4 at 1 ms remains stable.
  p.secondary_lateral.band = 0.05 * kFoot;   // DEL1, ft/s (mass: truck + wheelsets, 201 slug)
  p.secondary_vertical.band = 0.02 * kFoot;  // DEL4, ft/s (carbody roll)
  p.warp.band = 0.01;                        // DEL3, rad/s (2 m_S d^2 + I_BZ = 686 slug ft^2)
  p.centreplate.band = 0.01;                 // DEL2, rad/s
  // DECIDED (issue 18): the elements stick, 0.25 mm of slip at the rubbing faces before
  // gross sliding (the catalog's coulomb.yaml says why).
  p.secondary_lateral.presliding_stiffness = 6.53e7;  // N/m
  p.secondary_vertical.presliding_stiffness = 6.23e7; // N/m
  p.warp.presliding_stiffness = 2.54e7;               // N m/rad
  p.centreplate.presliding_stiffness = 3.90e5;        // N m/rad
  return p;
}

void use_band_friction(VehicleParams& p) {
  for (ConnectionElement* e : {&p.secondary_lateral, &p.secondary_vertical, &p.warp, &p.centreplate})
    e->presliding_stiffness = 0.0;
}

VehicleParams radial_vehicle() {
  VehicleParams p = baseline_vehicle();
  // DECIDED: +20 % for the steering arms carried on the axles (the task's statement).
  p.wheelset_mass = 91.92 * kSlug;                     // m_W = 1.2 x 76.6
  p.wheelset_yaw_inertia = 538.2 * kSlugFootSquared;   // I_WZ = 1.2 x 448.5
  // DECIDED (representative, not from the thesis): elastomeric adapter pads of about
  // 40 kip/in in shear each way, the order of published steered-truck pads, soften the
  // primary by two orders; the arms give a shear stiffness of 100 kip/in between the
  // axles, for stability, and a bending stiffness well below the conventional truck's warp
  // stiffness (4.0e6 ft-lb/rad), so that the wheelsets can align radially.
  p.primary_longitudinal.stiffness = 480000.0 * kPoundForcePerFoot;  // k_PX, 40 kip/in
  p.primary_lateral.stiffness = 480000.0 * kPoundForcePerFoot;       // k_PY, 40 kip/in
  p.interaxle_shear_stiffness = 1200000.0 * kPoundForcePerFoot;      // k_S, 100 kip/in
  p.interaxle_bending_stiffness = 1000000.0 * kFootPoundForce;       // k_B (lbf*ft/rad)
  return p;
}

TrackLayout baseline_track() {
  TrackLayout t;
  t.tangent_length = 10.0 * kFoot;
  t.spiral_length = 150.0 * kFoot;
  t.curve_length = 500.0 * kFoot;
  // Chord definition (thesis section 2.4, SUBROUTINE INITIAL): a 100 ft chord subtends the
  // degree of curve, so 1/R = sin(D/2) / 50 ft: R = 2292 ft for 2.5 degrees.
  t.curvature = std::sin(0.5 * (2.5 * kDegree)) / (50.0 * kFoot);
  // 50 ft/s is the curve's balancing speed: zero cant deficiency sets the superelevation.
  const double speed = 50.0 * kFoot, cant_deficiency = 0.0 * kDegree;
  t.superelevation = speed * speed * t.curvature / kGravity - cant_deficiency;
  return t;
}

RunConditions baseline_run(const VehicleParams& vehicle) {
  RunConditions r;
  r.speed = 50.0 * kFoot;  // 50 ft/s
  // The lead truck starts at s = 0 (SUBROUTINE CURVE: DIS(1) = 0, DIS(2) = -L).
  r.carbody_start_position = -vehicle.half_truck_spacing;
  return r;
}

// DECIDED: the thesis's tables (Heller and Law) are lost; this is a new AAR-style 1:20
// tapered freight wheel on a new AREMA-style rail head (baseline.yaml).
NewFreightShapes new_freight_shapes() {
  const double taper = 0.05;                           // 1:20
  const double flange_clearance = 0.375 * kInch;       // each side, at the gauge line, wheelset centred
  const double track_gauge = 56.5 * kInch;             // standard gauge
  const double gauge_depth = 0.625 * kInch;            // gauge measured 5/8 in below the top of rail
  NewRailShape rail;
  rail.gauge_face_position = 0.5 * track_gauge;
  rail.head_width = 2.9375 * kInch;                    // 136RE head, 2 15/16 in
  rail.crown_radius = 10.0 * kInch;
  rail.corner_radius = 0.5 * kInch;
  NewWheelShape wheel;
  wheel.tape_line_radius = 18.0 * kInch;               // 36 in wheel of a 100-ton car
  wheel.taper = taper;
  wheel.flange_angle = 75.0 * kDegree;                 // AAR flank angle
  wheel.flange_height = 1.0 * kInch;                   // above the tape line
  wheel.throat_radius = 0.75 * kInch;
  // Tape line over the crown point whose slope equals the taper: the centred wheelset
  // then rolls on its tape-line radius.
  wheel.tape_line_position = rail.gauge_face_position + 0.5 * rail.head_width -
                             rail.crown_radius * std::sin(std::atan(taper));
  wheel.flank_position = flank_position_for_clearance(wheel, rail, flange_clearance, gauge_depth);
  return {wheel, rail};
}

const ContactTableData& new_freight_wheel_table() {
  static const ContactTableData table = [] {
    const NewFreightShapes s = new_freight_shapes();
    RigidContactOptions opt;
    opt.step = 0.05 * kMillimetre;
    opt.max_shift = 1.0 * kInch;  // cut short where the contact reaches the flange top
    ContactTableData d = solve_rigid_contact(NewWheelProfile(s.wheel), NewRailProfile(s.rail), opt).data;
    d.source = "new freight wheel on new rail (analytic)";
    return d;
  }();
  return table;
}

std::shared_ptr<const WheelRailSide> new_freight_wheel_elastic() {
  static const std::shared_ptr<const WheelRailSide> side = [] {
    const NewFreightShapes s = new_freight_shapes();
    ElasticContactOptions o;
    o.steel = {2.1e11, 0.28};  // the case format's default steel (design/input/case.hpp)
    return std::make_shared<const WheelRailSide>(NewWheelProfile(s.wheel), NewRailProfile(s.rail), o);
  }();
  return side;
}

FreightCar ThesisCase::make_car(bool elastic) const {
  auto table = std::make_shared<const ContactTable>(contact_table, flange_contact_angle);
  ModelOptions o;
  if (elastic) o.elastic_contact = new_freight_wheel_elastic();
  return FreightCar(vehicle, Track(track), table, run, o);
}

namespace {

ThesisCase on_baseline_track(VehicleParams vehicle) {
  ThesisCase c;
  c.vehicle = std::move(vehicle);
  c.track = baseline_track();
  c.run = baseline_run(c.vehicle);
  c.contact_table = new_freight_wheel_table();
  c.flange_contact_angle = kNewFreightWheelFlangeAngle;
  // 6 s: the trailing truck (37.2 ft behind the lead) leaves the spiral at 3.9 s; the rest
  // shows the settling in the body of the curve.
  SimulationOptions& so = c.simulation;
  so.duration = 6.0;
  so.output_interval = 1.0 * kMillisecond;
  so.adaptive.relative_tolerance = 1e-6;
  so.adaptive.absolute_tolerance = 1e-9;
  so.adaptive.max_step = 10.0 * kMillisecond;
  // The stiff integrator; see model/README.md, "Integrators".
  so.stiff.relative_tolerance = 3e-4;
  so.stiff.displacement_tolerance = 3e-6;  // m or rad
  so.stiff.rate_tolerance = 3e-4;          // m/s or rad/s
  so.stiff.max_step = 50.0 * kMillisecond;
  so.stiff.max_order = 2;
  so.stiff.events = true;  // restart at flange onsets and track section boundaries
  // DECIDED: the thesis's DT1, DT2 are not given. The stiffest mode off the flange is the
  // longitudinal creep damping of the spin perturbation (2 r0^2 f33 / (V I_WY) = 1600/s at
  // 50 ft/s), which RK4 integrates stably up to 2.78/1600 = 1.7 ms; 1 ms keeps a margin.
  // On the flange the contact and rail stiffen further; a quarter of it.
  so.rk4_step = 1.0 * kMillisecond;
  so.thesis_off_flange_step = 1.0 * kMillisecond;
  so.thesis_on_flange_step = 0.25 * kMillisecond;
  return c;
}

}  // namespace

ThesisCase baseline_case() {
  ThesisCase c = on_baseline_track(baseline_vehicle());
  // DECIDED: 10 ms. The thesis's program kept 105 output points a run (XPRINT(12,105));
  // 600 here. Peak forces and wear work sampled every 10 ms differ from 1 ms sampling by
  // less than 0.02 % (bench/README.md), and each sample costs a contact solution.
  c.simulation.output_interval = 10.0 * kMillisecond;
  // DECIDED: the stiff integrator, 20 times faster than the thesis's RK4 at 0.75 ms for
  // the same peak forces, angles of attack and wear work (model/README.md, "Integrators").
  c.simulation.integrator = IntegratorKind::bdf;
  return c;
}

ThesisCase coulomb_case() {
  ThesisCase c = on_baseline_track(coulomb_vehicle());
  // As coulomb.yaml: still Dormand-Prince, the closest to RK4 at 1e-5 s on this
  // stick-slip run (a fit runs BDF at 1e-7: results/calibration/study.yaml).
  c.simulation.integrator = IntegratorKind::adaptive;
  return c;
}

ThesisCase radial_case() {
  ThesisCase c = on_baseline_track(radial_vehicle());
  c.simulation.integrator = IntegratorKind::bdf;
  // DECIDED: tighter than the baseline's: at 3e-4 this case's small peak angles of attack
  // were up to 4.6 % off RK4 at 1e-5 s; at 3e-5 within 0.62 % (bench/integrator_accuracy --case).
  c.simulation.stiff.relative_tolerance = 3e-5;
  c.simulation.stiff.displacement_tolerance = 3e-7;  // m or rad
  c.simulation.stiff.rate_tolerance = 3e-5;          // m/s or rad/s
  return c;
}

}  // namespace truckopt::testing
