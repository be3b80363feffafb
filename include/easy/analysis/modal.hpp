#pragma once
/// Modal analysis of a linear model (easy/analysis/linearize.hpp): the eigenvalues of A with,
/// for each mode, natural frequency, damping ratio, time constant, period, and the states that
/// take part in it most, by name.
///
///   auto modes = easy::modal_analysis(lin);
///   for (const auto& m : modes) m.natural_frequency, m.damping_ratio, m.participation[0].state;
///   std::cout << easy::modal_report(modes);
///
/// For an eigenvalue λ = σ + jω_d:
///   natural frequency  ω_n = |λ|                      rad/s
///   damping ratio      ζ = −σ / |λ|                   (1 for a stable real root, −1 for an
///                                                      unstable one, 0 for λ = 0)
///   time constant      τ = 1 / |σ|                    s (∞ for σ = 0); the time to decay by
///                                                      1/e if stable, to grow by e if not
///   damped frequency   ω_d = |Im λ|, period 2π/ω_d
/// A complex pair is one mode (listed once, with Im λ > 0). Modes are sorted by natural
/// frequency.
///
/// Participation: the participation factor of state k in mode i is p_ki = |v_ki·w_ik|, v the
/// right eigenvector and w the left one (row i of V⁻¹), normalized so that a mode's factors sum
/// to 1 (Pérez-Arriaga, Verghese & Schweppe, IEEE PAS-101(9), 1982). Unlike eigenvector
/// components, the factors do not depend on the states' units. The left eigenvectors come from
/// the eigenvectors of Aᵀ. For a repeated eigenvalue (whose eigenvectors are not unique) or a
/// defective A, the normalized magnitudes |v_ki| are used instead and
/// `participation_from_eigenvectors` is set.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "easy/analysis/linearize.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

struct participation_entry {
  std::string state;
  double factor = 0;  ///< normalized participation, 0..1
};

struct mode {
  std::complex<double> eigenvalue;
  double natural_frequency = 0;  ///< rad/s
  double damping_ratio = 0;
  double time_constant = 0;     ///< s (infinity for a root on the imaginary axis)
  double damped_frequency = 0;  ///< rad/s
  double period = 0;            ///< s (infinity for a real root)
  bool oscillatory = false;     ///< a complex pair
  bool stable = false;          ///< Re λ < 0 (Re λ = 0 is neither: neutrally stable)
  bool neutral = false;         ///< |Re λ| at rounding level (1e-12 of the largest |λ|, at least 1e-12)
  Eigen::VectorXcd shape;       ///< the right eigenvector (unit 2-norm)
  std::vector<participation_entry> participation;  ///< all states, largest first
  bool participation_from_eigenvectors = false;
};

