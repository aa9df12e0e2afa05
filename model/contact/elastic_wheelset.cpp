#include "contact/elastic_wheelset.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/small_linear.hpp"

namespace truckopt {
namespace {

// cos(angle) of a patch's contact plane from its slope, tan(angle): no libm call.
double plane_cosine(const PatchGeometry& q) { return 1.0 / std::sqrt(1.0 + q.rail_slope * q.rail_slope); }

// A wheel's patches as the wheelset sees them (+1 for the left wheel, -1 for the right,
// whose patches are held mirrored), with what the axle height's iteration needs of each:
// the vertical force per vertical penetration^(3/2) (N = C (p cos gamma)^(3/2) acts along
// the contact normal, its vertical part is N cos gamma) and the penetration at which that
// patch alone would carry the load.
struct Wheel {
  const WheelPatches& patches;
  double side;
  double vertical[kMaxPatchesPerWheel] = {};
  double alone[kMaxPatchesPerWheel] = {};
  Wheel(const WheelPatches& P, double side_, double load) : patches(P), side(side_) {
    for (int k = 0; k < P.count; ++k) {
      const double c = plane_cosine(P.patch[k]);
      vertical[k] = P.patch[k].hertz_stiffness * c * c * std::sqrt(c);
      // A patch faded out to weight 0 (elastic_geometry.cpp) cannot carry the load alone.
      alone[k] = vertical[k] > 0.0 ? std::cbrt((load / vertical[k]) * (load / vertical[k]))
                                   : std::numeric_limits<double>::infinity();
    }
  }
};

// The axle height at which one wheel carries `load` with the roll moved by `droll` from
// that of its patches, and the load-weighted sensitivities of that height to the roll and
// to the wheelset's lateral position.
struct WheelHeight {
  double height = 0.0, per_roll = 0.0, per_lateral = 0.0;
};

bool axle_height(const Wheel& w, double droll, double load, WheelHeight& out) {
  const WheelPatches& P = w.patches;
  if (P.count == 0) return false;  // no patch: the wheel has left its rail
  // From the lowest patch that can carry load alone (the others only add load): V(zeta)
  // is convex and falling in zeta, so Newton's method from this side converges
  // monotonically (in one step where that patch is the only one loaded).
  double q[kMaxPatchesPerWheel] = {};
  int lowest = -1;
  for (int k = 0; k < P.count; ++k) {
    q[k] = P.patch[k].gap + w.side * P.patch[k].gap_roll * droll;
    if (std::isfinite(w.alone[k]) && (lowest < 0 || q[k] < q[lowest])) lowest = k;
  }
  if (lowest < 0) return false;
  double zeta = -q[lowest] - w.alone[lowest];
  double sum_w = 0.0, sum_ws = 0.0, sum_wt = 0.0;
  for (int it = 0; it < 60; ++it) {
    double V = 0.0;
    sum_w = sum_ws = sum_wt = 0.0;
    for (int k = 0; k < P.count; ++k) {
      const double p = -(zeta + q[k]);
      if (!(p > 0.0)) continue;
      const double root = std::sqrt(p);
      V += w.vertical[k] * p * root;
      const double wk = 1.5 * w.vertical[k] * root;
      sum_w += wk;
      sum_ws += wk * w.side * P.patch[k].gap_roll;
      sum_wt += wk * -w.side * P.patch[k].rail_slope;  // d gap / d y_W
    }
    if (!(sum_w > 0.0)) return false;
    const double step = (V - load) / sum_w;
    zeta += step;
    if (std::abs(step) < 1e-14) break;
  }
  out.height = zeta;
  out.per_roll = -sum_ws / sum_w;
  out.per_lateral = -sum_wt / sum_w;
  return true;
}

// Both wheels' heights agree: F(droll) = zeta_L - zeta_R = 0, by Newton's method.
bool reference_roll(const WheelPatches& left, const WheelPatches& right, double load, double& droll,
                    WheelHeight& hl, WheelHeight& hr) {
  const Wheel L(left, +1.0, load), R(right, -1.0, load);
  droll = 0.0;
  for (int it = 0; it < 30; ++it) {
    if (!axle_height(L, droll, load, hl) || !axle_height(R, droll, load, hr)) return false;
    const double F = hl.height - hr.height, dF = hl.per_roll - hr.per_roll;
    if (!(std::abs(dF) > 0.0)) return false;
    const double step = -F / dF;
    droll += step;
    if (std::abs(step) < 1e-14) {
      return axle_height(L, droll, load, hl) && axle_height(R, droll, load, hr);
    }
  }
  return false;
}

// The patches found at one roll carried along their minima to the roll droll away (a
// roll of -droll in the right wheel's mirrored frame): their points, radii and offsets to
// first order, their gaps at the partial rate gap_roll (the gap is stationary in the wheel
// point). Their plane angles, Hertz shapes and Kalker coefficients stay as found (over a
// micrometre the angle turns by at most 1e-4 rad, on a 13 mm gauge corner), so the
// equilibrium solved with them is the one handed on. `points` false: the points stay.
void move_to_roll(WheelPatches& P, double side, double droll, bool points) {
  const double d = side * droll;
  for (int k = 0; k < P.count; ++k) {
    PatchGeometry& q = P.patch[k];
    q.gap += q.gap_roll * d;
    q.wheel_angle -= d;
    if (!points) continue;
    q.wheel_y += q.per_roll * d;
    q.rail_y += q.rail_y_per_roll * d;
    q.lateral += q.rail_y_per_roll * d;
    q.height += q.height_per_roll * d;
    q.rolling_radius += q.radius_per_roll * d;
  }
}

}  // namespace

PatchSearch elastic_reference(const WheelRailSide& side, double shift_left, double shift_right,
                              double wheel_load, double roll_guess, ElasticWheelsetGeometry& out) {
  // The patches are searched at a roll and carried along their minima to the reference
  // roll droll away (move_to_roll). They serve while none is carried farther than
  // kCarried, and are searched again at the roll reached beyond it: on a tread (0.7 m/rad)
  // up to 1.4e-6 rad of roll, on a flange (1-5 m/rad) 2e-7 to 1e-6 rad. Next to a
  // minimum's birth or end its rate grows without bound and first order fails: there the
  // searches are bounded, and the last one's patches serve where they were found, only
  // their gaps moved (a few micrometres off, as the rolls of successive searches converge).
  constexpr double kCarried = 1e-6;  // m
  constexpr int kSearches = 4;
  auto fastest = [](const WheelPatches& P) {  // m/rad
    double v = 0.0;
    for (int k = 0; k < P.count; ++k) v = std::max(v, std::abs(P.patch[k].per_roll));
    return v;
  };
  double roll = roll_guess;
  for (int search = 0; search < kSearches; ++search) {
    if (side.find(shift_left, roll, out.left) != PatchSearch::ok ||
        side.find(-shift_right, -roll, out.right) != PatchSearch::ok)
      return PatchSearch::off_profile;
    double droll = 0.0;
    WheelHeight hl, hr;
    if (!reference_roll(out.left, out.right, wheel_load, droll, hl, hr)) return PatchSearch::off_profile;
    const bool carry = std::abs(droll) * std::max(fastest(out.left), fastest(out.right)) < kCarried;
    if (carry || search + 1 == kSearches) {
      move_to_roll(out.left, +1.0, droll, carry);
      move_to_roll(out.right, -1.0, droll, carry);
      out.roll = roll + droll;
      out.axle_height = hl.height;
      // d phi / dy_W from F(phi, y_W) = 0: -(dF/dy) / (dF/dphi).
      out.roll_slope = -(hl.per_lateral - hr.per_lateral) / (hl.per_roll - hr.per_roll);
      return PatchSearch::ok;
    }
    roll += droll;
  }
  return PatchSearch::off_profile;
}

namespace {

// What the dynamic stage holds fixed of a patch: its creepages, offset and plane, and the
// constants of its forces as powers of n = N^(1/3) (the semi-axes grow as n): Kalker's
// coefficients f33 = k_long n^2, f11 = k_lat n^2, f12 = k_lat_spin n^3, f22 = k_spin n^4.
struct PatchMotion {
  Creepage xi;
  double lateral;          // signed contact offset y_k from the wheelset centre, m
  double c, s;             // cosine and sine of the contact plane's angle
  double normal_constant;  // N = this * (vertical penetration)^(3/2)
  double cube_root;        // n = this * (vertical penetration)^(1/2)
  double k_long, k_lat, k_lat_spin, k_spin;
};

// A patch's creep forces at n = N^(1/3), saturated, and their derivatives in n.
struct PatchCreep {
  CreepForce f, df;
};

PatchCreep creep_at(const PatchMotion& pm, double n, double friction, bool saturate) {
  const double n2 = n * n, n3 = n2 * n, n4 = n3 * n;
  const Creepage& xi = pm.xi;
  PatchCreep c;
  c.f.longitudinal = -pm.k_long * n2 * xi.longitudinal;
  c.f.lateral = -pm.k_lat * n2 * xi.lateral - pm.k_lat_spin * n3 * xi.spin;
  c.f.spin_moment = pm.k_lat_spin * n3 * xi.lateral - pm.k_spin * n4 * xi.spin;
  c.df.longitudinal = -2.0 * pm.k_long * n * xi.longitudinal;
  c.df.lateral = -2.0 * pm.k_lat * n * xi.lateral - 3.0 * pm.k_lat_spin * n2 * xi.spin;
  c.df.spin_moment = 3.0 * pm.k_lat_spin * n2 * xi.lateral - 4.0 * pm.k_spin * n3 * xi.spin;
  const double magnitude = std::sqrt(c.f.longitudinal * c.f.longitudinal + c.f.lateral * c.f.lateral);
  if (!saturate || !(magnitude > 0.0)) return c;
  // epsilon(x), x = |F| / (mu N), N = n^3.
  const double x = magnitude / (friction * n3);
  const double d_magnitude = (c.f.longitudinal * c.df.longitudinal + c.f.lateral * c.df.lateral) / magnitude;
  const double dx = d_magnitude / (friction * n3) - 3.0 * x / n;
  double slope;
  const double eps = saturation_of_ratio(x, slope), deps = slope * dx;
  c.df.longitudinal = deps * c.f.longitudinal + eps * c.df.longitudinal;
  c.df.lateral = deps * c.f.lateral + eps * c.df.lateral;
  c.df.spin_moment = deps * c.f.spin_moment + eps * c.df.spin_moment;
  c.f.longitudinal *= eps;
  c.f.lateral *= eps;
  c.f.spin_moment *= eps;
  return c;
}

// A patch's forces in the track frame (A.26-A.37 with its angle), from its creep forces
// and normal force; linear in both, so it serves their derivatives too.
struct TrackForces {
  double fx, fy, fz, mx, my, mz, ny, nz;
};

TrackForces to_track(const CreepForce& f, double N, double c, double s, double side, double psi) {
  return {f.longitudinal - f.lateral * psi * c,  f.longitudinal * psi + f.lateral * c,
          side * f.lateral * s,                  side * f.spin_moment * psi * s,
          -side * f.spin_moment * s,             f.spin_moment * c,
          -side * N * s,                         N * c};
}

// The forces at unknowns u = (axle height change, roll change, lateral acceleration), the
// residuals of the vertical, roll and lateral equations and their Jacobian (exact: every
// force depends on u through the patches' penetrations alone). Newton's iterations need
// only r and J; `out`, the wheels' and patches' forces, is written (kReport) once, at the
// solution: the same arithmetic, so the same bits.
struct Evaluation {
  const ElasticWheelsetGeometry& g;
  const WheelsetMotion& m;
  const WheelsetLoads& loads;
  const ElasticWheelRailParams& p;
  PatchMotion motion[2][kMaxPatchesPerWheel];

