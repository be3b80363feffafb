#pragma once
/// EASY TERRA, terrain profile (seed Vol. II §3.7.9: "simulate a rough terrain with random
/// profile or a sinusoidal and (1-cosine) bump profiles. For random profiles the vertical
/// elevation is stored in tabular form as a function of position").
///
/// `easy::terrain_profile<T>` is the function object (other components, e.g. a trunk touching
/// the ground at many points, hold one and call `at(x)`); `easy::terrain<T>` is the component
/// that exposes it at one position. Elevation z(x) [ft] (up positive) and slope dz/dx [ft/ft]
/// along the runway x [ft], by `kind`:
///   flat       z = base
///   sinusoid   z = base + A·sin(2π(x − x0)/λ) on x0 ≤ x ≤ x0 + N·λ (N = count; 0: no end),
///              base elsewhere (continuous; the slope jumps at the ends)
///   bumps      N (1 − cos) bumps of height A and length λ, the k-th starting at x0 + k·s
///              (s = spacing ≥ λ; 0 means s = λ, back to back; N = count, 0: no end):
///              z = base + (A/2)·(1 − cos(2π(x − x_k)/λ)) on the bump, base between bumps
///   table      z(x) through the points (x_table, z_table), linear, end values held outside
///   random     a reproducible random profile from `seed`, periodic with period L (`length`):
///              z = base + Σ_k A_k·cos(Ω_k (x − x0) + φ_k), Ω_k = 2πk/L for the harmonics k with
///              λ_min ≤ 2π/Ω_k ≤ λ_max, phases φ_k uniform on [0, 2π) (counter-based stream,
///              easy/components/blocks/detail/random_stream.hpp), amplitudes from the one-sided
///              displacement spectrum Φ(Ω) = c·Ω^(−w) (w = `waviness`; w = 2 is the usual
///              road/runway roughness law, e.g. ISO 8608), A_k = sqrt(2Φ(Ω_k)·ΔΩ), ΔΩ = 2π/L,
///              with c set so that the mean square Σ A_k²/2 is `roughness`² exactly.
///              Stored as a table every L/M ≤ λ_min/8 (M samples per period, exact there) and
///              interpolated linearly, as the seed stores it; the slope is the table's.
///
/// ports   in: x [ft]    out: elev [ft], slope [ft/ft]
/// params  kind [code 0-4], base [ft], amplitude A [ft], wavelength λ [ft] (> 0), start x0 [ft],
///         count N [-] (≥ 0), spacing s [ft] (0 or ≥ λ), x_table, z_table [ft] (table),
///         seed [-], roughness [ft] (≥ 0), waviness w [-], lambda_min, lambda_max, length [ft]
///         (random: 0 < λ_min < λ_max ≤ L, L/λ_min ≤ 1e5)

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "easy/components/blocks/detail/random_stream.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

/// TERRA profile shapes.
enum class terrain_kind : int { flat = 0, sinusoid = 1, bumps = 2, table = 3, random = 4 };

/// TERRA parameters (the terrain component's `params`).
template <class T = double>
struct terrain_params {
  terrain_kind kind = terrain_kind::flat;  ///< shape
  T base = 0;                    ///< elevation of the flat ground [ft]
  T amplitude = 0.5;             ///< A: sinusoid amplitude or bump height [ft]
  T wavelength = 100;            ///< λ: sinusoid period or bump length [ft], > 0
  T start = 0;                   ///< x0: where the sinusoid, bumps or random profile start [ft]
  int count = 1;                 ///< N: cycles or bumps, ≥ 0 (0: no end)
  T spacing = 0;                 ///< s: bump pitch [ft], 0 (= λ) or ≥ λ
  std::vector<double> x_table{}; ///< table: positions [ft], strictly increasing
  std::vector<double> z_table{}; ///< table: elevations [ft]
  std::uint64_t seed = 1;        ///< random: stream
  double roughness = 0.05;       ///< random: rms elevation [ft], ≥ 0
  double waviness = 2;           ///< random: w in Φ ∝ Ω^(−w) [-]
  double lambda_min = 1;         ///< random: shortest wavelength [ft]
  double lambda_max = 200;       ///< random: longest wavelength [ft]
  double length = 2000;          ///< random: period L of the profile [ft]
};

/// Elevation [ft] and slope [ft/ft] at one position.
template <class T>
struct terrain_point {
  T elevation;
  T slope;
};

/// The TERRA function object: z(x) and dz/dx for one set of parameters.
template <class T = double>
class terrain_profile {
 public:
  static constexpr component_info info{"terrain", "TERRA", "easy"};

