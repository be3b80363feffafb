#pragma once
/// Frequency response of a linear model (easy/analysis/linearize.hpp) from one input to one
/// output: H(jω) = C·(jωI − A)⁻¹·B + D, with magnitude in dB, phase in degrees (unwrapped),
/// over a frequency grid; and Bode plots as PNG (two panels, log frequency axis), like the
/// seed's Figures 3(b)-6(b).
///
///   auto lin = easy::linearize(sys, {.inputs = {"fin"}, .outputs = {"servo.fo"}});
///   auto fr = easy::frequency_response(lin, "fin", "servo.fo", easy::log_frequencies(1e-2, 1e3,
///   400)); fr.magnitude_db[k], fr.phase_deg[k], fr.omega[k]; easy::plot_bode_png({fr}, {.path =
///   "servo_bode.png", .title = "Elevator servo"});
///
/// Method (Laub, "Efficient multivariable frequency response computations", IEEE TAC 26(2),
/// 1981): A is reduced once to upper Hessenberg form H = QᵀAQ by Householder reflections, and
/// each frequency solves (jωI − H)·x = QᵀB by Gaussian elimination with partial pivoting in
/// O(n²), instead of O(n³) for a general solve.
///
/// Phase: arg H in (−180°, 180°] at the first frequency, then continued so that consecutive
/// points differ by less than 180° (unwrapped). A grid too coarse to follow a fast phase change
/// (a lightly damped resonance) can unwrap to the wrong branch; use a finer grid there. A
/// transmission zero exactly on the grid gives −inf dB.

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "easy/analysis/linearize.hpp"
#include "easy/analysis/plot.hpp"
#include "easy/analysis/time_history.hpp"
#include "easy/core/errors.hpp"

namespace easy {

/// One frequency response, input to output.
struct frequency_data {
  std::string input, output;
  std::string input_unit, output_unit;
  std::vector<double> omega;                ///< rad/s
  std::vector<std::complex<double>> value;  ///< H(jω) [output unit / input unit]
  std::vector<double> magnitude_db;         ///< 20·log10|H|
  std::vector<double> phase_deg;            ///< arg H, unwrapped, deg
};

/// n frequencies spaced evenly in log(ω) from w0 to w1 inclusive, rad/s.
inline std::vector<double> log_frequencies(double w0, double w1, std::size_t n) {
  if (!(w0 > 0) || !(w1 > w0) || n < 2)
    throw simulation_error("easy::log_frequencies: need 0 < w0 < w1 and n >= 2 (w0 = " +
                           detail::format_number(w0) + ", w1 = " + detail::format_number(w1) + ")");
  std::vector<double> w(n);
  const double a = std::log10(w0), b = std::log10(w1);
  for (std::size_t k = 0; k < n; ++k)
    w[k] = std::pow(10.0, a + (b - a) * static_cast<double>(k) / static_cast<double>(n - 1));
  w.front() = w0;
  w.back() = w1;
  return w;
}

namespace detail {

// The functions below that run Eigen's dense solvers are templates with an unused parameter
// (`template <int = 0>`): a plain inline function would make every file that includes this
// header compile those solvers, called or not (see modal.hpp).
/// Reduces A to upper Hessenberg form H = QᵀAQ in place, and applies the same orthogonal
/// similarity to B (QᵀB) and C (CQ). Householder reflections, Golub & Van Loan §7.4.3.
template <int = 0>
void hessenberg_reduce(Eigen::MatrixXd& A, Eigen::MatrixXd& B, Eigen::MatrixXd& C) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index k = 0; k + 2 < n; ++k) {
    const Eigen::Index len = n - k - 1;
    Eigen::VectorXd v = A.col(k).tail(len);
    const double norm = v.norm();
    if (norm == 0) continue;
    const double alpha = v[0] > 0 ? -norm : norm;
    v[0] -= alpha;
    const double vn = v.norm();
    if (vn == 0) continue;
    v /= vn;  // P = I − 2·v·vᵀ
    A.bottomRows(len) -= 2.0 * v * (v.transpose() * A.bottomRows(len));
    A.rightCols(len) -= 2.0 * (A.rightCols(len) * v) * v.transpose();
    B.bottomRows(len) -= 2.0 * v * (v.transpose() * B.bottomRows(len));
    C.rightCols(len) -= 2.0 * (C.rightCols(len) * v) * v.transpose();
    A.col(k).tail(len - 1).setZero();
    A(k + 1, k) = alpha;
  }
}

