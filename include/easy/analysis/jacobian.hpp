#pragma once
/// Exact Jacobians of a fused system by forward-mode automatic differentiation, and
/// finite-difference Jacobians as a fallback and a cross-check.
///
///   easy::jacobian_evaluator<Model> jac(sys);     // rebinds the system once (allocates)
///   jac.state_jacobian(x, t, A);                  // A = df/dx, no allocation
///   jac.jacobians(x, u, t, J);                    // A, B, C, D, f and y at once
///   sys.set_parameter("servo.tc", 0.3);  jac.sync(sys);   // after the double system changed
///
/// With  dx/dt = f(x, u, t)  and  y = g(x, u, t)  (x the states, u the external inputs, y the
/// output variables, all in the system's order):
///
///   A = df/dx  [n_states × n_states]     B = df/du  [n_states × n_externals]
///   C = dg/dx  [n_outputs × n_states]    D = dg/du  [n_outputs × n_externals]
///
/// How: the evaluator holds a copy of the system rebound to an AD scalar (by default
/// `easy::dual<K>`, K = min(n_states, 16), easy/core/dual.hpp; Eigen's `AutoDiffScalar` with a
/// fixed-size derivative vector also works). Each call seeds up to K of the variables, evaluates
/// the model once on the AD scalar and reads K columns of the Jacobian. With n_states <= K,
/// `state_jacobian` is one AD pass; `jacobians` needs ceil((n_states + n_externals) / K)
/// passes. The results are exact to rounding: no step size, no truncation error.
///
/// What the evaluator copies at construction and at `sync(sys)`: the components (parameters,
/// and discrete state through their converting constructors), the external input values, the
/// Integrator Controls (frozen states), the warning log (shared), the segment end. Call
/// `sync` again after any of these changed in the double system (after `set_parameter`,
/// `set_input`, `freeze`, or a discrete update that returned true). `sync` allocates; the
/// Jacobian calls do not (provided the model's components do not allocate in their hooks, as
/// the component contract requires).
///
/// Frozen states: the system holds a frozen state's derivative at zero, so its row of A and B
/// is zero; its column is kept (its constant value still drives the other states).
///
/// Time: t is a plain double in the system, so no AD scalar differentiates with respect to
/// it; `time_derivative` gives df/dt by a forward difference (a Rosenbrock stepper for a
/// non-autonomous system needs it). It does not see a switch (time event) inside [t, t + h].
///
/// Non-smooth models: derivatives are those of the branch taken at the point (a saturated
/// limiter gives a zero derivative, see easy/core/scalar.hpp).
///
/// Cheap updates without a sync: `set_inputs(u)` (the held external inputs) and
/// `set_segment_end(t)` (mirrors system::set_segment_end for time events inside a run).
///
/// An evaluator holds its own work buffers: use one per thread.
///
/// Speed: the derivative arithmetic is SIMD-bound; built for x86-64-v3 (AVX2, FMA) a state
/// Jacobian costs about 4-5 right-hand sides on a 12-state six-DOF model, run with SSE2 only
/// 6-10. With g++ on x86-64 Linux the AD evaluation on easy::dual is also compiled for AVX2
/// and that copy is chosen at load time on a CPU that has it (same results bit for bit): a
/// default x86-64 build then costs about 4.2 (docs/benchmarks.md, "Jacobians"). Opt out with
/// EASY_NO_TARGET_CLONES (easy/detail/target_clones.hpp).
///
/// Size limit: the Jacobian matrices are fixed-size Eigen matrices, so Eigen's limit on
/// fixed-size objects (EIGEN_STACK_ALLOCATION_LIMIT, 128 KiB) bounds n_states at about 128.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include "easy/core/dual.hpp"
#include "easy/core/scalar.hpp"
#include "easy/core/system.hpp"
#include "easy/detail/target_clones.hpp"

