#pragma once
/// easy::bdf<N>: a stiff integrator for landing-size models, the variable-order (1-5),
/// variable-step numerical differentiation formulas NDF of Shampine and Reichelt (the method of
/// MATLAB's ode15s) or the classical backward differentiation formulas (BDF), with Newton's
/// iteration on a Jacobian and a factorisation that are kept across steps, per-state absolute
/// tolerances and a continuous (dense) output, on fixed-size Eigen vectors.
///
///   struct decay {                         // any type with these two members
///     void rhs(const vec& x, vec& dxdt, double t);
///     void jacobian(const vec& x, double t, mat& dfdx);
///   };
///   easy::bdf<2> st({.rtol = 1e-6, .atol = 1e-8});
///   st.initialize(x0, 0.0);                 // first step: estimated (or settings.first_step)
///   while (st.current_time() < 100) st.do_step(problem, 100.0);
///   st.calc_state(t, x);                    // any t in [previous_time, current_time]
///
/// The formulas (L. F. Shampine and M. W. Reichelt, The MATLAB ODE Suite, SIAM J. Sci. Comput.
/// 18 (1997) 1-22, §2). With the backward differences D_j = nabla^j y_n on a grid of constant
/// step h, order k, gamma_k = sum_{i<=k} 1/i and the NDF constants kappa_k (below; kappa = 0 is
/// the BDF), the step to t + h solves for the correction d = y_{n+1} - y_pred:
///   y_pred = sum_{j<=k} D_j,  psi = sum_{j=1..k} gamma_j D_j / alpha_k,
///   alpha_k = (1 - kappa_k) gamma_k,  c = h / alpha_k:
///   d = c f(t + h, y_pred + d) - psi                 (the formula of order k)
/// by Newton's iteration (I - c J) delta = c f - psi - d. Its local error is estimated by
/// (kappa_k gamma_k + 1 / (k + 1)) d. After an accepted step the differences are updated
/// (D_{k+2} = d - D_{k+1}, D_{k+1} = d, D_j += D_{j+1} for j = k..0); a new step size h' = r h
/// interpolates them onto the new grid, D <- (R(r) U)^T D with R_ij = prod_{m=1..i} (m - 1 - r j) / m
/// and U = R(1) (op. cit., §2.3). The continuous output is the interpolating polynomial itself,
///   y(t_n + s h) = sum_{j<=k} D_j prod_{m=0..j-1} (s + m) / (m + 1),   s in [-1, 0].
/// Order and step: after k + 1 steps of the same size the error estimates of orders k - 1, k and
/// k + 1 (from D_k and D_{k+2}) each propose a step (factor err^(-1/(order + 1)), safety factor
/// depending on the Newton iterations, at most 10x); the largest wins, and the step stays if the
/// order stays and the gain is under 20 % (each change costs k + 1 steps before the next).
///
/// The lessons of CVODE (A. C. Hindmarsh et al., SUNDIALS, ACM TOMS 31 (2005) 363-396, §2.1; G.
/// D. Byrne and A. C. Hindmarsh, A polyalgorithm for the numerical solution of ODEs, ACM TOMS 1
/// (1975) 71-96) on what the Newton iteration needs:
///   - The Jacobian J is kept across steps; it is re-evaluated (and counted, by reason) when
///     the iteration fails to converge with a Jacobian that is not fresh, when the iteration
///     converged slowly (all 3 iterations, flagged for the next step), after
///     `jacobian_max_age` steps (CVODE: 51), and after every restart (a discontinuity may
///     change the model) except restart_keeping_step(), easy::simulate's restart after a
///     discrete update (a held sample: order 1 from the step reached, the Jacobian kept).
///   - The factorisation of I - c J is kept while c changes by less than `gamma_change` (CVODE:
///     0.3) and for at most `factorization_max_age` steps (CVODE: 20); with a stale c the Newton
///     correction is scaled by 2 / (1 + c / c_lu), as CVODE does, so the iteration converges
///     unchanged on the stiff components.
///   - The iteration stops when the estimated remaining error, the correction times the
///     convergence rate (measured, and carried over from the previous step, CVODE's crate), is
///     under 0.03 of what the error test allows (CVODE: 0.1; see newton()); at most 3
///     iterations, and a rate over 2 is divergence (CVODE's maxcor and rdiv).
///   - A failed iteration with a fresh Jacobian quarters the step (CVODE's etacf); a failed
///     error test cuts it by the error estimate, at least to 1/5, and after the third failed
///     test in a row drops to order 1 (CVODE's rule).
///
/// Error control: the weighted root-mean-square norm with weights w_i = atol_i + rtol |y_i|
/// (atol_i: `atol_per_state`, or the scalar atol), the error test at most 1.
///
/// First step: the starting-step algorithm of Hairer, Norsett and Wanner (Solving ODEs I, 2nd
/// ed., §II.4), for order 1, unless settings.first_step is set.
///
/// Storage: for N <= 64 every vector and matrix, and the LU factorisation, is fixed-size (no
/// heap); above, allocated once in the constructor. No step allocates.

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "easy/core/errors.hpp"

