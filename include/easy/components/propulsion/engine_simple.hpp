#pragma once
/// EASY ES, simple engine model (seed Vol. II §4.4.1-4.4.2): thrust from the power lever angle
/// with "all dynamic effects accounted for by a first order lag for the thrust calculation",
/// and bleed- and fan-air pressures and temperatures from the corrected engine speed.
///
///   F_ss = thrust_table(M, PLA)                   steady-state net thrust [lb]
///   dF/dt = (F_ss - F) / TAU                      (first-order lag; the F-16 model of Stevens &
///                                                 Lewis, "Aircraft Control and Simulation",
///                                                 2nd ed., 2003, ch. 3, also lags engine power
///                                                 to first order)
///   N/√θ, P_bleed, T_bleed, P_fan, T_fan          from (M, F): see detail/engine_air.hpp
///
/// Step response from F(0) = F0 at constant demand: F(t) = F_ss + (F0 - F_ss)·exp(-t/TAU).
/// The air outputs read the lagged thrust F (a state), so they depend directly on M and the
/// ambient conditions only.
///
/// ports   in:  pla [deg] (power lever angle); mach [-] (default 0); p_amb [psia] (default
///              14.696); t_amb [deg R] (default 518.67)
///         state: thrust [lb]
///         out: thrust_demand [lb] (F_ss); speed [%] (corrected engine speed N/√θ);
///              p_bleed, p_fan [psia]; t_bleed, t_fan [deg R]
/// params  thrust_table (table2d: Mach x PLA [deg] -> lb) [table]; tau [s] (> 0);
///         speed_table (table2d: Mach x thrust [lb] -> %) [table]; bleed_p_table,
///         bleed_t_table, fan_p_table, fan_t_table (table1d: speed [%] -> ratio to ambient)

#include "easy/components/propulsion/detail/engine_air.hpp"
#include "easy/components/tables/grid_table.hpp"
#include "easy/components/tables/table_range.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class engine_simple {
 public:
  static constexpr component_info info{"engine_simple", "ES", "easy"};

  static constexpr input<"pla", "deg"> pla{};
  static constexpr input<"mach", "-", defaults_to(0)> mach{};
  static constexpr input<"p_amb", "psia", defaults_to(14.696)> p_amb{};
  static constexpr input<"t_amb", "deg R", defaults_to(518.67)> t_amb{};
  static constexpr state<"thrust", "lb"> thrust{};
  static constexpr output<"thrust_demand", "lb", feedthrough<"pla", "mach">> thrust_demand{};
  static constexpr output<"speed", "%", feedthrough<"mach">> speed{};
  static constexpr output<"p_bleed", "psia", feedthrough<"mach", "p_amb">> p_bleed{};
  static constexpr output<"t_bleed", "deg R", feedthrough<"mach", "t_amb">> t_bleed{};
  static constexpr output<"p_fan", "psia", feedthrough<"mach", "p_amb">> p_fan{};
  static constexpr output<"t_fan", "deg R", feedthrough<"mach", "t_amb">> t_fan{};
  static constexpr port_list ports{pla,   mach,    p_amb,   t_amb, thrust, thrust_demand,
                                   speed, p_bleed, t_bleed, p_fan, t_fan};

  struct params {
    table2d thrust_table = table2d({0, 1}, {0, 1}, {0, 0, 0, 0});  ///< (M, PLA) -> lb
    T tau = 1;                                                     ///< thrust lag [s]
    table2d speed_table = detail::default_speed_table();           ///< (M, F) -> N/√θ [%]
    table1d bleed_p_table = detail::unit_ratio_table();  ///< N/√θ -> P_bleed / p_amb
    table1d bleed_t_table = detail::unit_ratio_table();  ///< N/√θ -> T_bleed / t_amb
    table1d fan_p_table = detail::unit_ratio_table();    ///< N/√θ -> P_fan / p_amb
    table1d fan_t_table = detail::unit_ratio_table();    ///< N/√θ -> T_fan / t_amb
  };
  static constexpr parameter_table<7> parameter_info{{{"thrust_table", "table"},
                                                      {"tau", "s"},
                                                      {"speed_table", "table"},
                                                      {"bleed_p_table", "table"},
                                                      {"bleed_t_table", "table"},
                                                      {"fan_p_table", "table"},
                                                      {"fan_t_table", "table"}}};

  explicit engine_simple(const params& p = {}) : p_(p) {
    require_finite(info, "tau", p.tau);
    require(info, value_of(p.tau) > 0, "tau", p.tau, "the thrust time constant TAU must be positive");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[thrust_demand] = p_.thrust_table(c[mach], c[pla],
                                       warn_on_range(c, "thrust_table_range", "ES thrust table"));
    detail::engine_air<engine_simple>(c, p_, T(c[mach]), T(c[thrust]), T(c[p_amb]), T(c[t_amb]));
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(thrust) = (c[thrust_demand] - c[thrust]) / p_.tau;
  }

 private:
  params p_;
};

}  // namespace easy