namespace easy {

namespace detail {

/// Seeding and reading an AD scalar. Specialised for easy::dual and for scalars shaped like
/// Eigen's AutoDiffScalar with a fixed-size derivative vector (checked without including
/// <unsupported/Eigen/AutoDiff>).
template <class S>
struct ad_traits;

template <int N>
struct ad_traits<dual<N>> {
  static constexpr int directions = N;
  static void set_variable(dual<N>& s, double v, int k) { s.reset(v, k); }
  static void set_constant(dual<N>& s, double v) { s.reset(v); }
  static double value(const dual<N>& s) { return s.value(); }
  static double derivative(const dual<N>& s, int k) { return s.derivative(k); }
};

template <class S>
requires requires(const S& s) {
  typename S::DerType;
  s.value();
  s.derivatives();
  requires std::remove_cvref_t<typename S::DerType>::RowsAtCompileTime >
  0;
}
struct ad_traits<S> {
  static constexpr int directions = std::remove_cvref_t<typename S::DerType>::RowsAtCompileTime;
  static void set_variable(S& s, double v, int k) { s = S(v, directions, k); }
  static void set_constant(S& s, double v) { s = S(v); }
  static double value(const S& s) { return s.value(); }
  static double derivative(const S& s, int k) { return s.derivatives()[k]; }
};

/// The widest dual the evaluator uses by default. Wider is slower per direction: easy::dual
/// unrolls its loops up to 16 directions, and a pass costs its width whatever the number of
/// colours it serves. On the 60-state chain of docs/benchmarks.md ("Jacobians") 16 beats 32
/// (dense and coloured) and 8 (coloured: 9 colours need two passes of 8).
inline constexpr int max_default_directions = 16;

template <class Model>
constexpr int default_directions() {
  constexpr std::size_t n = system<Model, double>::n_states;
  return n == 0 ? 1 : (n > max_default_directions ? max_default_directions : static_cast<int>(n));
}

template <class T, std::size_t N>
using buffer = std::array<T, N == 0 ? 1 : N>;

/// The structural pattern of A = df/dx from the model's wiring (its compile-time plan):
/// rows[i] lists the states j for which df_i/dx_j may be nonzero. Conservative under the
/// component contract (a component reads only its own ports): a component's derivatives may
/// depend on all its states and all its inputs; its outputs on all its states and on the inputs
/// its feedthrough declaration names; an input carries the dependencies of its source (a
/// state, an output, or none for an external input or a constant). Computed at run time from
/// the constexpr plan (the wiring check has excluded algebraic loops, so the recursion ends).
template <class Model>
std::vector<std::vector<std::size_t>> state_jacobian_pattern() {
  const auto& plan = plan_of<Model>::value;
  const std::size_t nx = plan.n_states, nin = plan.n_inputs, nout = plan.n_outputs, ni = plan.n_instances;
  using set = std::vector<bool>;
  std::vector<set> own(ni, set(nx, false));
  for (std::size_t s = 0; s < nx; ++s) own[plan.states[s].instance][s] = true;
  struct closure {
    const decltype(plan)& p;
    const std::vector<set>& own;
    std::vector<set> in, out;
    std::vector<char> in_done, out_done;
    void merge(set& a, const set& b) {
      for (std::size_t k = 0; k < a.size(); ++k) a[k] = a[k] || b[k];
    }
    const set& input(std::size_t i) {
      if (!in_done[i]) {
        in_done[i] = 1;
        const auto& src = p.sources[i];
        if (src.kind == source_kind::state) in[i][src.index] = true;
        if (src.kind == source_kind::output) merge(in[i], output(src.index));
      }
      return in[i];
    }
    const set& output(std::size_t o) {
      if (!out_done[o]) {
        out_done[o] = 1;
        set d = own[p.outputs[o].instance];
        for (std::size_t e = p.ft_begin[o]; e < p.ft_begin[o + 1]; ++e) merge(d, input(p.ft_input[e]));
        out[o] = std::move(d);
      }
      return out[o];
    }
  } c{plan, own, std::vector<set>(nin, set(nx, false)), std::vector<set>(nout, set(nx, false)),
      std::vector<char>(nin, 0), std::vector<char>(nout, 0)};
  std::vector<set> inst(ni);
  for (std::size_t k = 0; k < ni; ++k) inst[k] = own[k];
  for (std::size_t i = 0; i < nin; ++i) c.merge(inst[plan.inputs[i].instance], c.input(i));
  std::vector<std::vector<std::size_t>> rows(nx);
  for (std::size_t s = 0; s < nx; ++s) {
    const set& d = inst[plan.states[s].instance];
    for (std::size_t j = 0; j < nx; ++j)
      if (d[j]) rows[s].push_back(j);
  }
  return rows;
}

/// Curtis-Powell-Reid grouping (A. R. Curtis, M. J. D. Powell and J. K. Reid, On the estimation
/// of sparse Jacobian matrices, J. Inst. Maths Applics 13 (1974) 117-119): columns that share
/// no row get the same colour, greedily in column order. Returns the colour of every column and
/// sets n_colours.
inline std::vector<int> colour_columns(const std::vector<std::vector<std::size_t>>& rows, std::size_t n,
                                       int& n_colours) {
  std::vector<std::vector<std::size_t>> cols(n);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j : rows[i]) cols[j].push_back(i);
  std::vector<int> colour(n, -1);
  std::vector<std::size_t> used_by(n + 1, n);  // used_by[c] == j: colour c is taken for column j
  n_colours = 0;
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i : cols[j])
      for (std::size_t k : rows[i])
        if (colour[k] >= 0) used_by[static_cast<std::size_t>(colour[k])] = j;
    int c = 0;
    while (used_by[static_cast<std::size_t>(c)] == j) ++c;
    colour[j] = c;
    n_colours = std::max(n_colours, c + 1);
  }
  return colour;
}

}  // namespace detail

