#pragma once
/// EASY DV, valve in a duct (seed Vol. II §4.1.4): the duct node of DU (duct_node.hpp) whose
/// outlet is a butterfly, gate or globe valve (VLX, valve_flow.hpp).
///
///   dP1/dt = R·T2·(W1 − W2) / (8640·V)
///   W2     = VLX(type, opening, P1, P2, T1)
///   T2     = TW + (T1 − TW)·exp(−h·A_h/(60·|W2|·cp))
/// The opening (deg for a butterfly valve, fraction of full opening for gate and globe valves)
/// is an input, normally the output of a controller; outside its normal range VLX continues the
/// flow smoothly (and warns) so that steady-state searches converge.
///
/// ports   in:  w1 [lb/min], t1 [deg R], p2 [psia], opening [deg or 1], tw [deg R] (default
///              518.67), sh [lb/lb] (default 0)
///         out: w2 [lb/min] (feedthrough t1, p2, opening, sh), t2 [deg R]
///         state: p1 [psia]
/// params  volume [ft³], valve_type [code 1 butterfly, 2 gate, 3 globe], valve_diameter [in]
///         (bore or seat), poppet_diameter [in] (globe, >= seat), lift_max [in] (globe, 0 =
///         seat/4), diameter [in] hydraulic, heat_area [ft²], length [ft]

#include "easy/components/flow/valve_flow.hpp"
#include "easy/components/pneumatics/duct_node.hpp"
#include "easy/components/properties/humid_air.hpp"
#include "easy/components/properties/warn.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class duct_valve {
 public:
  static constexpr component_info info{"duct_valve", "DV", "easy"};

  static constexpr input<"w1", "lb/min"> w1{};
  static constexpr input<"t1", "degR"> t1{};
  static constexpr input<"p2", "psia"> p2{};
  static constexpr input<"opening", "deg|1"> opening{};
  static constexpr input<"tw", "degR", defaults_to(518.67)> tw{};
  static constexpr input<"sh", "lb/lb", defaults_to(0.0)> sh{};
  static constexpr output<"w2", "lb/min", feedthrough<"t1", "p2", "opening", "sh">> w2{};
  static constexpr output<"t2", "degR", feedthrough<"t1", "p2", "opening", "tw", "sh">> t2{};
  static constexpr state<"p1", "psia"> p1{};
  static constexpr port_list ports{w1, t1, p2, opening, tw, sh, w2, t2, p1};

  struct params {
    T volume = 1;                                 ///< V [ft³]
    valve_type type = valve_type::butterfly;      ///< VLX valve type (code)
    double valve_diameter = 2;                    ///< bore or seat diameter [in]
    double poppet_diameter = 0;                   ///< globe poppet diameter [in]
    double lift_max = 0;                          ///< globe full lift [in], 0: seat/4
    T diameter = 2;                               ///< hydraulic diameter [in]
    T heat_area = 0;                              ///< heat-transfer area [ft²]
    T length = 1;                                 ///< heated length [ft]
  };
  static constexpr parameter_table<8> parameter_info{
      {{"volume", "ft^3"}, {"type", "code"}, {"valve_diameter", "in"}, {"poppet_diameter", "in"},
       {"lift_max", "in"}, {"diameter", "in"}, {"heat_area", "ft^2"}, {"length", "ft"}}};

  explicit duct_valve(const params& p = {})
      : p_(p), geo_{p.type, p.valve_diameter, p.poppet_diameter, p.lift_max} {
    detail::duct::validate_node(info, p);
    validate_valve_geometry(info, geo_);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto warn = warn_through(c);
    const T g = humid_air_gamma(c[t1], c[sh], warn);
    const T r = humid_air_gas_constant(c[sh], warn);
    const T w = valve_flow(geo_, T(c[opening]), c[p1], c[p2], c[t1], g, r, warn).w;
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
  valve_geometry geo_;
};

}  // namespace easy
