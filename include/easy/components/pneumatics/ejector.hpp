#pragma once
/// EASY EJ, air ejector with a converging-diverging primary nozzle, subsonic or choked (seed
/// Vol. II §4.2.1): a 2-D table of flow ratio (total/primary) vs the pressure ratios
/// (total/secondary) and (primary/secondary).
///
///   W_p = FNFLOW(P_p, P_s, T_p, Cd·A_t, K = 1)   primary nozzle flow: the throat chokes when
///         P_s/P_p < 0.528; otherwise the nozzle exit pressure is the secondary supply pressure
///         (the seed: "for subsonic flow the exit pressure equals secondary supply pressure")
///   dP_p/dt = R·T_p·(W_in − W_p)/(8640·V)         the primary supply volume: for choked flow
///         its pressure settles where the nozzle passes the supplied flow (the seed: "upstream
///         pressure is computed to match flow"), W√T/(A P) = 0.532 lb/s·sqrt(R)/(in²·psia)
///   W_t = W_p·FR(P_t/P_s, P_p/P_s)                 total (discharge) flow
///   W_s = W_t − W_p                                secondary (entrained) flow
///   T_t = (W_p·T_p + W_s·T_s)/W_t  for W_s >= 0 (adiabatic mixing at constant cp), T_p when the
///         table gives a ratio below 1 (primary air spilling out of the secondary inlet)
/// P_t is the pressure the ejector discharges into (an input, the state of the downstream
/// volume; port convention duct_node.hpp).
///
/// ports   in:  w_in [lb/min] primary supply flow, tp [deg R] primary temperature, ps [psia]
///              secondary supply pressure, ts [deg R] secondary temperature, pt [psia]
///              discharge pressure, sh [lb/lb] (default 0)
///         out: wt [lb/min] total flow, wp [lb/min] primary nozzle flow, ws [lb/min] secondary
///              flow, tt [deg R] discharge temperature
///         state: pp [psia] primary pressure
/// params  flow_ratio (table2d: P_t/P_s x P_p/P_s -> W_t/W_p), throat_area [in²] (> 0),
///         discharge_coefficient [1] (0, 1], volume [ft³] (> 0)

#include "easy/components/flow/duct_flow.hpp"
#include "easy/components/pneumatics/duct_node.hpp"
#include "easy/components/properties/humid_air.hpp"
#include "easy/components/properties/warn.hpp"
#include "easy/components/tables/grid_table.hpp"
#include "easy/components/tables/table_range.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class ejector {
 public:
  static constexpr component_info info{"ejector", "EJ", "easy"};

  static constexpr input<"w_in", "lb/min"> w_in{};
  static constexpr input<"tp", "degR"> tp{};
  static constexpr input<"ps", "psia"> ps{};
  static constexpr input<"ts", "degR"> ts{};
  static constexpr input<"pt", "psia"> pt{};
  static constexpr input<"sh", "lb/lb", defaults_to(0.0)> sh{};
  static constexpr output<"wp", "lb/min", feedthrough<"tp", "ps", "sh">> wp{};
  static constexpr output<"wt", "lb/min", feedthrough<"tp", "ps", "pt", "sh">> wt{};
  static constexpr output<"ws", "lb/min", feedthrough<"tp", "ps", "pt", "sh">> ws{};
  static constexpr output<"tt", "degR", feedthrough<"tp", "ps", "ts", "pt", "sh">> tt{};
  static constexpr state<"pp", "psia"> pp{};
  static constexpr port_list ports{w_in, tp, ps, ts, pt, sh, wp, wt, ws, tt, pp};

  struct params {
    table2d flow_ratio{{1.0, 2.0}, {1.0, 10.0}, {1.0, 4.0, 1.0, 2.0}};  ///< Pt/Ps x Pp/Ps -> Wt/Wp
    T throat_area = 0.1;            ///< primary nozzle throat area [in²]
    T discharge_coefficient = 1;    ///< nozzle discharge coefficient
    T volume = 0.1;                 ///< primary supply volume [ft³]
  };
  static constexpr parameter_table<4> parameter_info{{{"flow_ratio", "table"},
                                                      {"throat_area", "in^2"},
                                                      {"discharge_coefficient", "1"},
                                                      {"volume", "ft^3"}}};

  explicit ejector(const params& p = {}) : p_(p) {
    require_finite(info, "throat_area", p.throat_area);
    require(info, p.throat_area > 0, "throat_area", p.throat_area, "the throat area must be positive");
    require_finite(info, "discharge_coefficient", p.discharge_coefficient);
    require(info, p.discharge_coefficient > 0 && p.discharge_coefficient <= 1,
            "discharge_coefficient", p.discharge_coefficient, "the discharge coefficient must be in (0, 1]");
    require_finite(info, "volume", p.volume);
    require(info, p.volume > 0, "volume", p.volume, "the primary volume must be positive");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto warn = warn_through(c);
    const T g = humid_air_gamma(c[tp], c[sh], warn);
    const T r = humid_air_gas_constant(c[sh], warn);
    const T w_p = duct_flow(c[pp], c[ps], c[tp], T(p_.discharge_coefficient * p_.throat_area),
                            T(1), g, r, 1e-4, warn).w;
    const T ratio = p_.flow_ratio(T(c[pt] / c[ps]), T(c[pp] / c[ps]),
                                  warn_on_range(c, "table_range", "EJ flow-ratio table"));
    const T w_t = w_p * ratio;
    const T w_s = w_t - w_p;
    c[wp] = w_p;
    c[wt] = w_t;
    c[ws] = w_s;
    c[tt] = value_of(w_s) >= 0 && value_of(w_t) > 0 ? T((w_p * c[tp] + w_s * c[ts]) / w_t) : T(c[tp]);
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    const T r = humid_air_gas_constant(c[sh]);
    c.derivative(pp) = detail::duct::pressure_rate(r, T(c[tp]), T(c[w_in] - c[wp]), p_.volume);
  }

 private:
  params p_;
};

}  // namespace easy
