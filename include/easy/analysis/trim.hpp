#pragma once
/// easy::trim: the steady-state analysis, one of EASY's three analyses. Finds an operating point
/// where the chosen derivatives vanish (or take chosen values) and chosen outputs take chosen
/// values, by varying the free states, external inputs and parameters.
///
///   easy::trim_spec spec;                        // defaults: see below
///   spec.hold("body.u", 300)                     // a state held at a value
///       .free("elevator", -0.02, -0.4, 0.4)      // an external input free, guess, bounds
///       .free_parameter("engine.trim", 0.5)      // a parameter free (finite differences)
///       .unsteady("body.x")                      // d(body.x) left free
///       .derivative("body.h", 10.0)              // d(body.h) = 10 ft/s (a climb)
///       .output("body.gamma", 0.0);              // an output held at a value
///   auto r = easy::trim(sys, spec);
///   if (!r.converged) std::cerr << r.report();   // names the residuals that remain
///   r.apply(sys);                                // initial state, inputs, parameters
///
/// The specification, per variable (as Simulink's operating-point specification):
///   states            free (default; the guess is the system's initial state) or held; free
///                     ones may have bounds. A frozen state (Integrator Control) is always
///                     held at its initial value and its derivative is not an equation.
///   external inputs   held at the system's current value (default) or free, with bounds.
///   parameters        held (default) or free, with bounds ("instance.parameter").
///   derivatives       of every non-frozen state required zero (default), left free
///                     (`unsteady`), or required to equal a value (`derivative`).
///   outputs / states  optionally required to equal a value (`output`): extra equations.
///
/// Method: Newton's method on the residuals r(z) (z the free variables), with the exact
/// Jacobian (easy/analysis/jacobian.hpp; forward differences for free parameters), a
/// minimum-norm least-squares step (complete orthogonal decomposition), a backtracking line
/// search on ½‖r‖², projection onto the bounds with variables at an active bound removed from
/// the step, and a Levenberg-Marquardt step (Marquardt's diagonal scaling) when the line search
/// fails. The solver works on the scaled residuals (value − target)/scale_i (scale 1 unless
/// given, in the residual's own unit: unit/s for a derivative); residual i is satisfied when
/// |value − target| <= tolerance · scale_i. The scales also weight the equations of a
/// least-squares (overdetermined or infeasible) problem.
///
/// Square, over- and under-determined: with as many equations as unknowns the solution is
/// Newton's. With more equations, the step is the least-squares one; the point converges only
/// if every residual still meets its tolerance (a consistent system), otherwise the result is
/// the least-squares minimum, reported as not converged. With fewer equations, the step is the
/// minimum-norm one, so the free variables move as little as possible (in units of their
/// `scale`) from the guess. `result.problem` says which case it was.
///
/// Warnings: the system's warnings are disabled during the iterations (seed Vol. II §II: "during
/// the course of finding a steady state solution, it is of no significance if invalid data are
/// used provided the final steady state point is based on valid data") and enabled again for
/// one final evaluation at the solution, whose warnings reach the sink as usual
/// (`result.final_warnings` counts them).
///
/// Failure: `trim` never reports an unconverged point as converged. `result.converged` is
/// false, `result.message` says why (iteration limit, stagnation, least-squares minimum), and
/// `result.unsatisfied()` lists the residuals that remain, by name, with values and units.
/// `result.require_converged()` throws `easy::trim_error` with that list. A specification that
/// names no such variable throws `easy::name_error`; one that is contradictory (a variable both
/// held and free, a frozen state freed, a guess outside its bounds is clamped, not an error)
/// throws `easy::trim_error`. A component's `fatal_error` at a trial point is treated as a
/// failed step (the step is shortened); at the initial guess it propagates.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "easy/analysis/jacobian.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/system.hpp"

namespace easy {

/// The steady-state search failed (thrown by trim_result::require_converged), or its
/// specification is contradictory.
class trim_error : public simulation_error {
 public:
  using simulation_error::simulation_error;
};

/// What the operating point must satisfy, and what may vary; see the top of this header.
class trim_spec {
 public:
  static constexpr double inf = std::numeric_limits<double>::infinity();

  /// A state or external input held: at `value`, or at the system's current value.
  trim_spec& hold(std::string name, std::optional<double> value = std::nullopt) {
    variables_.push_back({std::move(name), false, false, value, -inf, inf, 1});
    return *this;
  }
  /// A state or external input free: initial guess (default: the system's current value),
  /// bounds, and the scale of the minimum-norm step (underdetermined problems).
  trim_spec& free(std::string name, std::optional<double> guess = std::nullopt, double lower = -inf,
                  double upper = inf, double scale = 1) {
    variables_.push_back({std::move(name), true, false, guess, lower, upper, scale});
    return *this;
  }
  /// A numeric parameter "instance.parameter" free (its Jacobian column by forward differences).
  trim_spec& free_parameter(std::string name, std::optional<double> guess = std::nullopt,
                            double lower = -inf, double upper = inf, double scale = 1) {
    variables_.push_back({std::move(name), true, true, guess, lower, upper, scale});
    return *this;
  }
  /// A parameter held at `value` for the search (default: its current value).
  trim_spec& hold_parameter(std::string name, std::optional<double> value = std::nullopt) {
    variables_.push_back({std::move(name), false, true, value, -inf, inf, 1});
    return *this;
  }

