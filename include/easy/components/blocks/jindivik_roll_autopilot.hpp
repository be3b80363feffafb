#pragma once
/// EASY AR, Jindivik roll autopilot, aileron servo and ground-commanded course control (seed
/// Vol. II §3.4.10 and Table 7; call list AR(AIL, ZET, ZETD, IZET, AGR, AGAD, IAGR, A1, A1D,
/// IA1, A2, A2D, IA2, X1, X1D, IX1, X2, X2D, IX2, AID, AZI, CRS, DC, ROL, ROLD, R, GL1, GL2)):
///
///   eq. 3.4-13   ζ_d = 0.196·(φ̇ − φ̇_d) + 0.42·(φ − φ_d) + 0.2·R + K_r·∫R dt + 0.0082·∫∫R dt
///   eq. 3.4-14   ζ / ζ_d = (1 + 0.32 s) / ((1 + 0.4 s)(1 + 0.11 s + 0.0063 s²))
///
/// ζ_d the aileron demand (AID), ζ the aileron servo deflection (ZET), φ and φ̇ roll angle and
/// rate (ROL, ROLD), R the yaw rate, φ_d the roll gyro reference angle (AGR) and φ̇_d its rate
/// (AGAD). K_r = 0.35 in flight and on the approach, 0 after touchdown: here from the time
/// `touchdown_time` on (a time event). The seed writes "after touchdown (t = 0)": its landing
/// runs start at touchdown, so the default is 0; set it to the touchdown time of an approach
/// run, or +inf for flight only.
///
/// Course control by ground commands (Table 7's comments): a left or right turn command
/// rotates the gyro reference angle at 10 deg/s, limited to ±30 deg; a straight command
/// derotates it at 10 deg/s until it is zero. The command comes from the course error
/// e = CRS − AZI (wrapped to ±180 deg, both + clockwise): right turn for e > DC, left turn for
/// e < −DC, straight while |e| ≤ DC (DC the allowable course error, taken as |DC|). The
/// reference angle moves toward its target (+30, −30 or 0 deg) as
///   dAGR/dt = clamp(GL1·(target − AGR), −10, +10) deg/s,
/// i.e. at 10 deg/s until it is within 10/GL1 deg of the target, then exponentially onto it
/// with time constant 1/GL1, never past it (GL1, "gain for gyro ref angle limits", > 0).
/// Positive φ is right wing down; a positive course error (demanded course to the right)
/// banks right.
///
/// Aileron servo: the jindivik_servo law (jindivik_servo.hpp). ZET is the deflection state,
/// X1 and X2 the servo's intermediate states; AIL is ZET held within the travel limits
/// [ail_lower, ail_upper], which act on the ZET integrator with feedback gain GL2 ("gain for
/// integration limits on aileron servo angle"), as in IT.
///
/// Inferences (the flowchart is lost): A1 = ∫R dt and A2 = ∫A1 dt are the integrals of
/// eq. 3.4-13 (Table 7 calls them "servo motor parameters", but the third-order servo needs only
/// ZET, X1 and X2, and eq. 3.4-13 needs two integrator states); the command logic from
/// AZI, CRS and DC as above; the limits act through GL1 and GL2 as written here; the travel
/// limits' values are lost (infinite by default, exactly linear).
///
/// ports   in: azi, crs, dc [deg]; rol [deg], rold [deg/s], r [deg/s]
///         out: ail [deg] (no feedthrough), aid [deg] (ζ_d)
///         states: zet [deg], agr [deg], a1 [deg], a2 [deg·s], x1 [deg], x2 [deg/s]
///         (ZETD, AGAD, A1D, ... are the derivatives "d(zet)", "d(agr)", ...)
/// params  k_roll_rate, k_roll, k_yaw_rate [deg/(deg/s), deg/deg, deg/(deg/s)], k_r [1/s],
///         k_r2 [1/s²], touchdown_time [s]; turn_rate [deg/s], reference_limit [deg],
///         gl1 [1/s]; servo_lead [s], servo_lag [s], servo_b1 [s], servo_b2 [s²];
///         ail_lower, ail_upper [deg]; gl2 [1/s]

#include <cmath>
#include <limits>

