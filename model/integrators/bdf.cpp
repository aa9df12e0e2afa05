#include "bdf.hpp"

#include "newton_system.hpp"
#include "serial_vector_ops.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <Eigen/Core>

namespace truckopt {

namespace {

// CVODE's linear solver: the Newton system of newton_system.hpp, in place of an LU of all
// n states (SUNDIALS' own took a third of a curve entry; Eigen's, of the 54 states, a
// tenth of a default run's instructions).
SUNLinearSolver make_newton_solver(SUNContext context, NewtonSystem* system) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (!s) return nullptr;
  s->content = system;  // owned by Bdf::Sundials
  s->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
  s->ops->setup = [](SUNLinearSolver self, SUNMatrix) -> int {
    return static_cast<NewtonSystem*>(self->content)->factorise() ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
  };
  s->ops->solve = [](SUNLinearSolver self, SUNMatrix, N_Vector x, N_Vector b, realtype) -> int {
    N_VScale(1.0, b, x);
    static_cast<NewtonSystem*>(self->content)->solve(N_VGetArrayPointer(x));
    return SUNLS_SUCCESS;
  };
  s->ops->free = [](SUNLinearSolver self) -> int {
    self->content = nullptr;
    SUNLinSolFreeEmpty(self);
    return SUNLS_SUCCESS;
  };
  return s;
}

}  // namespace

struct Bdf::Sundials {
  // The last difference-quotient Jacobian, kept here rather than in CVODE's saved copy
  // (its copy and scale-add of dense matrices took 5 % of a curve entry). A column whose
  // right-hand side failed leaves it half written: not valid until formed again.
  Eigen::MatrixXd jacobian_saved;
  bool jacobian_valid = false;
  std::unique_ptr<NewtonSystem> newton;
  bool wrong_pair = false;  // a kinematic pair's position row was not its rate's
  SUNContext context = nullptr;
  N_Vector y = nullptr, scratch = nullptr, atol = nullptr;
  SUNMatrix newton_matrix = nullptr;  // CVODE wants one; the Newton system holds its own
  SUNLinearSolver solver = nullptr;
  void* cvode = nullptr;
  bool initialised = false;
  double t_stop = std::numeric_limits<double>::quiet_NaN();

  ~Sundials() {
    if (cvode) CVodeFree(&cvode);
    if (solver) SUNLinSolFree(solver);
    if (newton_matrix) SUNMatDestroy(newton_matrix);
    for (N_Vector v : {y, scratch, atol})
      if (v) N_VDestroy(v);
    if (context) SUNContext_Free(&context);
  }
};

struct BdfCallbacks {
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    Bdf& b = *static_cast<Bdf*>(user);
    const bool ok = b.rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), b.user_);
    if (!ok) return 1;  // recoverable: CVODE shortens the step
    const double* d = N_VGetArrayPointer(ydot);
    for (int i = 0; i < b.n_; ++i)
      if (!std::isfinite(d[i])) return 1;
    return 0;
  }
  static int roots(realtype t, N_Vector y, realtype* out, void* user) {
    Bdf& b = *static_cast<Bdf*>(user);
    return b.roots_(t, N_VGetArrayPointer(y), out, b.user_) ? 0 : -1;
  }
  // Difference-quotient Jacobian, one column per state (CVODE's own would do the same;
  // this one counts its right-hand sides and chooses the increments).
  static bool jacobian(Bdf& b, realtype t, N_Vector y, N_Vector fy, N_Vector tmp, Eigen::MatrixXd& J) {
    const int n = b.n_;
    double* x = N_VGetArrayPointer(y);
    const double* f0 = N_VGetArrayPointer(fy);
    double* f1 = N_VGetArrayPointer(tmp);
    for (int j = 0; j < n; ++j) {
      // sqrt(machine epsilon) of the state, or of the size below which error control
      // treats it as zero (absolute over relative tolerance).
      const double xj = x[j];
      const double scale = std::max(std::abs(xj), b.opt_.absolute_tolerance[j] / b.opt_.relative_tolerance);
      const double inc = 1.5e-8 * scale;
      x[j] = xj + inc;
      ++b.jacobian_rhs_;
      const bool ok = b.rhs_(t, x, f1, b.user_);
      x[j] = xj;
      if (!ok) return false;
      double* col = J.col(j).data();
      for (int i = 0; i < n; ++i) col[i] = (f1[i] - f0[i]) / inc;
    }
    return true;
  }
  // The Newton system of I - gamma J, with a new J when CVODE judges the last one stale
  // (jok false). CVODE's matrix A is left as it is: no solver reads it.
  static int linear_system(realtype t, N_Vector y, N_Vector fy, SUNMatrix, booleantype jok,
                           booleantype* jcur, realtype gamma, void* user, N_Vector tmp, N_Vector, N_Vector) {
    Bdf& b = *static_cast<Bdf*>(user);
    Bdf::Sundials& s = *b.s_;
    *jcur = SUNFALSE;
    if (!jok || !s.jacobian_valid) {
      s.jacobian_valid = false;
      if (!jacobian(b, t, y, fy, tmp, s.jacobian_saved)) return 1;  // recoverable
      if (!s.newton->set_jacobian(s.jacobian_saved)) {
        s.wrong_pair = true;
        return -1;  // unrecoverable: step() says why
      }
      s.jacobian_valid = true;
      ++b.jacobians_;
      *jcur = SUNTRUE;
    }
    s.newton->form(gamma);
    return 0;
  }
  // CVODE reports failures through its return codes, which step() turns into
  // message(); its own printing to stderr is silenced here.
  static void quiet(int, const char*, const char*, char*, void*) {}
};

