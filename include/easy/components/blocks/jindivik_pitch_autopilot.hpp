#pragma once
/// EASY AP, Jindivik pitch autopilot and elevator servo (seed Vol. II §3.4.9):
///
///   eq. 3.4-11   η_d = 0.28·(θ̇ − θ̇_d) + 0.533·(θ − θ_d)
///   eq. 3.4-12   η / η_d = (1 + 0.32 s) / ((1 + 0.4 s)(1 + 0.11 s + 0.0063 s²))
///
/// η_d the elevator demand, η the elevator angle, θ and θ̇ pitch angle and rate, θ_d and θ̇_d
/// the pitch reference angle and rate (inputs, 0 when unconnected). The gains and the servo
/// coefficients are parameters with the seed's values as defaults. The servo is the
/// jindivik_servo law (jindivik_servo.hpp: realisation, optional travel limits). Signs as the
/// seed: a positive (nose-up) attitude error gives a positive elevator demand, i.e. trailing
/// edge down with the usual convention, which pitches the nose down.
/// Assumption: the seed's call list (Table 6) is lost; the ports are named after AR's
/// (Table 7): ELE, ETA, EID for AR's AIL, ZET, AID, and PIT, PITD for ROL, ROLD.
///
/// ports   in: pit θ [deg], pitd θ̇ [deg/s], pitr θ_d [deg] (default 0), pitrd θ̇_d [deg/s]
///             (default 0)
///         out: ele [deg] (elevator, η held within the travel limits; no feedthrough),
///              eid [deg] (elevator demand η_d, eq. 3.4-11)
///         states: x1 [deg] (demand lagged by the servo's 0.4 s), eta [deg] (η), x2 [deg/s]
/// params  k_rate [deg/(deg/s)], k_attitude [deg/deg]; servo_lead [s], servo_lag [s],
///         servo_b1 [s], servo_b2 [s²]; ele_lower, ele_upper [deg]; limit_gain [1/s]

#include <limits>

#include "easy/components/blocks/jindivik_servo.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class jindivik_pitch_autopilot {
 public:
  static constexpr component_info info{"jindivik_pitch_autopilot", "AP", "easy"};

  static constexpr input<"pit", "deg"> pit{};
  static constexpr input<"pitd", "deg/s"> pitd{};
  static constexpr input<"pitr", "deg", defaults_to(0)> pitr{};
  static constexpr input<"pitrd", "deg/s", defaults_to(0)> pitrd{};
  static constexpr output<"ele", "deg", no_feedthrough> ele{};
  static constexpr output<"eid", "deg"> eid{};
  static constexpr state<"x1", "deg"> x1{};
  static constexpr state<"eta", "deg"> eta{};
  static constexpr state<"x2", "deg/s"> x2{};
  static constexpr port_list ports{pit, pitd, pitr, pitrd, ele, eid, x1, eta, x2};

  struct params {
    T k_rate = 0.28;       ///< pitch-rate gain of eq. 3.4-11 [deg/(deg/s)]
    T k_attitude = 0.533;  ///< pitch-attitude gain of eq. 3.4-11 [deg/deg]
    T servo_lead = 0.32;   ///< servo numerator time constant [s]
    T servo_lag = 0.4;     ///< servo first-order lag [s], > 0
    T servo_b1 = 0.11;     ///< servo quadratic s coefficient [s], > 0
    T servo_b2 = 0.0063;   ///< servo quadratic s² coefficient [s²], > 0
    T ele_lower = -std::numeric_limits<double>::infinity();  ///< elevator travel limit [deg]
    T ele_upper = std::numeric_limits<double>::infinity();   ///< elevator travel limit [deg]
    T limit_gain = 0;  ///< feedback gain at a travel limit [1/s], >= 0
  };
  static constexpr parameter_table<9> parameter_info{{{"k_rate", "deg/(deg/s)"},
                                                      {"k_attitude", "deg/deg"},
                                                      {"servo_lead", "s"},
                                                      {"servo_lag", "s"},
                                                      {"servo_b1", "s"},
                                                      {"servo_b2", "s^2"},
                                                      {"ele_lower", "deg"},
                                                      {"ele_upper", "deg"},
                                                      {"limit_gain", "1/s"}}};

  explicit jindivik_pitch_autopilot(const params& p = {})
      : p_(p), servo_{p.servo_lead, p.servo_lag, p.servo_b1,  p.servo_b2,
                      p.ele_lower,  p.ele_upper, p.limit_gain} {
    require_finite(info, "k_rate", p.k_rate);
    require_finite(info, "k_attitude", p.k_attitude);
    servo_.validate(info, {"servo_lead", "servo_lag", "servo_b1", "servo_b2", "ele_lower",
                           "ele_upper", "limit_gain"});
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[ele] = servo_.limited(c[eta]);
    c[eid] = demand(c);
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    const auto d = servo_.derivatives(demand(c), c[x1], c[eta], c[x2]);  // eq. 3.4-12
    c.derivative(x1) = d.x1;
    c.derivative(eta) = d.delta;
    c.derivative(x2) = d.x2;
  }

 private:
  template <class Ctx>
  T demand(const Ctx& c) const {
    return p_.k_rate * (c[pitd] - c[pitrd]) + p_.k_attitude * (c[pit] - c[pitr]);  // eq. 3.4-11
  }
  params p_;
  jindivik_servo_law<T> servo_;
};

}  // namespace easy
