#pragma once
/// EASY DU, duct (seed Vol. II §4.1.1): a single-state duct whose only dynamic effect is flow
/// capacitance, pressure being the state; heat transfer to the duct wall; outlet flow through
/// an effective area with a loss factor K (FNFLOW).
///
///   dP1/dt = R·T2·(W1 − W2) / (8640·V)                        (duct_node.hpp)
///   W2     = FNFLOW(P1, P2, T1, A, K)                          (duct_flow.hpp)
///   T2     = TW + (T1 − TW)·exp(−h·A_h/(60·|W2|·cp))           (h from HI, cp from SHCP)
/// R and cp of humid air at the specific humidity sh. Warning "temperature_change" when
/// |T2 − T1| > 300 deg F (seed). Port convention: see duct_node.hpp (the duct owns the
/// pressure at its inlet, takes the downstream pressure, computes its outflow).
///
/// ports   in:  w1 [lb/min] inflow, t1 [deg R] inflow temperature, p2 [psia] pressure
///              downstream of the outlet, tw [deg R] wall temperature (default 518.67),
///              sh [lb water/lb dry air] specific humidity (default 0)
///         out: w2 [lb/min] outflow (feedthrough t1, p2, sh), t2 [deg R] outlet temperature
///         state: p1 [psia] duct pressure
/// params  volume [ft³] (> 0), area [in²] outlet effective area (> 0), k [1] loss factor (> 0),
///         diameter [in] hydraulic diameter (> 0), heat_area [ft²] (>= 0, 0 = adiabatic),
///         length [ft] heated length (> 0)

#include "easy/components/flow/duct_flow.hpp"
#include "easy/components/pneumatics/duct_node.hpp"
#include "easy/components/properties/humid_air.hpp"
#include "easy/components/properties/warn.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class duct {
 public:
  static constexpr component_info info{"duct", "DU", "easy"};

  static constexpr input<"w1", "lb/min"> w1{};
  static constexpr input<"t1", "degR"> t1{};
  static constexpr input<"p2", "psia"> p2{};
  static constexpr input<"tw", "degR", defaults_to(518.67)> tw{};
  static constexpr input<"sh", "lb/lb", defaults_to(0.0)> sh{};
  static constexpr output<"w2", "lb/min", feedthrough<"t1", "p2", "sh">> w2{};
  static constexpr output<"t2", "degR", feedthrough<"t1", "p2", "tw", "sh">> t2{};
  static constexpr state<"p1", "psia"> p1{};
  static constexpr port_list ports{w1, t1, p2, tw, sh, w2, t2, p1};

  struct params {
    T volume = 1;       ///< V, internal volume [ft³]
    T area = 1;         ///< A, outlet effective flow area [in²]
    T k = 1;            ///< K, outlet loss factor [velocity heads], 1 for an orifice
    T diameter = 2;     ///< hydraulic diameter for Re and h [in]
    T heat_area = 0;    ///< heat-transfer area [ft²], 0 for an adiabatic duct
    T length = 1;       ///< heated length for the laminar (Graetz) correlation [ft]
  };
  static constexpr parameter_table<6> parameter_info{{{"volume", "ft^3"}, {"area", "in^2"},
                                                      {"k", "1"}, {"diameter", "in"},
                                                      {"heat_area", "ft^2"}, {"length", "ft"}}};

  explicit duct(const params& p = {}) : p_(p) {
    detail::duct::validate_node(info, p);
    detail::duct::validate_leg(info, "area", p.area, "k", p.k);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto warn = warn_through(c);
    const T g = humid_air_gamma(c[t1], c[sh], warn);
    const T r = humid_air_gas_constant(c[sh], warn);
    const T w = duct_flow(c[p1], c[p2], c[t1], p_.area, p_.k, g, r, 1e-4, warn).w;
    c[w2] = w;
    const T tout = detail::duct::node_outlet_temperature(c, T(c[t1]), T(c[tw]), T(w), T(c[sh]), p_);
    c[t2] = tout;
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    const T r = humid_air_gas_constant(c[sh]);
    c.derivative(p1) = detail::duct::pressure_rate(r, T(c[t2]), T(c[w1] - c[w2]), p_.volume);
  }

 private:
  params p_;
};

}  // namespace easy
