#pragma once
/// EASY EC, complex engine model (seed Vol. II §4.4.2): engine pressure ratio (EPR) from the
/// power lever angle, a second-order response when the engine accelerates and a first-order
/// response when it decelerates, net forward or reverse thrust from Mach and EPR, and bleed-
/// and fan-air pressures and temperatures from the corrected engine speed.
///
///   ε_d = epr_table(PLA)                                             demanded EPR
///   accelerating (ε_d > ε):  ε' = ε̇,  ε̇' = ωn²(ε_d - ε) - 2ζ ωn ε̇,   ωn = wn_table(ε)
///   decelerating (ε_d <= ε): ε' = (ε_d - ε)/TAU,  ε̇' = ((ε_d - ε)/TAU - ε̇)/TAU
///   F = thrust_table(M, ε)            (reverser < 0.5, forward thrust)
///   F = -reverse_table(M, ε)          (reverser >= 0.5, reverse thrust)
///   N/√θ, P_bleed, T_bleed, P_fan, T_fan from (M, F): see detail/engine_air.hpp
///
/// The seed's "engine spinup" input is the initial EPR rate ε̇(0) (set the state epr_rate).
/// While decelerating, ε̇ tracks the first-order rate through a lag of the same TAU, so that
/// a new acceleration starts from the engine's current rate (our choice; the seed's flowchart
/// is lost). Accelerating with a constant ωn from rest, ε follows the standard second-order
/// step response (e.g. Ogata, "Modern Control Engineering", 5th ed., §5-3); decelerating, the
/// exponential ε_d + (ε0 - ε_d)·exp(-t/TAU).
///
/// ports   in:  pla [deg]; mach [-] (default 0); reverser [-] (0 forward, 1 reverse; default
///              0); p_amb [psia] (default 14.696); t_amb [deg R] (default 518.67)
///         state: epr [-]; epr_rate [1/s]
///         out: epr_demand [-]; thrust [lb]; speed [%]; p_bleed, p_fan [psia]; t_bleed, t_fan
///              [deg R]
/// params  epr_table (table1d: PLA [deg] -> EPR); wn_table (table1d: EPR -> ωn [rad/s],
///         values > 0); zeta [-] (> 0); tau [s] (> 0, deceleration); thrust_table,
///         reverse_table (table2d: Mach x EPR -> lb); speed_table, bleed_p_table,
///         bleed_t_table, fan_p_table, fan_t_table (as ES)

#include <string>

#include "easy/components/propulsion/detail/engine_air.hpp"
#include "easy/components/tables/grid_table.hpp"
#include "easy/components/tables/table_range.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class engine_complex {
 public:
  static constexpr component_info info{"engine_complex", "EC", "easy"};

  static constexpr input<"pla", "deg"> pla{};
  static constexpr input<"mach", "-", defaults_to(0)> mach{};
  static constexpr input<"reverser", "-", defaults_to(0)> reverser{};
  static constexpr input<"p_amb", "psia", defaults_to(14.696)> p_amb{};
  static constexpr input<"t_amb", "deg R", defaults_to(518.67)> t_amb{};
  static constexpr state<"epr", "-"> epr{};
  static constexpr state<"epr_rate", "1/s"> epr_rate{};
  static constexpr output<"epr_demand", "-", feedthrough<"pla">> epr_demand{};
  static constexpr output<"thrust", "lb", feedthrough<"mach", "reverser">> thrust{};
  static constexpr output<"speed", "%", feedthrough<"mach", "reverser">> speed{};
  static constexpr output<"p_bleed", "psia", feedthrough<"mach", "reverser", "p_amb">> p_bleed{};
  static constexpr output<"t_bleed", "deg R", feedthrough<"mach", "reverser", "t_amb">> t_bleed{};
  static constexpr output<"p_fan", "psia", feedthrough<"mach", "reverser", "p_amb">> p_fan{};
  static constexpr output<"t_fan", "deg R", feedthrough<"mach", "reverser", "t_amb">> t_fan{};
  static constexpr port_list ports{pla,        mach,   reverser, p_amb,   t_amb,
                                   epr,        epr_rate, epr_demand, thrust, speed,
                                   p_bleed,    t_bleed, p_fan,   t_fan};

  struct params {
    table1d epr_table = table1d({0, 100}, {1, 2});                   ///< PLA [deg] -> EPR
    table1d wn_table = table1d({0, 10}, {5, 5});                     ///< EPR -> ωn [rad/s]
    T zeta = 0.7;                                                    ///< damping ratio [-]
    T tau = 1;                                                       ///< deceleration [s]
    table2d thrust_table = table2d({0, 1}, {1, 2}, {0, 1000, 0, 1000});  ///< (M, EPR) -> lb
    table2d reverse_table = table2d({0, 1}, {1, 2}, {0, 0, 0, 0});      ///< (M, EPR) -> lb
    table2d speed_table = detail::default_speed_table();
    table1d bleed_p_table = detail::unit_ratio_table();
    table1d bleed_t_table = detail::unit_ratio_table();
    table1d fan_p_table = detail::unit_ratio_table();
    table1d fan_t_table = detail::unit_ratio_table();
  };
  static constexpr parameter_table<11> parameter_info{{{"epr_table", "table"},
                                                       {"wn_table", "table"},
                                                       {"zeta", "-"},
                                                       {"tau", "s"},
                                                       {"thrust_table", "table"},
                                                       {"reverse_table", "table"},
                                                       {"speed_table", "table"},
                                                       {"bleed_p_table", "table"},
                                                       {"bleed_t_table", "table"},
                                                       {"fan_p_table", "table"},
                                                       {"fan_t_table", "table"}}};

  explicit engine_complex(const params& p = {}) : p_(p) {
    require_finite(info, "zeta", p.zeta);
    require(info, value_of(p.zeta) > 0, "zeta", p.zeta, "the damping ratio must be positive");
    require_finite(info, "tau", p.tau);
    require(info, value_of(p.tau) > 0, "tau", p.tau,
            "the deceleration time constant TAU must be positive");
    for (double wn : p.wn_table.values())
      require(info, wn > 0, "wn_table", wn, "every natural frequency must be positive (rad/s)");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[epr_demand] = p_.epr_table(c[pla], warn_on_range(c, "epr_table_range", "EC EPR table"));
    const T e = c[epr];
    T f;
    if (value_of(c[reverser]) >= 0.5) {
      f = -p_.reverse_table(c[mach], e, warn_on_range(c, "reverse_table_range", "EC reverse thrust table"));
    } else {
      f = p_.thrust_table(c[mach], e, warn_on_range(c, "thrust_table_range", "EC thrust table"));
    }
    c[thrust] = f;
    detail::engine_air<engine_complex>(c, p_, T(c[mach]), f, T(c[p_amb]), T(c[t_amb]));
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    const T err = c[epr_demand] - c[epr];
    const T rate = c[epr_rate];
    if (value_of(err) > 0) {
      const T wn = p_.wn_table(c[epr], warn_on_range(c, "wn_table_range", "EC natural-frequency table"));
      c.derivative(epr) = rate;
      c.derivative(epr_rate) = wn * wn * err - 2 * p_.zeta * wn * rate;
    } else {
      const T first = err / p_.tau;
      c.derivative(epr) = first;
      c.derivative(epr_rate) = (first - rate) / p_.tau;
    }
  }

 private:
  params p_;
};

}  // namespace easy