  explicit terrain_profile(const terrain_params<T>& p = {}) : p_(p) {
    const int k = static_cast<int>(p.kind);
    require(info, k >= 0 && k <= 4, "kind", k,
            "the terrain kind must be 0 (flat), 1 (sinusoid), 2 (bumps), 3 (table) or 4 (random)");
    require_finite(info, "base", p.base);
    require_finite(info, "amplitude", p.amplitude);
    require_finite(info, "wavelength", p.wavelength);
    require(info, value_of(p.wavelength) > 0, "wavelength", p.wavelength,
            "the wavelength (sinusoid period, bump length) must be positive");
    require_finite(info, "start", p.start);
    require(info, p.count >= 0, "count", p.count,
            "the number of cycles or bumps must not be negative (0: no end)");
    require_finite(info, "spacing", p.spacing);
    require(info, value_of(p.spacing) == 0 || value_of(p.spacing) >= value_of(p.wavelength),
            "spacing", p.spacing,
            "the bump spacing must be 0 (back to back) or at least the bump length");
    if (p.kind == terrain_kind::table) check_table();
    if (p.kind == terrain_kind::random) build_random();
  }
  [[nodiscard]] const terrain_params<T>& parameters() const { return p_; }

  /// Elevation and slope at position x [ft].
  [[nodiscard]] terrain_point<T> at(const T& x) const {
    using std::cos;
    using std::sin;
    const double two_pi = 2.0 * pi;
    switch (p_.kind) {
      case terrain_kind::flat: break;
      case terrain_kind::sinusoid: {
        const T rel = x - p_.start;
        const double r = value_of(rel);
        const double end = static_cast<double>(p_.count) * value_of(p_.wavelength);
        if (r < 0 || (p_.count > 0 && r > end)) break;
        const T k = two_pi / p_.wavelength;
        return {p_.base + p_.amplitude * sin(k * rel), p_.amplitude * k * cos(k * rel)};
      }
      case terrain_kind::bumps: {
        const double r = value_of(x - p_.start);
        if (r < 0) break;
        const T pitch = value_of(p_.spacing) > 0 ? p_.spacing : p_.wavelength;
        const double i = std::floor(r / value_of(pitch));
        if (p_.count > 0 && i >= static_cast<double>(p_.count)) break;
        const T local = x - p_.start - i * pitch;
        if (value_of(local) > value_of(p_.wavelength)) break;
        const T k = two_pi / p_.wavelength;
        return {p_.base + 0.5 * p_.amplitude * (1.0 - cos(k * local)),
                0.5 * p_.amplitude * k * sin(k * local)};
      }
      case terrain_kind::table: {
        const auto& xs = p_.x_table;
        const auto& zs = p_.z_table;
        const double v = value_of(x);
        if (v <= xs.front()) return {p_.base + zs.front(), T(0)};
        if (v >= xs.back()) return {p_.base + zs.back(), T(0)};
        std::size_t i = 0;
        while (v >= xs[i + 1]) ++i;
        const double s = (zs[i + 1] - zs[i]) / (xs[i + 1] - xs[i]);
        return {p_.base + zs[i] + (x - xs[i]) * s, T(s)};
      }
      case terrain_kind::random: {
        const auto m = grid_.size();
        const T u = (x - p_.start) / step_;
        const double uf = std::floor(value_of(u));
        const double wraps = std::floor(uf / static_cast<double>(m));
        const auto j = static_cast<std::size_t>(uf - wraps * static_cast<double>(m));
        const std::size_t j1 = j + 1 == m ? 0 : j + 1;
        const T frac = u - uf;
        const double s = (grid_[j1] - grid_[j]) / step_;
        return {p_.base + grid_[j] + frac * (grid_[j1] - grid_[j]), T(s)};
      }
    }
    return {p_.base, T(0)};
  }

  /// Random profile: the samples of one period (elevations above base, every L/M) [ft].
  [[nodiscard]] const std::vector<double>& random_samples() const { return grid_; }
  /// Random profile: the harmonic numbers k (Ω_k = 2πk/L) and amplitudes A_k [ft].
  [[nodiscard]] std::size_t first_harmonic() const { return k_first_; }
  [[nodiscard]] const std::vector<double>& harmonic_amplitudes() const { return amp_; }

 private:
  void check_table() const {
    const auto& xs = p_.x_table;
    require(info, xs.size() >= 2, "x_table", xs.size(),
            "a table terrain needs at least two points");
    require(info, p_.z_table.size() == xs.size(), "z_table", p_.z_table.size(),
            "z_table must have one elevation per x_table point");
    for (std::size_t i = 0; i < xs.size(); ++i) {
      require(info, std::isfinite(xs[i]) && (i == 0 || xs[i] > xs[i - 1]), "x_table", xs[i],
              "the table positions must be finite and strictly increasing");
      require(info, std::isfinite(p_.z_table[i]), "z_table", p_.z_table[i],
              "the table elevations must be finite");
    }
  }

