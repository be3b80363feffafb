#pragma once
/// EASY IT, integrator with output limits (seed Vol. II §3.4.11; parameters AMA, AMI, GKL).
///
///   inside the limits:                 dx/dt = GAIN·FIN
///   at or past a limit, driven outward: dx/dt = −GKL·(x − limit)     (0 when GKL = 0)
///   output                             FO = min(max(x, AMI), AMA)
///
/// The integration stops at a limit (no wind-up) and resumes as soon as the input reverses.
/// With GKL = 0 (a hard limit) a step that carries the state past a limit is corrected after
/// the step: the state is set onto the limit (a discrete update; the integrator restarts), so
/// the output holds the limit exactly and leaves it the moment the input reverses. With GKL > 0
/// (a soft limit, after the seed's remark that saturation is applied by feedback around the
/// integrator, §3.4.7) a state past a limit is pulled back onto it with time constant 1/GKL;
/// the output is clamped in both cases.
/// Limits may be infinite, and are by default: without limits the block is a plain integrator
/// (dx/dt = GAIN·FIN). The seed gives no default for AMA and AMI, so a model of IT states them;
/// a default of +-1, as before, clipped any integrator that did not set them, silently. When a
/// limit first holds the state (at it and driven outward) the block warns once per run
/// (codes "at_upper_limit", "at_lower_limit"; the throttled sink counts the repeats), so a limit
/// that acts where it was not expected is seen.
/// Assumption: the seed's flowchart is lost; this is the standard anti-windup limited
/// integrator (e.g. Franklin, Powell & Emami-Naeini, Feedback Control of Dynamic Systems,
/// §9.4, integrator antiwindup), with GKL interpreted as above.
///
/// ports   in: fin [any]    out: fo [any·s] (no feedthrough)    state: x [any·s]
/// params  gain [1], upper (AMA) and lower (AMI) output limits [any·s] (default +-infinity:
///         none), limit_gain (GKL) [1/s]

#include <cmath>
#include <limits>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class limited_integrator {
 public:
  static constexpr component_info info{"limited_integrator", "IT", "easy"};

  static constexpr input<"fin", "any"> fin{};
  static constexpr output<"fo", "any*s", no_feedthrough> fo{};
  static constexpr state<"x", "any*s"> x{};
  static constexpr port_list ports{fin, fo, x};

  struct params {
    T gain = 1;         ///< integrator gain [1]
    T upper = std::numeric_limits<double>::infinity();   ///< AMA, upper output limit [any·s]
    T lower = -std::numeric_limits<double>::infinity();  ///< AMI, lower output limit [any·s]
    T limit_gain = 0;   ///< GKL, feedback gain at a limit [1/s], >= 0
  };
  static constexpr parameter_table<4> parameter_info{
      {{"gain", "1"}, {"upper", "any*s"}, {"lower", "any*s"}, {"limit_gain", "1/s"}}};

  explicit limited_integrator(const params& p = {}) : p_(p) {
    require_finite(info, "gain", p.gain);
    require(info, !std::isnan(static_cast<double>(value_of(p.upper))), "upper", p.upper, "the upper limit AMA must be a number (infinity: none)");
    require(info, !std::isnan(static_cast<double>(value_of(p.lower))), "lower", p.lower, "the lower limit AMI must be a number (-infinity: none)");
    require_finite(info, "limit_gain", p.limit_gain);
    require(info, p.upper > p.lower, "upper", p.upper,
            "the upper limit AMA must exceed the lower limit AMI");
    require(info, p.limit_gain >= 0, "limit_gain", p.limit_gain,
            "the limit feedback gain GKL must not be negative");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[fo] = easy::clamp(c[x], p_.lower, p_.upper);
  }
  /// Hard limit (GKL = 0): put a state that a step carried past a limit back onto it.
  template <class Ctx>
  bool update(Ctx& c) {
    if (value_of(p_.limit_gain) != 0) return false;
    const double v = value_of(c[x]);
    if (v > value_of(p_.upper)) {
      c.reset(x, p_.upper);
      return true;
    }
    if (v < value_of(p_.lower)) {
      c.reset(x, p_.lower);
      return true;
    }
    return false;
  }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    const T& s = c[x];
    const T rate = p_.gain * c[fin];
    if (value_of(s) >= value_of(p_.upper) && value_of(rate) >= 0) {
      c.warn("at_upper_limit", [&] {
        return "the upper limit AMA = " + detail::format_number(value_of(p_.upper)) + " holds the state";
      });
      c.derivative(x) = -p_.limit_gain * (s - p_.upper);
    } else if (value_of(s) <= value_of(p_.lower) && value_of(rate) <= 0) {
      c.warn("at_lower_limit", [&] {
        return "the lower limit AMI = " + detail::format_number(value_of(p_.lower)) + " holds the state";
      });
      c.derivative(x) = -p_.limit_gain * (s - p_.lower);
    } else {
      c.derivative(x) = rate;
    }
  }

 private:
  params p_;
};

}  // namespace easy