Bdf::Bdf(int n, BdfOptions options)
    : n_(n), opt_(std::move(options)), s_(new Sundials) {
  if (static_cast<int>(opt_.absolute_tolerance.size()) != n)
    throw std::invalid_argument("BDF: one absolute tolerance per state is needed");
  if (SUNContext_Create(nullptr, &s_->context) != 0) throw std::runtime_error("SUNContext_Create");
  s_->y = N_VNew_Serial(n, s_->context);
  s_->scratch = N_VNew_Serial(n, s_->context);
  s_->atol = N_VNew_Serial(n, s_->context);
  for (N_Vector v : {s_->y, s_->scratch, s_->atol})
    if (v) use_compiled_vector_ops(v);  // CVODE's own vectors are clones of y
  std::copy(opt_.absolute_tolerance.begin(), opt_.absolute_tolerance.end(),
            N_VGetArrayPointer(s_->atol));
  s_->newton_matrix = SUNDenseMatrix(n, n, s_->context);
  s_->jacobian_saved.resize(n, n);
  s_->newton = std::make_unique<NewtonSystem>(n, opt_.kinematic_pairs);
  s_->solver = make_newton_solver(s_->context, s_->newton.get());
  s_->cvode = CVodeCreate(CV_BDF, s_->context);
  if (!s_->y || !s_->scratch || !s_->atol || !s_->newton_matrix || !s_->solver || !s_->cvode)
    throw std::runtime_error("BDF: SUNDIALS could not allocate");
}

Bdf::~Bdf() = default;

const double* Bdf::x() const { return N_VGetArrayPointer(s_->y); }

