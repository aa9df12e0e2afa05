#include "analysis/stability.hpp"

#include "contact/elastic_reference_sweep.hpp"
#include "contact/kalker_coefficients.hpp"
#include "illinois.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

namespace truckopt {

bool LinearisationOptions::IsValid(std::string* why) const {
  if (conicity_amplitude > 0 && friction_velocity > 0 && friction_angular_velocity > 0) return true;
  if (why) *why = "linearisation: amplitudes and reference velocities must be positive";
  return false;
}

namespace {

ContactTableData linear_table(const ContactTable& t, const LinearisationOptions& o) {
  // Slopes at the centre by central differences on the interpolated table.
  const double h = std::min(1e-5, 0.5 * std::min(t.y_max(), -t.y_min()));
  ContactGeometry a, b, c;
  t.evaluate(-h, a);
  t.evaluate(0.0, c);
  t.evaluate(+h, b);
  auto slope = [&](double va, double vb) { return (vb - va) / (2 * h); };
  double drl = slope(a.left.rolling_radius, b.left.rolling_radius);
  double drr = slope(a.right.rolling_radius, b.right.rolling_radius);
  if (o.profile == LinearisationOptions::Profile::equivalent_conicity) {
    // A symmetric cone: r_L - r_R = 2 lambda_e y.
    const double lambda = [&] {
      // Delta r first harmonic, computed as in conicity.cpp.
      constexpr int n = 720;
      double sum = 0.0;
      for (int k = 0; k < n; ++k) {
        const double th = 2.0 * M_PI * k / n;
        ContactGeometry g;
        if (!t.evaluate(o.conicity_amplitude * std::sin(th), g))
          throw std::invalid_argument("linearisation: conicity amplitude beyond the table");
        sum += (g.left.rolling_radius - g.right.rolling_radius) * std::sin(th);
      }
      return (2.0 * sum / n) / (2.0 * o.conicity_amplitude);
    }();
    drl = lambda;
    drr = -lambda;
  }
  const double ddl = slope(a.left.contact_angle, b.left.contact_angle);
  const double ddr = slope(a.right.contact_angle, b.right.contact_angle);
  const double dphi = slope(a.roll, b.roll);
  ContactTableData d;
  for (int i = -100; i <= 100; ++i) {
    const double y = 5e-4 * i;  // +-50 mm: a linear model has no flange
    d.y.push_back(y);
    d.r_left.push_back(c.left.rolling_radius + drl * y);
    d.r_right.push_back(c.right.rolling_radius + drr * y);
    d.delta_left.push_back(c.left.contact_angle + ddl * y);
    d.delta_right.push_back(c.right.contact_angle + ddr * y);
    d.roll.push_back(c.roll + dphi * y);
  }
  d.source = "linearised " + t.data().source;
  return d;
}

void viscous_equivalent(ConnectionElement& e, double velocity) {
  if (!(e.breakout > 0.0)) return;
  // The band caps it at the band's own slope; a stick element (no band) takes the
  // describing function alone.
  const double describing = 4.0 * e.breakout / (M_PI * velocity);
  e.damping += e.band > 0.0 ? std::min(describing, e.breakout / e.band) : describing;
  e.breakout = 0.0;
}

}  // namespace

FreightCar linearised_car(const VehicleParams& params, const ContactTable& table, double speed,
                          const LinearisationOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument(why);
  VehicleParams p = params;
  p.centreplate = p.friction_elements()[layout::kCentreBowl];  // the side bearings' friction with the bowl's
  p.side_bearing_preload = 0.0;
  viscous_equivalent(p.secondary_lateral, o.friction_velocity);
  viscous_equivalent(p.secondary_vertical, o.friction_velocity);
  viscous_equivalent(p.warp, o.friction_angular_velocity);
  viscous_equivalent(p.centreplate, o.friction_angular_velocity);
  TrackLayout tangent;
  tangent.tangent_length = 1e9;
  RunConditions run;
  run.speed = speed;
  ModelOptions mo;
  mo.creep_saturation = false;
  auto linear = std::make_shared<const ContactTable>(linear_table(table, o), table.flange_angle());
  return FreightCar(p, Track(tangent), linear, run, mo);
}

VehicleParams with_table_creep(const VehicleParams& p, const ContactTable& table,
                               const WheelRailSide* elastic) {
  if (p.creep_convention != CreepConvention::patch) return p;
  if (!elastic) throw std::invalid_argument("creep convention patch: the analysis needs the elastic contact's patches");
  const double wheel_load = p.static_wheel_load(kGravity);
  ElasticWheelsetGeometry g;
  if (elastic_reference(*elastic, 0.0, 0.0, wheel_load, 0.0, g) != PatchSearch::ok)
    throw std::invalid_argument("creep convention patch: no centred elastic contact");
  CreepCoefficients sum;
  double normal = 0.0;
  for (int k = 0; k < g.left.count; ++k) {
    const PatchGeometry& q = g.left.patch[k];
    const ReferencePatchLoad load = reference_patch_load(q, g.axle_height);
    if (!(load.normal > 0.0)) continue;
    const CreepCoefficients unit = patch_creep_coefficients(q.kalker, q.hertz.rolling_axis, q.hertz.lateral_axis,
                                                            elastic->options().steel.shear_modulus());
    const CreepCoefficients at = scale_to_load(unit, load.normal, 1.0);  // unit n: N^(1/3) = 1
    sum.lateral += at.lateral;
    sum.lateral_spin += at.lateral_spin;
    sum.spin += at.spin;
    sum.longitudinal += at.longitudinal;
    normal += load.normal;
  }
  // The centred tread carries the wheel's load on one patch: eq. 2.5 moves the sum from
  // that load to the table's N0.
  VehicleParams out = p;
  out.creep = scale_to_load(sum, wheel_load / std::cos(table.nominal_contact_angle()), normal);
  out.creep_convention = CreepConvention::wheel_load;
  return out;
}

StateMatrix state_matrix(const FreightCar& car) {
  Workspace ws = car.make_workspace();
  const State x0 = car.centred_equilibrium(ws);
  Eigen::Matrix<double, kStateCount, kStateCount> J;
  State fp, fm;
  for (int k = 0; k < kStateCount; ++k) {
    const double h = 1e-7;
    State xp = x0, xm = x0;
    xp[k] += h;
    xm[k] -= h;
    if (!car.derivatives(0.0, xp, fp, ws) || !car.derivatives(0.0, xm, fm, ws))
      throw std::runtime_error(std::string("state matrix: model not defined near the equilibrium (") +
                               to_string(ws.status) + ")");
    J.col(k) = (fp - fm) / (2 * h);
  }
  StateMatrix m;
  for (int k = 0; k < kStateCount; ++k)
    if (J.row(k).cwiseAbs().maxCoeff() > 0.0 || J.col(k).cwiseAbs().maxCoeff() > 0.0)
      m.states.push_back(k);
  const int n = static_cast<int>(m.states.size());
  m.A.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m.A(i, j) = J(m.states[i], m.states[j]);
  return m;
}

namespace {

// Each displacement state's body, motion and the inertia that weighs it (the mode's
// kinetic energy share is inertia * |component|^2).
struct Dof {
  std::string name;
  double inertia;
};

std::vector<Dof> dof_table(const VehicleParams& p) {
  using namespace layout;
  std::vector<Dof> t(kStateCount, Dof{"", 0.0});
  const char* ws_names[] = {"lead truck's lead wheelset", "lead truck's trailing wheelset",
                            "trailing truck's lead wheelset", "trailing truck's trailing wheelset"};
  for (int i = 0; i < kWheelsetCount; ++i) {
    t[kWheelsetBase[i] + kWsLateral] = {std::string(ws_names[i]) + " lateral", p.wheelset_mass};
    t[kWheelsetBase[i] + kWsYaw] = {std::string(ws_names[i]) + " yaw", p.wheelset_yaw_inertia};
  }
  const double d = p.half_sideframe_spacing;
  const double J = 2 * p.sideframe_mass * d * d + p.bolster_yaw_inertia;
  const char* tr_names[] = {"lead truck", "trailing truck"};
  for (int j = 0; j < kTruckCount; ++j) {
    t[kTruckBase[j] + kTrLateral] = {std::string(tr_names[j]) + " lateral", 2 * p.sideframe_mass};
    t[kTruckBase[j] + kTrYaw] = {std::string(tr_names[j]) + " yaw", 2 * p.sideframe_yaw_inertia + J};
    t[kTruckBase[j] + kTrWarp] = {std::string(tr_names[j]) + " warp", J};
  }
  t[kCarbodyBase + kCbLateral] = {"carbody lateral", p.carbody_mass + 2 * p.bolster_mass};
  t[kCarbodyBase + kCbRoll] = {"carbody roll", p.carbody_roll_inertia + 2 * p.bolster_roll_inertia};
  t[kCarbodyBase + kCbYaw] = {"carbody yaw", p.carbody_yaw_inertia +
                                                 2 * p.bolster_mass * p.half_truck_spacing * p.half_truck_spacing};
  return t;
}

// Eigenvalue l with its right eigenvector v (over m.states) as a Mode: frequency,
// damping and the bodies that hold most of its kinetic energy.
Mode describe_mode(std::complex<double> l, const Eigen::Ref<const Eigen::VectorXcd>& v,
                   const std::vector<Dof>& dofs, const std::vector<int>& states) {
  Mode mode;
  mode.eigenvalue = l;
  mode.frequency = l.imag() / (2 * M_PI);
  mode.damping_ratio = -l.real() / std::abs(l);
  // Energy shares of the displacement components.
  std::vector<std::pair<double, std::string>> share;
  double total = 0.0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const Dof& d = dofs[states[i]];
    if (d.inertia <= 0.0) continue;
    const double e = d.inertia * std::norm(v(static_cast<int>(i)));
    share.push_back({e, d.name});
    total += e;
  }
  std::sort(share.begin(), share.end(), [](auto& a, auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; i < std::min<std::size_t>(3, share.size()); ++i) {
    if (total <= 0.0 || share[i].first < 0.05 * total) break;
    if (i) mode.description += ", ";
    mode.description += share[i].second + " " + std::to_string(int(std::round(100 * share[i].first / total))) + " %";
  }
  if (mode.description.empty()) mode.description = "rails";
  return mode;
}

// The eigenvalues modes() keeps: one of each pair, the rigid modes left out.
bool kept(std::complex<double> l) { return l.imag() >= 0.0 && std::abs(l) >= 1e-9; }

// The index of the kept eigenvalue with the largest real part, or -1 when none is kept.
int least_stable(const Eigen::VectorXcd& values) {
  int top = -1;
  for (int k = 0; k < values.size(); ++k)
    if (kept(values[k]) && (top < 0 || values[k].real() > values[top].real())) top = k;
  return top;
}

// The eigenvalue of A nearest mu with its right and left eigenvectors v and w (held from
// the last call: each iteration starts from them), by two passes of inverse iteration on
// one factorisation; false when the pair is not an eigenpair to 1e-8 of A's size.
bool eigenpair_near(const Eigen::MatrixXd& A, std::complex<double> mu, std::complex<double>& lambda,
                    Eigen::VectorXcd& v, Eigen::VectorXcd& w) {
  const int n = static_cast<int>(A.rows());
  const Eigen::MatrixXcd Ac = A.cast<std::complex<double>>();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(Ac - mu * Eigen::MatrixXcd::Identity(n, n));
  for (int pass = 0; pass < 2; ++pass) {
    v = lu.solve(v);
    v /= v.norm();
    w = lu.adjoint().solve(w);
    w /= w.norm();
  }
  const std::complex<double> wv = w.dot(v);  // w^H v
  if (!(std::abs(wv) > 1e-12)) return false;
  lambda = w.dot(Ac * v) / wv;
  const double residual = (Ac * v - lambda * v).norm();
  return std::isfinite(residual) && residual <= 1e-8 * A.cwiseAbs().maxCoeff();
}

// A's least stable mode: its eigenvalue from the eigenvalues alone, its vectors by inverse
// iteration at it, nudged off it by a relative 1e-10 so that the factors stay finite (each
// pass shrinks every other component by 1e-10 or more); `refined` is the Rayleigh quotient
// and `accurate` eigenpair_near's verdict.
struct LeastStable {
  std::complex<double> value, refined;
  Eigen::VectorXcd right, left;
  bool accurate = false;
};
// A's least stable kept eigenvalue, from the eigenvalues alone; empty if A has no modes.
std::optional<std::complex<double>> least_stable_value(const Eigen::MatrixXd& A) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, /*computeEigenvectors=*/false);
  const int top = least_stable(es.eigenvalues());
  if (top < 0) return std::nullopt;
  return es.eigenvalues()[top];
}

