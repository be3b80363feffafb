#pragma once
/// EASY FH, externally driven axial fan with stall/recovery hysteresis and a transition time
/// constant (seed Vol. II §4.2.2).
///
///   PR = P2/P1,  Nc = N/sqrt(theta),  theta = T1/518.67,  delta = P1/14.696
///   mode: normal -> stalled when PR > PR_stall; stalled -> normal when PR < PR_recover
///         (PR_recover < PR_stall: between them the mode depends on the history)
///   ds/dt = (m − s)/tau,  m = 1 stalled, 0 normal    (s: stalled fraction, 0..1)
///   W2 = ((1 − s)·WN(Nc, PR) + s·WS(Nc, PR))·delta/sqrt(theta)
///   T2 = exit_temperature(T1, PR, eta, gamma) for W2 >= 0, else T1    (fan_detail.hpp)
///   dP1/dt = R·T1·(W1 − W2)/(8640·V)
/// WN and WS are the normal and the stalled corrected-flow characteristics (lb/min). The mode
/// is a discrete state changed only in `update` (after each accepted step), which restarts the
/// integrator; the flow then moves between the two characteristics with time constant tau.
/// The seed's flowchart (Table 30) is lost; this is the behaviour its text describes.
///
/// ports   in:  w1 [lb/min], t1 [deg R], p2 [psia], n [rpm], sh [lb/lb] (default 0)
///         out: w2 [lb/min], t2 [deg R], pr [1], stalled [0/1] (the discrete mode)
///         states: p1 [psia] inlet pressure, s [1] stalled fraction
/// params  normal_map, stall_map (table2d: Nc [rpm] x PR -> corrected flow [lb/min]),
///         pr_stall [1], pr_recover [1] (< pr_stall), tau [s] (> 0), efficiency [1] (0, 1],
///         volume [ft³] (> 0), start_stalled [0/1]

#include <cmath>
#include <string>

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
class fan_hysteresis {
 public:
  static constexpr component_info info{"fan_hysteresis", "FH", "easy"};

  static constexpr input<"w1", "lb/min"> w1{};
  static constexpr input<"t1", "degR"> t1{};
  static constexpr input<"p2", "psia"> p2{};
  static constexpr input<"n", "rpm"> n{};
  static constexpr input<"sh", "lb/lb", defaults_to(0.0)> sh{};
  static constexpr output<"w2", "lb/min", feedthrough<"t1", "p2", "n">> w2{};
  static constexpr output<"t2", "degR", feedthrough<"t1", "p2", "n", "sh">> t2{};
  static constexpr output<"pr", "1", feedthrough<"p2">> pr{};
  static constexpr output<"stalled", "0/1", no_feedthrough> stalled{};
  static constexpr state<"p1", "psia"> p1{};
  static constexpr state<"s", "1"> s{};
  static constexpr port_list ports{w1, t1, p2, n, sh, w2, t2, pr, stalled, p1, s};

  struct params {
    table2d normal_map{{0.0, 10000.0}, {0.8, 1.5}, {0.0, 0.0, 120.0, 60.0}};  ///< Nc x PR -> Wc
    table2d stall_map{{0.0, 10000.0}, {0.8, 1.5}, {0.0, 0.0, 50.0, 30.0}};    ///< Nc x PR -> Wc
    T pr_stall = 1.3;          ///< stall when PR exceeds this
    T pr_recover = 1.15;       ///< recover when PR falls below this
    T tau = 0.2;               ///< transition time constant [s]
    T efficiency = 0.8;        ///< adiabatic efficiency
    T volume = 1;              ///< inlet volume [ft³]
    bool start_stalled = false;
  };
  static constexpr parameter_table<8> parameter_info{
      {{"normal_map", "table"}, {"stall_map", "table"}, {"pr_stall", "1"}, {"pr_recover", "1"},
       {"tau", "s"}, {"efficiency", "1"}, {"volume", "ft^3"}, {"start_stalled", "0/1"}}};

  explicit fan_hysteresis(const params& p = {}) : p_(p), stalled_(p.start_stalled) {
    require_finite(info, "pr_stall", p.pr_stall);
    require_finite(info, "pr_recover", p.pr_recover);
    require(info, p.pr_recover < p.pr_stall, "pr_recover", p.pr_recover,
            "the recovery pressure ratio must be below the stall pressure ratio");
    require_finite(info, "tau", p.tau);
    require(info, p.tau > 0, "tau", p.tau, "the transition time constant must be positive");
    detail::fan::validate_efficiency(info, "efficiency", p.efficiency);
    require_finite(info, "volume", p.volume);
    require(info, p.volume > 0, "volume", p.volume, "the inlet volume must be positive");
  }
  /// Rebinding to another scalar keeps the discrete mode.
  template <class U>
  explicit fan_hysteresis(const fan_hysteresis<U>& other)
      : fan_hysteresis(convert<U>(other.parameters())) {
    stalled_ = other.is_stalled();
  }
  [[nodiscard]] const params& parameters() const { return p_; }
  [[nodiscard]] bool is_stalled() const { return stalled_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    using std::sqrt;
    const T theta = c[t1] / detail::fan::t_std, delta = c[p1] / detail::fan::p_std;
    const T ratio = c[p2] / c[p1];
    const T nc = c[n] / sqrt(theta);
    const T wn = p_.normal_map(nc, ratio, warn_on_range(c, "map_range", "FH normal map"));
    const T ws = p_.stall_map(nc, ratio, warn_on_range(c, "map_range", "FH stall map"));
    const T w = ((1 - c[s]) * wn + c[s] * ws) * delta / sqrt(theta);
    c[w2] = w;
    c[pr] = ratio;
    c[stalled] = T(stalled_ ? 1.0 : 0.0);
    const T g = humid_air_gamma(c[t1], c[sh], warn_through(c));
    c[t2] = value_of(w) >= 0 ? detail::fan::exit_temperature(T(c[t1]), ratio, p_.efficiency, g)
                             : T(c[t1]);
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    const T r = humid_air_gas_constant(c[sh]);
    c.derivative(p1) = detail::duct::pressure_rate(r, T(c[t1]), T(c[w1] - c[w2]), p_.volume);
    c.derivative(s) = ((stalled_ ? 1.0 : 0.0) - c[s]) / p_.tau;
  }
  /// The hysteresis latch: stall above pr_stall, recover below pr_recover.
  template <class Ctx>
  bool update(Ctx& c) {
    const double ratio = value_of(c[p2]) / value_of(c[p1]);
    if (!stalled_ && ratio > value_of(p_.pr_stall)) {
      stalled_ = true;
      c.warn("stall", [&] {
        return std::string("FH: the fan stalls at pressure ratio ") + detail::format_number(ratio);
      });
      return true;
    }
    if (stalled_ && ratio < value_of(p_.pr_recover)) {
      stalled_ = false;
      return true;
    }
    return false;
  }

 private:
  template <class U>
  static params convert(const typename fan_hysteresis<U>::params& o) {
    return {o.normal_map, o.stall_map, T(value_of(o.pr_stall)), T(value_of(o.pr_recover)),
            T(value_of(o.tau)), T(value_of(o.efficiency)), T(value_of(o.volume)), o.start_stalled};
  }
  params p_;
  bool stalled_ = false;
};

}  // namespace easy