namespace easy {

/// Which family of formulas bdf<N> uses.
enum class bdf_formulas {
  ndf,  ///< Klopfenstein-Shampine NDF (ode15s's default): orders 1-4 take about 20 % larger steps
  bdf,  ///< classical backward differentiation formulas
};

/// Settings of the BDF stepper.
struct bdf_settings {
  double rtol = 1e-6;                  ///< relative tolerance
  double atol = 1e-9;                  ///< absolute tolerance (state units), all states
  std::vector<double> atol_per_state{};  ///< per-state absolute tolerances; empty: `atol`
  double max_dt = 0;                   ///< largest step, s (0: no limit)
  double first_step = 0;               ///< first trial step, s (0: estimated)
  int max_order = 5;                   ///< 1..5
  bdf_formulas formulas = bdf_formulas::ndf;
  std::size_t jacobian_max_age = 50;   ///< steps before the Jacobian is re-evaluated
  std::size_t factorization_max_age = 20;  ///< steps before I - cJ is refactored
  double gamma_change = 0.3;           ///< relative change of c = h / alpha that refactors
  std::size_t max_rejections = 60;     ///< consecutive failed trials before the stepper gives up
};

/// What the BDF stepper did.
struct bdf_statistics {
  std::size_t steps = 0;                 ///< accepted steps
  std::size_t error_test_failures = 0;
  std::size_t convergence_failures = 0;  ///< Newton iterations that failed
  std::size_t rhs_evaluations = 0;       ///< by the stepper (its Jacobians are the problem's)
  std::size_t newton_iterations = 0;
  std::size_t jacobians = 0;             ///< all Jacobian evaluations, of which:
  std::size_t jacobians_at_start = 0;    ///<   the first after a (re)start
  std::size_t jacobians_by_age = 0;      ///<   jacobian_max_age steps old
  std::size_t jacobians_on_failure = 0;  ///<   a failed iteration with a stale Jacobian
  std::size_t jacobians_on_slow_convergence = 0;  ///< 3 iterations in the last step
  std::size_t factorizations = 0;        ///< LU decompositions of I - c J
  std::array<std::size_t, 6> steps_at_order{};  ///< accepted steps by order (index 1..5)
  std::size_t restarts_keeping_step = 0;  ///< restart_keeping_step() calls (held-input samples)
};

namespace detail {

/// The formula constants of orders 0..6 (index = order; 0 and 6 only pad the tables).
struct ndf_constants {
  std::array<double, 7> kappa{}, gamma{}, alpha{}, error{};
  explicit constexpr ndf_constants(bool ndf) {
    // Shampine & Reichelt (1997), Table 1: the NDF's kappa; order 5 is the BDF (kappa = 0).
    const std::array<double, 7> k_ndf{0, -0.1850, -1.0 / 9.0, -0.0823, -0.0415, 0, 0};
    double g = 0;
    for (int k = 0; k < 7; ++k) {
      if (k > 0) g += 1.0 / k;
      const auto i = static_cast<std::size_t>(k);
      kappa[i] = ndf ? k_ndf[i] : 0.0;
      gamma[i] = g;
      alpha[i] = (1 - kappa[i]) * g;
      error[i] = kappa[i] * g + 1.0 / (k + 1);
    }
  }
};

}  // namespace detail

template <int N>
class bdf {
  static_assert(N > 0, "easy::bdf: the state size N must be a positive compile-time size");
  static constexpr bool fixed = N <= 64;