bool Bdf::start(double t, const double* x) {
  std::copy(x, x + n_, N_VGetArrayPointer(s_->y));
  void* m = s_->cvode;
  if (!s_->initialised) {
    if (CVodeInit(m, BdfCallbacks::rhs, t, s_->y) != CV_SUCCESS) return false;
    CVodeSetErrHandlerFn(m, BdfCallbacks::quiet, nullptr);
    CVodeSetUserData(m, this);
    CVodeSVtolerances(m, opt_.relative_tolerance, s_->atol);
    CVodeSetLinearSolver(m, s_->solver, s_->newton_matrix);
    CVodeSetLinSysFn(m, BdfCallbacks::linear_system);
    CVodeSetMaxStep(m, opt_.max_step);
    CVodeSetMaxOrd(m, opt_.max_order);
    CVodeSetMaxNumSteps(m, -1);  // step() asks for one step at a time
    // Lightly damped modes (the primary suspension's) sit near the imaginary axis, where
    // BDF of order 3-5 is not stable; CVODE's detector lowers the order there.
    CVodeSetStabLimDet(m, SUNTRUE);
    CVodeSetMaxNonlinIters(m, opt_.max_newton_iterations);
    CVodeSetDeltaGammaMaxLSetup(m, opt_.gamma_change_for_setup);
    CVodeSetJacEvalFrequency(m, opt_.steps_per_jacobian);
    if (root_count_ > 0) {
      CVodeRootInit(m, root_count_, BdfCallbacks::roots);
      CVodeSetNoInactiveRootWarn(m);
    }
    s_->initialised = true;
  } else {
    done_ = done_ + current();  // CVodeReInit zeroes CVODE's counters
    jacobian_rhs_ = 0;
    jacobians_ = 0;
    if (CVodeReInit(m, t, s_->y) != CV_SUCCESS) return false;
  }
  CVodeSetInitStep(m, opt_.initial_step);  // 0: CVODE estimates it
  s_->t_stop = std::numeric_limits<double>::quiet_NaN();
  t_ = t_old_ = t;
  roots_found_.assign(static_cast<std::size_t>(root_count_), 0);
  return true;
}

Bdf::Outcome Bdf::step(double t_stop) {
  void* m = s_->cvode;
  if (!(t_stop == s_->t_stop)) {
    CVodeSetStopTime(m, t_stop);
    s_->t_stop = t_stop;
  }
  double t_reached = t_;
  const int flag = CVode(m, t_stop, s_->y, &t_reached, CV_ONE_STEP);
  if (flag < 0) {
    char* name = CVodeGetReturnFlagName(flag);  // malloc'ed: ours to free
    message_ = s_->wrong_pair ? "a kinematic pair's position does not have its rate for derivative"
                              : name ? name : "CVODE failure";
    std::free(name);
    return Outcome::failed;
  }
  double h_last = 0.0, t_current = t_reached;
  CVodeGetLastStep(m, &h_last);
  CVodeGetCurrentTime(m, &t_current);
  // A root lies inside the last step: the interpolant covers [t_current - h_last, root].
  t_old_ = std::max(t_, t_current - h_last);
  t_ = t_reached;
  if (h_last > 0.0) {
    smallest_ = smallest_ > 0.0 ? std::min(smallest_, h_last) : h_last;
    largest_ = std::max(largest_, h_last);
  }
  if (flag == CV_ROOT_RETURN) {
    CVodeGetRootInfo(m, roots_found_.data());
    return Outcome::root;
  }
  return flag == CV_TSTOP_RETURN ? Outcome::stop : Outcome::step;
}

void Bdf::dense(double t, double* x) const {
  CVodeGetDky(s_->cvode, t, 0, s_->scratch);
  const double* d = N_VGetArrayPointer(s_->scratch);
  std::copy(d, d + n_, x);
}

Bdf::Counters Bdf::current() const {
  Counters c;
  if (!s_->initialised) return c;
  long nfe = 0, nfe_ls = 0, netf = 0, ncf = 0;
  CVodeGetNumRhsEvals(s_->cvode, &nfe);
  CVodeGetNumLinRhsEvals(s_->cvode, &nfe_ls);
  CVodeGetNumSteps(s_->cvode, &c.steps);
  CVodeGetNumErrTestFails(s_->cvode, &netf);
  CVodeGetNumNonlinSolvConvFails(s_->cvode, &ncf);
  c.jacobians = jacobians_;
  if (root_count_ > 0) CVodeGetNumGEvals(s_->cvode, &c.event_evaluations);
  c.rhs = nfe + nfe_ls + jacobian_rhs_;
  c.rejected = netf + ncf;
  return c;
}

void Bdf::add_stats(IntegratorStats& stats) const {
  const Counters c = done_ + current();
  stats.rhs_evaluations += c.rhs;
  stats.accepted_steps += c.steps;
  stats.rejected_steps += c.rejected;
  stats.jacobians += c.jacobians;
  stats.event_evaluations += c.event_evaluations;
  if (smallest_ > 0.0) stats.smallest_step = std::min(stats.smallest_step, smallest_);
  stats.largest_step = std::max(stats.largest_step, largest_);
}


}  // namespace truckopt
