#pragma once
/// The Jindivik control-surface servo of the seed's autopilots AP and AR (seed Vol. II §3.4.9,
/// eq. 3.4-12, elevator; §3.4.10, eq. 3.4-14, aileron; the same transfer function):
///
///   δ / δ_d = (1 + A·s) / ((1 + τ·s)(1 + B1·s + B2·s²)),   A = 0.32 s, τ = 0.4 s,
///                                                           B1 = 0.11 s, B2 = 0.0063 s²
///
/// (data: Australian GAF, "Aerodynamic derivatives and autopilot/servo transfer functions for
/// Mk 203A short span Jindivik fitted with Mk 7/8 wing tip fuel pods", 1973, as quoted in the
/// seed's Table 7, which prints "short bran", read here as "short span"). Realised as the lead-lag
/// (1 + A·s)/(1 + τ·s) followed by the quadratic lag, with three states:
///
///   dX1/dt = (δ_d − X1)/τ                         X1: the demand lagged by τ
///   w      = (A/τ)·δ_d + (1 − A/τ)·X1              the lead-lag's output
///   dδ/dt  = X2                                    δ: the surface (servo) deflection
///   dX2/dt = (w − δ − B1·X2)/B2                    X2: its rate
///
/// Surface travel limits [lower, upper] act on the deflection integrator as on IT (§3.4.11):
/// at or past a limit and driven outward, dδ/dt = −G·(δ − limit) (0 when the limit gain G = 0),
/// and the limited output is clamp(δ, lower, upper). The rate X2 is not limited; it stays
/// bounded (it settles to (w − limit)/B1) and δ leaves the limit once X2 reverses. The limits
/// are infinite by default (the seed's values are lost): then the servo is exactly linear.
/// With τ, B1, B2 > 0 all three poles are in the left half plane (the seed's values give
/// −2.5 and −8.73 ± 9.08j rad/s: ωn = 12.6 rad/s, ζ = 0.69).
///
/// `jindivik_servo_law<T>` holds the law and is the parameter set of the stand-alone component
/// `jindivik_servo<T>`; AP (jindivik_pitch_autopilot.hpp) and AR (jindivik_roll_autopilot.hpp)
/// embed the same law.
///
/// ports   in: demand [deg]    out: deflection [deg] (limited, no feedthrough)
///         states: x1 [deg], delta [deg], x2 [deg/s]
/// params  lead A [s], lag τ [s], b1 [s], b2 [s²], lower, upper [deg], limit_gain G [1/s]

#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
struct jindivik_servo_law {
  T lead = 0.32;                                       ///< A, numerator time constant [s]
  T lag = 0.4;                                         ///< τ, first-order lag [s], > 0
  T b1 = 0.11;                                         ///< B1, quadratic s coefficient [s], > 0
  T b2 = 0.0063;                                       ///< B2, quadratic s² coefficient [s²], > 0
  T lower = -std::numeric_limits<double>::infinity();  ///< lower travel limit [deg]
  T upper = std::numeric_limits<double>::infinity();   ///< upper travel limit [deg], > lower
  T limit_gain = 0;                                    ///< G, feedback gain at a limit [1/s], >= 0

  /// Validates the law for component `who`; `names` are the component's parameter names for
  /// lead, lag, b1, b2, lower, upper and limit_gain, in that order.
  void validate(const component_info& who, const std::array<std::string_view, 7>& names) const {
    require_finite(who, names[0], lead);
    require_finite(who, names[1], lag);
    require_finite(who, names[2], b1);
    require_finite(who, names[3], b2);
    require(who, value_of(lag) > 0, names[1], lag, "the servo lag time constant must be positive");
    require(who, value_of(b1) > 0, names[2], b1,
            "the servo's quadratic s coefficient must be positive (a damped, stable servo)");
    require(who, value_of(b2) > 0, names[3], b2,
            "the servo's quadratic s² coefficient must be positive (a stable servo)");
    require(who, !std::isnan(value_of(lower)), names[4], lower, "must be a number");
    require(who, value_of(upper) > value_of(lower), names[5], upper,
            "the upper travel limit must exceed the lower one (both may be infinite)");
    require_finite(who, names[6], limit_gain);
    require(who, value_of(limit_gain) >= 0, names[6], limit_gain,
            "the limit feedback gain must not be negative");
  }

  struct rates {
    T x1, delta, x2;
  };
  /// The three state derivatives for demand δ_d and states (x1, δ, x2).
  [[nodiscard]] rates derivatives(const T& demand, const T& x1, const T& delta, const T& x2) const {
    const T r = lead / lag;
    const T w = r * demand + (T(1) - r) * x1;
    T ddelta = x2;
    if (value_of(delta) >= value_of(upper) && value_of(x2) >= 0) {
      ddelta = -limit_gain * (delta - upper);
    } else if (value_of(delta) <= value_of(lower) && value_of(x2) <= 0) {
      ddelta = -limit_gain * (delta - lower);
    }
    return {T((demand - x1) / lag), ddelta, T((w - delta - b1 * x2) / b2)};
  }
  /// The deflection held within the travel limits.
  [[nodiscard]] T limited(const T& delta) const { return easy::clamp(delta, lower, upper); }
};

template <class T = double>
class jindivik_servo {
 public:
  static constexpr component_info info{"jindivik_servo", "", "easy"};

  static constexpr input<"demand", "deg"> demand{};
  static constexpr output<"deflection", "deg", no_feedthrough> deflection{};
  static constexpr state<"x1", "deg"> x1{};
  static constexpr state<"delta", "deg"> delta{};
  static constexpr state<"x2", "deg/s"> x2{};
  static constexpr port_list ports{demand, deflection, x1, delta, x2};

  using params = jindivik_servo_law<T>;
  static constexpr parameter_table<7> parameter_info{{{"lead", "s"},
                                                      {"lag", "s"},
                                                      {"b1", "s"},
                                                      {"b2", "s^2"},
                                                      {"lower", "deg"},
                                                      {"upper", "deg"},
                                                      {"limit_gain", "1/s"}}};

  explicit jindivik_servo(const params& p = {}) : p_(p) {
    p.validate(info, {"lead", "lag", "b1", "b2", "lower", "upper", "limit_gain"});
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[deflection] = p_.limited(c[delta]);
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    const auto d = p_.derivatives(c[demand], c[x1], c[delta], c[x2]);  // eq. 3.4-12
    c.derivative(x1) = d.x1;
    c.derivative(delta) = d.delta;
    c.derivative(x2) = d.x2;
  }

 private:
  params p_;
};

}  // namespace easy