  /// d(state)/dt = 0 required (the default for every non-frozen state); `scale` scales its
  /// tolerance (unit of the state per second).
  trim_spec& steady(std::string state, double scale = 1) {
    derivatives_.push_back({std::move(state), true, 0.0, scale});
    return *this;
  }
  /// d(state)/dt = value required.
  trim_spec& derivative(std::string state, double value, double scale = 1) {
    derivatives_.push_back({std::move(state), true, value, scale});
    return *this;
  }
  /// d(state)/dt left free (e.g. a position that grows at constant speed).
  trim_spec& unsteady(std::string state) {
    derivatives_.push_back({std::move(state), false, 0.0, 1});
    return *this;
  }
  /// An output variable or a state required to equal `value` (an extra equation).
  trim_spec& output(std::string name, double value, double scale = 1) {
    outputs_.push_back({std::move(name), value, scale});
    return *this;
  }

  /// Whether states are free unless held (default true). With false, every state not named in
  /// `free` is held at its initial value.
  trim_spec& states_free_by_default(bool on) {
    states_free_ = on;
    return *this;
  }
  /// Whether every non-frozen state's derivative is required zero unless named otherwise
  /// (default true). With false, only the derivatives named in `steady`/`derivative` count.
  trim_spec& derivatives_steady_by_default(bool on) {
    derivatives_steady_ = on;
    return *this;
  }

  struct variable_entry {
    std::string name;
    bool free = true;
    bool parameter = false;
    std::optional<double> value;
    double lower = -inf, upper = inf, scale = 1;
  };
  struct derivative_entry {
    std::string state;
    bool required = true;
    double target = 0, scale = 1;
  };
  struct output_entry {
    std::string name;
    double target = 0, scale = 1;
  };
  [[nodiscard]] const std::vector<variable_entry>& variables() const { return variables_; }
  [[nodiscard]] const std::vector<derivative_entry>& derivatives() const { return derivatives_; }
  [[nodiscard]] const std::vector<output_entry>& outputs() const { return outputs_; }
  [[nodiscard]] bool states_free() const { return states_free_; }
  [[nodiscard]] bool derivatives_steady() const { return derivatives_steady_; }

 private:
  std::vector<variable_entry> variables_;
  std::vector<derivative_entry> derivatives_;
  std::vector<output_entry> outputs_;
  bool states_free_ = true;
  bool derivatives_steady_ = true;
};

struct trim_options {
  double time = 0;          ///< the time at which the model is evaluated, s
  double tolerance = 1e-9;  ///< |residual_i| <= tolerance · scale_i
  std::size_t max_iterations = 100;
  double min_step = 1e-14;  ///< relative step below which the search has stagnated
  finite_difference_options parameter_differences{};  ///< for free parameters
};

/// One residual at the final point: a derivative "d(inst.state)" or an output constraint.
struct trim_residual {
  std::string name;
  std::string unit;
  double value = 0;      ///< the residual (derivative − target, or output − target)
  double tolerance = 0;  ///< |value| <= tolerance to be satisfied
  [[nodiscard]] bool satisfied() const { return std::abs(value) <= tolerance; }
};

/// One free variable at the final point.
struct trim_unknown {
  std::string name;
  std::string unit;
  double value = 0;
  double lower = -trim_spec::inf, upper = trim_spec::inf;
  bool parameter = false;
  [[nodiscard]] bool at_bound() const { return value <= lower || value >= upper; }
};

enum class trim_problem { square, overdetermined, underdetermined };

template <class Model>
struct trim_result {
  using system_type = system<Model, double>;
  bool converged = false;
  std::string message;
  trim_problem problem = trim_problem::square;
  typename system_type::state_type x;                      ///< states at the point
  typename system_type::input_type u;                      ///< external inputs at the point
  std::vector<std::pair<std::string, double>> parameters;  ///< free parameters' values
  std::vector<trim_unknown> unknowns;
  std::vector<trim_residual> residuals;
  std::size_t iterations = 0;
  std::size_t evaluations = 0;  ///< residual evaluations (Jacobian passes not counted)
  std::size_t jacobians = 0;
  std::size_t final_warnings = 0;  ///< warnings reported at the final evaluation

  /// The residuals that do not meet their tolerance.
  [[nodiscard]] std::vector<trim_residual> unsatisfied() const {
    std::vector<trim_residual> out;
    for (const auto& r : residuals)
      if (!r.satisfied()) out.push_back(r);
    return out;
  }
  [[nodiscard]] double max_residual_ratio() const {
    double m = 0;
    for (const auto& r : residuals)
      m = std::max(m, r.tolerance > 0 ? std::abs(r.value) / r.tolerance : std::abs(r.value));
    return m;
  }

