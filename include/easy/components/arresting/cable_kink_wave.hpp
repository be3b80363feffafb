#pragma once
/// EASY KINK and RES, the kink wave that runs along an arresting-gear pendant when the hook
/// strikes it, and the cable strain behind the wave (seed Vol. II §3.7.7 KINK: "the arresting
/// gear cable kink wave angle at landing impact"; §3.7.8 RES: "the arresting cable strain",
/// called only by KINK). The flowcharts (Tables 55, 77) and Volume I, Section VIII are lost;
/// this is the classical solution for the transverse impact of a long, perfectly flexible,
/// linearly elastic string at constant speed (Rakhmatulin 1945; Smith, McCrackin & Schiefer
/// 1958):
///
///   c0 = sqrt(EA / mu)                           longitudinal wave speed (E/rho per unit area)
///   V  = c0 sqrt(2 eps sqrt(eps (1 + eps)) - eps^2)    impact speed for strain eps    (RES)
///   U  = c0 sqrt(eps / (1 + eps))                kink speed, material (Lagrangian) coordinate
///   W  = c0 (sqrt(eps (1 + eps)) - eps)          kink speed seen from the runway
///   w  = c0 eps                                  inflow speed of the cable ahead of the kink
///   theta = atan2(V, W)                          kink angle, from the undeflected cable line
///   T  = EA eps                                  tension behind the longitudinal wave
///
/// A longitudinal strain wave leaves the impact point at c0; the cable it has passed flows
/// toward the hook at c0 eps; the kink follows at W, and between hook and kink the cable is
/// straight at angle theta, so the pull on the hook is T sin(theta) from each side. The three
/// speeds check one another: V^2 + W^2 = c0^2 eps (1 + eps) = ((1 + eps) U)^2, the deflected
/// length grows at the stretched material rate. For small strain V/c0 ~ 2^(1/2) eps^(3/4),
/// eps ~ (V/c0)^(4/3) / 2^(2/3).
///
/// RES inverts the impact-speed relation: f(eps) = 2 eps sqrt(eps (1 + eps)) - eps^2 is
/// increasing for eps > 0 (f' = 2 sqrt(eps(1+eps)) + (1 + 2 eps) sqrt(eps/(1+eps)) - 2 eps > 0,
/// since sqrt(eps(1+eps)) > eps) and f(eps) >= eps^2, so the root of f(eps) = (V/c0)^2 lies in
/// (0, V/c0]; safeguarded Newton from the small-strain estimate, in double, then one Newton step
/// in T so that an AD scalar carries d(eps)/dV = 2 V / (c0^2 f'(eps)) (implicit function).
///
/// Assumptions: the string is long (the wave has not reached a sheave: the arresting gear
/// bounds the phase), perfectly flexible (no bending stiffness: a wire rope's is small), linear
/// elastic with the rope's effective modulus (not the steel's: a stranded rope is softer),
/// initially slack-free and at zero tension; the impact speed is constant while the wave runs.
/// Sources: Kh. A. Rakhmatulin, "Impact on a flexible thread" (in Russian), Prikl. Mat. Mekh. 9
/// (1945); J. C. Smith, F. L. McCrackin and H. F. Schiefer, "Stress-strain relationships in
/// yarns subjected to rapid impact loading, part V: wave propagation in long textile yarns
/// impacted transversely", Textile Research Journal 28 (1958) 288-302 (as recalled: the papers
/// were not retrieved); the ACLS modelling brief §5 (the impact-speed relation, marked there as
/// unverified). Rederived here from the jump conditions at the kink: U = sqrt(T/(mu (1 + eps)))
/// and [v] = -U [dr/dX] between the cable ahead (velocity -c0 eps along it) and behind (moving
/// with the hook at angle alpha) give c0 eps = c0 q (1 - cos alpha), V = c0 q sin alpha,
/// q = sqrt(eps (1 + eps)): the relation for V, and tan alpha = V/W.
///
///   cable_impact_strain(V, c0)          RES: strain eps [-] for impact speed V [ft/s]
///   transverse_impact_speed(eps, c0)    the forward relation, V [ft/s] (for checks)
///   cable_kink_wave(V, EA, mu)          KINK: the whole wave (strain, tension, speeds, angle)

#include <algorithm>
#include <cmath>
#include <limits>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

