#pragma once
// easy-header-requires: SUNDIALS::cvode_shared
/// easy::simulate_cvode: easy::simulate on SUNDIALS CVODE (6.x), an optional backend.
///
///   #include "easy/analysis/cvode.hpp"          // link SUNDIALS::cvode_shared
///   auto run = easy::simulate_cvode(sys, {.t1 = 100, .rtol = 1e-6, .atol = 1e-8},
///                                   {.method = easy::cvode_method::bdf});
///
/// The same driver as easy::simulate (print times, time events landed on exactly through
/// CVodeSetStopTime, discrete updates, the guards, the time history, the event report and
/// handlers) with CVODE's variable-order BDF (stiff) or Adams (non-stiff) methods, one
/// CV_ONE_STEP call per step, and CVODE's dense output (CVodeGetDky) at print times. State
/// events are located by CVODE's own root finding (CVodeRootInit, CVodeSetRootDirection), to
/// CVODE's tolerance of about 100 u (|t| + |h|) (u the unit roundoff), not to event_tol.
/// After every discontinuity CVODE is re-initialised (CVodeReInit: order 1, new history).
///
/// The options' method, dt (CVODE picks its first step) and event_tol are not used; rtol,
/// atol, max_dt, max_steps, max_events, print_interval, record and events are.
/// Linear algebra: SUNDIALS' dense matrix and dense direct solver, with the Jacobian from
/// CVODE's difference quotients (cvode_jacobian::internal) or easy's finite differences of the
/// fused system (cvode_jacobian::finite_difference).
///
/// CVODE's C callbacks never let an exception through: an exception from the model (a
/// simulation_error for a non-finite derivative, a fatal_error) is kept, CVODE is told to stop,
/// and the exception is rethrown from simulate_cvode.
///
/// Reference: A. C. Hindmarsh et al., SUNDIALS: Suite of nonlinear and differential/algebraic
/// equation solvers, ACM TOMS 31 (2005) 363-396; the CVODE 6.4 user guide.

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdlib>
#include <exception>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "easy/analysis/rosenbrock.hpp"
#include "easy/analysis/simulate.hpp"

namespace easy {

enum class cvode_method {
  bdf,    ///< backward differentiation formulas, orders 1-5, Newton iteration (stiff)
  adams,  ///< Adams-Moulton, orders 1-12, fixed-point iteration (non-stiff)
};

enum class cvode_jacobian {
  internal,           ///< CVODE's dense difference-quotient Jacobian
  finite_difference,  ///< easy's forward differences of the fused system
};

struct cvode_options {
  cvode_method method = cvode_method::bdf;
  cvode_jacobian jacobian = cvode_jacobian::internal;
  int max_order = 0;  ///< 0: CVODE's default (5 for BDF, 12 for Adams)
};

namespace detail {

template <class Sys>
class cvode_adaptor {
 public:
  using state = typename Sys::state_type;
  static constexpr bool locates_events = true;
  static constexpr int n = static_cast<int>(Sys::n_states);

  cvode_adaptor(simulation_run<Sys>& run, const simulation_options& o, const cvode_options& co)
      : run_(&run), rhs_(run.rhs()), o_(o), co_(co) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw simulation_error("easy::simulate_cvode: SUNContext_Create failed");
    y_ = N_VNew_Serial(n, ctx_);
    mem_ = CVodeCreate(co.method == cvode_method::bdf ? CV_BDF : CV_ADAMS, ctx_);
    if (y_ == nullptr || mem_ == nullptr) fail("cannot allocate CVODE's memory");
    CVodeSetErrHandlerFn(mem_, &cvode_adaptor::on_error, this);
    x_.setZero();
    rootsfound_.assign(run.n_events(), 0);
  }
  cvode_adaptor(const cvode_adaptor&) = delete;
  cvode_adaptor& operator=(const cvode_adaptor&) = delete;
  ~cvode_adaptor() {
    if (mem_ != nullptr) CVodeFree(&mem_);
    if (ls_ != nullptr) SUNLinSolFree(ls_);
    if (nls_ != nullptr) SUNNonlinSolFree(nls_);
    if (a_ != nullptr) SUNMatDestroy(a_);
    if (y_ != nullptr) N_VDestroy(y_);
    if (ctx_ != nullptr) SUNContext_Free(&ctx_);
  }