  /// A table: status, unknowns, residuals.
  [[nodiscard]] std::string report() const {
    std::string s = std::string("easy::trim: ") + (converged ? "converged" : "NOT converged") +
                    ": " + message + "\n";
    s += "  " + std::to_string(unknowns.size()) + " unknowns, " + std::to_string(residuals.size()) +
         " equations (" +
         (problem == trim_problem::square           ? "square"
          : problem == trim_problem::overdetermined ? "overdetermined: least squares"
                                                    : "underdetermined: minimum norm") +
         "), " + std::to_string(iterations) + " iterations\n";
    char buf[256];
    for (const auto& v : unknowns) {
      std::snprintf(buf, sizeof buf, "  %-32s = %-14.8g %s%s%s\n", v.name.c_str(), v.value,
                    v.unit.c_str(), v.parameter ? " (parameter)" : "",
                    v.at_bound() ? " (at a bound)" : "");
      s += buf;
    }
    for (const auto& r : residuals) {
      std::snprintf(buf, sizeof buf, "  residual %-23s = %-14.6g %s%s\n", r.name.c_str(), r.value,
                    r.unit.c_str(), r.satisfied() ? "" : "   <-- not satisfied");
      s += buf;
    }
    return s;
  }

  /// Throws trim_error listing the unsatisfied residuals unless converged.
  const trim_result& require_converged() const {
    if (!converged) {
      std::string s = "easy::trim: no steady state: " + message + "; residuals that remain:";
      for (const auto& r : unsatisfied())
        s += " " + r.name + " = " + detail::format_number(r.value) + " " + r.unit + ";";
      throw trim_error(s);
    }
    return *this;
  }

