#pragma once
/// EASY FR, fan/compressor with surge analysis (seed Vol. II §4.2.3; theory in the unavailable
/// Vol. I §3.2.2): performance from steady-state maps, inlet pressure the one state.
///
///   theta = T1/518.67, delta = P1/14.696, PR = P2/P1, Nc = N/sqrt(theta)
///   W2  = WMAP(Nc, PR)·delta/sqrt(theta)          (corrected-flow map, lb/min)
///   eta = EMAP(Nc, PR)                            (adiabatic efficiency map)
///   T2  = exit_temperature(T1, PR, eta, gamma)    (fan_detail.hpp) for W2 >= 0; T1 for reverse
///   dP1/dt = R·T1·(W1 − W2)/(8640·V)              (inlet volume, duct_node.hpp)
/// The maps are the user's: they may extend to pressure ratios below 1 and, beyond surge, to
/// negative (reverse) corrected flow, which the model then follows (the seed's reverse-flow
/// capability); the efficiency map is clamped to [0.05, 1]. An optional surge line
/// PR_surge(Nc) raises the warning "surge" whenever PR exceeds it.
///
/// ports   in:  w1 [lb/min] inflow to the inlet volume, t1 [deg R] inlet temperature, p2 [psia]
///              discharge pressure, n [rpm] speed, sh [lb/lb] (default 0)
///         out: w2 [lb/min] fan flow, t2 [deg R] discharge temperature, pr [1] P2/P1
///         state: p1 [psia] inlet pressure
/// params  flow_map (table2d: Nc [rpm] x PR -> corrected flow [lb/min]), efficiency_map
///         (table2d: Nc x PR -> eta), surge_line (table1d: Nc -> PR), use_surge_line [0/1],
///         volume [ft³] (> 0)

#include <cmath>

#include "easy/components/pneumatics/duct_node.hpp"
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
class compressor_map {
 public:
  static constexpr component_info info{"compressor_map", "FR", "easy"};

  static constexpr input<"w1", "lb/min"> w1{};
  static constexpr input<"t1", "degR"> t1{};
  static constexpr input<"p2", "psia"> p2{};
  static constexpr input<"n", "rpm"> n{};
  static constexpr input<"sh", "lb/lb", defaults_to(0.0)> sh{};
  static constexpr output<"w2", "lb/min", feedthrough<"t1", "p2", "n">> w2{};
  static constexpr output<"t2", "degR", feedthrough<"t1", "p2", "n", "sh">> t2{};
  static constexpr output<"pr", "1", feedthrough<"p2">> pr{};
  static constexpr state<"p1", "psia"> p1{};
  static constexpr port_list ports{w1, t1, p2, n, sh, w2, t2, pr, p1};

  struct params {
    table2d flow_map{{0.0, 10000.0}, {0.5, 2.0}, {0.0, 0.0, 100.0, 0.0}};  ///< Nc x PR -> Wc [lb/min]
    table2d efficiency_map{{0.0, 10000.0}, {0.5, 2.0}, {0.8, 0.8, 0.8, 0.8}};  ///< Nc x PR -> eta
    table1d surge_line{{0.0, 10000.0}, {1.0, 2.0}};  ///< Nc -> surge pressure ratio
    bool use_surge_line = false;                     ///< warn when PR exceeds the surge line
    T volume = 1;                                    ///< inlet volume [ft³]
  };
  static constexpr parameter_table<5> parameter_info{{{"flow_map", "table"},
                                                      {"efficiency_map", "table"},
                                                      {"surge_line", "table"},
                                                      {"use_surge_line", "0/1"},
                                                      {"volume", "ft^3"}}};

  explicit compressor_map(const params& p = {}) : p_(p) {
    require_finite(info, "volume", p.volume);
    require(info, p.volume > 0, "volume", p.volume, "the inlet volume must be positive");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    using std::sqrt;
    const T theta = c[t1] / detail::fan::t_std, delta = c[p1] / detail::fan::p_std;
    const T ratio = c[p2] / c[p1];
    const T nc = c[n] / sqrt(theta);
    const T wc = p_.flow_map(nc, ratio, warn_on_range(c, "map_range", "FR flow map"));
    const T w = wc * delta / sqrt(theta);
    c[w2] = w;
    c[pr] = ratio;
    const T eta = easy::clamp(T(p_.efficiency_map(nc, ratio, warn_on_range(c, "map_range", "FR efficiency map"))), 0.05, 1.0);
    const T g = humid_air_gamma(c[t1], c[sh], warn_through(c));
    c[t2] = value_of(w) >= 0 ? detail::fan::exit_temperature(T(c[t1]), ratio, eta, g) : T(c[t1]);
    if (p_.use_surge_line) {
      const double surge = value_of(p_.surge_line(nc));
      if (value_of(ratio) > surge)
        c.warn("surge", [&] {
          return std::string("FR: pressure ratio ") + detail::format_number(value_of(ratio)) +
                 " exceeds the surge line " + detail::format_number(surge);
        });
    }
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    const T r = humid_air_gas_constant(c[sh]);
    c.derivative(p1) = detail::duct::pressure_rate(r, T(c[t1]), T(c[w1] - c[w2]), p_.volume);
  }

 private:
  params p_;
};

}  // namespace easy