/// The four Jacobians, the derivatives f and the outputs y at one point, in fixed-size
/// matrices.
template <std::size_t NX, std::size_t NU, std::size_t NY>
struct jacobian_set {
  static constexpr int nx = static_cast<int>(NX), nu = static_cast<int>(NU),
                       ny = static_cast<int>(NY);
  Eigen::Matrix<double, nx, nx> A;  ///< df/dx
  Eigen::Matrix<double, nx, nu> B;  ///< df/du
  Eigen::Matrix<double, ny, nx> C;  ///< dg/dx
  Eigen::Matrix<double, ny, nu> D;  ///< dg/du
  Eigen::Matrix<double, nx, 1> f;   ///< dx/dt at the point
  Eigen::Matrix<double, ny, 1> y;   ///< outputs at the point
};

/// Reusable exact-Jacobian evaluator for `system<Model, double>`; see the top of this header.
template <class Model, class Scalar = dual<detail::default_directions<Model>()>>
class jacobian_evaluator {
  using traits = detail::ad_traits<Scalar>;

 public:
  using system_type = system<Model, double>;
  using ad_scalar = Scalar;
  using ad_system_type = system<Model, Scalar>;

  static constexpr std::size_t n_states = system_type::n_states;
  static constexpr std::size_t n_inputs = system_type::n_externals;  ///< external inputs
  static constexpr std::size_t n_outputs = system_type::n_outputs;
  static constexpr int directions = traits::directions;  ///< columns per AD pass

  static constexpr int nx = static_cast<int>(n_states), nu = static_cast<int>(n_inputs),
                       ny = static_cast<int>(n_outputs);
  using state_vector = typename system_type::state_type;
  using input_vector = typename system_type::input_type;
  using output_vector = typename system_type::output_type;
  using state_matrix = Eigen::Matrix<double, nx, nx>;         ///< A = df/dx
  using input_matrix = Eigen::Matrix<double, nx, nu>;         ///< B = df/du
  using output_state_matrix = Eigen::Matrix<double, ny, nx>;  ///< C = dg/dx
  using output_input_matrix = Eigen::Matrix<double, ny, nu>;  ///< D = dg/du
  using set_type = jacobian_set<n_states, n_inputs, n_outputs>;

  explicit jacobian_evaluator(const system_type& sys)
      : base_(sys), ad_(sys.template rebind<Scalar>()) {
    u_ = sys.inputs();
  }

  /// Re-copies parameters, inputs, frozen states and the segment end from `sys` (allocates).
  void sync(const system_type& sys) {
    base_ = sys;
    ad_ = sys.template rebind<Scalar>();
    u_ = sys.inputs();
  }

  /// The external inputs used when none are given (those of the system at the last sync).
  [[nodiscard]] const input_vector& inputs() const { return u_; }
  /// Replaces the held external inputs without a full sync (no allocation).
  void set_inputs(const input_vector& u) { u_ = u; }
  /// Mirrors `system::set_segment_end` (time events), for use inside an integrator.
  void set_segment_end(double t) {
    base_.set_segment_end(t);
    ad_.set_segment_end(t);
  }

