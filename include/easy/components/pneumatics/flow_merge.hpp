#pragma once
/// EASY MG, flow merge (seed Vol. II §4.1.3): two inlets, one outlet; the node of a duct
/// (duct_node.hpp) with an outlet leg of effective area A3 and loss factor K3.
///
///   dP/dt = R·T3·(W1 + W2 − W3) / (8640·V)
///   W3    = FNFLOW(P, P3, Tm, A3, K3)
///   Tm    = (|W1|·T1 + |W2|·T2 + e·(T1 + T2)/2) / (|W1| + |W2| + e),  e = 1e-9 lb/min
///           (adiabatic mixing at constant cp; e only keeps Tm defined when both flows vanish)
///   T3    = TW + (Tm − TW)·exp(−h·A_h/(60·|W3|·cp)),  h from HI
/// Warning "temperature_change" when |T3 − Tm| > 300 deg F.
///
/// ports   in:  w1, w2 [lb/min] inflows, t1, t2 [deg R] their temperatures, p3 [psia] pressure
///              downstream of the outlet, tw [deg R] (default 518.67), sh [lb/lb] (default 0)
///         out: w3 [lb/min], t3 [deg R] (both feed through from w1, w2, t1, t2, p3, sh; t3 also tw)
///         state: p [psia] junction pressure (the pressure at inlet ports 1 and 2)
/// params  volume [ft³], area3 [in²], k3 [1], diameter [in], heat_area [ft²], length [ft]

#include "easy/components/flow/duct_flow.hpp"
#include "easy/components/pneumatics/duct_node.hpp"
#include "easy/components/properties/humid_air.hpp"
#include "easy/components/properties/warn.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class flow_merge {
 public:
  static constexpr component_info info{"flow_merge", "MG", "easy"};

  static constexpr input<"w1", "lb/min"> w1{};
  static constexpr input<"t1", "degR"> t1{};
  static constexpr input<"w2", "lb/min"> w2{};
  static constexpr input<"t2", "degR"> t2{};
  static constexpr input<"p3", "psia"> p3{};
  static constexpr input<"tw", "degR", defaults_to(518.67)> tw{};
  static constexpr input<"sh", "lb/lb", defaults_to(0.0)> sh{};
  static constexpr output<"w3", "lb/min", feedthrough<"w1", "w2", "t1", "t2", "p3", "sh">> w3{};
  static constexpr output<"t3", "degR", feedthrough<"w1", "w2", "t1", "t2", "p3", "tw", "sh">> t3{};
  static constexpr state<"p", "psia"> p{};
  static constexpr port_list ports{w1, t1, w2, t2, p3, tw, sh, w3, t3, p};

  struct params {
    T volume = 1;     ///< V [ft³]
    T area3 = 1;      ///< outlet effective area [in²]
    T k3 = 1;         ///< outlet loss factor [1]
    T diameter = 2;   ///< hydraulic diameter [in]
    T heat_area = 0;  ///< heat-transfer area [ft²]
    T length = 1;     ///< heated length [ft]
  };
  static constexpr parameter_table<6> parameter_info{{{"volume", "ft^3"}, {"area3", "in^2"},
                                                      {"k3", "1"}, {"diameter", "in"},
                                                      {"heat_area", "ft^2"}, {"length", "ft"}}};

  explicit flow_merge(const params& p = {}) : p_(p) {
    detail::duct::validate_node(info, p);
    detail::duct::validate_leg(info, "area3", p.area3, "k3", p.k3);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto warn = warn_through(c);
    constexpr double e = 1e-9;
    const T a1 = easy::abs(T(c[w1])), a2 = easy::abs(T(c[w2]));
    const T tm = T((a1 * c[t1] + a2 * c[t2] + e * 0.5 * (c[t1] + c[t2])) / (a1 + a2 + e));
    const T g = humid_air_gamma(tm, c[sh], warn);
    const T r = humid_air_gas_constant(c[sh], warn);
    const T w = duct_flow(c[p], c[p3], tm, p_.area3, p_.k3, g, r, 1e-4, warn).w;
    c[w3] = w;
    const T tout = detail::duct::node_outlet_temperature(c, T(tm), T(c[tw]), T(w), T(c[sh]), p_);
    c[t3] = tout;
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    const T r = humid_air_gas_constant(c[sh]);
    c.derivative(p) = detail::duct::pressure_rate(r, T(c[t3]), T(c[w1] + c[w2] - c[w3]), p_.volume);
  }

 private:
  params p_;
};

}  // namespace easy
