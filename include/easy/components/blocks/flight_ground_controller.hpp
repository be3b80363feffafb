#pragma once
/// EASY FG, simple general-purpose flight and ground controller for aircraft (seed Vol. II
/// §3.4.8, Table 29; call list FG(FG, FDDOT, IFG, FIN, G1, MX1, MN1, G2, MX2, MN2)): a limited
/// command gain followed by an integrator with limits on its output,
///
///   C      = clamp(G1·FIN, MN1, MX1)               the command, saturated
///   dFG/dt = G2·C     while MN2 < FG < MX2         (FDDOT)
///   dFG/dt = 0        at or past a limit and driven outward (no wind-up)
///   FO     = clamp(FG, MN2, MX2)
///
/// FG is the Output State (its Output Derivative FDDOT is "d(fg)", its Integrator Control IFG
/// the system's freeze/release); FO is FG held exactly within the output limits, for wiring.
/// The integration resumes the moment the command reverses. MX1/MN1 therefore bound the rate
/// of the output (G2·MN1 <= dFG/dt <= G2·MX1) and MX2/MN2 its value.
/// Assumption (the flowchart is lost): G2, "loop gain (slope) for the integrator", is the
/// integrator's gain; the loop is the one the user closes around FG. Fed with an error,
/// FIN = command − FO (e.g. through MC), the controller is, inside all limits, the first-order
/// lag FO/command = 1/(1 + s/(G1·G2)): G1·G2 is the loop gain (bandwidth, rad/s).
/// Limit handling as IT with GKL = 0 (limited_integrator.hpp); a state that starts outside
/// [MN2, MX2] stays there until the command drives it back, while FO holds the limit.
///
/// ports   in: fin [in]    out: fo [out] (no feedthrough)    state: fg [out]
/// params  g1 [cmd/in], mx1 > mn1 [cmd]; g2 [out/(cmd·s)], mx2 > mn2 [out]

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class flight_ground_controller {
 public:
  static constexpr component_info info{"flight_ground_controller", "FG", "easy"};

  static constexpr input<"fin", "in"> fin{};
  static constexpr output<"fo", "out", no_feedthrough> fo{};
  static constexpr state<"fg", "out"> fg{};
  static constexpr port_list ports{fin, fo, fg};

  struct params {
    T g1 = 1;    ///< G1, gain (slope) on the command signal [cmd/in]
    T mx1 = 1;   ///< MX1, upper limit of the command [cmd]
    T mn1 = -1;  ///< MN1, lower limit of the command [cmd], < MX1
    T g2 = 1;    ///< G2, integrator (loop) gain [out/(cmd·s)]
    T mx2 = 1;   ///< MX2, upper limit of the output [out]
    T mn2 = -1;  ///< MN2, lower limit of the output [out], < MX2
  };
  static constexpr parameter_table<6> parameter_info{{{"g1", "cmd/in"},
                                                      {"mx1", "cmd"},
                                                      {"mn1", "cmd"},
                                                      {"g2", "out/(cmd*s)"},
                                                      {"mx2", "out"},
                                                      {"mn2", "out"}}};

  explicit flight_ground_controller(const params& p = {}) : p_(p) {
    require_finite(info, "g1", p.g1);
    require_finite(info, "mx1", p.mx1);
    require_finite(info, "mn1", p.mn1);
    require_finite(info, "g2", p.g2);
    require_finite(info, "mx2", p.mx2);
    require_finite(info, "mn2", p.mn2);
    require(info, value_of(p.mx1) > value_of(p.mn1), "mx1", p.mx1,
            "the upper command limit MX1 must exceed the lower one MN1");
    require(info, value_of(p.mx2) > value_of(p.mn2), "mx2", p.mx2,
            "the upper output limit MX2 must exceed the lower one MN2");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[fo] = easy::clamp(c[fg], p_.mn2, p_.mx2);
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    const T rate = p_.g2 * easy::clamp(T(p_.g1 * c[fin]), p_.mn1, p_.mx1);
    const double x = value_of(c[fg]);
    const bool held = (x >= value_of(p_.mx2) && value_of(rate) >= 0) ||
                      (x <= value_of(p_.mn2) && value_of(rate) <= 0);
    c.derivative(fg) = held ? T(0) : rate;
  }

 private:
  params p_;
};

}  // namespace easy