  /// Writes the point into a system: initial state, external inputs, free parameters.
  void apply(system_type& sys) const {
    sys.set_initial_state(x);
    sys.set_inputs(u);
    for (const auto& [name, value] : parameters) sys.set_parameter(name, value);
  }
};

namespace detail {

// The functions below that run Eigen's dense solvers are templates with an unused parameter
// (`template <int = 0>`): a plain inline function would make every file that includes this
// header compile those solvers, called or not (see modal.hpp).
/// Applies the Householder reflection I − β·v·vᵀ (v(0) = 1 implied by the caller's storage)
/// to the rows `first..` of the columns [c0, c1) of M.
template <int = 0>
void reflect_rows(Eigen::MatrixXd& M, Eigen::Index first, const Eigen::VectorXd& v,
                  double beta, Eigen::Index c0, Eigen::Index c1) {
  for (Eigen::Index j = c0; j < c1; ++j) {
    const double s = beta * v.dot(M.col(j).segment(first, v.size()));
    M.col(j).segment(first, v.size()) -= s * v;
  }
}

/// A Householder vector for x: (I − β·v·vᵀ)·x = (α, 0, ..., 0). Returns false if x = 0.
template <int = 0>
bool householder(const Eigen::VectorXd& x, Eigen::VectorXd& v, double& beta, double& alpha) {
  const double norm = x.norm();
  if (norm == 0) return false;
  alpha = x[0] > 0 ? -norm : norm;
  v = x;
  v[0] -= alpha;
  beta = 2.0 / v.squaredNorm();
  return true;
}

/// The minimum-norm least-squares solution of A·x ≈ b: exact for a square regular A, least
/// squares for a tall one, minimum norm for a wide or rank-deficient one. Complete orthogonal
/// decomposition (Golub & Van Loan, Matrix Computations, 4th ed., §5.4.2 and §5.5.4):
/// A·P = Q·[R11 R12; 0 0] by Householder QR with column pivoting, numerical rank r where
/// |R(k,k)| <= max(m, n)·eps·|R(0,0)|; then [R11 R12] = [T 0]·Z by Householder reflections
/// from the right, and x = P·Zᵀ·[T⁻¹·(Qᵀb)(0..r); 0]. Written out (plain loops on dense
/// matrices) rather than using Eigen's CompleteOrthogonalDecomposition, which costs several
/// seconds of compile time in every translation unit that includes this header.
template <int = 0>
Eigen::VectorXd min_norm_solve(Eigen::MatrixXd A, Eigen::VectorXd b) {
  const Eigen::Index m = A.rows(), n = A.cols(), p = std::min(m, n);
  std::vector<Eigen::Index> perm(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j) perm[static_cast<std::size_t>(j)] = j;
  Eigen::VectorXd v;
  double beta = 0, alpha = 0;
  Eigen::Index rank = 0;
  double r00 = 0;
  for (Eigen::Index k = 0; k < p; ++k) {
    Eigen::Index best = k;
    double best_norm = -1;
    for (Eigen::Index j = k; j < n; ++j) {
      const double cn = A.col(j).tail(m - k).squaredNorm();
      if (cn > best_norm) {
        best_norm = cn;
        best = j;
      }
    }
    if (best != k) {
      A.col(k).swap(A.col(best));
      std::swap(perm[static_cast<std::size_t>(k)], perm[static_cast<std::size_t>(best)]);
    }
    if (!householder(A.col(k).tail(m - k), v, beta, alpha)) break;
    reflect_rows(A, k, v, beta, k, n);
    const double s = beta * v.dot(b.segment(k, m - k));
    b.segment(k, m - k) -= s * v;
    A(k, k) = alpha;
    A.col(k).tail(m - k - 1).setZero();
    if (k == 0) r00 = std::abs(alpha);
    if (std::abs(alpha) <=
        static_cast<double>(std::max(m, n)) * std::numeric_limits<double>::epsilon() * r00)
      break;
    rank = k + 1;
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  if (rank == 0) return x;
  // [R11 R12] (rank × n) = [T 0]·Z: reflections from the right zero R12 row by row, from the
  // last row up; Z is kept as the list of reflections.
  Eigen::MatrixXd R = A.topRows(rank);
  std::vector<Eigen::VectorXd> zv;
  std::vector<double> zb;
  if (rank < n) {
    for (Eigen::Index k = rank - 1; k >= 0; --k) {
      // Row k, entries k and rank..n−1: reflect so that only entry k remains.
      Eigen::VectorXd x_row(1 + n - rank);
      x_row[0] = R(k, k);
      x_row.tail(n - rank) = R.row(k).tail(n - rank).transpose();
      Eigen::VectorXd w;
      double bw = 0, aw = 0;
      if (householder(x_row, w, bw, aw)) {
        for (Eigen::Index i = 0; i <= k; ++i) {
          const double s = bw * (w[0] * R(i, k) + w.tail(n - rank).dot(R.row(i).tail(n - rank)));
          R(i, k) -= s * w[0];
          R.row(i).tail(n - rank) -= s * w.tail(n - rank).transpose();
        }
      } else {
        w = Eigen::VectorXd::Zero(1 + n - rank);
      }
      zv.push_back(w);
      zb.push_back(bw);
    }
  }
  // T·y = (Qᵀb)(0..rank): back substitution (T upper triangular, rank × rank).
  Eigen::VectorXd y = b.head(rank);
  for (Eigen::Index i = rank - 1; i >= 0; --i) {
    double acc = y[i];
    for (Eigen::Index j = i + 1; j < rank; ++j) acc -= R(i, j) * y[j];
    y[i] = acc / R(i, i);
  }
  // x' = Zᵀ·[y; 0]: the reflections applied in reverse order (each is symmetric).
  Eigen::VectorXd xp = Eigen::VectorXd::Zero(n);
  xp.head(rank) = y;
  for (std::size_t t = zv.size(); t-- > 0;) {
    const Eigen::Index k = rank - 1 - static_cast<Eigen::Index>(t);
    const Eigen::VectorXd& w = zv[t];
    const double s = zb[t] * (w[0] * xp[k] + w.tail(n - rank).dot(xp.tail(n - rank)));
    xp[k] -= s * w[0];
    xp.tail(n - rank) -= s * w.tail(n - rank);
  }
  for (Eigen::Index j = 0; j < n; ++j) x[perm[static_cast<std::size_t>(j)]] = xp[j];
  return x;
}

/// Restores the enabled state of a warning log on scope exit.
class warnings_paused {
 public:
  explicit warnings_paused(warning_log& log) : log_(log), was_(log.enabled()) {
    log_.enable(false);
  }
  ~warnings_paused() { log_.enable(was_); }
  warnings_paused(const warnings_paused&) = delete;
  warnings_paused& operator=(const warnings_paused&) = delete;

 private:
  warning_log& log_;
  bool was_;
};

template <class Model>
class trim_solver {
  using sys_t = system<Model, double>;
  using state = typename sys_t::state_type;
  using input = typename sys_t::input_type;
  static constexpr std::size_t nx = sys_t::n_states, nu = sys_t::n_externals, ny = sys_t::n_outputs;
  using vec = Eigen::VectorXd;
  using mat = Eigen::MatrixXd;

  enum class var_kind { state, external, parameter };
  struct unknown {
    var_kind kind;
    std::size_t index;  // state or external index; parameter: index into param_names_
    std::string name, unit;
    double lower, upper, scale;
  };
  enum class eq_kind { derivative, output, state_value };
  struct equation {
    eq_kind kind;
    std::size_t index;
    double target, scale;  // the solver works on (value − target)/scale
    std::string name, unit;
  };

 public:
  trim_solver(const sys_t& sys, const trim_spec& spec, const trim_options& o)
      : work_(sys), o_(o), jac_(sys) {
    x_ = sys.initial_state();
    u_ = sys.inputs();
    build(spec);
  }

  trim_result<Model> solve() {
    trim_result<Model> res;
    const std::size_t n = unknowns_.size(), m = equations_.size();
    res.problem = m == n ? trim_problem::square
                         : (m > n ? trim_problem::overdetermined : trim_problem::underdetermined);

    vec z = initial_z();
    vec r(m);
    {
      warnings_paused quiet(work_.warnings());
      residuals(z, r);  // at the guess: a fatal_error propagates
      ++res.evaluations;
      double phi = 0.5 * r.squaredNorm();
      double lambda = 1e-3;
      mat J(m, n);
      res.message = "the iteration limit was reached";
      bool done = false;
      for (std::size_t it = 0; it < o_.max_iterations && !done; ++it) {
        if (satisfied(r)) {
          res.converged = true;
          res.message = "every residual meets its tolerance";
          break;
        }
        if (n == 0) {
          res.message = "there are no free variables, and the residuals do not vanish";
          break;
        }
        jacobian(z, r, J);
        ++res.jacobians;
        ++res.iterations;
        const vec g = J.transpose() * r;  // gradient of phi
        // Newton / Gauss-Newton step, minimum norm, in scaled variables; variables at a bound
        // whose step points outward are removed from the step.
        vec d = newton_step(J, r, z);
        bool accepted = false;
        vec z_new(n), r_new(m);
        double phi_new = phi;
        for (double alpha = 1; alpha >= 1.0 / 1024; alpha *= 0.5) {
          z_new = project(z + alpha * d);
          if (!try_point(z_new, r_new, phi_new, res)) continue;
          if (phi_new <= phi + 1e-4 * g.dot(z_new - z)) {
            accepted = true;
            break;
          }
        }
        // Levenberg-Marquardt when the Newton direction fails.
        if (!accepted) {
          // (JᵀJ + λ·D)·d = −Jᵀr with D = diag(JᵀJ), solved as the least-squares problem
          // [J; sqrt(λ·D)]·d ≈ [−r; 0] (no normal equations).
          const Eigen::Index nn = J.cols(), mm = J.rows();
          const vec D = J.colwise().squaredNorm().transpose().cwiseMax(
              1e-12 * std::max(1.0, J.colwise().squaredNorm().maxCoeff()));
          mat aug(mm + nn, nn);
          vec rhs = vec::Zero(mm + nn);
          rhs.head(mm) = -r;
          for (; lambda <= 1e12; lambda *= 10) {
            aug.topRows(mm) = J;
            aug.bottomRows(nn) = (lambda * D).cwiseSqrt().asDiagonal();
            const vec dl = min_norm_solve(aug, rhs);
            z_new = project(z + dl);
            if (!try_point(z_new, r_new, phi_new, res)) continue;
            if (phi_new < phi) {
              accepted = true;
              lambda = std::max(lambda / 10, 1e-12);
              break;
            }
          }
        }
        if (!accepted) {
          set(z);
          res.message = stationary_message(g, r);
          done = true;
          break;
        }
        const double step = ((z_new - z).array() / (z.array().abs() + 1.0)).abs().maxCoeff();
        z = z_new;
        r = r_new;
        phi = phi_new;
        set(z);
        if (step <= o_.min_step && !satisfied(r)) {
          res.message = stationary_message(g, r) + " (the step became negligible)";
          done = true;
        }
      }
      if (!res.converged && satisfied(r)) {
        res.converged = true;
        res.message = "every residual meets its tolerance";
      }
    }
    // The final evaluation, with warnings enabled. Flushing first empties the throttle table,
    // so that a warning at the final point is reported even if it occurred before the search.
    work_.warnings().flush();
    const std::size_t before = work_.warnings().total();
    residuals(z, r);
    ++res.evaluations;
    res.final_warnings = work_.warnings().total() - before;
    fill(res, z, r);
    return res;
  }

 private:
  void build(const trim_spec& spec) {
    std::vector<int> state_role(nx, -1), input_role(nu, -1);  // -1 default, 0 held, 1 free
    std::vector<const trim_spec::variable_entry*> state_entry(nx, nullptr),
        input_entry(nu, nullptr);
    std::vector<std::string> seen_params;
    for (const auto& v : spec.variables()) {
      if (v.parameter) {
        const double current = work_.parameter(v.name);  // throws name_error if unknown
        if (std::find(seen_params.begin(), seen_params.end(), v.name) != seen_params.end())
          throw trim_error("easy::trim: parameter '" + v.name + "' is specified twice");
        seen_params.push_back(v.name);
        check_bounds(v);
        if (v.free) {
          const double guess = std::clamp(v.value.value_or(current), v.lower, v.upper);
          param_names_.push_back(v.name);
          param_values_.push_back(guess);
          unknowns_.push_back({var_kind::parameter, param_names_.size() - 1, v.name,
                               parameter_unit(v.name), v.lower, v.upper, v.scale});
        } else if (v.value) {
          work_.set_parameter(v.name, *v.value);
        }
        continue;
      }
      const signal_ref ref = sys_t::signal(v.name);
      if (ref.kind == signal_kind::state) {
        set_role(state_role, state_entry, ref.index, v);
        if (work_.frozen(ref.index) && v.free)
          throw trim_error("easy::trim: state '" + v.name +
                           "' is frozen (Integrator Control); release it to make it free");
        if (v.value) x_[static_cast<Eigen::Index>(ref.index)] = *v.value;
      } else if (ref.kind == signal_kind::external) {
        set_role(input_role, input_entry, ref.index, v);
        if (v.value) u_[static_cast<Eigen::Index>(ref.index)] = *v.value;
      } else {
        throw trim_error("easy::trim: '" + v.name +
                         "' is an output variable; only states, external inputs and parameters "
                         "can be held or free (constrain an output with spec.output)");
      }
    }
    if (!param_names_.empty()) {
      for (std::size_t p = 0; p < param_names_.size(); ++p)
        work_.set_parameter(param_names_[p], param_values_[p]);
    }
    jac_.sync(work_);
    synced_params_ = param_values_;
    // Free states and inputs become unknowns (states first, in order).
    std::vector<unknown> vars;
    for (std::size_t k = 0; k < nx; ++k) {
      const bool free =
          state_role[k] == 1 || (state_role[k] == -1 && spec.states_free() && !work_.frozen(k));
      if (!free) continue;
      const auto* e = state_entry[k];
      const double lo = e ? e->lower : -trim_spec::inf, hi = e ? e->upper : trim_spec::inf;
      auto& xv = x_[static_cast<Eigen::Index>(k)];
      xv = std::clamp(xv, lo, hi);
      vars.push_back({var_kind::state, k, sys_t::state_names()[k],
                      std::string(sys_t::state_unit(k)), lo, hi, e ? e->scale : 1.0});
    }
    for (std::size_t e = 0; e < nu; ++e) {
      if (input_role[e] != 1) continue;
      const auto* v = input_entry[e];
      auto& uv = u_[static_cast<Eigen::Index>(e)];
      uv = std::clamp(uv, v->lower, v->upper);
      vars.push_back({var_kind::external, e, sys_t::external_names()[e],
                      sys_t::signal(sys_t::external_names()[e]).unit, v->lower, v->upper,
                      v->scale});
    }
    vars.insert(vars.end(), unknowns_.begin(), unknowns_.end());  // parameters last
    unknowns_ = std::move(vars);
    for (const auto& v : unknowns_)
      if (!(v.scale > 0) || !std::isfinite(v.scale))
        throw trim_error("easy::trim: the scale of '" + v.name + "' must be positive and finite");

    // Equations: derivatives, then output constraints.
    std::vector<int> eq_role(nx, -1);
    std::vector<const trim_spec::derivative_entry*> eq_entry(nx, nullptr);
    for (const auto& d : spec.derivatives()) {
      const std::size_t k = sys_t::state_index(d.state);
      if (eq_role[k] != -1)
        throw trim_error("easy::trim: the derivative of '" + d.state + "' is specified twice");
      if (work_.frozen(k) && d.required && d.target != 0)
        throw trim_error("easy::trim: state '" + d.state +
                         "' is frozen, so its derivative is zero and cannot equal " +
                         format_number(d.target));
      eq_role[k] = d.required ? 1 : 0;
      eq_entry[k] = &d;
    }
    for (std::size_t k = 0; k < nx; ++k) {
      if (work_.frozen(k)) continue;  // held at zero by the system: not an equation
      const bool required = eq_role[k] == 1 || (eq_role[k] == -1 && spec.derivatives_steady());
      if (!required) continue;
      const auto* e = eq_entry[k];
      const double scale = e ? e->scale : 1.0;
      if (!(scale > 0))
        throw trim_error("easy::trim: the scale of d(" + sys_t::state_names()[k] +
                         ") must be positive");
      equations_.push_back({eq_kind::derivative, k, e ? e->target : 0.0, scale,
                            "d(" + sys_t::state_names()[k] + ")",
                            std::string(sys_t::state_unit(k)) + "/s"});
    }
    for (const auto& c : spec.outputs()) {
      const signal_ref ref = sys_t::signal(c.name);
      if (!(c.scale > 0))
        throw trim_error("easy::trim: the scale of output '" + c.name + "' must be positive");
      if (ref.kind == signal_kind::output) {
        equations_.push_back({eq_kind::output, ref.index, c.target, c.scale, c.name, ref.unit});
      } else if (ref.kind == signal_kind::state) {
        equations_.push_back(
            {eq_kind::state_value, ref.index, c.target, c.scale, c.name, ref.unit});
      } else {
        throw trim_error("easy::trim: '" + c.name +
                         "' is an external input; hold it with spec.hold instead");
      }
    }
  }

  template <class Entry>
  static void set_role(std::vector<int>& role, std::vector<const Entry*>& entry, std::size_t i,
                       const Entry& v) {
    if (role[i] != -1)
      throw trim_error("easy::trim: '" + v.name + "' is specified twice (held or free)");
    check_bounds(v);
    role[i] = v.free ? 1 : 0;
    entry[i] = &v;
  }
  static void check_bounds(const trim_spec::variable_entry& v) {
    if (!(v.lower <= v.upper) || std::isnan(v.lower) || std::isnan(v.upper))
      throw trim_error("easy::trim: the bounds of '" + v.name + "' are empty or not numbers (" +
                       format_number(v.lower) + " .. " + format_number(v.upper) + ")");
    if (v.value && !std::isfinite(*v.value))
      throw trim_error("easy::trim: the value of '" + v.name + "' is not a finite number");
  }
  std::string parameter_unit(const std::string& name) const {
    for (const auto& e : work_.parameters())
      if (e.name == name) return e.unit;
    return {};
  }

  vec initial_z() const {
    vec z(static_cast<Eigen::Index>(unknowns_.size()));
    for (std::size_t i = 0; i < unknowns_.size(); ++i)
      z[idx(i)] = get(unknowns_[i]) / unknowns_[i].scale;
    return z;
  }
  double get(const unknown& v) const {
    switch (v.kind) {
      case var_kind::state:
        return x_[idx(v.index)];
      case var_kind::external:
        return u_[idx(v.index)];
      case var_kind::parameter:
        break;
    }
    return param_values_[v.index];
  }
  // Sets the variables (states, inputs, and the parameters of the working system) from z.
  void set(const vec& z) {
    for (std::size_t i = 0; i < unknowns_.size(); ++i) {
      const unknown& v = unknowns_[i];
      const double value = z[idx(i)] * v.scale;
      switch (v.kind) {
        case var_kind::state:
          x_[idx(v.index)] = value;
          break;
        case var_kind::external:
          u_[idx(v.index)] = value;
          break;
        case var_kind::parameter:
          if (param_values_[v.index] != value) {
            work_.set_parameter(param_names_[v.index], value);
            param_values_[v.index] = value;
          }
          break;
      }
    }
  }

  vec project(const vec& z) const {
    vec p = z;
    for (std::size_t i = 0; i < unknowns_.size(); ++i)
      p[idx(i)] = std::clamp(p[idx(i)], unknowns_[i].lower / unknowns_[i].scale,
                             unknowns_[i].upper / unknowns_[i].scale);
    return p;
  }

  void residuals(const vec& z, vec& r) {
    set(z);
    state f;
    typename sys_t::output_type y;
    work_.evaluate(x_, u_, f, y, o_.time);
    for (std::size_t i = 0; i < equations_.size(); ++i) {
      const equation& e = equations_[i];
      const double v = e.kind == eq_kind::derivative ? f[idx(e.index)]
                       : e.kind == eq_kind::output   ? y[idx(e.index)]
                                                     : x_[idx(e.index)];
      r[idx(i)] = (v - e.target) / e.scale;
    }
  }

  // Evaluates a trial point; false if the model failed there (fatal_error, parameter_error or
  // non-finite residuals).
  bool try_point(const vec& z, vec& r, double& phi, trim_result<Model>& res) {
    ++res.evaluations;
    try {
      residuals(z, r);
    } catch (const fatal_error&) {
      return false;
    } catch (const parameter_error&) {
      return false;
    }
    if (!r.allFinite()) return false;
    phi = 0.5 * r.squaredNorm();
    return std::isfinite(phi);
  }

  // J = dr/dz at z (r = r(z) given), in scaled variables.
  void jacobian(const vec& z, const vec& r, mat& J) {
    set(z);
    if (param_values_ != synced_params_) {
      jac_.sync(work_);
      synced_params_ = param_values_;
    }
    jac_.jacobians(x_, u_, o_.time, set_);
    for (std::size_t j = 0; j < unknowns_.size(); ++j) {
      const unknown& v = unknowns_[j];
      for (std::size_t i = 0; i < equations_.size(); ++i) {
        const equation& e = equations_[i];
        double d = 0;
        if (v.kind == var_kind::state) {
          d = e.kind == eq_kind::derivative ? set_.A(idx(e.index), idx(v.index))
              : e.kind == eq_kind::output   ? set_.C(idx(e.index), idx(v.index))
                                            : (e.index == v.index ? 1.0 : 0.0);
        } else if (v.kind == var_kind::external) {
          d = e.kind == eq_kind::derivative ? set_.B(idx(e.index), idx(v.index))
              : e.kind == eq_kind::output   ? set_.D(idx(e.index), idx(v.index))
                                            : 0.0;
        } else {
          continue;  // parameters below
        }
        J(idx(i), idx(j)) = d * v.scale;
      }
    }
    // Parameters: forward differences (backward if the forward value is rejected).
    for (std::size_t j = 0; j < unknowns_.size(); ++j) {
      const unknown& v = unknowns_[j];
      if (v.kind != var_kind::parameter) continue;
      vec zp = z;
      const double p = z[idx(j)] * v.scale;
      double h = difference_step(p, o_.parameter_differences);
      if (p + h > v.upper) h = -h;
      vec rp(r.size());
      bool ok = false;
      for (int attempt = 0; attempt < 2 && !ok; ++attempt) {
        zp[idx(j)] = (p + h) / v.scale;
        try {
          residuals(zp, rp);
          ok = rp.allFinite();
        } catch (const parameter_error&) {
          ok = false;
        } catch (const fatal_error&) {
          ok = false;
        }
        if (!ok) h = -h;
      }
      if (!ok)
        throw trim_error("easy::trim: the model cannot be evaluated on either side of parameter '" +
                         v.name + "' = " + format_number(p));
      J.col(idx(j)) = (rp - r) / h * v.scale;
    }
    set(z);  // back to the point itself (the differences moved the parameters)
  }

  vec newton_step(const mat& J, const vec& r, const vec& z) const {
    const Eigen::Index n = J.cols();
    std::vector<bool> fixed(static_cast<std::size_t>(n), false);
    vec d = vec::Zero(n);
    for (int pass = 0; pass < 2; ++pass) {
      mat Jr = J;
      for (Eigen::Index j = 0; j < n; ++j)
        if (fixed[static_cast<std::size_t>(j)]) Jr.col(j).setZero();
      d = -min_norm_solve(Jr, r);
      bool changed = false;
      for (Eigen::Index j = 0; j < n; ++j) {
        const auto& v = unknowns_[static_cast<std::size_t>(j)];
        const bool at_lo = z[j] <= v.lower / v.scale && d[j] < 0;
        const bool at_hi = z[j] >= v.upper / v.scale && d[j] > 0;
        if ((at_lo || at_hi) && !fixed[static_cast<std::size_t>(j)]) {
          fixed[static_cast<std::size_t>(j)] = true;
          changed = true;
        }
      }
      if (!changed) break;
    }
    for (Eigen::Index j = 0; j < n; ++j)
      if (fixed[static_cast<std::size_t>(j)]) d[j] = 0;
    return d;
  }

  bool satisfied(const vec& r) const {
    for (std::size_t i = 0; i < equations_.size(); ++i)
      if (!(std::abs(r[idx(i)]) <= o_.tolerance)) return false;
    return true;
  }

  std::string stationary_message(const vec& g, const vec& r) const {
    // At a stationary point of ½‖r‖² with r ≠ 0 the residuals cannot all vanish nearby.
    const double gn = g.norm(), rn = r.norm();
    if (gn <= 1e-10 * std::max(1.0, rn) * std::max<double>(1.0, static_cast<double>(g.size())))
      return "the residuals cannot all vanish: a least-squares minimum was reached (|r| = " +
             format_number(rn) + ")";
    bool any_bound = false;
    for (std::size_t i = 0; i < unknowns_.size(); ++i) {
      const double v = get(unknowns_[i]);
      if (v <= unknowns_[i].lower || v >= unknowns_[i].upper) any_bound = true;
    }
    return any_bound ? "no further progress with variables held at their bounds"
                     : "no step reduces the residuals (the model may be discontinuous here)";
  }

  void fill(trim_result<Model>& res, const vec& z, const vec& r) {
    set(z);
    res.x = x_;
    res.u = u_;
    for (std::size_t p = 0; p < param_names_.size(); ++p)
      res.parameters.emplace_back(param_names_[p], param_values_[p]);
    for (std::size_t i = 0; i < unknowns_.size(); ++i) {
      const auto& v = unknowns_[i];
      res.unknowns.push_back(
          {v.name, v.unit, get(v), v.lower, v.upper, v.kind == var_kind::parameter});
    }
    for (std::size_t i = 0; i < equations_.size(); ++i) {
      const auto& e = equations_[i];
      res.residuals.push_back({e.name, e.unit, r[idx(i)] * e.scale, o_.tolerance * e.scale});
    }
    if (res.converged && !res.unsatisfied().empty()) {
      // Defensive: the final evaluation must agree with the iterations.
      res.converged = false;
      res.message = "the final evaluation does not meet the tolerances";
    }
  }

  static Eigen::Index idx(std::size_t k) { return static_cast<Eigen::Index>(k); }
  static std::string format_number(double v) { return detail::format_number(v); }

  sys_t work_;
  trim_options o_;
  jacobian_evaluator<Model> jac_;
  typename jacobian_evaluator<Model>::set_type set_{};
  state x_;
  input u_;
  std::vector<std::string> param_names_;
  std::vector<double> param_values_;
  std::vector<unknown> unknowns_;
  std::vector<equation> equations_;
  std::vector<double> synced_params_;  // the parameter values jac_ was last synced with
};

}  // namespace detail

/// Finds an operating point of `sys` that meets `spec`; see the top of this header. The system
/// itself is not changed (use `result.apply(sys)`); its warning log is shared.
template <class Model>
trim_result<Model> trim(const system<Model, double>& sys, const trim_spec& spec = {},
                        const trim_options& o = {}) {
  if (!(o.tolerance > 0)) throw trim_error("easy::trim: the tolerance must be positive");
  detail::trim_solver<Model> solver(sys, spec, o);
  return solver.solve();
}

}  // namespace easy