#include "easy/components/blocks/jindivik_servo.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class jindivik_roll_autopilot {
 public:
  static constexpr component_info info{"jindivik_roll_autopilot", "AR", "easy"};

  static constexpr input<"azi", "deg"> azi{};      // aircraft azimuth, + clockwise
  static constexpr input<"crs", "deg"> crs{};      // demanded course, + clockwise
  static constexpr input<"dc", "deg"> dc{};        // allowable course error, ±
  static constexpr input<"rol", "deg"> rol{};      // roll angle
  static constexpr input<"rold", "deg/s"> rold{};  // roll rate
  static constexpr input<"r", "deg/s"> r{};        // yaw rate
  static constexpr output<"ail", "deg", no_feedthrough> ail{};
  static constexpr output<"aid", "deg"> aid{};
  static constexpr state<"zet", "deg"> zet{};
  static constexpr state<"agr", "deg"> agr{};
  static constexpr state<"a1", "deg"> a1{};
  static constexpr state<"a2", "deg*s"> a2{};
  static constexpr state<"x1", "deg"> x1{};
  static constexpr state<"x2", "deg/s"> x2{};
  static constexpr port_list ports{azi, crs, dc, rol, rold, r, ail, aid, zet, agr, a1, a2, x1, x2};

  struct params {
    T k_roll_rate = 0.196;      ///< roll-rate gain of eq. 3.4-13 [deg/(deg/s)]
    T k_roll = 0.42;            ///< roll-attitude gain [deg/deg]
    T k_yaw_rate = 0.2;         ///< yaw-rate gain [deg/(deg/s)]
    T k_r = 0.35;               ///< K_r, gain on ∫R dt before touchdown [1/s]
    T k_r2 = 0.0082;            ///< gain on ∫∫R dt [1/s²]
    double touchdown_time = 0;  ///< K_r = 0 from this time on [s] (+inf: never)
    T turn_rate = 10;           ///< gyro reference rotation rate [deg/s], > 0
    T reference_limit = 30;     ///< gyro reference angle limit [deg], > 0
    T gl1 = 100;                ///< GL1, gain for the reference angle limits [1/s], > 0
    T servo_lead = 0.32;        ///< servo numerator time constant [s]
    T servo_lag = 0.4;          ///< servo first-order lag [s], > 0
    T servo_b1 = 0.11;          ///< servo quadratic s coefficient [s], > 0
    T servo_b2 = 0.0063;        ///< servo quadratic s² coefficient [s²], > 0
    T ail_lower = -std::numeric_limits<double>::infinity();  ///< aileron travel limit [deg]
    T ail_upper = std::numeric_limits<double>::infinity();   ///< aileron travel limit [deg]
    T gl2 = 0;  ///< GL2, feedback gain at an aileron travel limit [1/s], >= 0
  };
  static constexpr parameter_table<16> parameter_info{{{"k_roll_rate", "deg/(deg/s)"},
                                                       {"k_roll", "deg/deg"},
                                                       {"k_yaw_rate", "deg/(deg/s)"},
                                                       {"k_r", "1/s"},
                                                       {"k_r2", "1/s^2"},
                                                       {"touchdown_time", "s"},
                                                       {"turn_rate", "deg/s"},
                                                       {"reference_limit", "deg"},
                                                       {"gl1", "1/s"},
                                                       {"servo_lead", "s"},
                                                       {"servo_lag", "s"},
                                                       {"servo_b1", "s"},
                                                       {"servo_b2", "s^2"},
                                                       {"ail_lower", "deg"},
                                                       {"ail_upper", "deg"},
                                                       {"gl2", "1/s"}}};

  explicit jindivik_roll_autopilot(const params& p = {})
      : p_(p), servo_{p.servo_lead, p.servo_lag, p.servo_b1, p.servo_b2,
                      p.ail_lower,  p.ail_upper, p.gl2} {
    require_finite(info, "k_roll_rate", p.k_roll_rate);
    require_finite(info, "k_roll", p.k_roll);
    require_finite(info, "k_yaw_rate", p.k_yaw_rate);
    require_finite(info, "k_r", p.k_r);
    require_finite(info, "k_r2", p.k_r2);
    require(info, !std::isnan(p.touchdown_time), "touchdown_time", p.touchdown_time,
            "must be a number (+inf: no touchdown)");
    require_finite(info, "turn_rate", p.turn_rate);
    require(info, value_of(p.turn_rate) > 0, "turn_rate", p.turn_rate,
            "the gyro reference rotation rate must be positive");
    require_finite(info, "reference_limit", p.reference_limit);
    require(info, value_of(p.reference_limit) > 0, "reference_limit", p.reference_limit,
            "the gyro reference angle limit must be positive");
    require_finite(info, "gl1", p.gl1);
    require(info, value_of(p.gl1) > 0, "gl1", p.gl1,
            "the reference angle limit gain GL1 must be positive");
    servo_.validate(
        info, {"servo_lead", "servo_lag", "servo_b1", "servo_b2", "ail_lower", "ail_upper", "gl2"});
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  /// The ground command derived from the course error: +1 right, −1 left, 0 straight.
  template <class Ctx>
  [[nodiscard]] int command(const Ctx& c) const {
    const double e = std::remainder(value_of(c[crs]) - value_of(c[azi]), 360.0);  // in [−180, 180]
    const double band = std::abs(value_of(c[dc]));
    return e > band ? 1 : (e < -band ? -1 : 0);
  }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[ail] = servo_.limited(c[zet]);
    c[aid] = demand(c, reference_rate(c));
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    const T agad = reference_rate(c);
    const auto d = servo_.derivatives(demand(c, agad), c[x1], c[zet], c[x2]);  // eq. 3.4-14
    c.derivative(zet) = d.delta;
    c.derivative(x1) = d.x1;
    c.derivative(x2) = d.x2;
    c.derivative(agr) = agad;
    c.derivative(a1) = c[r];
    c.derivative(a2) = c[a1];
  }

  template <class Sink>
  void time_events(Sink&& at) const {
    if (std::isfinite(p_.touchdown_time)) at(p_.touchdown_time);
  }

 private:
  /// AGAD, the gyro reference rate (φ̇_d).
  template <class Ctx>
  T reference_rate(const Ctx& c) const {
    const T target = T(double(command(c)) * p_.reference_limit);
    return easy::clamp(T(p_.gl1 * (target - c[agr])), T(-p_.turn_rate), T(p_.turn_rate));
  }
  /// AID, eq. 3.4-13.
  template <class Ctx>
  T demand(const Ctx& c, const T& agad) const {
    const T kr = c.reached(p_.touchdown_time) ? T(0) : p_.k_r;
    return p_.k_roll_rate * (c[rold] - agad) + p_.k_roll * (c[rol] - c[agr]) +
           p_.k_yaw_rate * c[r] + kr * c[a1] + p_.k_r2 * c[a2];
  }
  params p_;
  jindivik_servo_law<T> servo_;
};

}  // namespace easy