/// Solves (s·I − H)·x = b for upper Hessenberg H: elimination of the subdiagonal with partial
/// pivoting between adjacent rows, then back substitution. M is workspace (n × n).
template <int = 0>
void hessenberg_solve(const Eigen::MatrixXd& H, std::complex<double> s,
                      const Eigen::VectorXd& b, Eigen::MatrixXcd& M, Eigen::VectorXcd& x) {
  const Eigen::Index n = H.rows();
  M = -H.cast<std::complex<double>>();
  M.diagonal().array() += s;
  x = b.cast<std::complex<double>>();
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (std::abs(M(k + 1, k)) > std::abs(M(k, k))) {
      M.row(k).tail(n - k).swap(M.row(k + 1).tail(n - k));
      std::swap(x[k], x[k + 1]);
    }
    if (M(k + 1, k) == 0.0) continue;
    const std::complex<double> l = M(k + 1, k) / M(k, k);
    M.row(k + 1).tail(n - k) -= l * M.row(k).tail(n - k);
    x[k + 1] -= l * x[k];
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    std::complex<double> acc = x[i];
    for (Eigen::Index j = i + 1; j < n; ++j) acc -= M(i, j) * x[j];
    x[i] = acc / M(i, i);
  }
}

/// Unwraps a phase sequence in degrees so that consecutive values differ by at most 180°.
inline void unwrap_degrees(std::vector<double>& p) {
  for (std::size_t k = 1; k < p.size(); ++k) {
    const double d = p[k] - p[k - 1];
    p[k] -= 360.0 * std::round(d / 360.0);
  }
}

}  // namespace detail

/// The frequency response of `m` from `input` to `output` at the frequencies `omega` (rad/s).
template <int = 0>
frequency_data frequency_response(const linear_model& m, std::string_view input,
                                  std::string_view output,
                                  const std::vector<double>& omega) {
  const auto i = static_cast<Eigen::Index>(m.input_index(input));
  const auto o = static_cast<Eigen::Index>(m.output_index(output));
  for (double w : omega)
    if (!std::isfinite(w) || w < 0)
      throw simulation_error("easy::frequency_response: frequencies must be finite and >= 0 (got " +
                             detail::format_number(w) + " rad/s)");
  frequency_data fr;
  fr.input = m.input_names[static_cast<std::size_t>(i)];
  fr.output = m.output_names[static_cast<std::size_t>(o)];
  fr.input_unit = m.input_units[static_cast<std::size_t>(i)];
  fr.output_unit = m.output_units[static_cast<std::size_t>(o)];
  fr.omega = omega;

  Eigen::MatrixXd H = m.A, B = m.B.col(i), C = m.C.row(o);
  detail::hessenberg_reduce(H, B, C);
  const double d = m.D(o, i);
  Eigen::MatrixXcd M;
  Eigen::VectorXcd x;
  const Eigen::VectorXd b = B.col(0);
  for (double w : omega) {
    std::complex<double> h = d;
    if (H.rows() > 0) {
      detail::hessenberg_solve(H, {0.0, w}, b, M, x);
      h += (C.row(0).cast<std::complex<double>>() * x)(0);
    }
    fr.value.push_back(h);
    fr.magnitude_db.push_back(20.0 * std::log10(std::abs(h)));
    fr.phase_deg.push_back(std::arg(h) * 180.0 / 3.14159265358979323846);
  }
  detail::unwrap_degrees(fr.phase_deg);
  return fr;
}

/// The responses as a table: column 0 (the "time" column) is ω in rad/s; per response the
/// columns "<output>/<input> magnitude" [dB] and "<output>/<input> phase" [deg].
inline time_history bode_table(const std::vector<frequency_data>& responses) {
  if (responses.empty()) throw simulation_error("easy::bode_table: no responses");
  std::vector<std::string> names, units;
  for (const auto& r : responses) {
    if (r.omega != responses.front().omega)
      throw simulation_error("easy::bode_table: the responses use different frequency grids");
    names.push_back(r.output + "/" + r.input + " magnitude");
    units.push_back("dB");
    names.push_back(r.output + "/" + r.input + " phase");
    units.push_back("deg");
  }
  time_history h(names, units);
  std::vector<double> row(names.size());
  for (std::size_t k = 0; k < responses.front().omega.size(); ++k) {
    for (std::size_t r = 0; r < responses.size(); ++r) {
      row[2 * r] = responses[r].magnitude_db[k];
      row[2 * r + 1] = responses[r].phase_deg[k];
    }
    h.append(responses.front().omega[k], row);
  }
  return h;
}

/// A Bode plot: magnitude (dB) above phase (deg), against ω on a log axis. Uses `o.path`,
/// `o.title`, `o.width`, `o.height` and `o.gnuplot`; the panels are made here.
inline void plot_bode_png(const std::vector<frequency_data>& responses, plot_options o) {
  const time_history h = bode_table(responses);
  plot_panel mag{{}, "magnitude [dB]", true, false}, phase{{}, "phase [deg]", true, false};
  for (std::size_t r = 0; r < responses.size(); ++r) {
    mag.series.push_back(h.names()[2 * r]);
    phase.series.push_back(h.names()[2 * r + 1]);
  }
  o.panels = {mag, phase};
  o.xlabel = "omega [rad/s]";
  plot_png(h, o);
}

}  // namespace easy