  /// A = df/dx at (x, t), inputs held.
  void state_jacobian(const state_vector& x, double t, state_matrix& A) {
    state_vector f;
    state_jacobian(x, u_, t, A, f);
  }
  /// A = df/dx and f = dx/dt at (x, t), inputs held.
  void state_jacobian(const state_vector& x, double t, state_matrix& A, state_vector& f) {
    state_jacobian(x, u_, t, A, f);
  }
  /// A = df/dx and f at (x, u, t).
  void state_jacobian(const state_vector& x, const input_vector& u, double t, state_matrix& A,
                      state_vector& f) {
    set_constant_inputs(u);
    for (std::size_t first = 0; first < n_states || first == 0; first += directions) {
      seed_states(x, first);
      evaluate(t);
      const int count = chunk(n_states, first);
      for (std::size_t i = 0; i < n_states; ++i) {
        if (first == 0) f[idx(i)] = traits::value(dxs_[i]);
        for (int d = 0; d < count; ++d) A(idx(i), idx(first) + d) = traits::derivative(dxs_[i], d);
      }
      if (n_states == 0) break;
    }
  }

  /// A = df/dx at (x, t), inputs held, by the coloured seeding of the Jacobian's structural
  /// pattern (detail::state_jacobian_pattern): one direction per colour instead of one per
  /// state, ceil(colours / directions) passes. The first call computes the pattern and the
  /// colouring (allocates); later calls do not. Entries outside the pattern are set to zero.
  void coloured_state_jacobian(const state_vector& x, double t, state_matrix& A) {
    if (colour_.empty() && n_states > 0) {
      pattern_ = detail::state_jacobian_pattern<Model>();
      colour_ = detail::colour_columns(pattern_, n_states, n_colours_);
    }
    set_constant_inputs(u_);
    A.setZero();
    for (int first = 0; first < n_colours_; first += directions) {
      for (std::size_t k = 0; k < n_states; ++k) {
        const int d = colour_[k] - first;
        if (d >= 0 && d < directions)
          traits::set_variable(xs_[k], x[idx(k)], d);
        else
          traits::set_constant(xs_[k], x[idx(k)]);
      }
      evaluate(t);
      for (std::size_t i = 0; i < n_states; ++i)
        for (std::size_t j : pattern_[i]) {
          const int d = colour_[j] - first;
          if (d >= 0 && d < directions) A(idx(i), idx(j)) = traits::derivative(dxs_[i], d);
        }
    }
  }
  /// The number of colours of the state Jacobian's pattern (after a coloured_state_jacobian).
  [[nodiscard]] int colours() const { return n_colours_; }
  /// The structural pattern: for each state, the states its derivative may depend on.
  [[nodiscard]] const std::vector<std::vector<std::size_t>>& pattern() const { return pattern_; }

  /// B = df/du at (x, u, t).
  void input_jacobian(const state_vector& x, const input_vector& u, double t, input_matrix& B) {
    set_constant_states(x);
    for (std::size_t first = 0; first < n_inputs; first += directions) {
      seed_inputs(u, first);
      evaluate(t);
      const int count = chunk(n_inputs, first);
      for (std::size_t i = 0; i < n_states; ++i)
        for (int d = 0; d < count; ++d) B(idx(i), idx(first) + d) = traits::derivative(dxs_[i], d);
    }
  }

  /// A, B, C, D, f and y at (x, u, t): the variables [x; u] seeded K at a time.
  void jacobians(const state_vector& x, const input_vector& u, double t, set_type& J) {
    constexpr std::size_t n_vars = n_states + n_inputs;
    for (std::size_t first = 0; first < n_vars || first == 0; first += directions) {
      seed_states(x, first);
      seed_inputs(u, first, n_states);
      evaluate(t);
      const int count = chunk(n_vars, first);
      if (first == 0) {
        for (std::size_t i = 0; i < n_states; ++i) J.f[idx(i)] = traits::value(dxs_[i]);
        for (std::size_t j = 0; j < n_outputs; ++j) J.y[idx(j)] = traits::value(ys_[j]);
      }
      for (int d = 0; d < count; ++d) {
        const std::size_t v = first + static_cast<std::size_t>(d);
        if (v < n_states) {
          for (std::size_t i = 0; i < n_states; ++i)
            J.A(idx(i), idx(v)) = traits::derivative(dxs_[i], d);
          for (std::size_t j = 0; j < n_outputs; ++j)
            J.C(idx(j), idx(v)) = traits::derivative(ys_[j], d);
        } else {
          const std::size_t e = v - n_states;
          for (std::size_t i = 0; i < n_states; ++i)
            J.B(idx(i), idx(e)) = traits::derivative(dxs_[i], d);
          for (std::size_t j = 0; j < n_outputs; ++j)
            J.D(idx(j), idx(e)) = traits::derivative(ys_[j], d);
        }
      }
      if (n_vars == 0) break;
    }
  }
  /// A, B, C, D, f and y at (x, t) with the held inputs.
  void jacobians(const state_vector& x, double t, set_type& J) { jacobians(x, u_, t, J); }