  template <bool kReport>
  void residual(const double u[3], WheelsetContact& out, double r[3], double J[3][3]) const {
    double Fy = 0.0, Fz = 0.0, Mx = 0.0, Mz = 0.0, My = 0.0;
    for (int i = 0; i < 3; ++i) J[i][0] = J[i][1] = J[i][2] = 0.0;
    const double psi = m.yaw;
    for (int w = 0; w < 2; ++w) {
      const WheelPatches& P = w == 0 ? g.left : g.right;
      const double side = w == 0 ? 1.0 : -1.0;
      WheelForces& F = w == 0 ? out.left : out.right;
      if constexpr (kReport) {
        F = WheelForces{};
        F.patch_count = P.count;
      }
      double most_load = -1.0, flange_most = -1e9;
      for (int k = 0; k < P.count; ++k) {
        const PatchGeometry& q = P.patch[k];
        const PatchMotion& pm = motion[w][k];
        const double pen = -(g.axle_height + u[0] + q.gap + side * q.gap_roll * u[1]);
        double N = 0.0, n = 0.0;
        PatchCreep creep{};
        TrackForces t{};
        if (pen > 0.0) {
          const double root = std::sqrt(pen);
          N = pm.normal_constant * pen * root;
          n = pm.cube_root * root;
          creep = creep_at(pm, n, p.friction_coefficient, p.saturate);
          t = to_track(creep.f, N, pm.c, pm.s, side, psi);
          // d/d pen: dN = 1.5 C sqrt(pen), dn = n / (2 pen).
          const double dn = 0.5 * n / pen;
          const CreepForce df{creep.df.longitudinal * dn, creep.df.lateral * dn, creep.df.spin_moment * dn};
          const TrackForces d = to_track(df, 1.5 * pm.normal_constant * root, pm.c, pm.s, side, psi);
          const double y = pm.lateral, z = q.height;
          const double dr[3] = {d.fz + d.nz, y * (d.fz + d.nz) - z * (d.fy + d.ny) + d.mx,
                                (d.fy + d.ny) / loads.mass};
          for (int i = 0; i < 3; ++i) {
            J[i][0] -= dr[i];
            J[i][1] -= dr[i] * side * q.gap_roll;
          }
        }
        const double y = pm.lateral, z = q.height;
        Fy += t.fy + t.ny;
        Fz += t.fz + t.nz;
        Mx += y * (t.fz + t.nz) - z * (t.fy + t.ny) + t.mx;
        if constexpr (!kReport) continue;
        const CreepForce& f = creep.f;
        Mz += -y * t.fx - y * psi * (t.fy + t.ny) + t.mz;
        My += -q.rolling_radius * t.fx + t.my;
        PatchForces& out_k = F.patches[k];
        F.normal += N;
        F.fx += t.fx; F.fy += t.fy; F.fz += t.fz;
        F.mx += t.mx; F.my += t.my; F.mz += t.mz;
        F.ny += t.ny; F.nz += t.nz;
        out_k.normal = N;
        out_k.angle = q.angle;
        out_k.wheel_y = q.wheel_y;
        out_k.rail_y = q.rail_y;
        out_k.rolling_radius = q.rolling_radius;
        out_k.penetration = pen > 0.0 ? pen * pm.c : 0.0;
        out_k.semi_axis_rolling = q.hertz.rolling_axis * n;
        out_k.semi_axis_lateral = q.hertz.lateral_axis * n;
        out_k.creepage = pm.xi;
        out_k.creep = f;
        out_k.fy = t.fy;
        out_k.ny = t.ny;
        out_k.wear_number = wear_number(f, pm.xi);
        F.wear_number += out_k.wear_number;
        if (N > most_load) {
          most_load = N;
          F.creepage = pm.xi;
          F.creep = f;
        }
        if (N > 0.0 && q.angle > flange_most) flange_most = q.angle;
      }
      if constexpr (kReport)
        F.contact_angle_track = flange_most > -1e9 ? flange_most : (P.count ? P.patch[0].angle : 0.0);
    }
    // The roll, like the height, is quasi-static: no I_WX phi_ddot (elastic_wheelset.hpp).
    r[0] = Fz - loads.vertical_load;
    r[1] = Mx - loads.roll_moment;
    r[2] = (loads.lateral_force + Fy) / loads.mass - u[2];
    J[2][2] = -1.0;
    if constexpr (kReport) {
      out.yaw_moment = Mz;
      out.spin_moment = My;
    }
  }
};

constexpr int kMaxIterations = 30;
constexpr double kRelativeTolerance = 1e-11;

}  // namespace

WheelsetContact solve_elastic_wheelset(const ElasticWheelsetGeometry& g, const WheelsetMotion& m,
                                       const WheelsetLoads& loads, const ElasticWheelRailParams& p) {
  Evaluation ev{g, m, loads, p, {}};
  const double V = m.speed, r0 = p.nominal_rolling_radius;
  const double lateral_slip = m.lateral_rate / V - m.yaw;
  const double spin_axis = 1.0 / r0 + m.spin_rate / V;
  const double yaw_rel = m.yaw_rate / V - m.curvature;
  for (int w = 0; w < 2; ++w) {
    const WheelPatches& P = w == 0 ? g.left : g.right;
    const double side = w == 0 ? 1.0 : -1.0;
    for (int k = 0; k < P.count; ++k) {
      const PatchGeometry& q = P.patch[k];
      PatchMotion& pm = ev.motion[w][k];
      const double y = side * q.lateral, r = q.rolling_radius, d = q.wheel_angle;
      pm.lateral = y;
      pm.c = plane_cosine(q);
      pm.s = q.rail_slope * pm.c;
      pm.normal_constant = q.hertz_stiffness * pm.c * std::sqrt(pm.c);
      // Its cube root from the Hertz compliance (hertz_stiffness = fade / compliance^(3/2)).
      pm.cube_root = std::sqrt(pm.c / q.hertz.compliance) * (q.fade == 1.0 ? 1.0 : std::cbrt(q.fade));
      // Kalker's coefficients at unit n: the semi-axes' constants (a = rolling_axis n).
      const CreepCoefficients unit =
          p.table_creep ? *p.table_creep
                        : patch_creep_coefficients(q.kalker, q.hertz.rolling_axis, q.hertz.lateral_axis,
                                                   p.creep_reduction * p.shear_modulus);
      pm.k_long = unit.longitudinal;
      pm.k_lat = unit.lateral;
      pm.k_lat_spin = unit.lateral_spin;
      pm.k_spin = unit.spin;
      // Creepages at this patch (A.41-A.50 with its own position, radius and angle).
      pm.xi.longitudinal = 1.0 + y * m.curvature - r / r0 - y * m.yaw_rate / V - r * m.spin_rate / V;
      pm.xi.lateral = (lateral_slip + r * m.roll_rate / V) / std::cos(d);
      pm.xi.spin = -side * std::sin(d) * spin_axis + std::cos(d) * yaw_rel;
    }
  }

  WheelsetContact out;
  const double scale_n = std::max(loads.vertical_load, 1.0);
  const double lever = std::max(g.left.count ? g.left.patch[0].lateral : 0.75, 0.1);
  const double scale_a = scale_n / loads.mass;
  // The scaled residual's Euclidean norm: Newton's direction descends it wherever the
  // Jacobian is regular, so the backtracking below always finds a decrease (the sum of
  // absolute values it replaced need not: on a worn flange at 79 degrees Newton's steps
  // cycled between two lateral accelerations for all 30 iterations).
  auto size_of = [&](const double r[3]) {
    const double a = r[0] / scale_n, b = r[1] / (scale_n * lever), c = r[2] / scale_a;
    return std::sqrt(a * a + b * b + c * c);
  };
  double u[3] = {0.0, 0.0, 0.0};
  double J[3][3], Jt[3][3];
  bool converged = false;
  int iterations = 0;
  double r[3];
  ev.residual<false>(u, out, r, J);
  for (int it = 1; it <= kMaxIterations; ++it) {
    iterations = it;
    const double size = size_of(r);
    if (size < kRelativeTolerance) {
      converged = true;
      break;
    }
    double du[3];
    newton_step3(J, r, du);
    // Backtracking: a full step can unload a wheel's only patch (its force is flat at zero
    // there, and the Jacobian singular); halve it until the residual falls. The accepted
    // trial's residual and Jacobian are the next iteration's.
    double t = 1.0;
    for (int half = 0; half < 12; ++half, t *= 0.5) {
      const double trial[3] = {u[0] + t * du[0], u[1] + t * du[1], u[2] + t * du[2]};
      double rt[3];
      ev.residual<false>(trial, out, rt, Jt);
      if (size_of(rt) < size || half == 11) {
        for (int i = 0; i < 3; ++i) u[i] = trial[i], r[i] = rt[i];
        std::copy(&Jt[0][0], &Jt[0][0] + 9, &J[0][0]);
        break;
      }
    }
  }
  ev.residual<true>(u, out, r, J);
  out.iterations = iterations;
  out.converged = converged;
  std::copy(&J[0][0], &J[0][0] + 9, &out.jacobian[0][0]);
  out.lateral_accel = u[2];
  out.wheel_lift = !(out.left.normal > 0.0) || !(out.right.normal > 0.0);
  // Flange climb: a loaded patch at the flange tip, or no quasi-static position at all
  // while a patch on the flank carries load (the wheel rises on its flange faster than
  // the equilibrium without vertical inertia can follow: on the worn pair at 79 degrees
  // the residual's least value stays at three quarters of the load).
  constexpr double kFlank = 65.0 * 3.14159265358979323846 / 180.0;  // rad, below every flank here
  for (int w = 0; w < 2; ++w) {
    const WheelForces& F = w == 0 ? out.left : out.right;
    for (int k = 0; k < F.patch_count; ++k) {
      const PatchForces& q = F.patches[k];
      if (q.normal > 0.0 && (std::abs(q.wheel_y - p.flange_tip) < p.flange_tip_margin || (!converged && q.angle > kFlank)))
        out.flange_climb = true;
    }
  }
  return out;
}

}  // namespace truckopt