// The pair of A's least stable eigenvalue `value` (from least_stable_value).
LeastStable least_stable_pair(const Eigen::MatrixXd& A, std::complex<double> value) {
  const int n = static_cast<int>(A.rows());
  LeastStable p{value, 0.0, Eigen::VectorXcd::Ones(n), Eigen::VectorXcd::Ones(n)};
  p.accurate = eigenpair_near(A, p.value * (1.0 + 1e-10) + 1e-12, p.refined, p.right, p.left);
  return p;
}

// The mode of m's least stable eigenvalue `value` (least_stable_value(m.A)).
Mode least_stable_mode(const VehicleParams& params, const StateMatrix& m,
                       const std::optional<std::complex<double>>& value) {
  if (!value) throw std::runtime_error("least stable mode: the state matrix has no modes");
  const LeastStable p = least_stable_pair(m.A, *value);
  return describe_mode(p.value, p.right, dof_table(params), m.states);
}

}  // namespace

std::vector<Mode> modes(const FreightCar& car, const StateMatrix& m) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(m.A);
  const Eigen::MatrixXcd vectors = es.eigenvectors();  // assembled on each call: once
  const std::vector<Dof> dofs = dof_table(car.params());
  std::vector<Mode> out;
  for (int k = 0; k < es.eigenvalues().size(); ++k)
    if (kept(es.eigenvalues()[k])) out.push_back(describe_mode(es.eigenvalues()[k], vectors.col(k), dofs, m.states));
  std::sort(out.begin(), out.end(),
            [](const Mode& a, const Mode& b) { return a.eigenvalue.real() > b.eigenvalue.real(); });
  return out;
}