  /// df/dt at (x, t) by a forward difference on the double system, inputs held; h = 0 picks
  /// sqrt(machine epsilon)·max(1, |t|).
  void time_derivative(const state_vector& x, double t, state_vector& dfdt, double h = 0) const {
    if (!(h > 0))
      h = std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(t));
    const double th = t + h;
    h = th - t;  // exactly representable step
    state_vector f0, f1;
    base_.rhs(x, u_, f0, t);
    base_.rhs(x, u_, f1, th);
    dfdt = (f1 - f0) / h;
  }

  /// Number of AD evaluations of the model made so far (for tests and benchmarks).
  [[nodiscard]] std::size_t passes() const { return passes_; }

  /// The rebound AD system (e.g. to read its warning log).
  [[nodiscard]] const ad_system_type& ad_system() const { return ad_; }

 private:
  static Eigen::Index idx(std::size_t k) { return static_cast<Eigen::Index>(k); }
  // The number of variables seeded in the pass that starts at `first`, of n in all.
  static int chunk(std::size_t n, std::size_t first) {
    return first >= n ? 0 : static_cast<int>(std::min<std::size_t>(directions, n - first));
  }
  static bool in_chunk(std::size_t k, std::size_t first) {
    return k >= first && k < first + static_cast<std::size_t>(directions);
  }
  void set_constant_inputs(const input_vector& u) {
    for (std::size_t e = 0; e < n_inputs; ++e) traits::set_constant(us_[e], u[idx(e)]);
  }
  void set_constant_states(const state_vector& x) {
    for (std::size_t k = 0; k < n_states; ++k) traits::set_constant(xs_[k], x[idx(k)]);
  }
  // Variable number v (states first, then inputs from `offset`) is seeded in direction
  // v − first when it falls in [first, first + directions).
  void seed_states(const state_vector& x, std::size_t first) {
    for (std::size_t k = 0; k < n_states; ++k) {
      if (in_chunk(k, first))
        traits::set_variable(xs_[k], x[idx(k)], static_cast<int>(k - first));
      else
        traits::set_constant(xs_[k], x[idx(k)]);
    }
  }
  void seed_inputs(const input_vector& u, std::size_t first, std::size_t offset = 0) {
    for (std::size_t e = 0; e < n_inputs; ++e) {
      const std::size_t v = offset + e;
      if (in_chunk(v, first))
        traits::set_variable(us_[e], u[idx(e)], static_cast<int>(v - first));
      else
        traits::set_constant(us_[e], u[idx(e)]);
    }
  }
  void evaluate(double t) {
    for (auto& y : ys_) traits::set_constant(y, 0);
    if constexpr (EASY_AD_CLONES && is_dual_v<Scalar>)
      evaluate_dual(t);
    else
      ad_.evaluate_raw(xs_.data(), us_.data(), dxs_.data(), ys_.data(), t);
    ++passes_;
  }
  // On easy::dual: compiled for AVX2 and for the build's target, chosen at load time
  // (easy/detail/target_clones.hpp); the same results bit for bit.
  EASY_AD_TARGET_CLONES void evaluate_dual(double t) {
    ad_.evaluate_raw(xs_.data(), us_.data(), dxs_.data(), ys_.data(), t);
  }

  system_type base_;
  ad_system_type ad_;
  input_vector u_;
  detail::buffer<Scalar, n_states> xs_{}, dxs_{};
  detail::buffer<Scalar, n_inputs> us_{};
  detail::buffer<Scalar, n_outputs> ys_{};
  std::size_t passes_ = 0;
  std::vector<std::vector<std::size_t>> pattern_{};
  std::vector<int> colour_{};
  int n_colours_ = 0;
};

template <class Model>
jacobian_evaluator(const system<Model, double>&) -> jacobian_evaluator<Model>;

// ---- finite differences -------------------------------------------------------------------

enum class difference_scheme {
  forward,  ///< (f(x + h) − f(x)) / h, h = sqrt(eps)·max(|x|, 1); n + 1 evaluations
  central,  ///< (f(x + h) − f(x − h)) / 2h, h = cbrt(eps)·max(|x|, 1); 2n + 1 evaluations
};

struct finite_difference_options {
  difference_scheme scheme = difference_scheme::forward;
  double relative_step = 0;  ///< 0: sqrt(eps) (forward) or cbrt(eps) (central)
  double min_step = 0;       ///< 0: the relative step itself (for variables near 0)
};