  void restart(const state& x, double t, restart_cause) {
    state_map(y_) = x;
    if (!initialized_) {
      check(CVodeInit(mem_, &cvode_adaptor::f, t, y_), "CVodeInit");
      check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
      if (o_.atol_per_state.empty()) {
        check(CVodeSStolerances(mem_, o_.rtol, o_.atol), "CVodeSStolerances");
      } else {
        N_Vector atol = N_VNew_Serial(n, ctx_);
        if (atol == nullptr) fail("cannot allocate the tolerance vector");
        for (int i = 0; i < n; ++i) N_VGetArrayPointer(atol)[i] = o_.atol_per_state[static_cast<std::size_t>(i)];
        const int flag = CVodeSVtolerances(mem_, o_.rtol, atol);  // CVODE keeps a copy
        N_VDestroy(atol);
        check(flag, "CVodeSVtolerances");
      }
      if (co_.method == cvode_method::bdf) {
        a_ = SUNDenseMatrix(n, n, ctx_);
        ls_ = SUNLinSol_Dense(y_, a_, ctx_);
        if (a_ == nullptr || ls_ == nullptr) fail("cannot allocate the dense linear solver");
        check(CVodeSetLinearSolver(mem_, ls_, a_), "CVodeSetLinearSolver");
        if (co_.jacobian == cvode_jacobian::finite_difference)
          check(CVodeSetJacFn(mem_, &cvode_adaptor::jac), "CVodeSetJacFn");
      } else {
        nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
        if (nls_ == nullptr) fail("cannot allocate the fixed-point iteration");
        check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
      }
      if (co_.max_order > 0) check(CVodeSetMaxOrd(mem_, co_.max_order), "CVodeSetMaxOrd");
      if (o_.max_dt > 0) check(CVodeSetMaxStep(mem_, o_.max_dt), "CVodeSetMaxStep");
      if (run_->n_events() > 0) {
        check(CVodeRootInit(mem_, static_cast<int>(run_->n_events()), &cvode_adaptor::g), "CVodeRootInit");
        std::vector<int> dirs;
        for (std::size_t k = 0; k < run_->n_events(); ++k) {
          const crossing d = run_->direction(k);
          dirs.push_back(d == crossing::rising ? 1 : d == crossing::falling ? -1 : 0);
        }
        check(CVodeSetRootDirection(mem_, dirs.data()), "CVodeSetRootDirection");
        check(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
      }
      initialized_ = true;
    } else {
      const counts c = current();  // CVodeReInit zeroes CVODE's counters
      base_.steps += c.steps;
      base_.rejected += c.rejected;
      base_.jacobians += c.jacobians;
      base_.setups += c.setups;
      check(CVodeReInit(mem_, t, y_), "CVodeReInit");
    }
    x_ = x;
    t_ = t;
    t_prev_ = t;
    stop_ = std::numeric_limits<double>::quiet_NaN();
    root_ = false;
  }

  void step(double b, double) {
    if (!(stop_ == b)) {
      check(CVodeSetStopTime(mem_, b), "CVodeSetStopTime");
      stop_ = b;
    }
    double tret = t_;
    const int flag = CVode(mem_, b, y_, &tret, CV_ONE_STEP);
    if (pending_) std::rethrow_exception(std::exchange(pending_, nullptr));
    if (flag < 0)
      throw simulation_error("easy::simulate_cvode: CVODE failed at t = " + format_number(tret) + " s: " +
                             flag_name(flag) + (message_.empty() ? "" : " (" + message_ + ")"));
    root_ = flag == CV_ROOT_RETURN;
    if (root_) check(CVodeGetRootInfo(mem_, rootsfound_.data()), "CVodeGetRootInfo");
    t_prev_ = t_;
    t_ = flag == CV_TSTOP_RETURN ? b : tret;
    x_ = state_map(y_);
  }

  void interpolate(double t, state& x) {
    if (t >= t_) {
      x = x_;
      return;
    }
    double tcur = t_, hlast = 0;
    CVodeGetCurrentTime(mem_, &tcur);
    CVodeGetLastStep(mem_, &hlast);
    const double lo = std::max(t_prev_, tcur - std::abs(hlast));
    N_Vector out = N_VMake_Serial(n, x.data(), ctx_);
    const int flag = CVodeGetDky(mem_, std::clamp(t, lo, tcur), 0, out);
    N_VDestroy(out);
    if (flag < 0) throw simulation_error("easy::simulate_cvode: CVodeGetDky failed: " + flag_name(flag));
  }

  [[nodiscard]] double t_prev() const { return t_prev_; }
  [[nodiscard]] double t_now() const { return t_; }
  [[nodiscard]] const state& x_now() const { return x_; }
  [[nodiscard]] bool root_found() const { return root_; }
  [[nodiscard]] int root_direction(std::size_t k) const { return root_ ? rootsfound_[k] : 0; }
  [[nodiscard]] std::size_t rejected() const { return base_.rejected + current().rejected; }
  [[nodiscard]] std::size_t jacobians() const { return base_.jacobians + current().jacobians; }
  /// The linear solver's setups: with the dense direct solver, one LU factorisation each.
  [[nodiscard]] std::size_t factorizations() const { return base_.setups + current().setups; }
  /// CVODE's internal steps (a root return is not one).
  [[nodiscard]] std::size_t cvode_steps() const { return base_.steps + current().steps; }

 private:
  static Eigen::Map<state> state_map(N_Vector v) { return Eigen::Map<state>(N_VGetArrayPointer(v)); }

  static int f(double t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<cvode_adaptor*>(user);
    try {
      state x = state_map(y), dx;
      self->rhs_(x, dx, t);
      state_map(ydot) = dx;
      return 0;
    } catch (...) {
      self->pending_ = std::current_exception();
      return -1;
    }
  }

  static int g(double t, N_Vector y, double* gout, void* user) {
    auto* self = static_cast<cvode_adaptor*>(user);
    try {
      const state x = state_map(y);
      self->run_->event_values(x, t, gout);
      return 0;
    } catch (...) {
      self->pending_ = std::current_exception();
      return -1;
    }
  }

  static int jac(double t, N_Vector y, N_Vector fy, SUNMatrix j, void* user, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<cvode_adaptor*>(user);
    try {
      const state x = state_map(y), fx = state_map(fy);
      Eigen::Map<Eigen::Matrix<double, n, n>> jm(SUNDenseMatrix_Data(j));
      finite_difference_state_jacobian(self->rhs_, x, t, fx, jm);
      return 0;
    } catch (...) {
      self->pending_ = std::current_exception();
      return -1;
    }
  }

  static void on_error(int, const char*, const char*, char* msg, void* user) {
    static_cast<cvode_adaptor*>(user)->message_ = msg != nullptr ? msg : "";
  }

  struct counts {
    std::size_t steps = 0, rejected = 0, jacobians = 0, setups = 0;
  };
  /// CVODE's counters since the last (re)initialisation.
  [[nodiscard]] counts current() const {
    if (!initialized_) return {};
    long steps = 0, etf = 0, ncf = 0, nje = 0, nsetups = 0;
    CVodeGetNumSteps(mem_, &steps);
    CVodeGetNumErrTestFails(mem_, &etf);
    CVodeGetNumNonlinSolvConvFails(mem_, &ncf);
    if (co_.method == cvode_method::bdf) CVodeGetNumJacEvals(mem_, &nje);
    if (co_.method == cvode_method::bdf) CVodeGetNumLinSolvSetups(mem_, &nsetups);
    return {static_cast<std::size_t>(steps), static_cast<std::size_t>(etf + ncf), static_cast<std::size_t>(nje),
            static_cast<std::size_t>(nsetups)};
  }

  void check(int flag, const char* what) {
    if (pending_) std::rethrow_exception(std::exchange(pending_, nullptr));
    if (flag < 0) fail(std::string(what) + " returned " + flag_name(flag) + (message_.empty() ? "" : " (" + message_ + ")"));
  }
  static std::string flag_name(int flag) {
    const char* s = CVodeGetReturnFlagName(flag);
    std::string out = s != nullptr ? s : std::to_string(flag);
    std::free(const_cast<char*>(s));  // CVodeGetReturnFlagName allocates its answer
    return out;
  }
  [[noreturn]] static void fail(const std::string& what) { throw simulation_error("easy::simulate_cvode: " + what); }

  simulation_run<Sys>* run_;
  checked_rhs<Sys> rhs_;
  const simulation_options& o_;
  cvode_options co_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix a_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  void* mem_ = nullptr;
  bool initialized_ = false, root_ = false;
  state x_;
  double t_ = 0, t_prev_ = 0, stop_ = 0;
  std::vector<int> rootsfound_;
  std::exception_ptr pending_{};
  std::string message_{};
  counts base_{};
};

}  // namespace detail

/// Simulates from x0 with CVODE, calling on_event(record, sys, x) at every state event.
template <class Model, class Handler>
simulation_result<typename system<Model, double>::state_type> simulate_cvode(
    system<Model, double>& sys, const typename system<Model, double>::state_type& x0,
    const simulation_options& o, const cvode_options& co, Handler&& on_event) {
  using sys_t = system<Model, double>;
  if constexpr (sys_t::n_states == 0) {
    (void)co;
    return simulate<with_stiff>(sys, x0, o, on_event);  // nothing to integrate (and nothing stiff)
  } else {
    detail::check_atol_per_state<sys_t>(o, true);
    detail::simulation_run<sys_t> run(sys, x0, o);
    detail::cvode_adaptor<sys_t> st(run, o, co);
    run.run(st, on_event);
    return run.finish(st);
  }
}

/// Simulates from x0 with CVODE; state events are located, recorded and reported.
template <class Model>
auto simulate_cvode(system<Model, double>& sys, const typename system<Model, double>::state_type& x0,
                    const simulation_options& o, const cvode_options& co = {}) {
  return simulate_cvode(sys, x0, o, co, detail::no_event_handler{});
}

/// Simulates from the system's initial state with CVODE.
template <class Model>
auto simulate_cvode(system<Model, double>& sys, const simulation_options& o, const cvode_options& co = {}) {
  return simulate_cvode(sys, sys.initial_state(), o, co, detail::no_event_handler{});
}

/// Simulates from the system's initial state with CVODE and an event handler.
template <class Model, class Handler>
auto simulate_cvode(system<Model, double>& sys, const simulation_options& o, const cvode_options& co,
                    Handler&& on_event) {
  return simulate_cvode(sys, sys.initial_state(), o, co, static_cast<Handler&&>(on_event));
}

}  // namespace easy