Mode least_stable_mode(const VehicleParams& params, const StateMatrix& m) {
  return least_stable_mode(params, m, least_stable_value(m.A));
}

SpeedDependentStateMatrix::SpeedDependentStateMatrix(const VehicleParams& params, const ContactTable& table,
                                                     const LinearisationOptions& o, double v_low,
                                                     double v_high) {
  if (!(v_low > 0.0 && v_high > v_low))
    throw std::invalid_argument("state matrix over speed: need 0 < v_low < v_high");
  const double v[3] = {v_low, std::sqrt(v_low * v_high), v_high};
  StateMatrix m[3];
  for (int k = 0; k < 3; ++k) m[k] = state_matrix(linearised_car(params, table, v[k], o));
  states_ = m[0].states;
  if (m[1].states != states_ || m[2].states != states_)
    throw std::runtime_error("state matrix over speed: the moving states differ between speeds");
  // Each element's (a0, a1, a2) from a0 + v a1 + a2 / v at the three speeds.
  Eigen::Matrix3d basis;
  for (int k = 0; k < 3; ++k) basis.row(k) << 1.0, v[k], 1.0 / v[k];
  const Eigen::Matrix3d inverse = basis.inverse();
  a0_ = inverse(0, 0) * m[0].A + inverse(0, 1) * m[1].A + inverse(0, 2) * m[2].A;
  a1_ = inverse(1, 0) * m[0].A + inverse(1, 1) * m[1].A + inverse(1, 2) * m[2].A;
  a2_ = inverse(2, 0) * m[0].A + inverse(2, 1) * m[1].A + inverse(2, 2) * m[2].A;
}

