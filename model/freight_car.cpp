#include "freight_car.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace truckopt {

const char* to_string(ModelStatus s) {
  switch (s) {
    case ModelStatus::ok: return "ok";
    case ModelStatus::wheel_lift: return "wheel lift";
    case ModelStatus::left_contact_table: return "left the contact table";
    case ModelStatus::not_finite: return "non-finite force or acceleration";
  }
  return "unknown";
}

FreightCar::FreightCar(VehicleParams params, Track track,
                       std::shared_ptr<const ContactTable> contact, RunConditions run,
                       ModelOptions options)
    : params_(params), track_(std::move(track)), contact_(std::move(contact)), run_(run) {
  wheel_rail_.saturate = options.creep_saturation;
  if (run_.deceleration > 0.0 && !(run_.final_speed > 0.0 && run_.final_speed < run_.speed))
    throw std::invalid_argument("vehicle: a speed ramp needs 0 < final_speed < speed");
  std::string why;
  if (!params_.IsValid(&why)) throw std::invalid_argument("vehicle: " + why);
  if (!contact_) throw std::invalid_argument("vehicle: no contact table");
  if (!(run_.speed > 0.0)) throw std::invalid_argument("vehicle: speed must be positive");
  wheel_rail_.creep = params_.creep;
  wheel_rail_.friction_coefficient = params_.friction_coefficient;
  wheel_rail_.half_contact_spacing = params_.half_contact_spacing;
  wheel_rail_.nominal_rolling_radius = contact_->nominal_rolling_radius();
  // N0 of eq. 2.5 per wheel: the static wheel load along the nominal contact normal. (The
  // listing's N0 is the whole axle load, which would scale the per-wheel coefficients of
  // Table 1 by 0.5^(2/3); see model/README.md.)
  wheel_rail_.nominal_wheel_load =
      params_.static_wheel_load(kGravity) / std::cos(contact_->nominal_contact_angle());
}

double FreightCar::speed(double t) const {
  if (!(run_.deceleration > 0.0)) return run_.speed;
  return std::max(run_.speed - run_.deceleration * t, run_.final_speed);
}

double FreightCar::carbody_position(double t) const {
  if (!(run_.deceleration > 0.0)) return run_.carbody_start_position + run_.speed * t;
  const double t_end = (run_.speed - run_.final_speed) / run_.deceleration;
  const double tr = std::min(t, t_end);
  return run_.carbody_start_position + run_.speed * tr - 0.5 * run_.deceleration * tr * tr +
         run_.final_speed * std::max(0.0, t - t_end);
}

namespace {

// Geometry of the track under each body and the track-frame terms it produces.
struct BodyTrack {
  TrackPoint tp;
  double cant_deficiency;       // phi_d = V^2 rho / g - phi_SE, rad
  double superelevation_rate;   // d phi_SE / dt
  double superelevation_accel;  // d^2 phi_SE / dt^2
  double frame_yaw_accel;       // V d rho / dt: the local frame's angular acceleration
                                // enters every yaw equation as psi_ddot - V rho_dot
};

BodyTrack body_track(const Track& track, double s, double V) {
  BodyTrack b;
  b.tp = track.at(s);
  b.cant_deficiency = V * V * b.tp.curvature / kGravity - b.tp.superelevation;
  b.superelevation_rate = V * b.tp.superelevation_slope;
  b.superelevation_accel = V * V * b.tp.superelevation_curvature;
  b.frame_yaw_accel = V * V * b.tp.curvature_slope;
  return b;
}

}  // namespace

