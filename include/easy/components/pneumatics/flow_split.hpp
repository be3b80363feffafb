#pragma once
/// EASY FS, flow split (seed Vol. II §4.1.2): one inlet, two outlets; the node of a duct
/// (duct_node.hpp) whose outlet legs each have an effective area and a loss factor.
///
///   dP1/dt = R·T·(W1 − W2 − W3) / (8640·V)
///   W2 = FNFLOW(P1, P2, T1, A2, K2),   W3 = FNFLOW(P1, P3, T1, A3, K3)
///   T  = TW + (T1 − TW)·exp(−h·A_h/(60·|W1|·cp)),  h from HI at the inlet flow W1 and the
///        hydraulic diameter; both outlets leave at T.
/// The heat transfer uses the inlet flow (it is the flow through the node's body); the outlet
/// temperature therefore feeds through from w1 as well. Warning "temperature_change" above
/// 300 deg F.
///
/// ports   in:  w1 [lb/min], t1 [deg R], p2 [psia], p3 [psia], tw [deg R] (default 518.67),
///              sh [lb/lb] (default 0)
///         out: w2, w3 [lb/min] (feedthrough t1, p2/p3, sh), t2 [deg R] (feedthrough w1, t1, tw, sh)
///         state: p1 [psia]
/// params  volume [ft³], area2, area3 [in²], k2, k3 [1], diameter [in], heat_area [ft²],
///         length [ft]

#include "easy/components/flow/duct_flow.hpp"
#include "easy/components/pneumatics/duct_node.hpp"
#include "easy/components/properties/humid_air.hpp"
#include "easy/components/properties/warn.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class flow_split {
 public:
  static constexpr component_info info{"flow_split", "FS", "easy"};

  static constexpr input<"w1", "lb/min"> w1{};
  static constexpr input<"t1", "degR"> t1{};
  static constexpr input<"p2", "psia"> p2{};
  static constexpr input<"p3", "psia"> p3{};
  static constexpr input<"tw", "degR", defaults_to(518.67)> tw{};
  static constexpr input<"sh", "lb/lb", defaults_to(0.0)> sh{};
  static constexpr output<"w2", "lb/min", feedthrough<"t1", "p2", "sh">> w2{};
  static constexpr output<"w3", "lb/min", feedthrough<"t1", "p3", "sh">> w3{};
  static constexpr output<"t2", "degR", feedthrough<"w1", "t1", "tw", "sh">> t2{};
  static constexpr state<"p1", "psia"> p1{};
  static constexpr port_list ports{w1, t1, p2, p3, tw, sh, w2, w3, t2, p1};

  struct params {
    T volume = 1;     ///< V [ft³]
    T area2 = 1;      ///< outlet 2 effective area [in²]
    T k2 = 1;         ///< outlet 2 loss factor [1]
    T area3 = 1;      ///< outlet 3 effective area [in²]
    T k3 = 1;         ///< outlet 3 loss factor [1]
    T diameter = 2;   ///< hydraulic diameter [in]
    T heat_area = 0;  ///< heat-transfer area [ft²]
    T length = 1;     ///< heated length [ft]
  };
  static constexpr parameter_table<8> parameter_info{
      {{"volume", "ft^3"}, {"area2", "in^2"}, {"k2", "1"}, {"area3", "in^2"}, {"k3", "1"},
       {"diameter", "in"}, {"heat_area", "ft^2"}, {"length", "ft"}}};

  explicit flow_split(const params& p = {}) : p_(p) {
    detail::duct::validate_node(info, p);
    detail::duct::validate_leg(info, "area2", p.area2, "k2", p.k2);
    detail::duct::validate_leg(info, "area3", p.area3, "k3", p.k3);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto warn = warn_through(c);
    const T g = humid_air_gamma(c[t1], c[sh], warn);
    const T r = humid_air_gas_constant(c[sh], warn);
    c[w2] = duct_flow(c[p1], c[p2], c[t1], p_.area2, p_.k2, g, r, 1e-4, warn).w;
    c[w3] = duct_flow(c[p1], c[p3], c[t1], p_.area3, p_.k3, g, r, 1e-4, warn).w;
    const T tout = detail::duct::node_outlet_temperature(c, T(c[t1]), T(c[tw]), T(c[w1]), T(c[sh]), p_);
    c[t2] = tout;
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    const T r = humid_air_gas_constant(c[sh]);
    c.derivative(p1) = detail::duct::pressure_rate(r, T(c[t2]), T(c[w1] - c[w2] - c[w3]), p_.volume);
  }

 private:
  params p_;
};

}  // namespace easy