double least_stable_real_part(const Eigen::MatrixXd& A) {
  const std::optional<std::complex<double>> value = least_stable_value(A);
  return value ? value->real() : -std::numeric_limits<double>::infinity();
}

namespace {

struct HopfPoint {
  double speed;
  std::complex<double> eigenvalue;
  Eigen::VectorXcd shape;
};

// Where the mode least stable at `hi` (its eigenvalue `top` there) crosses the imaginary
// axis, by Newton's method on Re lambda(V) with d lambda / dV = w^H A'(V) v / w^H v; empty
// if the iteration leaves [lo, hi], loses its mode or does not settle.
std::optional<HopfPoint> hopf_point(const SpeedDependentStateMatrix& A, double lo, double hi,
                                    std::complex<double> top) {
  LeastStable p = least_stable_pair(A.at(hi), top);
  if (!p.accurate) return std::nullopt;
  std::complex<double> lambda = p.refined;
  Eigen::VectorXcd &v = p.right, &w = p.left;
  double V = hi;
  for (int it = 0; it < 10; ++it) {
    const std::complex<double> slope = w.dot(A.derivative(V).cast<std::complex<double>>() * v) / w.dot(v);
    if (!(slope.real() > 0.0)) return std::nullopt;  // not rising through the axis here
    const double step = -lambda.real() / slope.real();
    const double next = V + step;
    if (!(next > lo && next < hi)) return std::nullopt;
    V = next;
    if (!eigenpair_near(A.at(V), lambda + slope * step, lambda, v, w)) return std::nullopt;
    if (std::abs(step) < 1e-9 * V) return HopfPoint{V, lambda, v};
  }
  return std::nullopt;
}

}  // namespace