namespace detail {

inline double difference_step(double v, const finite_difference_options& o) {
  const double rel = o.relative_step > 0
                         ? o.relative_step
                         : (o.scheme == difference_scheme::forward
                                ? std::sqrt(std::numeric_limits<double>::epsilon())
                                : std::cbrt(std::numeric_limits<double>::epsilon()));
  const double floor = o.min_step > 0 ? o.min_step : rel;
  const double h = std::max(rel * std::abs(v), floor);
  const double vh = v + h;
  return vh - v;  // exactly representable
}

/// Jacobian of `eval(vars, out)` with respect to `vars` by differences (dynamic sizes).
/// `out0` holds eval(vars) on entry (forward scheme).
template <class Vars, class Out, class Jac, class Eval>
void difference_columns(Vars& vars, const Out& out0, Jac& J, const finite_difference_options& o,
                        Eval&& eval) {
  Out fp = out0, fm = out0;
  for (Eigen::Index k = 0; k < vars.size(); ++k) {
    const double v = vars[k];
    const double h = difference_step(v, o);
    vars[k] = v + h;
    eval(vars, fp);
    if (o.scheme == difference_scheme::central) {
      vars[k] = v - h;
      eval(vars, fm);
      J.col(k) = (fp - fm) / (2 * h);
    } else {
      J.col(k) = (fp - out0) / h;
    }
    vars[k] = v;
  }
}

}  // namespace detail

/// A, B, C, D, f and y at (x, u, t) by finite differences on the double system: the fallback
/// and cross-check for `jacobian_evaluator::jacobians`. Forward differences agree with the
/// exact Jacobian to about sqrt(eps)·(scale of the second derivative); central ones to about
/// eps^(2/3).
template <class Model>
void finite_difference_jacobians(
    const system<Model, double>& sys, const typename system<Model, double>::state_type& x,
    const typename system<Model, double>::input_type& u, double t,
    jacobian_set<system<Model, double>::n_states, system<Model, double>::n_externals,
                 system<Model, double>::n_outputs>& J,
    const finite_difference_options& o = {}) {
  using sys_t = system<Model, double>;
  constexpr int nx = static_cast<int>(sys_t::n_states), nu = static_cast<int>(sys_t::n_externals),
                ny = static_cast<int>(sys_t::n_outputs);
  using out_t = Eigen::Matrix<double, nx + ny, 1>;
  auto eval_at = [&](const typename sys_t::state_type& xx, const typename sys_t::input_type& uu,
                     out_t& out) {
    typename sys_t::state_type f;
    typename sys_t::output_type y;
    sys.evaluate(xx, uu, f, y, t);
    out.template head<nx>() = f;
    out.template tail<ny>() = y;
  };
  out_t out0;
  eval_at(x, u, out0);
  J.f = out0.template head<nx>();
  J.y = out0.template tail<ny>();

  Eigen::Matrix<double, nx + ny, nx> Jx;
  typename sys_t::state_type xv = x;
  detail::difference_columns(
      xv, out0, Jx, o,
      [&](const typename sys_t::state_type& xx, out_t& out) { eval_at(xx, u, out); });
  J.A = Jx.template topRows<nx>();
  J.C = Jx.template bottomRows<ny>();

  Eigen::Matrix<double, nx + ny, nu> Ju;
  typename sys_t::input_type uv = u;
  detail::difference_columns(
      uv, out0, Ju, o,
      [&](const typename sys_t::input_type& uu, out_t& out) { eval_at(x, uu, out); });
  J.B = Ju.template topRows<nx>();
  J.D = Ju.template bottomRows<ny>();
}

/// A = df/dx at (x, u, t) by finite differences.
template <class Model>
void finite_difference_state_jacobian(
    const system<Model, double>& sys, const typename system<Model, double>::state_type& x,
    const typename system<Model, double>::input_type& u, double t,
    Eigen::Matrix<double, static_cast<int>(system<Model, double>::n_states),
                  static_cast<int>(system<Model, double>::n_states)>& A,
    const finite_difference_options& o = {}) {
  using state = typename system<Model, double>::state_type;
  state f0;
  sys.rhs(x, u, f0, t);
  state xv = x;
  detail::difference_columns(xv, f0, A, o,
                             [&](const state& xx, state& out) { sys.rhs(xx, u, out, t); });
}

}  // namespace easy