 public:
  using state_type = Eigen::Matrix<double, N, 1>;
  using matrix_type =
      std::conditional_t<fixed, Eigen::Matrix<double, N, N>, Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>>;
  static constexpr int highest_order = 5;
  static constexpr int max_newton_iterations = 3;  ///< CVODE's maxcor

  explicit bdf(const bdf_settings& s = {}) : s_(s), k_(s.formulas == bdf_formulas::ndf) {
    auto bad = [](const std::string& what) { throw simulation_error("easy::bdf: " + what); };
    if (!(s.rtol > 0) || !(s.atol >= 0) || !std::isfinite(s.rtol) || !std::isfinite(s.atol))
      bad("the tolerances must be positive and finite (rtol = " + detail::format_number(s.rtol) +
          ", atol = " + detail::format_number(s.atol) + ")");
    if (!(s.max_dt >= 0)) bad("max_dt must not be negative");
    if (!(s.first_step >= 0)) bad("the first step must not be negative");
    if (s.max_order < 1 || s.max_order > highest_order)
      bad("the maximum order must be 1 to 5, not " + std::to_string(s.max_order));
    if (!(s.gamma_change >= 0)) bad("gamma_change must not be negative");
    if (!s.atol_per_state.empty() && s.atol_per_state.size() != static_cast<std::size_t>(N))
      bad("atol_per_state has " + std::to_string(s.atol_per_state.size()) + " entries for " +
          std::to_string(N) + " states");
    for (Eigen::Index i = 0; i < N; ++i) {
      const double a = s.atol_per_state.empty() ? s.atol : s.atol_per_state[static_cast<std::size_t>(i)];
      if (!(a >= 0) || !std::isfinite(a))
        bad("the absolute tolerance of state " + std::to_string(i) + " is " + detail::format_number(a) +
            "; it must be finite and not negative");
      atol_[i] = a;
    }
    if constexpr (!fixed) {
      jac_.resize(N, N);
      m_.resize(N, N);
      lu_ = Eigen::PartialPivLU<matrix_type>(N);
    }
    for (auto& d : d_) d.setZero();
  }

  /// Starts (or restarts, after a discontinuity) at (x, t): order 1, a new step history, and a
  /// new Jacobian at the first step.
  void initialize(const state_type& x, double t) {
    d_[0] = x;
    for (std::size_t j = 1; j < d_.size(); ++j) d_[j].setZero();
    t_ = t;
    t_old_ = t;
    order_ = 1;
    h_ = 0;
    equal_steps_ = 0;
    started_ = false;
    have_jacobian_ = false;
    error_failures_ = 0;
    next_first_step_ = 0;
  }

  /// Restarts at (x, t) after a discontinuity that leaves the model's Jacobian as it was (a held
  /// input that took its next sample): order 1 and a new step history as initialize(), but the
  /// first trial step is the step the stepper had reached (not estimated again from scratch), and
  /// the Jacobian and its factorisation are kept (a stale one is re-evaluated when the Newton
  /// iteration fails, as always). Before the first step: initialize().
  void restart_keeping_step(const state_type& x, double t) {
    const double h = h_;
    const bool jacobian = have_jacobian_;
    initialize(x, t);
    if (!(h > 0)) return;
    next_first_step_ = h;
    have_jacobian_ = jacobian;
    ++stats_.restarts_keeping_step;
  }

