// The Ceres module, libtruckopt_ceres.so (module_loader.hpp): the fit itself.
#include "calibration.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <Eigen/Dense>
#include <ceres/ceres.h>
#include <ceres/covariance.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>
#include <glog/logging.h>

namespace truckopt {

namespace {

// theta -> SI
std::vector<double> values_of(const DesignSpace& space, const double* theta) {
  std::vector<double> v(space.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = space.variables()[i].log_scale ? std::exp(theta[i]) : theta[i];
  return v;
}

std::unique_ptr<ceres::LossFunction> make_loss(const CalibrationOptions& o) {
  switch (o.loss) {
    case RobustLoss::none: return nullptr;
    case RobustLoss::huber: return std::make_unique<ceres::HuberLoss>(o.loss_scale);
    case RobustLoss::cauchy: return std::make_unique<ceres::CauchyLoss>(o.loss_scale);
  }
  return nullptr;
}

// The residuals of one scenario: one simulation, every channel and sample. Ceres applies
// a loss function to a whole residual block's squared norm, and a block here is a whole
// trace, so the robust loss is applied per sample in here instead: each residual r becomes
// sign(r) sqrt(rho(r^2)), whose squares sum to the robust cost.
struct ScenarioResiduals {
  const VehicleParams* base;
  const DesignSpace* space;
  const CalibrationTarget* target;
  std::shared_ptr<const ceres::LossFunction> loss;
  bool operator()(double const* const* parameters, double* residuals) const {
    const auto sim = simulated_channels(space->with_values(*base, values_of(*space, parameters[0])), *target);
    std::size_t k = 0;
    for (std::size_t c = 0; c < sim.size(); ++c)
      for (std::size_t i = 0; i < sim[c].size(); ++i, ++k) {
        double r = (sim[c][i] - target->values[c][i]) / target->sigma[c];
        if (loss) {
          double rho[3];
          loss->Evaluate(r * r, rho);
          r = std::copysign(std::sqrt(rho[0]), r);
        }
        residuals[k] = r;
        if (!std::isfinite(r)) return false;
      }
    return true;
  }
};

std::string fmt_factor(double f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", f);
  return buf;
}

// One Ceres problem over theta: a residual block per scenario and the bounds.
struct Fit {
  ceres::Problem problem;
  ceres::Solver::Summary summary;
};

void build(Fit& f, std::vector<double>& theta, const std::vector<double>& lower, const std::vector<double>& upper,
           const VehicleParams& base, const DesignSpace& space, const std::vector<CalibrationTarget>& targets,
           const CalibrationOptions& o, int& m) {
  ceres::NumericDiffOptions diff;
  diff.relative_step_size = o.relative_step;
  const std::shared_ptr<const ceres::LossFunction> loss = make_loss(o);
  m = 0;
  for (const CalibrationTarget& t : targets) {
    auto* cost = new ceres::DynamicNumericDiffCostFunction<ScenarioResiduals, ceres::CENTRAL>(
        new ScenarioResiduals{&base, &space, &t, loss}, ceres::TAKE_OWNERSHIP, diff);
    cost->AddParameterBlock(static_cast<int>(theta.size()));
    const int rows = static_cast<int>(t.channels.size() * t.abscissa.size());
    cost->SetNumResiduals(rows);
    m += rows;
    f.problem.AddResidualBlock(cost, nullptr, theta.data());
  }
  for (std::size_t i = 0; i < theta.size(); ++i) {
    f.problem.SetParameterLowerBound(theta.data(), static_cast<int>(i), lower[i]);
    f.problem.SetParameterUpperBound(theta.data(), static_cast<int>(i), upper[i]);
  }
}

void solve(Fit& f, const CalibrationOptions& o) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.num_threads = std::max(1, o.threads);
  so.function_tolerance = 1e-8;
  so.parameter_tolerance = 1e-6;  // of theta: 0.0001 % in a log parameter
  so.logging_type = ceres::SILENT;
  // The projected line search that keeps steps inside the bounds: bisection needs no
  // gradient at its trial points (cubic interpolation would difference the traces again).
  so.line_search_interpolation_type = ceres::BISECTION;
  ceres::Solve(so, &f.problem, &f.summary);
}

std::string iterations_table(const ceres::Solver::Summary& summary) {
  std::string out = "iteration  cost  cost_change  step_norm  tr_radius  line_search_iterations  successful\n";
  for (const ceres::IterationSummary& it : summary.iterations)
    out += std::to_string(it.iteration) + "  " + std::to_string(it.cost) + "  " + std::to_string(it.cost_change) +
           "  " + std::to_string(it.step_norm) + "  " + std::to_string(it.trust_region_radius) + "  " +
           std::to_string(it.line_search_iterations) + "  " + (it.step_is_successful ? "yes" : "no") + "\n";
  return out;
}

// The parameters' uncertainty at the fit: the residual variance, each free parameter's
// variance over every direction of the Jacobian (an unseen direction, singular value below
// 1e-7 of the largest, counting as infinite), and Ceres's covariance (DENSE_SVD, so a
// rank-deficient problem is reported, not a crash) scaled by the residual variance.
// A Jacobian or residual that is not finite at the fit (a sigma so small that its residuals
// overflow) gives no uncertainty at all: Eigen's and Ceres's SVDs of it crashed. It is
// reported as unavailable, with the reason.
struct Assessment {
  double residual_variance = 0.0;
  std::vector<double> full_variance;  // per parameter; infinite when unseen
  std::vector<double> covariance;     // n x n, scaled
  bool covariance_ok = false;
  std::string unavailable;  // why there is no uncertainty at all; empty when there is
};

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

Assessment assess(Fit& f, std::vector<double>& theta, int m, int threads) {
  const std::size_t n = theta.size();
  Assessment a;
  double cost = 0.0;
  std::vector<double> res;
  ceres::CRSMatrix crs;
  const bool evaluated = f.problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, &res, nullptr, &crs);
  double ss = 0.0;
  for (double v : res) ss += v * v;
  const int dof = m - static_cast<int>(n);
  a.residual_variance = dof > 0 ? ss / dof : std::numeric_limits<double>::quiet_NaN();
  a.full_variance.assign(n, std::numeric_limits<double>::infinity());
  a.covariance.assign(n * n, std::numeric_limits<double>::quiet_NaN());
  if (!evaluated || !all_finite(res) || !all_finite(crs.values) || !std::isfinite(a.residual_variance)) {
    a.unavailable = "the residuals or their derivatives are not finite numbers at the fit (is a trace's sigma "
                    "far smaller than its channel's values?)";
    return a;
  }
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int row = 0; row < crs.num_rows; ++row)
    for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k) J(row, crs.cols[k]) = crs.values[k];
  if (J.cols() == static_cast<Eigen::Index>(n) && J.cols() > 0) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
    const Eigen::VectorXd sv = svd.singularValues();
    for (std::size_t c = 0; c < n; ++c) {
      double v = 0.0;
      for (Eigen::Index k = 0; k < sv.size(); ++k) {
        const double vik = svd.matrixV()(static_cast<Eigen::Index>(c), k);
        if (std::abs(vik) < 1e-3) continue;
        v += sv(k) > 1e-7 * sv(0) ? a.residual_variance * vik * vik / (sv(k) * sv(k))
                                  : std::numeric_limits<double>::infinity();
      }
      a.full_variance[c] = v;
    }
  }
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;  // drop directions below min_reciprocal_condition_number
  co.num_threads = threads;
  ceres::Covariance covariance(co);
  const std::vector<std::pair<const double*, const double*>> blocks{{theta.data(), theta.data()}};
  a.covariance_ok = covariance.Compute(blocks, &f.problem) &&
                    covariance.GetCovarianceBlock(theta.data(), theta.data(), a.covariance.data());
  for (double& c : a.covariance) c *= a.residual_variance;  // Ceres assumes unit-variance residuals
  return a;
}