LinearCriticalSpeed linear_critical_speed(const VehicleParams& params, const ContactTable& table,
                                          const LinearisationOptions& o,
                                          const std::vector<double>& speeds, double tolerance,
                                          bool scan_modes) {
  if (speeds.size() < 2) throw std::invalid_argument("linear critical speed: need two speeds");
  if (!(speeds.front() > 0.0) || !std::is_sorted(speeds.begin(), speeds.end()) || speeds.front() == speeds.back())
    throw std::invalid_argument("linear critical speed: speeds must be positive and ascending");
  const SpeedDependentStateMatrix A(params, table, o, speeds.front(), speeds.back());
  LinearCriticalSpeed r;
  std::optional<std::complex<double>> last;  // the least stable eigenvalue growth() last found
  auto growth = [&](double v) {
    ++r.eigen_solutions;
    last = least_stable_value(A.at(v));
    return last ? last->real() : -std::numeric_limits<double>::infinity();
  };
  // The modes, with their shapes, of the car at speed v (its own car for the dof table).
  auto modes_at = [&](double v) {
    return modes(linearised_car(params, table, v, o), StateMatrix{A.at(v), A.states()});
  };
  // The least stable mode of the state matrix Av, from its least stable eigenvalue (growth()
  // has it for the speed it last solved).
  auto mode_of = [&](const Eigen::MatrixXd& Av, const std::optional<std::complex<double>>& value) {
    return least_stable_mode(params, StateMatrix{Av, A.states()}, value);
  };
  if (scan_modes)
    for (double v : speeds) r.scan.push_back({v, modes_at(v)});
  double lo = 0.0, hi = 0.0, g_lo = 0.0, g_hi = 0.0;
  std::complex<double> top;  // the least stable eigenvalue at hi
  bool bracket = false;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const double g = growth(speeds[i]);
    if (g > 0.0) {
      if (i == 0) {
        r.status = LinearCriticalSpeed::Status::unstable_at_lowest_speed;
        r.speed = speeds[0];
        r.mode = mode_of(A.at(speeds[0]), last);
        return r;
      }
      hi = speeds[i];
      g_hi = g;
      top = *last;
      bracket = true;
      break;
    }
    lo = speeds[i];
    g_lo = g;
  }
  if (!bracket) {
    r.status = LinearCriticalSpeed::Status::stable_in_range;
    r.speed = speeds.back();
    r.mode = mode_of(A.at(speeds.back()), last);
    return r;
  }
  // The crossing of the mode least stable at hi, taken when every mode is stable just
  // below it: the growth rate changes sign there, and within the tolerance.
  if (const std::optional<HopfPoint> hopf = hopf_point(A, lo, hi, top);
      hopf && growth(std::max(lo, hopf->speed - 0.5 * tolerance)) < 0.0) {
    r.status = LinearCriticalSpeed::Status::found;
    r.speed = hopf->speed;
    r.mode = describe_mode(hopf->eigenvalue, hopf->shape, dof_table(params), A.states());
    return r;
  }
  // The growth rate is continuous in speed but kinks where the least stable mode changes:
  // a bracketing method.
  const Bracket crossing = illinois(growth, lo, hi, g_lo, g_hi, tolerance, 0.0, 100);
  r.status = LinearCriticalSpeed::Status::found;
  r.speed = 0.5 * (crossing.lo + crossing.hi);
  const Eigen::MatrixXd unstable = A.at(crossing.hi);  // the unstable side
  r.mode = mode_of(unstable, least_stable_value(unstable));
  return r;
}

}  // namespace truckopt