namespace detail::kink {
inline constexpr component_info res_info{"cable_impact_strain", "RES", "easy"};
inline constexpr component_info kink_info{"cable_kink_wave", "KINK", "easy"};

/// f(eps) = (V/c0)^2 and its slope.
template <class T>
T impact_speed_squared_ratio(const T& eps) {
  using std::sqrt;
  return 2 * eps * sqrt(eps * (1 + eps)) - eps * eps;
}
inline double impact_speed_squared_ratio_slope(double eps) {
  const double root = std::sqrt(eps * (1 + eps));
  return 2 * root + (1 + 2 * eps) * std::sqrt(eps / (1 + eps)) - 2 * eps;
}

/// The root of f(eps) = u > 0, in double.
inline double solve_strain(double u) {
  double lo = 0, hi = std::sqrt(u);            // f(0) = 0 < u <= hi^2 <= f(hi)
  double eps = std::min(std::cbrt(0.25 * u * u), hi);  // (u/2)^(2/3), the small-strain estimate
  for (int k = 0; k < 100; ++k) {
    const double g = impact_speed_squared_ratio(eps) - u;
    if (g == 0) break;
    (g < 0 ? lo : hi) = eps;
    double next = eps - g / impact_speed_squared_ratio_slope(eps);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    const bool done = std::abs(next - eps) <= 4 * std::numeric_limits<double>::epsilon() * next;
    eps = next;
    if (done || hi - lo <= 4 * std::numeric_limits<double>::epsilon() * hi) break;
  }
  return eps;
}

template <class T>
void require_wave_speed(const component_info& who, const T& c0) {
  require_finite(who, "c0", c0);
  require(who, value_of(c0) > 0, "c0", c0, "the longitudinal wave speed c0 must be positive");
}
}  // namespace detail::kink

/// RES: the cable strain eps [-] behind the longitudinal wave when a string of wave speed c0
/// [ft/s] is struck transversely at speed V [ft/s] (V >= 0; V = 0 gives 0).
template <class T>
T cable_impact_strain(const T& impact_speed, const T& c0) {
  const auto& who = detail::kink::res_info;
  require_finite(who, "impact_speed", impact_speed);
  require(who, value_of(impact_speed) >= 0, "impact_speed", impact_speed,
          "the impact speed must not be negative");
  detail::kink::require_wave_speed(who, c0);
  const T ratio = impact_speed / c0;
  const T u = ratio * ratio;
  if (value_of(u) == 0) return T(0 * u);
  const double eps = detail::kink::solve_strain(value_of(u));
  // One Newton step in T at the converged root: the value stays, the derivative is implicit.
  return T(eps - (detail::kink::impact_speed_squared_ratio(eps) - u) /
                     detail::kink::impact_speed_squared_ratio_slope(eps));
}

/// The forward relation: the impact speed V [ft/s] that leaves strain eps [-] in the cable.
template <class T>
T transverse_impact_speed(const T& strain, const T& c0) {
  using std::sqrt;
  const auto& who = detail::kink::res_info;
  require_finite(who, "strain", strain);
  require(who, value_of(strain) >= 0, "strain", strain, "the strain must not be negative");
  detail::kink::require_wave_speed(who, c0);
  return c0 * sqrt(detail::kink::impact_speed_squared_ratio(strain));
}

/// The kink wave of a transverse impact (KINK).
template <class T>
struct kink_wave {
  T strain;             ///< eps [-], behind the longitudinal wave (RES)
  T tension;            ///< EA eps [lb]
  T wave_speed;         ///< c0 [ft/s], longitudinal
  T kink_speed;         ///< W [ft/s], the kink's speed along the runway (laboratory frame)
  T material_speed;     ///< U [ft/s], the kink's speed through the cable material
  T inflow_speed;       ///< c0 eps [ft/s], cable flowing toward the hook ahead of the kink
  T kink_angle;         ///< theta [deg], the deflected cable from its undeflected line
  T hook_pull_per_side; ///< T sin(theta) [lb], along the impact direction
};

/// KINK: the wave when the hook strikes a cable of axial stiffness EA [lb] and mass per length
/// mu [slug/ft] at speed V [ft/s] normal to it.
template <class T>
kink_wave<T> cable_kink_wave(const T& impact_speed, const T& axial_stiffness,
                             const T& mass_per_length) {
  using std::atan2;
  using std::sqrt;
  const auto& who = detail::kink::kink_info;
  require_finite(who, "axial_stiffness", axial_stiffness);
  require(who, value_of(axial_stiffness) > 0, "axial_stiffness", axial_stiffness,
          "the cable's axial stiffness EA must be positive");
  require_finite(who, "mass_per_length", mass_per_length);
  require(who, value_of(mass_per_length) > 0, "mass_per_length", mass_per_length,
          "the cable's mass per length must be positive");
  const T c0 = sqrt(axial_stiffness / mass_per_length);
  const T eps = cable_impact_strain(impact_speed, c0);
  if (value_of(eps) == 0) {  // no impact: no wave (and no infinite slopes at eps = 0)
    const T zero = 0 * eps;
    return {zero, zero, c0, zero, zero, zero, zero, zero};
  }
  const T root = sqrt(eps * (1 + eps));
  const T w = c0 * (root - eps);
  const T theta = atan2(impact_speed, w);
  using std::sin;
  return {eps,
          axial_stiffness * eps,
          c0,
          w,
          c0 * sqrt(eps / (1 + eps)),
          c0 * eps,
          theta / rad_per_deg,
          axial_stiffness * eps * sin(theta)};
}

}  // namespace easy