// Whether the traces determine a parameter: its 95 % interval (from every direction)
// within the factor either way (log) and within its bounds; the reason when not.
std::optional<std::string> undetermined(const DesignVariable& v, double full_variance, double factor) {
  const double half = 1.959964 * std::sqrt(full_variance);
  if (!std::isfinite(half)) return "the traces do not change when it changes (a null direction of the Jacobian)";
  if (v.log_scale && half > std::log(factor))
    return "its 95 % interval would span a factor " + fmt_factor(std::exp(half)) + " either way";
  const double range = v.log_scale ? std::log(v.upper / v.lower) : v.upper - v.lower;
  if (2 * half > range) return std::string("its 95 % interval would be wider than its bounds");
  return std::nullopt;
}

// Ceres logs through glog: uninitialised, glog prints a banner, and a rank-deficient
// covariance warns on stderr in several lines. Everything it would say, the calibration
// reports itself (the summary, the undetermined parameters), so only fatal errors remain.
void quiet_ceres_logging() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging("truckopt");
    FLAGS_minloglevel = google::GLOG_FATAL;
  });
}

// The arguments are checked by calibrate (calibration.cpp) before the module opens.
CalibrationResult fit_parameters(const VehicleParams& base, const DesignSpace& space,
                                 const std::vector<CalibrationTarget>& targets, const std::vector<double>& start,
                                 const CalibrationOptions& o) {
  quiet_ceres_logging();
  const std::size_t n = space.size();
  std::vector<double> theta(n), lower(n), upper(n);
  for (std::size_t i = 0; i < n; ++i) {
    const DesignVariable& v = space.variables()[i];
    const double x = std::clamp(start[i], v.lower, v.upper);
    theta[i] = v.log_scale ? std::log(x) : x;
    lower[i] = v.log_scale ? std::log(v.lower) : v.lower;
    upper[i] = v.log_scale ? std::log(v.upper) : v.upper;
  }

  CalibrationResult r;
  int m = 0;
  Fit fit;
  build(fit, theta, lower, upper, base, space, targets, o, m);
  solve(fit, o);
  const ceres::Solver::Summary& last = fit.summary;
  r.initial_cost = last.initial_cost;
  r.report = last.FullReport() + "\n" + iterations_table(last);
  const int iterations = static_cast<int>(last.iterations.size()) - 1;
  const Assessment a = assess(fit, theta, m, o.threads);

  r.final_cost = last.final_cost;
  r.iterations = iterations;
  r.converged = last.termination_type == ceres::CONVERGENCE;
  r.termination = last.message;
  r.residuals = m;
  r.residual_variance = a.residual_variance;
  if (!a.unavailable.empty())
    r.warnings.push_back("no covariance: " + a.unavailable);
  else if (!a.covariance_ok)
    r.warnings.push_back("Ceres could not compute the covariance (rank deficient at the fit)");

  const std::vector<double> fitted = values_of(space, theta.data());
  for (std::size_t i = 0; i < n; ++i) {
    const DesignVariable& v = space.variables()[i];
    FittedParameter p;
    p.name = v.name;
    p.initial = std::clamp(start[i], v.lower, v.upper);
    p.fitted = fitted[i];
    p.log_scale = v.log_scale;
    const std::optional<std::string> why = a.unavailable.empty()
                                               ? undetermined(v, a.full_variance[i], o.undetermined_factor)
                                               : "no uncertainty: " + a.unavailable;
    if (why) {
      p.determined = false;
      p.why_undetermined = *why;
      r.warnings.push_back(v.name + ": undetermined by these traces: " + p.why_undetermined);
    } else {
      const double se = std::sqrt(a.covariance[i * n + i]);
      p.standard_error = std::isfinite(se) ? se : std::sqrt(a.full_variance[i]);
      const double h = 1.959964 * *p.standard_error;
      p.lower95 = v.log_scale ? p.fitted * std::exp(-h) : p.fitted - h;
      p.upper95 = v.log_scale ? p.fitted * std::exp(h) : p.fitted + h;
    }
    r.parameters.push_back(p);
  }
  r.correlation.assign(n, std::vector<double>(n, std::numeric_limits<double>::quiet_NaN()));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (r.parameters[i].determined && r.parameters[j].determined)
        r.correlation[i][j] = a.covariance[i * n + j] / std::sqrt(a.covariance[i * n + i] * a.covariance[j * n + j]);
  if (!r.converged) r.warnings.push_back("Ceres did not converge: " + r.termination);
  return r;
}

constexpr CeresModule kModule{&fit_parameters};

}  // namespace
}  // namespace truckopt

extern "C" const truckopt::CeresModule* truckopt_ceres_module() { return &truckopt::kModule; }
