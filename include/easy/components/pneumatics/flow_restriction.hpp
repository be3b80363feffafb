#pragma once
/// easy flow_restriction (easy's own; no seed id): a resistive element with no volume, FNFLOW
/// as a component. It turns a boundary pressure (engine bleed port, atmosphere) into the flow
/// into, or out of, the first or last volume of a network (port convention: duct_node.hpp).
///
///   W = FNFLOW(P1, P2, T1, A, K)    (duct_flow.hpp; negative when P2 > P1)
///
/// ports   in:  p1 [psia] upstream pressure, t1 [deg R] upstream temperature, p2 [psia]
///              downstream pressure, sh [lb/lb] (default 0)
///         out: w [lb/min] (feedthrough all), t2 [deg R] = t1 (adiabatic, feedthrough t1)
/// params  area [in²] effective area (> 0), k [1] loss factor (> 0)

#include "easy/components/flow/duct_flow.hpp"
#include "easy/components/pneumatics/duct_node.hpp"
#include "easy/components/properties/humid_air.hpp"
#include "easy/components/properties/warn.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class flow_restriction {
 public:
  static constexpr component_info info{"flow_restriction", "", "easy"};

  static constexpr input<"p1", "psia"> p1{};
  static constexpr input<"t1", "degR"> t1{};
  static constexpr input<"p2", "psia"> p2{};
  static constexpr input<"sh", "lb/lb", defaults_to(0.0)> sh{};
  static constexpr output<"w", "lb/min"> w{};
  static constexpr output<"t2", "degR", feedthrough<"t1">> t2{};
  static constexpr port_list ports{p1, t1, p2, sh, w, t2};

  struct params {
    T area = 1;  ///< effective flow area [in²]
    T k = 1;     ///< loss factor [velocity heads]
  };
  static constexpr parameter_table<2> parameter_info{{{"area", "in^2"}, {"k", "1"}}};

  explicit flow_restriction(const params& p = {}) : p_(p) {
    detail::duct::validate_leg(info, "area", p.area, "k", p.k);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto warn = warn_through(c);
    const T g = humid_air_gamma(c[t1], c[sh], warn);
    const T r = humid_air_gas_constant(c[sh], warn);
    c[w] = duct_flow(c[p1], c[p2], c[t1], p_.area, p_.k, g, r, 1e-4, warn).w;
    c[t2] = c[t1];
  }

 private:
  params p_;
};

}  // namespace easy