// The functions below that run Eigen's dense solvers are templates with an unused parameter
// (`template <int = 0>`): a plain inline function would make every file that includes this
// header compile those solvers, called or not (modal.hpp alone: 13.9 s -> 3.2 s to compile on
// its own with g++ 12, 2026-12-17).
/// The modes of `m`; see the top of this header.
template <int = 0>
std::vector<mode> modal_analysis(const linear_model& m) {
  const Eigen::Index n = m.A.rows();
  std::vector<mode> out;
  if (n == 0) return out;
  if (!m.A.allFinite())
    throw simulation_error("easy::modal_analysis: the A matrix has non-finite entries");
  Eigen::EigenSolver<Eigen::MatrixXd> es(m.A, true);
  if (es.info() != Eigen::Success)
    throw simulation_error("easy::modal_analysis: the eigenvalue iteration did not converge");
  const Eigen::VectorXcd lambda = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  // Left eigenvectors: w is a left eigenvector of A for λ exactly when conj(w) is a right
  // eigenvector of Aᵀ for λ (A is real), so a second real eigensolver (the same code, no
  // complex LU) gives them; each is matched to its eigenvalue and scaled so that w·v = 1.
  Eigen::EigenSolver<Eigen::MatrixXd> est(m.A.transpose(), true);
  const bool have_left = est.info() == Eigen::Success;
  const Eigen::VectorXcd mu = have_left ? Eigen::VectorXcd(est.eigenvalues()) : Eigen::VectorXcd();
  const double spread = std::max(1.0, lambda.cwiseAbs().maxCoeff());
  auto left_for = [&](Eigen::Index i, Eigen::VectorXcd& u) {
    // The unique eigenvalue of Aᵀ that matches λ_i; none (repeated or unmatched roots): false.
    Eigen::Index best = -1;
    int close = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (std::abs(mu[j] - lambda[i]) <= 1e-8 * spread) {
        ++close;
        best = j;
      }
    }
    if (close != 1) return false;
    u = est.eigenvectors().col(best);  // Aᵀ·u = λ·u, so uᵀ·A = λ·uᵀ
    const std::complex<double> uv = u.transpose() * V.col(i);
    if (std::abs(uv) <= 1e-10 * u.norm() * V.col(i).norm()) return false;  // near-defective
    u /= uv;                                                               // uᵀ·v = 1
    return true;
  };

  double largest = 0;
  for (Eigen::Index i = 0; i < n; ++i) largest = std::max(largest, std::abs(lambda[i]));
  const double neutral_tol = 1e-12 * std::max(1.0, largest);

  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> l = lambda[i];
    // Skip the lower member of a complex pair (EigenSolver returns conjugates together).
    if (l.imag() < 0) continue;
    mode md;
    md.eigenvalue = l;
    const double sigma = l.real(), wd = std::abs(l.imag()), wn = std::abs(l);
    md.natural_frequency = wn;
    md.damping_ratio = wn > 0 ? -sigma / wn : 0.0;
    md.time_constant = sigma != 0 ? 1.0 / std::abs(sigma) : std::numeric_limits<double>::infinity();
    md.damped_frequency = wd;
    md.oscillatory = wd > 0;
    md.period = wd > 0 ? 2 * pi / wd : std::numeric_limits<double>::infinity();
    // A real part at rounding level (a heading or altitude integrator computed as 1e-15) is a
    // neutral root, not a stable or unstable one.
    md.neutral = std::abs(sigma) <= neutral_tol;
    md.stable = sigma < 0 && !md.neutral;
    md.shape = V.col(i).normalized();
    Eigen::VectorXcd u;
    const bool use_left = have_left && left_for(i, u);
    std::vector<double> p(static_cast<std::size_t>(n));
    double sum = 0;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double f = use_left ? std::abs(V(k, i) * u[k]) : std::abs(V(k, i));
      p[static_cast<std::size_t>(k)] = f;
      sum += f;
    }
    md.participation_from_eigenvectors = !use_left;
    for (Eigen::Index k = 0; k < n; ++k)
      md.participation.push_back({m.state_names[static_cast<std::size_t>(k)],
                                  sum > 0 ? p[static_cast<std::size_t>(k)] / sum : 0.0});
    std::stable_sort(md.participation.begin(), md.participation.end(),
                     [](const auto& a, const auto& b) { return a.factor > b.factor; });
    out.push_back(std::move(md));
  }
  std::stable_sort(out.begin(), out.end(), [](const mode& a, const mode& b) {
    return a.natural_frequency < b.natural_frequency;
  });
  return out;
}

/// A table of the modes with their `top` largest participations.
inline std::string modal_report(const std::vector<mode>& modes, std::size_t top = 3) {
  std::string s =
      "  eigenvalue                     wn [rad/s]   zeta       tau [s]      period [s]   "
      "largest participations\n";
  char buf[160];
  for (const auto& md : modes) {
    if (md.oscillatory)
      std::snprintf(buf, sizeof buf, "%.5g +/- %.5gj", md.eigenvalue.real(), md.eigenvalue.imag());
    else
      std::snprintf(buf, sizeof buf, "%.5g", md.eigenvalue.real());
    std::string ev = std::string("  ") + buf;
    ev.resize(std::max<std::size_t>(ev.size() + 1, 33), ' ');
    s += ev;
    std::snprintf(buf, sizeof buf, "%-12.5g %-10.4g %-12.5g %-12.5g ", md.natural_frequency,
                  md.damping_ratio, md.time_constant, md.period);
    s += buf;
    for (std::size_t k = 0; k < std::min(top, md.participation.size()); ++k) {
      std::snprintf(buf, sizeof buf, "%s%s %.2f", k > 0 ? ", " : "",
                    md.participation[k].state.c_str(), md.participation[k].factor);
      s += buf;
    }
    s += md.stable ? "\n" : (md.neutral ? "   (neutral)\n" : "   (unstable)\n");
  }
  return s;
}

}  // namespace easy