  void build_random() {
    const auto& p = p_;
    require(info, std::isfinite(p.roughness) && p.roughness >= 0, "roughness", p.roughness,
            "the rms elevation must be a non-negative number of feet");
    require(info, std::isfinite(p.waviness), "waviness", p.waviness, "must be a finite number");
    require(info, std::isfinite(p.lambda_min) && p.lambda_min > 0, "lambda_min", p.lambda_min,
            "the shortest wavelength must be positive");
    require(info, std::isfinite(p.lambda_max) && p.lambda_max > p.lambda_min, "lambda_max",
            p.lambda_max, "the longest wavelength must exceed the shortest");
    require(info, std::isfinite(p.length) && p.length >= p.lambda_max, "length", p.length,
            "the period of the random profile must be at least the longest wavelength");
    require(info, p.length / p.lambda_min <= 1e5, "length", p.length,
            "the random profile may hold at most 1e5 shortest wavelengths per period");
    const auto k1 = static_cast<std::size_t>(std::ceil(p.length / p.lambda_max - 1e-9));
    const auto k2 = static_cast<std::size_t>(std::floor(p.length / p.lambda_min + 1e-9));
    require(info, k1 >= 1 && k2 >= k1, "lambda_min", p.lambda_min,
            "the wavelength band must hold at least one harmonic of the period");
    const auto m = static_cast<std::size_t>(std::ceil(8.0 * p.length / p.lambda_min));
    step_ = p.length / static_cast<double>(m);
    k_first_ = k1;
    // A_k ∝ Ω_k^(−w/2), scaled so that Σ A_k²/2 = roughness².
    amp_.resize(k2 - k1 + 1);
    double sum = 0;
    for (std::size_t k = k1; k <= k2; ++k) {
      const double a = std::pow(static_cast<double>(k), -0.5 * p.waviness);
      amp_[k - k1] = a;
      sum += 0.5 * a * a;
    }
    const double scale = sum > 0 ? p.roughness / std::sqrt(sum) : 0.0;
    for (double& a : amp_) a *= scale;
    // Samples z_j = Σ A_k cos(2πkj/M + φ_k), each harmonic advanced by a rotation.
    const detail::random_stream phases(p.seed);
    grid_.assign(m, 0.0);
    for (std::size_t k = k1; k <= k2; ++k) {
      const double phi = 2.0 * pi * phases.uniform(k);
      const double th = 2.0 * pi * static_cast<double>(k) / static_cast<double>(m);
      const double ct = std::cos(th), st = std::sin(th);
      double c = std::cos(phi), s = std::sin(phi);
      const double a = amp_[k - k1];
      for (std::size_t j = 0; j < m; ++j) {
        grid_[j] += a * c;
        const double cn = c * ct - s * st;
        s = s * ct + c * st;
        c = cn;
        if ((j & 1023U) == 1023U) {  // keep the rotation on the unit circle
          const double r = 1.0 / std::hypot(c, s);
          c *= r;
          s *= r;
        }
      }
    }
  }

  terrain_params<T> p_;
  std::vector<double> grid_;  // random: one period of samples [ft]
  std::vector<double> amp_;   // random: A_k for k = k_first_ ...
  std::size_t k_first_ = 0;
  double step_ = 1;           // random: sample spacing [ft]
};

template <class T = double>
class terrain {
 public:
  static constexpr component_info info{"terrain", "TERRA", "easy"};

  static constexpr input<"x", "ft"> x{};
  static constexpr output<"elev", "ft"> elev{};
  static constexpr output<"slope", "ft/ft"> slope{};
  static constexpr port_list ports{x, elev, slope};

  using params = terrain_params<T>;
  static constexpr parameter_table<15> parameter_info{{{"kind", "code"},
                                                       {"base", "ft"},
                                                       {"amplitude", "ft"},
                                                       {"wavelength", "ft"},
                                                       {"start", "ft"},
                                                       {"count", "-"},
                                                       {"spacing", "ft"},
                                                       {"x_table", "table"},
                                                       {"z_table", "table"},
                                                       {"seed", "-"},
                                                       {"roughness", "ft"},
                                                       {"waviness", "-"},
                                                       {"lambda_min", "ft"},
                                                       {"lambda_max", "ft"},
                                                       {"length", "ft"}}};

  explicit terrain(const params& p = {}) : profile_(p) {}
  [[nodiscard]] const params& parameters() const { return profile_.parameters(); }
  [[nodiscard]] const terrain_profile<T>& profile() const { return profile_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto pt = profile_.at(c[x]);
    c[elev] = pt.elevation;
    c[slope] = pt.slope;
  }

 private:
  terrain_profile<T> profile_;
};

}  // namespace easy
