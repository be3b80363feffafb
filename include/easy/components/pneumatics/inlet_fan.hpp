#pragma once
/// EASY FN, fan at the inlet of a duct (seed Vol. II §4.2.5): flow from a table of flow vs
/// pressure ratio and fan speed, inlet pressure and temperature from ram recovery, outlet
/// temperature from the fan efficiency; optional stall line.
///
///   T1 = T0·(1 + (g−1)/2·M²)                                    (total temperature)
///   P1 = P0·(1 + eta_ram·((1 + (g−1)/2·M²)^(g/(g−1)) − 1))      (ram recovery efficiency on
///        the isentropic total-pressure rise; Seddon & Goldsmith, Intake Aerodynamics, §1.4)
///   PR = P2/P1,  W = WTAB(PR, N)                                 [lb/min]
///   if CORFN is neither 0 nor 0.99999 (the seed's convention) the table holds corrected flow
///   W·sqrt(theta)/delta and W = WTAB·delta/sqrt(theta), delta = P1/14.696, theta = T1/518.67
///   (the seed corrects the flow only, the speed axis is the actual rpm)
///   T2 = exit_temperature(T1, PR, eta_fan, g) for W >= 0, else T1     (fan_detail.hpp)
///   stall: with a stall line W_stall(PR), W < W_stall raises the warning "stall" ("The fan is
///   operating in the stall region", as the seed prints).
/// No state: FN feeds the first volume of a duct, whose pressure is P2.
///
/// ports   in:  p0 [psia] ambient static pressure, t0 [deg R] ambient static temperature,
///              mach [1] flight Mach number (default 0), n [rpm] fan speed, p2 [psia] pressure
///              downstream of the fan, sh [lb/lb] (default 0)
///         out: w [lb/min], p1 [psia] fan inlet total pressure, t1 [deg R] fan inlet total
///              temperature, t2 [deg R] fan outlet temperature, pr [1] P2/P1
/// params  flow_table (table2d: PR x rpm -> flow [lb/min], corrected if corfn says so),
///         corfn [code], ram_efficiency [1] (0..1], fan_efficiency [1] (0, 1], stall_line
///         (table1d: PR -> stall flow [lb/min], same correction as the flow table),
///         use_stall_line [0/1]

#include <cmath>
#include <string>

#include "easy/components/pneumatics/fan_detail.hpp"
#include "easy/components/properties/humid_air.hpp"
#include "easy/components/tables/grid_table.hpp"
#include "easy/components/tables/table_range.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class inlet_fan {
 public:
  static constexpr component_info info{"inlet_fan", "FN", "easy"};

  static constexpr input<"p0", "psia"> p0{};
  static constexpr input<"t0", "degR"> t0{};
  static constexpr input<"mach", "1", defaults_to(0.0)> mach{};
  static constexpr input<"n", "rpm"> n{};
  static constexpr input<"p2", "psia"> p2{};
  static constexpr input<"sh", "lb/lb", defaults_to(0.0)> sh{};
  static constexpr output<"w", "lb/min"> w{};
  static constexpr output<"p1", "psia", feedthrough<"p0", "t0", "mach", "sh">> p1{};
  static constexpr output<"t1", "degR", feedthrough<"p0", "t0", "mach", "sh">> t1{};
  static constexpr output<"t2", "degR"> t2{};
  static constexpr output<"pr", "1", feedthrough<"p0", "t0", "mach", "p2", "sh">> pr{};
  static constexpr port_list ports{p0, t0, mach, n, p2, sh, w, p1, t1, t2, pr};

  struct params {
    table2d flow_table{{0.8, 1.5}, {0.0, 10000.0}, {0.0, 150.0, 0.0, 50.0}};  ///< PR x rpm -> W
    double corfn = 0;               ///< CORFN: 0 or 0.99999 = table not corrected
    T ram_efficiency = 1;           ///< inlet ram recovery efficiency
    T fan_efficiency = 0.8;         ///< fan adiabatic efficiency
    table1d stall_line{{0.8, 1.5}, {0.0, 0.0}};  ///< PR -> stall flow [lb/min]
    bool use_stall_line = false;
  };
  static constexpr parameter_table<6> parameter_info{
      {{"flow_table", "table"}, {"corfn", "code"}, {"ram_efficiency", "1"},
       {"fan_efficiency", "1"}, {"stall_line", "table"}, {"use_stall_line", "0/1"}}};

  explicit inlet_fan(const params& p = {}) : p_(p) {
    require(info, std::isfinite(p.corfn), "corfn", p.corfn, "must be a finite number");
    require_finite(info, "ram_efficiency", p.ram_efficiency);
    require(info, p.ram_efficiency >= 0 && p.ram_efficiency <= 1, "ram_efficiency",
            p.ram_efficiency, "the ram recovery efficiency must be in [0, 1]");
    detail::fan::validate_efficiency(info, "fan_efficiency", p.fan_efficiency);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  /// True when the table holds corrected flow (the seed's CORFN rule).
  [[nodiscard]] bool corrected() const { return p_.corfn != 0.0 && p_.corfn != 0.99999; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    using std::exp;
    using std::log;
    using std::sqrt;
    const auto warn = warn_through(c);
    const T g = humid_air_gamma(c[t0], c[sh], warn);
    const T ram = 1 + (g - 1) / 2 * c[mach] * c[mach];
    const T tt = c[t0] * ram;
    const T pt_rise = exp(T(g / (g - 1) * log(ram))) - 1;
    const T pin = c[p0] * (1 + p_.ram_efficiency * pt_rise);
    c[t1] = tt;
    c[p1] = pin;
    const T ratio = c[p2] / pin;
    c[pr] = ratio;
    const T scale = corrected() ? T((pin / detail::fan::p_std) / sqrt(T(tt / detail::fan::t_std))) : T(1);
    const T wv = p_.flow_table(ratio, T(c[n]), warn_on_range(c, "table_range", "FN flow table")) * scale;
    c[w] = wv;
    c[t2] = value_of(wv) >= 0 ? detail::fan::exit_temperature(tt, ratio, p_.fan_efficiency, g) : tt;
    if (p_.use_stall_line) {
      const double ws = value_of(p_.stall_line(ratio) * scale);
      if (value_of(wv) < ws)
        c.warn("stall", [&] {
          return std::string("The fan is operating in the stall region (flow ") +
                 detail::format_number(value_of(wv)) + " lb/min below the stall line " +
                 detail::format_number(ws) + " lb/min at pressure ratio " +
                 detail::format_number(value_of(ratio)) + ")";
        });
    }
  }

 private:
  params p_;
};

}  // namespace easy