  /// One accepted step from current_time(), ending at or before t_max. Returns the step taken.
  template <class Problem>
  double do_step(Problem& p, double t_max) {
    const double remaining = t_max - t_;
    if (!(remaining > 0))
      throw simulation_error("easy::bdf: the step must end after the current time t = " + detail::format_number(t_));
    if (!started_) start(p, remaining);
    // The step limits: max_dt, and the end of the interval (no sliver before it).
    double h = h_;
    if (s_.max_dt > 0) h = std::min(h, s_.max_dt);
    bool lands = false;
    if (h >= remaining * (1 - 1e-12) || remaining < 1.05 * h) {
      h = remaining;
      lands = true;
    }
    if (h != h_) rescale(h / h_);

    const auto& K = k_;
    std::size_t rejections = 0;
    for (;;) {
      const double min_h = 16 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t_), 1.0);
      if (!(h_ >= min_h))
        throw simulation_error("easy::bdf: the step size underflowed (h = " + detail::format_number(h_) +
                               ") at t = " + detail::format_number(t_) + " s");
      if (rejections > s_.max_rejections)
        throw simulation_error("easy::bdf: " + std::to_string(rejections) + " consecutive failed steps at t = " +
                               detail::format_number(t_) + " s (last step " + detail::format_number(h_) + " s)");
      const int k = order_;
      const auto ku = static_cast<std::size_t>(k);
      const double t_new = lands ? t_max : t_ + h_;
      pred_ = d_[0];
      psi_.setZero();
      for (std::size_t j = 1; j <= ku; ++j) {
        pred_ += d_[j];
        psi_ += K.gamma[j] * d_[j];
      }
      psi_ /= K.alpha[ku];
      const double c = h_ / K.alpha[ku];
      weights(d_[0], w_);

      // The Newton matrix: a new Jacobian if due, a new factorisation if c moved too far.
      bool fresh_jacobian = false;
      if (!have_jacobian_ || since_jacobian_ >= s_.jacobian_max_age || refresh_next_) {
        if (!have_jacobian_) {
          ++stats_.jacobians_at_start;
        } else if (refresh_next_) {
          ++stats_.jacobians_on_slow_convergence;
        } else {
          ++stats_.jacobians_by_age;
        }
        evaluate_jacobian(p, pred_, t_new);
        fresh_jacobian = true;
      }
      if (fresh_jacobian || !have_lu_ || since_lu_ >= s_.factorization_max_age ||
          std::abs(c / c_lu_ - 1) > s_.gamma_change)
        factorize(c);

      int iterations = 0;
      bool converged = newton(p, t_new, c, iterations);
      while (!converged && !fresh_jacobian) {
        // A stale Jacobian first: re-evaluate it and try the same step again.
        ++stats_.convergence_failures;
        ++stats_.jacobians_on_failure;
        evaluate_jacobian(p, pred_, t_new);
        fresh_jacobian = true;
        factorize(c);
        converged = newton(p, t_new, c, iterations);
      }
      if (!converged) {
        ++stats_.convergence_failures;
        ++rejections;
        rescale(0.25);
        lands = false;
        continue;
      }

      // The error test, with weights from the larger of the old and the new state.
      double sum = 0;
      for (Eigen::Index i = 0; i < N; ++i) {
        const double wi = atol_[i] + s_.rtol * std::max(std::abs(d_[0][i]), std::abs(y_[i]));
        const double e = K.error[ku] * corr_[i] / wi;
        sum += e * e;
      }
      const double err = std::sqrt(sum / N);
      const double safety = 0.9 * (2 * max_newton_iterations + 1) / (2 * max_newton_iterations + iterations);
      if (!(err <= 1)) {
        ++stats_.error_test_failures;
        ++rejections;
        ++error_failures_;
        double factor = std::isfinite(err) ? std::max(0.2, safety * std::pow(err, -1.0 / (k + 1))) : 0.2;
        if (error_failures_ >= 3 && order_ > 1) {
          order_ = 1;  // CVODE: after repeated failures the history is not to be trusted
          factor = std::min(factor, 0.25);
        }
        rescale(std::min(factor, 0.9));
        lands = false;
        continue;
      }