bool FreightCar::wheelset_contact(int i, const State& x, double rail_left, double rail_right,
                                  const WheelsetMotion& motion, WheelsetLoads loads,
                                  Workspace& ws) const {
  const int base = layout::kWheelsetBase[i];
  const double y = x[base + layout::kWsLateral];
  ContactGeometry& g = ws.geometry[i];
  if (!contact_->evaluate(y - rail_left, y - rail_right, g)) return false;
  WheelsetMotion m = motion;
  m.roll_rate = g.roll_slope * motion.lateral_rate;
  loads.roll_slope = g.roll_slope;
  loads.roll_accel_offset += g.roll_curvature * motion.lateral_rate * motion.lateral_rate;
  Workspace::ContactMemo& memo = ws.memo[static_cast<std::size_t>(i)];
  auto same = [](const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  if (!(memo.car == this && same(memo.geometry, g) && same(memo.motion, m) &&
        same(memo.loads, loads))) {
    const bool warm = ws.warm_start_contact && memo.car == this;
    ws.contact[i] = solve_wheelset_contact(g, m, loads, wheel_rail_, warm ? &ws.contact[i] : nullptr);
    memo = {this, g, m, loads};
  }
  ws.rail_left[i] = rail_left;
  ws.rail_right[i] = rail_right;
  return true;
}

State FreightCar::centred_equilibrium(Workspace& ws) const {
  State x = State::Zero();
  const bool damped = params_.rail_lateral_stiffness > 0.0 && params_.rail_lateral_damping > 0.0;
  // The rail equation's fixed point k_T y = -F(y) (the tread's gravitational stiffness is
  // tiny against k_T, so the iteration contracts fast), and the spin perturbation that
  // balances the spin moments on the axle: beta'' = 0, found by Newton steps with the
  // longitudinal creep damping d beta''/d beta' = -2 r^2 f33 / (V I_WY).
  State dx;
  const double V = run_.speed, r0 = wheel_rail_.nominal_rolling_radius;
  for (int it = 0; it < 50; ++it) {
    if (!derivatives(0.0, x, dx, ws)) break;
    double change = 0.0;
    for (int i = 0; i < kWheelsetCount; ++i) {
      const int base = layout::kWheelsetBase[i];
      if (damped) {
        for (int side : {layout::kWsRailLeft, layout::kWsRailRight}) {
          const double step = dx[base + side] * params_.rail_lateral_damping /
                              params_.rail_lateral_stiffness;
          x[base + side] += step;
          change = std::max(change, std::abs(step));
        }
      }
      const double r = ws.geometry[i].left.rolling_radius;
      const double n = ws.contact[i].left.normal;
      const double f33 = scale_to_load(params_.creep, n, wheel_rail_.nominal_wheel_load).longitudinal;
      const double slope = 2.0 * r * r * f33 / (V * params_.wheelset_spin_inertia);
      const double step = dx[base + layout::kWsSpinRate] / slope;
      x[base + layout::kWsSpinRate] += step;
      change = std::max(change, std::abs(step) * r0 / V);
    }
    if (change < 1e-15) break;
  }
  return x;
}

void FreightCar::effective_excursions(int i, const State& x, double& left, double& right) const {
  const bool flexible = params_.rail_lateral_stiffness > 0.0 && params_.rail_lateral_damping > 0.0;
  const int base = layout::kWheelsetBase[i];
  const double y = x[base + layout::kWsLateral];
  left = y - (flexible ? x[base + layout::kWsRailLeft] : 0.0);
  right = y - (flexible ? x[base + layout::kWsRailRight] : 0.0);
}

bool FreightCar::any_wheel_on_flange(const State& x) const {
  for (int i = 0; i < kWheelsetCount; ++i) {
    double yl, yr;
    effective_excursions(i, x, yl, yr);
    ContactGeometry g;
    if (!contact_->evaluate(yl, yr, g)) return true;
    if (contact_->on_flange(g.left) || contact_->on_flange(g.right)) return true;
  }
  return false;
}

const ConnectionElement* FreightCar::secondary_elements(int k) const {
  const ConnectionElement* e[4] = {&params_.secondary_lateral, &params_.secondary_vertical,
                                   &params_.warp, &params_.centreplate};
  return e[k];
}

int FreightCar::event_count() const {
  int friction = 0;
  for (int k = 0; k < 4; ++k) friction += secondary_elements(k)->breakout > 0.0 ? 1 : 0;
  return 2 * kWheelsetCount + kTruckCount * friction;
}

bool FreightCar::event_margins(double t, const State& x, Workspace& ws, double* out) const {
  // A table without a flange on one side never reaches it: a margin that stays negative.
  auto finite = [](double onset, double fallback) { return std::isfinite(onset) ? onset : fallback; };
  const double onset_left = finite(contact_->flange_onset_left(), 1.0);
  const double onset_right = finite(contact_->flange_onset_right(), -1.0);
  for (int i = 0; i < kWheelsetCount; ++i) {
    double yl, yr;
    effective_excursions(i, x, yl, yr);
    *out++ = yl - onset_left;
    *out++ = onset_right - yr;
  }
  if (event_count() == 2 * kWheelsetCount) return true;
  // The secondary rates need the sideframes' roll from the contact table: the derivative
  // function works them out.
  State dx;
  if (!derivatives(t, x, dx, ws)) return false;
  for (int j = 0; j < kTruckCount; ++j)
    for (int k = 0; k < 4; ++k) {
      const ConnectionElement& e = *secondary_elements(k);
      if (e.breakout > 0.0) *out++ = std::abs(ws.secondary_rate[j][k]) - e.band;
    }
  return true;
}

std::vector<double> FreightCar::track_section_times(double duration) const {
  const double L = params_.half_truck_spacing, b = params_.half_wheelbase;
  const double offsets[] = {0.0, L, -L, L + b, L - b, -L + b, -L - b};
  std::vector<double> times;
  for (double boundary : track_.section_boundaries()) {
    for (double offset : offsets) {
      // carbody_position is increasing: bisect for the time the body reaches the boundary.
      auto ahead = [&](double t) { return carbody_position(t) + offset - boundary; };
      if (!(ahead(0.0) < 0.0 && ahead(duration) > 0.0)) continue;
      double lo = 0.0, hi = duration;
      for (int k = 0; k < 100 && hi - lo > 1e-12 * duration; ++k)
        (ahead(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
      times.push_back(hi);
    }
  }
  std::sort(times.begin(), times.end());
  return times;
}

bool FreightCar::derivatives(double t, const State& x, State& dx, Workspace& ws) const {
  using namespace layout;
  const VehicleParams& p = params_;
  ws.status = ModelStatus::ok;
  ws.failed_wheelset = -1;
  dx.setZero();

  const double V = speed(t), g = kGravity;
  // A speed ramp decelerates the axles' nominal spin Omega = V / r0 too; the spin
  // perturbation beta' is measured from it, so it sees -dOmega/dt.
  const double nominal_spin_accel =
      (run_.deceleration > 0.0 && V > run_.final_speed) ? -run_.deceleration / wheel_rail_.nominal_rolling_radius : 0.0;
  const double L = p.half_truck_spacing, b = p.half_wheelbase, d = p.half_sideframe_spacing;
  const double r0 = wheel_rail_.nominal_rolling_radius;
  const double spin_nominal = V / r0;  // Omega
  const double hS = p.sideframe_cg_height, hB = p.bolster_cg_height;
  const double hC = p.carbody_cg_height, hT = p.hinge_height;

  // --- Where each body is on the track -------------------------------------------------
  const double sC = carbody_position(t);
  const double lambda[kTruckCount] = {+1.0, -1.0};  // lead truck ahead of the carbody centre
  const BodyTrack trC = body_track(track_, sC, V);
  BodyTrack trT[kTruckCount], trW[kWheelsetCount];
  RelativeCentreline relT[kTruckCount], relW[kWheelsetCount];
  double sigma[kWheelsetCount];
  for (int j = 0; j < kTruckCount; ++j) {
    trT[j] = body_track(track_, sC + lambda[j] * L, V);
    relT[j] = relative_centreline(trT[j].tp, trC.tp, lambda[j] * L, V);
  }
  for (int i = 0; i < kWheelsetCount; ++i) {
    const int j = truck_of_wheelset(i);
    sigma[i] = is_leading_in_truck(i) ? +1.0 : -1.0;
    ws.position[i] = sC + lambda[j] * L + sigma[i] * b;
    trW[i] = body_track(track_, ws.position[i], V);
    relW[i] = relative_centreline(trW[i].tp, trT[j].tp, sigma[i] * b, V);
  }

  const int c = kCarbodyBase;
  const double yC = x[c + kCbLateral], phiC = x[c + kCbRoll], psiC = x[c + kCbYaw];
  const double vyC = x[c + kCbLateralRate], vphiC = x[c + kCbRollRate], vpsiC = x[c + kCbYawRate];

  // --- Rails: rigid, damped (states) or quasi-static (solved below) ----------------------
  const bool rigid_rails = !(p.rail_lateral_stiffness > 0.0);
  const bool damped_rails = !rigid_rails && p.rail_lateral_damping > 0.0;
  double rail_l[kWheelsetCount], rail_r[kWheelsetCount];
  for (int i = 0; i < kWheelsetCount; ++i) {
    const int base = kWheelsetBase[i];
    rail_l[i] = damped_rails ? x[base + kWsRailLeft] : 0.0;
    rail_r[i] = damped_rails ? x[base + kWsRailRight] : 0.0;
  }

  // Quasi-static rails couple the wheelsets' geometry (through the sideframe roll) to the
  // rail forces; a few passes settle them. Other rail models need one pass.
  const int passes = (rigid_rails || damped_rails) ? 1 : 4;
  double wheel_yaw[kWheelsetCount];
  double truck_lateral[kTruckCount], truck_yaw[kTruckCount], truck_warp[kTruckCount];
  double car_lateral = 0.0, car_roll = 0.0, car_yaw = 0.0;

  for (int pass = 0; pass < passes; ++pass) {
    // Wheelset roll from the contact table at the effective excursions (section 2.5).
    double roll[kWheelsetCount], roll_rate[kWheelsetCount];
    for (int i = 0; i < kWheelsetCount; ++i) {
      const int base = kWheelsetBase[i];
      const double y = x[base + kWsLateral];
      if (!contact_->evaluate(y - rail_l[i], y - rail_r[i], ws.geometry[i])) {
        ws.status = ModelStatus::left_contact_table;
        ws.failed_wheelset = i;
        return false;
      }
      roll[i] = ws.geometry[i].roll;
      roll_rate[i] = ws.geometry[i].roll_slope * x[base + kWsLateralRate];
    }

    car_lateral = car_roll = car_yaw = 0.0;
    WheelsetLoads loads[kWheelsetCount];
    WheelsetMotion motion[kWheelsetCount];
    for (int j = 0; j < kTruckCount; ++j) {
      const int tb = kTruckBase[j];
      const double yT = x[tb + kTrLateral], psiT = x[tb + kTrYaw], th = x[tb + kTrWarp];
      const double vyT = x[tb + kTrLateralRate], vpsiT = x[tb + kTrYawRate],
                   vth = x[tb + kTrWarpRate];
      const int w0 = 2 * j, w1 = 2 * j + 1;
      const double phiS = 0.5 * (roll[w0] + roll[w1]);
      const double vphiS = 0.5 * (roll_rate[w0] + roll_rate[w1]);

      // Wheelsets in the truck's frame.
      double yw[2], vyw[2], pw[2], vpw[2], f_primary[2], m_primary[2];
      for (int k = 0; k < 2; ++k) {
        const int i = w0 + k, base = kWheelsetBase[i];
        yw[k] = x[base + kWsLateral] + relW[i].offset;
        vyw[k] = x[base + kWsLateralRate] + relW[i].offset_rate;
        pw[k] = x[base + kWsYaw] + relW[i].heading;
        vpw[k] = x[base + kWsYawRate] + relW[i].heading_rate;
        // Primary lateral (B.27, B.38): bearing h_S below the sideframe CG.
        const double dy = yw[k] - (yT + sigma[i] * b * psiT + hS * phiS);
        const double dvy = vyw[k] - (vyT + sigma[i] * b * vpsiT + hS * vphiS);
        f_primary[k] = 2.0 * p.primary_lateral.force(dy, dvy);
        // Primary longitudinal at +-d (B.25, B.39): the sideframes move as psi_T + theta.
        const double dpsi = pw[k] - psiT - th, dvpsi = vpw[k] - vpsiT - vth;
        m_primary[k] = 2.0 * d * p.primary_longitudinal.force(d * dpsi, d * dvpsi);
      }
      // Interaxle shear and bending (B.29, B.30, B.38, B.39).
      const double shear = (yw[0] - b * pw[0]) - (yw[1] + b * pw[1]);
      const double f_shear[2] = {-p.interaxle_shear_stiffness * shear,
                                 +p.interaxle_shear_stiffness * shear};
      const double m_shear = b * p.interaxle_shear_stiffness * shear;
      const double bend = pw[1] - pw[0];
      const double m_bend[2] = {+p.interaxle_bending_stiffness * bend,
                                -p.interaxle_bending_stiffness * bend};

      // Secondary lateral (B.31): spring nest at the bolster height h_B above the axle.
      const double y_nest = yT + relT[j].offset - (hB - hS) * phiS;
      const double vy_nest = vyT + relT[j].offset_rate - (hB - hS) * vphiS;
      const double y_car = yC + lambda[j] * L * psiC + hT * phiC;
      const double vy_car = vyC + lambda[j] * L * vpsiC + hT * vphiC;
      const double f_secondary = 2.0 * p.secondary_lateral.force(y_nest - y_car, vy_nest - vy_car);
      // Secondary vertical at +-d (B.33): roll of the carbody on the sideframes.
      const double m_vertical =
          2.0 * d * p.secondary_vertical.force(d * (phiC - phiS), d * (vphiC - vphiS));
      // Warp (B.35) and centreplate (B.36): bolster yaw psi_T + theta.
      const double m_warp = p.warp.force(th, vth);
      const double cp = psiT + th + relT[j].heading - psiC;
      const double vcp = vpsiT + vth + relT[j].heading_rate - vpsiC;
      const double m_centreplate = p.centreplate.force(cp, vcp);
      ws.secondary_rate[j] = {vy_nest - vy_car, d * (vphiC - vphiS), vth, vcp};

      // Truck generalized forces (B.41-B.44 combined as B.45-B.47).
      truck_lateral[j] = -(f_primary[0] + f_primary[1]) + f_secondary +
                         2.0 * p.sideframe_mass *
                             (g * trT[j].cant_deficiency + (r0 + hS) * trT[j].superelevation_accel);
      truck_yaw[j] = -b * (f_primary[0] - f_primary[1]) - (m_primary[0] + m_primary[1]) +
                     m_centreplate;
      truck_warp[j] = -(m_primary[0] + m_primary[1]) + m_centreplate + m_warp;

      // Carbody generalized forces from this truck's bolster (virtual work of the forces
      // at the bolster, which moves laterally by y_C + lambda L psi_C + h_T phi_C).
      const double bolster_ext =
          p.bolster_mass * (g * trT[j].cant_deficiency + (r0 + hB) * trT[j].superelevation_accel);
      car_lateral += -f_secondary + bolster_ext;
      car_roll += hT * (-f_secondary + bolster_ext) + m_vertical;
      car_yaw += lambda[j] * L * (-f_secondary + bolster_ext) - m_centreplate;

      // Loads on each wheelset for its contact solution.
      const double carried_height = p.sideframe_mass * hS + 0.5 * p.bolster_mass * hB +
                                    0.25 * p.carbody_mass * (hB + hC);
      const double m_carried = p.carried_mass_per_wheelset();
      for (int k = 0; k < 2; ++k) {
        const int i = w0 + k, base = kWheelsetBase[i];
        const BodyTrack& tw = trW[i];
        WheelsetLoads& ld = loads[i];
        ld.mass = p.wheelset_mass;
        ld.roll_inertia = p.wheelset_yaw_inertia;
        ld.lateral_force = f_primary[k] + f_shear[k] +
                           p.wheelset_mass * (g * tw.cant_deficiency + r0 * tw.superelevation_accel);
        ld.vertical_load = (p.wheelset_mass + m_carried) *
                               (g + V * V * tw.tp.curvature * tw.tp.superelevation) +
                           p.wheelset_mass * p.half_contact_spacing * tw.superelevation_accel;
        // Load transfer (A.10, A.20; the listing's AXLEM): the carried weight and its
        // lateral inertia-gravity load at the carried bodies' centres of gravity.
        const double e_side = yT + sigma[i] * b * psiT - yw[k];
        const double e_bolster = y_car - relT[j].offset - yw[k];
        const double e_car = e_bolster - hC * phiC;
        const double load_transfer =
            g * (carried_height * (tw.cant_deficiency - roll[i]) + p.sideframe_mass * e_side +
                 0.5 * p.bolster_mass * e_bolster + 0.25 * p.carbody_mass * e_car);
        const double spin = spin_nominal + x[base + kWsSpinRate];
        ld.roll_moment = -p.wheelset_spin_inertia * spin *
                             (x[base + kWsYawRate] - V * tw.tp.curvature) +
                         load_transfer;
        ld.roll_accel_offset = tw.superelevation_accel;
        WheelsetMotion& mo = motion[i];
        mo.lateral_rate = x[base + kWsLateralRate];
        mo.yaw = x[base + kWsYaw];
        mo.yaw_rate = x[base + kWsYawRate];
        mo.spin_rate = x[base + kWsSpinRate];
        mo.speed = V;
        mo.curvature = tw.tp.curvature;
        wheel_yaw[i] = m_primary[k] + m_shear + m_bend[k];
      }
    }

    // --- Wheel/rail forces -------------------------------------------------------------
    double rail_change = 0.0;
    for (int i = 0; i < kWheelsetCount; ++i) {
      if (rigid_rails || damped_rails) {
        if (!wheelset_contact(i, x, rail_l[i], rail_r[i], motion[i], loads[i], ws)) {
          ws.status = ModelStatus::left_contact_table;
          ws.failed_wheelset = i;
          return false;
        }
        continue;
      }
      // Quasi-static rails: k_T y_rail = force of the wheel on the rail, by Newton.
      const double kT = p.rail_lateral_stiffness;
      double yl = rail_l[i], yr = rail_r[i];
      auto residual = [&](double al, double ar, double& r1, double& r2) {
        if (!wheelset_contact(i, x, al, ar, motion[i], loads[i], ws)) return false;
        r1 = kT * al + ws.contact[i].left.lateral();
        r2 = kT * ar + ws.contact[i].right.lateral();
        return true;
      };
      for (int it = 0; it < 20; ++it) {
        double r1, r2, a1, a2, b1, b2;
        const double h = 1e-7;
        if (!residual(yl, yr, r1, r2) || !residual(yl + h, yr, a1, a2) ||
            !residual(yl, yr + h, b1, b2)) {
          ws.status = ModelStatus::left_contact_table;
          ws.failed_wheelset = i;
          return false;
        }
        const double j11 = (a1 - r1) / h, j21 = (a2 - r2) / h;
        const double j12 = (b1 - r1) / h, j22 = (b2 - r2) / h;
        const double det = j11 * j22 - j12 * j21;
        const double dl = (-r1 * j22 + r2 * j12) / det, dr = (-r2 * j11 + r1 * j21) / det;
        yl += dl;
        yr += dr;
        if (std::abs(dl) + std::abs(dr) < 1e-11) break;  // 0.01 nm
      }
      if (!wheelset_contact(i, x, yl, yr, motion[i], loads[i], ws)) {
        ws.status = ModelStatus::left_contact_table;
        ws.failed_wheelset = i;
        return false;
      }
      rail_change = std::max(rail_change, std::abs(yl - rail_l[i]) + std::abs(yr - rail_r[i]));
      rail_l[i] = yl;
      rail_r[i] = yr;
    }
    if (rail_change < 1e-11) break;
  }

  // --- Accelerations -------------------------------------------------------------------
  for (int i = 0; i < kWheelsetCount; ++i) {
    const int base = kWheelsetBase[i];
    const WheelsetContact& wc = ws.contact[i];
    if (!wc.converged) ++ws.normal_force_nonconverged;
    if (wc.wheel_lift) {
      ws.status = ModelStatus::wheel_lift;
      ws.failed_wheelset = i;
      return false;
    }
    const double spin = spin_nominal + x[base + kWsSpinRate];
    const double roll_rate = ws.geometry[i].roll_slope * x[base + kWsLateralRate];
    dx[base + kWsLateral] = x[base + kWsLateralRate];
    dx[base + kWsYaw] = x[base + kWsYawRate];
    dx[base + kWsLateralRate] = wc.lateral_accel;
    // Yaw (B.39) with the gyroscopic moment of the spinning axle as it rolls (A.9).
    dx[base + kWsYawRate] =
        (wheel_yaw[i] + wc.yaw_moment -
         p.wheelset_spin_inertia * spin * (roll_rate + trW[i].superelevation_rate)) /
            p.wheelset_yaw_inertia +
        trW[i].frame_yaw_accel;
    dx[base + kWsSpinRate] = wc.spin_moment / p.wheelset_spin_inertia - nominal_spin_accel;  // A.17
    if (damped_rails) {  // eq. 2.13: the wheel pushes the rail with minus its rail force
      dx[base + kWsRailLeft] =
          -(p.rail_lateral_stiffness * x[base + kWsRailLeft] + wc.left.lateral()) /
          p.rail_lateral_damping;
      dx[base + kWsRailRight] =
          -(p.rail_lateral_stiffness * x[base + kWsRailRight] + wc.right.lateral()) /
          p.rail_lateral_damping;
    }
  }
  const double J = 2.0 * p.sideframe_mass * d * d + p.bolster_yaw_inertia;
  for (int j = 0; j < kTruckCount; ++j) {
    const int tb = kTruckBase[j];
    dx[tb + kTrLateral] = x[tb + kTrLateralRate];
    dx[tb + kTrYaw] = x[tb + kTrYawRate];
    dx[tb + kTrWarp] = x[tb + kTrWarpRate];
    dx[tb + kTrLateralRate] = truck_lateral[j] / (2.0 * p.sideframe_mass);
    // (2 I_SZ + J)(psi'' - V rho') + J theta'' = Q_psi ;  J (psi'' + theta'' - V rho') = Q_theta
    const double psi_dd = trT[j].frame_yaw_accel +
                          (truck_yaw[j] - truck_warp[j]) / (2.0 * p.sideframe_yaw_inertia);
    dx[tb + kTrYawRate] = psi_dd;
    dx[tb + kTrWarpRate] = truck_warp[j] / J + trT[j].frame_yaw_accel - psi_dd;
  }
  {
    // Carbody and bolsters: lateral and roll coupled through the hinge offsets (B.58, B.59),
    // yaw with the bolsters' masses at +-L (B.60).
    const double mC = p.carbody_mass, mB = p.bolster_mass;
    const double car_ext = mC * (g * trC.cant_deficiency + (r0 + hB + hC) * trC.superelevation_accel);
    const double Qy = car_lateral + car_ext;
    const double Qphi = car_roll + car_ext * (hT - hC) + mC * g * hC * phiC -
                        (p.carbody_roll_inertia + 2.0 * p.bolster_roll_inertia) *
                            trC.superelevation_accel;
    const double Qpsi = car_yaw;
    const double Myy = mC + 2.0 * mB;
    const double Myp = mC * (hT - hC) + 2.0 * mB * hT;
    const double Mpp = p.carbody_roll_inertia + 2.0 * p.bolster_roll_inertia +
                       mC * (hT - hC) * (hT - hC) + 2.0 * mB * hT * hT;
    const double det = Myy * Mpp - Myp * Myp;
    dx[c + kCbLateral] = vyC;
    dx[c + kCbRoll] = vphiC;
    dx[c + kCbYaw] = vpsiC;
    dx[c + kCbLateralRate] = (Mpp * Qy - Myp * Qphi) / det;
    dx[c + kCbRollRate] = (Myy * Qphi - Myp * Qy) / det;
    dx[c + kCbYawRate] =
        Qpsi / (p.carbody_yaw_inertia + 2.0 * mB * L * L) + trC.frame_yaw_accel;
  }
  if (!dx.allFinite()) {
    ws.status = ModelStatus::not_finite;
    return false;
  }
  return true;
}

}  // namespace truckopt
