// The Ipopt module, libtruckopt_ipopt.so (module_loader.hpp).
#include "ipopt_solver.hpp"
#include "first_failure.hpp"

#include <stdexcept>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace truckopt {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class Nlp : public Ipopt::TNLP {
 public:
  Nlp(const Problem& p, std::vector<double> x0, const IpoptOptions& o)
      : p_(p), x0_(std::move(x0)), o_(o) {
    std::tie(lower_, upper_) = p_.get_bounds();
    n_ = x0_.size();
    m_ = p_.get_nic();
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = static_cast<Index>(n_);
    m = static_cast<Index>(m_);
    nnz_jac = static_cast<Index>(n_ * m_);  // dense
    nnz_h = 0;                              // limited-memory Hessian
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    for (std::size_t i = 0; i < n_; ++i) {
      xl[i] = lower_[i];
      xu[i] = upper_[i];
    }
    for (std::size_t j = 0; j < m_; ++j) {
      gl[j] = -std::numeric_limits<double>::infinity();
      gu[j] = 0.0;
    }
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (std::size_t i = 0; i < n_; ++i) x[i] = std::clamp(x0_[i], lower_[i], upper_[i]);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = at(x).fitness[0];
    return std::isfinite(f);
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    const Point& p = at(x, true);
    for (std::size_t i = 0; i < n_; ++i) g[i] = p.jacobian[i];  // row 0
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    const Point& p = at(x);
    for (std::size_t j = 0; j < m_; ++j) g[j] = p.fitness[1 + j];
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      for (std::size_t j = 0, k = 0; j < m_; ++j)
        for (std::size_t i = 0; i < n_; ++i, ++k) {
          rows[k] = static_cast<Index>(j);
          cols[k] = static_cast<Index>(i);
        }
      return true;
    }
    const Point& p = at(x, true);
    for (std::size_t j = 0, k = 0; j < m_; ++j)
      for (std::size_t i = 0; i < n_; ++i, ++k) values[k] = p.jacobian[(1 + j) * n_ + i];
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index, const Number*, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    using T = SolverStatus::Termination;
    switch (status) {
      case Ipopt::SUCCESS:
      case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      case Ipopt::FEASIBLE_POINT_FOUND: best_.status.termination = T::converged; break;
      case Ipopt::MAXITER_EXCEEDED: best_.status.termination = T::evaluation_limit; break;
      case Ipopt::CPUTIME_EXCEEDED: best_.status.termination = T::time_limit; break;
      case Ipopt::STOP_AT_TINY_STEP: best_.status.termination = T::roundoff_limited; break;
      case Ipopt::USER_REQUESTED_STOP: best_.status.termination = T::stopped; break;
      default: best_.status.termination = T::failed;
    }
    best_.status.code = static_cast<int>(status);
    best_.status.message = "ipopt status " + std::to_string(best_.status.code);
  }
  OptimizeResult result() const { return best_; }
  // What the problem threw, which ended the solve: Ipopt catches it and keeps a status.
  void rethrow_failure() const { failure_.rethrow(); }

 private:
  struct Point {
    std::vector<double> x, fitness, jacobian;  // jacobian: (1 + m) x n, row-major
  };

  const Point& at(const Number* xp, bool with_jacobian = false) {
    return failure_.guard([&]() -> const Point& { return evaluate_at(xp, with_jacobian); });
  }

  // The fitness at x (and, on request, its central-difference Jacobian, with one-sided
  // differences at the bounds), remembered for the callbacks that follow at the same x.
  const Point& evaluate_at(const Number* xp, bool with_jacobian) {
    const std::vector<double> x(xp, xp + n_);
    if (x != last_.x) {
      last_ = Point{x, p_.fitness(x), {}};
      ++best_.evaluations;
      double violation = 0.0;
      for (std::size_t j = 1; j < last_.fitness.size(); ++j) violation += std::max(0.0, last_.fitness[j]);
      const bool feasible = violation <= 1e-8;
      if ((feasible && (!best_.feasible || last_.fitness[0] < best_.f)) || best_.x.empty()) {
        best_.x = x;
        best_.f = last_.fitness[0];
        best_.feasible = feasible;
      }
    }
    if (with_jacobian && last_.jacobian.empty()) {
      const double h = o_.difference_step;
      std::vector<std::vector<double>> probes;
      std::vector<double> width(n_);
      for (std::size_t i = 0; i < n_; ++i) {
        std::vector<double> up = x, down = x;
        up[i] = std::min(x[i] + h, upper_[i]);
        down[i] = std::max(x[i] - h, lower_[i]);
        width[i] = up[i] - down[i];
        probes.push_back(up);
        probes.push_back(down);
      }
      // One batch: the problem runs the probes in parallel (threads, or MPI ranks).
      const std::vector<Evaluation> probed = p_.batch_fitness(probes);
      std::vector<std::vector<double>> values;
      for (const Evaluation& e : probed) values.push_back(e.fitness);
      best_.evaluations += static_cast<int>(probes.size());
      last_.jacobian.assign((1 + m_) * n_, 0.0);
      for (std::size_t i = 0; i < n_; ++i)
        for (std::size_t r = 0; r < 1 + m_; ++r)
          last_.jacobian[r * n_ + i] = (values[2 * i][r] - values[2 * i + 1][r]) / width[i];
    }
    return last_;
  }

  const Problem& p_;
  FirstFailure failure_;
  std::vector<double> x0_, lower_, upper_;
  IpoptOptions o_;
  std::size_t n_ = 0, m_ = 0;
  Point last_;
  OptimizeResult best_;
};

// The options are checked by minimize_ipopt (ipopt_options.cpp) before the module opens.
OptimizeResult minimize(const Problem& problem, const std::vector<double>& x0, const IpoptOptions& o) {
  Ipopt::SmartPtr<Nlp> nlp = new Nlp(problem, x0, o);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", o.tolerance);
  app->Options()->SetIntegerValue("max_iter", o.max_iterations);
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    OptimizeResult r;
    r.status = {SolverStatus::Termination::not_run, 0, "ipopt failed to initialise"};
    return r;
  }
  app->OptimizeTNLP(nlp);
  nlp->rethrow_failure();
  return nlp->result();
}

constexpr IpoptModule kModule{&minimize};

}  // namespace
}  // namespace truckopt

extern "C" const truckopt::IpoptModule* truckopt_ipopt_module() { return &truckopt::kModule; }
