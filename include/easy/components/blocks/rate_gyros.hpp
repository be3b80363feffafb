#pragma once
/// EASY RG, dynamics and saturation of three rate gyros, roll, pitch and yaw (seed Vol. II
/// §3.4.7: "The same 2nd order dynamics and saturation limit is applied to each rate gyro.
/// Saturation is applied by increasing feedback signal around integrators by a factor of
/// 100."). Each gyro is the second-order lag
///
///   G / Ω = ωn² / (s² + 2ζωn·s + ωn²)        (Ω the body rate, G the indicated rate)
///
/// realised with two integrators, G and its rate Ġ:
///
///   dG/dt = Ġ
///   dĠ/dt = ωn²·(Ω − G − (F − 1)·E) − 2ζωn·Ġ,   E = G − clamp(G, −L, L)
///
/// Inside the limit (|G| ≤ L, E = 0) this is the linear gyro. Beyond it the position feedback
/// around the integrators acts F times as strongly on the excess E (F = 100, the seed's
/// factor): the static characteristic becomes G = L + (Ω − L)/F for Ω > L (and symmetrically
/// below −L), a limit with a residual slope of 1/F that is continuous at the limit (no jump
/// for the integrator or the steady-state solver). In saturation the loop is stiffer:
/// natural frequency √F·ωn, damping ratio ζ/√F (a fixed-step rk4 needs ωn·√F·dt below about
/// 2.8 to stay stable there).
/// Assumption (the flowchart, Table 78, is lost): the factor multiplies the feedback of the
/// part of G beyond the limit, not the whole feedback signal (which would make G jump) nor the
/// rate feedback; the three gyros share ωn, ζ, L and F as the seed says. The seed's gyro data
/// are lost: the defaults (ωn = 60 rad/s, ζ = 0.7, L = 100 deg/s) are illustrative only.
///
/// ports   in: p, q, r [deg/s] (body roll, pitch, yaw rates)
///         states: pg, qg, rg [deg/s] (indicated rates), pgd, qgd, rgd [deg/s²] (their rates)
/// params  wn ωn [rad/s] > 0, zeta ζ [1] > 0, limit L [deg/s] > 0 (may be +inf),
///         saturation_factor F [1] >= 1

#include <array>
#include <cmath>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class rate_gyros {
 public:
  static constexpr component_info info{"rate_gyros", "RG", "easy"};

  static constexpr input<"p", "deg/s"> p{};
  static constexpr input<"q", "deg/s"> q{};
  static constexpr input<"r", "deg/s"> r{};
  static constexpr state<"pg", "deg/s"> pg{};
  static constexpr state<"qg", "deg/s"> qg{};
  static constexpr state<"rg", "deg/s"> rg{};
  static constexpr state<"pgd", "deg/s^2"> pgd{};
  static constexpr state<"qgd", "deg/s^2"> qgd{};
  static constexpr state<"rgd", "deg/s^2"> rgd{};
  static constexpr port_list ports{p, q, r, pg, qg, rg, pgd, qgd, rgd};

  struct params {
    T wn = 60;                  ///< ωn, natural frequency [rad/s], > 0
    T zeta = 0.7;               ///< ζ, damping ratio [1], > 0
    T limit = 100;              ///< L, saturation limit of the indicated rate [deg/s], > 0
    T saturation_factor = 100;  ///< F, feedback multiplier beyond the limit [1], >= 1
  };
  static constexpr parameter_table<4> parameter_info{
      {{"wn", "rad/s"}, {"zeta", "1"}, {"limit", "deg/s"}, {"saturation_factor", "1"}}};

  explicit rate_gyros(const params& p = {}) : p_(p) {
    require_finite(info, "wn", p.wn);
    require(info, value_of(p.wn) > 0, "wn", p.wn, "the natural frequency must be positive");
    require_finite(info, "zeta", p.zeta);
    require(info, value_of(p.zeta) > 0, "zeta", p.zeta,
            "the damping ratio must be positive (an undamped gyro never settles)");
    require(info, value_of(p.limit) > 0, "limit", p.limit,
            "the saturation limit must be positive (+inf: no saturation)");
    require_finite(info, "saturation_factor", p.saturation_factor);
    require(info, value_of(p.saturation_factor) >= 1, "saturation_factor", p.saturation_factor,
            "the saturation feedback factor must be at least 1 (the seed uses 100)");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    axis(c, p, pg, pgd);
    axis(c, q, qg, qgd);
    axis(c, r, rg, rgd);
  }

  /// dĠ/dt for body rate `omega`, indicated rate `g` and its rate `gd`.
  [[nodiscard]] T acceleration(const T& omega, const T& g, const T& gd) const {
    const T excess = g - easy::clamp(g, T(-p_.limit), T(p_.limit));
    return p_.wn * p_.wn * (omega - g - (p_.saturation_factor - 1) * excess) -
           2 * p_.zeta * p_.wn * gd;
  }

 private:
  template <class Ctx, class In, class G, class Gd>
  void axis(Ctx& c, In in, G g, Gd gd) const {
    c.derivative(g) = c[gd];
    c.derivative(gd) = acceleration(c[in], c[g], c[gd]);
  }
  params p_;
};

}  // namespace easy
