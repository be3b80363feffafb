#pragma once
/// Step and impulse responses of a linear model (easy/analysis/linearize.hpp), computed exactly
/// on a uniform time grid (no integration error):
///
///   auto step = easy::step_response(lin, "fin", {.t1 = 3, .dt = 0.01});
///   step.value_at(1.0, "servo.fo");            // Δy at t = 1 s for a unit step at t = 0
///   easy::plot_png(step, {.path = "step.png", .series = {"servo.fo"}});
///
/// Method: with Φ = e^(A·h) and Γ = ∫₀ʰ e^(A·τ) dτ · B, both read from the exponential of the
/// augmented matrix [[A, B], [0, 0]]·h (Van Loan, IEEE TAC 23(3), 1978), the state after each
/// step of a constant input is exactly x(k+1) = Φ·x(k) + Γ·a. The exponential is Padé (6,6)
/// with scaling and squaring (Golub & Van Loan, Matrix Computations, Algorithm 11.3.1), which
/// bounds the relative error of e^(M) by about 4e-16 after scaling ‖M‖∞ to 1/2 or less.
///
/// Responses are deviations Δy from the operating point, starting from Δx = 0, with the input
/// applied at t = 0: the step response at t = 0 is D·a; the impulse response is C·e^(A·t)·B·a
/// (the Dirac part D·a·δ(t) of a direct feedthrough is not represented). With `absolute`, the
/// operating-point outputs y0 are added.

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "easy/analysis/linearize.hpp"
#include "easy/analysis/time_history.hpp"
#include "easy/core/errors.hpp"

namespace easy {

struct linear_response_options {
  double t1 = 10;                      ///< end time, s
  double dt = 0;                       ///< grid step, s; 0: t1 / 500
  double amplitude = 1;                ///< step height or impulse area [input unit]
  std::vector<std::string> outputs{};  ///< outputs to record; empty: all
  bool absolute = false;               ///< add the operating-point outputs y0
};

namespace detail {

// The functions below that run Eigen's dense solvers are templates with an unused parameter
// (`template <int = 0>`): a plain inline function would make every file that includes this
// header compile those solvers, called or not (see modal.hpp).
/// e^M by Padé (6,6) approximation with scaling and squaring (Golub & Van Loan Alg. 11.3.1).
template <int = 0>
Eigen::MatrixXd expm(const Eigen::MatrixXd& M) {
  const Eigen::Index n = M.rows();
  if (n == 0) return M;
  const double norm = M.cwiseAbs().rowwise().sum().maxCoeff();  // ‖M‖∞
  int s = 0;
  if (norm > 0.5) s = std::max(0, static_cast<int>(std::ceil(std::log2(norm / 0.5))));
  const Eigen::MatrixXd A = M / std::ldexp(1.0, s);
  constexpr int q = 6;
  Eigen::MatrixXd X = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n), D = Eigen::MatrixXd::Identity(n, n);
  double c = 1;
  for (int k = 1; k <= q; ++k) {
    c = c * (q - k + 1) / ((2.0 * q - k + 1) * k);
    X = A * X;
    N += c * X;
    D += (k % 2 == 0 ? c : -c) * X;
  }
  Eigen::MatrixXd F = D.partialPivLu().solve(N);
  for (int k = 0; k < s; ++k) F = F * F;
  return F;
}

enum class response_kind { step, impulse };

template <int = 0>
time_history linear_response(const linear_model& m, std::string_view input,
                             const linear_response_options& o, response_kind kind) {
  const auto i = static_cast<Eigen::Index>(m.input_index(input));
  if (!(o.t1 > 0) || !std::isfinite(o.t1))
    throw simulation_error("easy::step_response: the end time t1 must be positive");
  const double dt = o.dt > 0 ? o.dt : o.t1 / 500;
  const auto steps = static_cast<std::size_t>(std::ceil(o.t1 / dt * (1 - 1e-12)));
  std::vector<std::size_t> rows;
  if (o.outputs.empty()) {
    for (std::size_t r = 0; r < m.n_outputs(); ++r) rows.push_back(r);
  } else {
    for (const auto& name : o.outputs) rows.push_back(m.output_index(name));
  }
  std::vector<std::string> names, units;
  for (std::size_t r : rows) {
    names.push_back(m.output_names[r]);
    units.push_back(m.output_units[r]);
  }
  time_history h(names, units);
  h.reserve(steps + 1);

  const Eigen::Index n = m.A.rows();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + 1, n + 1);
  aug.topLeftCorner(n, n) = m.A;
  aug.topRightCorner(n, 1) = m.B.col(i);
  const Eigen::MatrixXd E = expm(aug * dt);
  const Eigen::MatrixXd Phi = E.topLeftCorner(n, n);
  const Eigen::VectorXd Gamma = E.topRightCorner(n, 1) * o.amplitude;

  Eigen::VectorXd x = kind == response_kind::step ? Eigen::VectorXd::Zero(n)
                                                  : Eigen::VectorXd(m.B.col(i) * o.amplitude);
  const double feed = kind == response_kind::step ? o.amplitude : 0.0;
  std::vector<double> row(rows.size());
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = k == steps ? o.t1 : static_cast<double>(k) * dt;
    for (std::size_t c = 0; c < rows.size(); ++c) {
      const auto r = static_cast<Eigen::Index>(rows[c]);
      double y = m.C.row(r).dot(x) + m.D(r, i) * feed;
      if (o.absolute) y += m.y0[r];
      row[c] = y;
    }
    h.append(t, row);
    if (k == steps) break;
    if (k + 1 == steps && t + dt != o.t1) {
      // The last step is shorter (t1 is not a multiple of dt).
      aug.setZero();
      aug.topLeftCorner(n, n) = m.A;
      aug.topRightCorner(n, 1) = m.B.col(i);
      const Eigen::MatrixXd El = expm(aug * (o.t1 - t));
      const Eigen::VectorXd g = El.topRightCorner(n, 1) * o.amplitude;
      x = El.topLeftCorner(n, n) * x + (kind == response_kind::step ? g : Eigen::VectorXd::Zero(n));
    } else {
      x = Phi * x + (kind == response_kind::step ? Gamma : Eigen::VectorXd::Zero(n));
    }
  }
  return h;
}

}  // namespace detail

/// The response Δy(t) to a step of `o.amplitude` in `input` at t = 0.
template <int = 0>
time_history step_response(const linear_model& m, std::string_view input,
                           const linear_response_options& o = {}) {
  return detail::linear_response(m, input, o, detail::response_kind::step);
}

/// The response Δy(t) to an impulse of area `o.amplitude` in `input` at t = 0.
template <int = 0>
time_history impulse_response(const linear_model& m, std::string_view input,
                              const linear_response_options& o = {}) {
  return detail::linear_response(m, input, o, detail::response_kind::impulse);
}

}  // namespace easy
