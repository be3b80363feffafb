#pragma once
/// EASY AC, aerodynamic coefficients by table lookup (seed Vol. II §4.3.10): "the six basic
/// aerodynamic coefficients; lift, drag, pitch moment, roll moment and yaw moment as functions
/// of angle of attack (α) and the side force coefficient as a function of angle of side slip
/// (β)". One-dimensional tables (easy::table1d: binary search, Lagrange interpolation of degree
/// 1..7, clamped or extrapolated; see easy/components/tables/grid_table.hpp):
///
///   CL = cl_table(α)   CD = cd_table(α)   Cm = cm_table(α)   Cl = croll_table(α)
///   Cn = cn_table(α)   CY = cy_table(β)                          (α, β in deg)
///
/// The lift and drag are also given as the stability-axis force coefficients CX = -CD and
/// CZ = -CL (Etkin & Reid, "Dynamics of Flight", 3rd ed., 1996, §5.2), ready for OL's cx_add and
/// cz_add inputs with OL in stability axes; Cm goes to OL's cm_add, CY, Cl, Cn to DL's cy_add,
/// cl_add, cn_add (DL in stability axes: the rolling and yawing moments are about the
/// stability axes). Then OL and DL add the rate, alpha-dot and control derivatives to these
/// static nonlinear coefficients. A lookup outside its table raises the non-fatal warning
/// "<table>_range" (e.g. "cl_table_range").
///
/// ports   in:  alpha, beta [deg]
///         out: cl, cd, cm, croll, cn, cy [-]; cx_s, cz_s [-] (stability-axis CX = -CD,
///              CZ = -CL)
/// params  cl_table, cd_table, cm_table, croll_table, cn_table (table1d: α [deg] -> coefficient),
///         cy_table (table1d: β [deg] -> coefficient) [table]

#include "easy/components/tables/grid_table.hpp"
#include "easy/components/tables/table_range.hpp"
#include "easy/core/component.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class aero_coefficient_tables {
 public:
  static constexpr component_info info{"aero_coefficient_tables", "AC", "easy"};

  static constexpr input<"alpha", "deg"> alpha{};
  static constexpr input<"beta", "deg"> beta{};
  static constexpr output<"cl", "-", feedthrough<"alpha">> cl{};
  static constexpr output<"cd", "-", feedthrough<"alpha">> cd{};
  static constexpr output<"cm", "-", feedthrough<"alpha">> cm{};
  static constexpr output<"croll", "-", feedthrough<"alpha">> croll{};
  static constexpr output<"cn", "-", feedthrough<"alpha">> cn{};
  static constexpr output<"cy", "-", feedthrough<"beta">> cy{};
  static constexpr output<"cx_s", "-", feedthrough<"alpha">> cx_s{};
  static constexpr output<"cz_s", "-", feedthrough<"alpha">> cz_s{};
  static constexpr port_list ports{alpha, beta, cl, cd, cm, croll, cn, cy, cx_s, cz_s};

  /// A zero coefficient over ±90 deg: the default of every table.
  static table1d zero_table() { return table1d({-90, 90}, {0, 0}); }

  struct params {
    table1d cl_table = zero_table();     ///< α [deg] -> CL
    table1d cd_table = zero_table();     ///< α [deg] -> CD
    table1d cm_table = zero_table();     ///< α [deg] -> Cm
    table1d croll_table = zero_table();  ///< α [deg] -> Cl (rolling moment)
    table1d cn_table = zero_table();     ///< α [deg] -> Cn
    table1d cy_table = zero_table();     ///< β [deg] -> CY
  };
  static constexpr parameter_table<6> parameter_info{{{"cl_table", "table"},
                                                      {"cd_table", "table"},
                                                      {"cm_table", "table"},
                                                      {"croll_table", "table"},
                                                      {"cn_table", "table"},
                                                      {"cy_table", "table"}}};

  explicit aero_coefficient_tables(const params& p = {}) : p_(p) {}
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const T a = c[alpha];
    const T lift = p_.cl_table(a, warn_on_range(c, "cl_table_range", "AC lift table"));
    const T drag = p_.cd_table(a, warn_on_range(c, "cd_table_range", "AC drag table"));
    c[cl] = lift;
    c[cd] = drag;
    c[cx_s] = -drag;
    c[cz_s] = -lift;
    c[cm] = p_.cm_table(a, warn_on_range(c, "cm_table_range", "AC pitching-moment table"));
    c[croll] = p_.croll_table(a, warn_on_range(c, "croll_table_range", "AC rolling-moment table"));
    c[cn] = p_.cn_table(a, warn_on_range(c, "cn_table_range", "AC yawing-moment table"));
    c[cy] = p_.cy_table(c[beta], warn_on_range(c, "cy_table_range", "AC side-force table"));
  }

 private:
  params p_;
};

}  // namespace easy