      // Accepted: the differences move on to t_new.
      error_failures_ = 0;
      const double h_taken = t_new - t_;
      t_old_ = t_;
      t_ = t_new;
      d_[ku + 2] = corr_ - d_[ku + 1];
      d_[ku + 1] = corr_;
      for (std::size_t j = ku + 1; j-- > 0;) d_[j] += d_[j + 1];
      d_[0] = y_;  // the same to rounding; exact, so that the output passes through it
      ++stats_.steps;
      ++stats_.steps_at_order[ku];
      ++equal_steps_;
      ++since_jacobian_;
      ++since_lu_;
      refresh_next_ = iterations >= max_newton_iterations && !fresh_jacobian;
      if (rejections == 0) choose_order_and_step(err, safety);
      return h_taken;
    }
  }

  /// The continuous output at t in [previous_time(), current_time()].
  void calc_state(double t, state_type& x) const {
    x = d_[0];
    if (h_ <= 0 || t == t_) return;
    const double s = (t - t_) / h_;
    double w = 1;
    for (int j = 1; j <= order_; ++j) {
      w *= (s + j - 1) / j;
      x += w * d_[static_cast<std::size_t>(j)];
    }
  }

  [[nodiscard]] const state_type& current_state() const { return d_[0]; }
  [[nodiscard]] double current_time() const { return t_; }
  [[nodiscard]] double previous_time() const { return t_old_; }
  /// The step the difference table is scaled to (the proposed next step).
  [[nodiscard]] double current_time_step() const { return h_; }
  [[nodiscard]] int current_order() const { return order_; }
  [[nodiscard]] const bdf_statistics& statistics() const { return stats_; }
  [[nodiscard]] const bdf_settings& settings() const { return s_; }

 private:
  template <class Problem>
  void start(Problem& p, double remaining) {
    state_type f0;
    p.rhs(d_[0], f0, t_);
    ++stats_.rhs_evaluations;
    double h = next_first_step_ > 0 ? next_first_step_ : s_.first_step > 0 ? s_.first_step : first_step(p, f0, remaining);
    next_first_step_ = 0;
    if (s_.max_dt > 0) h = std::min(h, s_.max_dt);
    h = std::min(h, remaining);
    h_ = h;
    d_[1] = h * f0;
    started_ = true;
  }

  /// Hairer, Norsett & Wanner I, §II.4: h0 from the sizes of x and f, h1 from a second-derivative
  /// estimate, for a method of order 1.
  template <class Problem>
  double first_step(Problem& p, const state_type& f0, double remaining) {
    weights(d_[0], w_);
    const double d0 = rms(d_[0]), d1 = rms(f0);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, remaining);
    state_type x1 = d_[0] + h0 * f0, f1;
    p.rhs(x1, f1, t_ + h0);
    ++stats_.rhs_evaluations;
    x1 = f1 - f0;
    const double d2 = rms(x1) / h0;
    const double dm = std::max(d1, d2);
    const double h1 = (dm <= 1e-15) ? std::max(1e-6, h0 * 1e-3) : std::sqrt(0.01 / dm);
    const double h = std::min(100 * h0, h1);
    return std::isfinite(h) && h > 0 ? h : 1e-6;
  }

  void weights(const state_type& y, state_type& w) const {
    w = atol_ + s_.rtol * y.cwiseAbs();
  }
  /// The weighted RMS norm with the current weights w_.
  double rms(const state_type& v) const {
    return std::sqrt((v.array() / w_.array()).square().sum() / N);
  }

  template <class Problem>
  void evaluate_jacobian(Problem& p, const state_type& x, double t) {
    p.jacobian(x, t, jac_);
    ++stats_.jacobians;
    have_jacobian_ = true;
    since_jacobian_ = 0;
    refresh_next_ = false;
  }

  void factorize(double c) {
    m_ = -c * jac_;
    m_.diagonal().array() += 1.0;
    lu_.compute(m_);
    ++stats_.factorizations;
    have_lu_ = true;
    c_lu_ = c;
    since_lu_ = 0;
    rate_ = 1;  // CVODE: the convergence rate is unknown after a new matrix
  }

  /// Newton's iteration for the correction corr_ (and y_ = pred_ + corr_); true if converged.
  template <class Problem>
  bool newton(Problem& p, double t_new, double c, int& iterations) {
    // CVODE's test: the iteration error, estimated as the correction times the convergence
    // rate, at most a fraction of what the error test allows for the correction (1 / error[k]).
    // CVODE's fraction is 0.1; here 0.03: with 0.1 the iteration error left in the stiff
    // components, amplified by the predictor, failed 14-26 % of the error tests on the stiff
    // lag (5 % with 0.03; 0.01 costs more iterations and Jacobians on Robertson).
    const double tol = 0.03 / k_.error[static_cast<std::size_t>(order_)];
    const double ratio = c / c_lu_;
    const double scale = ratio == 1 ? 1.0 : 2.0 / (1.0 + ratio);
    corr_.setZero();
    y_ = pred_;
    double norm_old = 0;
    for (int it = 0; it < max_newton_iterations; ++it) {
      p.rhs(y_, f_, t_new);
      ++stats_.rhs_evaluations;
      ++stats_.newton_iterations;
      iterations = it + 1;
      if (!f_.allFinite()) return false;
      delta_ = c * f_ - psi_ - corr_;
      delta_ = lu_.solve(delta_);
      if (scale != 1) delta_ *= scale;
      const double norm = rms(delta_);
      if (!std::isfinite(norm)) return false;
      if (it > 0) {
        const double r = norm / norm_old;
        if (r > 2) {  // CVODE's divergence test (rdiv = 2)
          rate_ = std::max(rate_, r);
          return false;
        }
        rate_ = std::max(0.3 * rate_, r);
      }
      y_ += delta_;
      corr_ += delta_;
      if (norm == 0 || norm * std::min(1.0, rate_) <= tol) return true;
      norm_old = norm;
    }
    return false;
  }

  /// After an accepted step (without a failure in it): the order and the step for the next one.
  void choose_order_and_step(double err, double safety) {
    const int k = order_;
    if (equal_steps_ < static_cast<std::size_t>(k + 1)) return;
    const auto ku = static_cast<std::size_t>(k);
    const auto& K = k_;
    weights(d_[0], w_);
    const double inf = std::numeric_limits<double>::infinity();
    const double err_lower = k > 1 ? rms(K.error[ku - 1] * d_[ku]) : inf;
    const double err_higher = k < s_.max_order ? rms(K.error[ku + 1] * d_[ku + 2]) : inf;
    const double f_lower = std::pow(std::max(err_lower, 1e-12), -1.0 / k);
    const double f_same = std::pow(std::max(err, 1e-12), -1.0 / (k + 1));
    const double f_higher = std::pow(std::max(err_higher, 1e-12), -1.0 / (k + 2));
    int order = k;
    double best = f_same;
    if (f_lower > best) {
      best = f_lower;
      order = k - 1;
    }
    if (f_higher > best) {
      best = f_higher;
      order = k + 1;
    }
    const double factor = std::min(10.0, safety * best);
    if (order == k && factor >= 1 && factor < 1.2) return;
    order_ = order;
    rescale(factor);
  }

  /// h <- r h: the differences of orders 0..k interpolated onto the new grid.
  void rescale(double r) {
    const int k = order_;
    using small = Eigen::Matrix<double, highest_order + 1, highest_order + 1>;
    auto table = [k](double rho) {
      small m = small::Zero();
      for (int j = 0; j <= k; ++j) {
        double prod = 1;
        m(0, j) = 1;
        for (int i = 1; i <= k; ++i) {
          prod *= (i - 1 - rho * j) / i;
          m(i, j) = prod;
        }
      }
      return m;
    };
    const small ru = table(r) * table(1.0);
    for (int j = 0; j <= k; ++j) {
      tmp_[static_cast<std::size_t>(j)].setZero();
      for (int i = 0; i <= k; ++i) tmp_[static_cast<std::size_t>(j)] += ru(i, j) * d_[static_cast<std::size_t>(i)];
    }
    for (int j = 1; j <= k; ++j) d_[static_cast<std::size_t>(j)] = tmp_[static_cast<std::size_t>(j)];
    h_ *= r;
    equal_steps_ = 0;
  }

  bdf_settings s_;
  detail::ndf_constants k_;
  state_type atol_;
  std::array<state_type, highest_order + 3> d_{};
  std::array<state_type, highest_order + 1> tmp_{};
  state_type pred_, psi_, w_, y_, f_, corr_, delta_;
  matrix_type jac_, m_;
  Eigen::PartialPivLU<matrix_type> lu_;
  double t_ = 0, t_old_ = 0, h_ = 0, c_lu_ = 1, rate_ = 1, next_first_step_ = 0;
  int order_ = 1;
  std::size_t equal_steps_ = 0, since_jacobian_ = 0, since_lu_ = 0, error_failures_ = 0;
  bool started_ = false, have_jacobian_ = false, have_lu_ = false, refresh_next_ = false;
  bdf_statistics stats_{};
};

}  // namespace easy
