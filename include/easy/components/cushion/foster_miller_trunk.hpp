#pragma once
/// EASY FM, the Foster-Miller inelastic trunk in the EASY mode (seed Vol. II §4.6.3, §3.8): the
/// Foster-Miller Associates ACLS model for NASA (heave, pitch and roll of a vehicle on an
/// inelastic trunk; Boghani, Captain, Wormley, NASA CR-2917, 1978, and CR-2550, 1975) as an
/// ordinary component for steady state, linear analysis and simulation. The FMA reports are not
/// available: the model is derived from the seed's descriptions and first principles, reusing
/// the cushion family's chambers, orifices and periphery (docs/cushion.md, "Foster-Miller trunk
/// FM", lists every assumption). The Foster-Miller mode is its own heave-pitch-roll body
/// (foster_miller/fm_body.hpp, wired to FM in foster_miller/fm_vehicle.hpp) and the static
/// analysis STATIC (foster_miller/fm_static.hpp).
///
/// Routines (include/easy/components/cushion/foster_miller/):
///   SEGMNT, TRUNK, HYCURV, SHAPE1, SHAPE2, CDVCHP   fm_geometry.hpp  racetrack segments; circular
///       sections; side free height H(λ) a user polynomial; frozen ends; volumes; ∂V/∂λ
///   ROTATE, COORDN, PROFILE, CLRNCE                fm_ground.hpp    segment heights over TERRA
///   FMFAN, DYNFAN                                  fm_fan.hpp       fan polynomials W(p), p(W)
///   VALVE                                          fm_valve.hpp     spring poppet relief valve
///   FLOW, FORCE, STEQU                             fm_flow.hpp      orifices, loads, pressure rates
///   PARAMS                                         `params` below   the documented defaults
///
/// Equations: chambers (eq. S1 of fm_flow.hpp)
///   (V_t/n)·ṗ_t + P_t·(V̇_t + ∂V_t/∂λ·λ̇) = R·T·(W_fan − W_jet − W_perf − W_relief)/60
///   (V_c/n)·ṗ_c + P_c·(V̇_c + ∂V_c/∂λ·λ̇) = R·T·(W_jet − W_leak)/60
/// fan, static mode (foster_miller_trunk): W_fan = FMFAN(p_t); dynamic mode
/// (foster_miller_trunk_dynamic_fan): W_fan is a state, dW_fan/dt = 60 g (A_d/L_d)(DYNFAN(W_fan) − p_t).
///
/// ports   in:  h [ft] c.g. height over the terrain datum; zd [ft/s] earth-down velocity;
///              pit [deg]; pitd [deg/s]; rol [deg] (default 0); rold [deg/s] (default 0);
///              x [ft] runway position (default 0); u [ft/s] runway speed (default 0);
///              fan_speed [-] fan speed / design speed (default 1); t_fan [deg R] supply
///              temperature (default 518.67); p_amb [psia] (default 14.696)
///         state: pt, pc [psfg] trunk and cushion gauge pressures;
///              wf [lb/min] fan flow (dynamic-fan variant only)
///         out: pt_abs, pc_abs [psia]; vt, vc [ft³]; vt_rate, vc_rate [ft³/s] (at fixed λ);
///              dvt_dlambda, dvc_dlambda [ft³] (CDVCHP); fx, fy, fz [lb]; mx, my, mz [ft·lb];
///              lift [lb] (pressure part of the vertical reaction, p_c A_c + p_t A_fp, as TK);
///              a_fp, a_c [ft²]; lambda [-] = pc/pt;
///              h_side [ft] (HYCURV); w_supply [lb/min] fan flow into the trunk; p_fan [psfg]
///              fan exit pressure; w_jet, w_leak, w_perf, w_relief [lb/min]; valve_area [in²];
///              fan_power [hp] theoretical air power W/(60 ρ_a)·p_fan/550
/// OUTFM (time outputs) should record: pt, pc, (wf), lambda, h_side, lift, fz, my, mx, a_fp, a_c,
///              w_supply, p_fan, w_jet, w_leak, w_perf, w_relief, valve_area, vt, vc, fan_power.
/// params  see `params` (units and meaning on each field; parameter_meaning for FMWRIT)

#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "easy/components/cushion/detail/chamber.hpp"
#include "easy/components/cushion/detail/periphery.hpp"
#include "easy/components/cushion/foster_miller/fm_fan.hpp"
#include "easy/components/cushion/foster_miller/fm_flow.hpp"
#include "easy/components/cushion/foster_miller/fm_geometry.hpp"
#include "easy/components/cushion/foster_miller/fm_ground.hpp"
#include "easy/components/cushion/foster_miller/fm_valve.hpp"
#include "easy/components/environment/terrain.hpp"
#include "easy/components/properties/humid_air.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

namespace foster_miller {
/// g [ft/s²] for the fan duct (eq. F3).
inline constexpr double gravity_ft_s2 = 9.80665 / 0.3048;

/// Everything one FM evaluation produces (the component's outputs and the STEQU rates).
template <class T>
struct trunk_point {
  shape_totals<T> shape{};
  flows<T> flow{};
  detail::cushion::body_loads<T> loads{};
  T lift{}, lambda{}, h_side{}, w_supply{}, p_fan{}, valve_area{}, fan_power{};
  T pt_rate{}, pc_rate{}, wf_rate{};
};
/// PARAMS: the defaults are a small test vehicle's trunk (12 ft × 6 ft racetrack, ~3,200 lb).
template <class T>
struct trunk_params {
  foster_miller::planform plan{};       ///< SEGMNT: racetrack planform and segment counts
  foster_miller::trunk_shape shape{};   ///< TRUNK, HYCURV: side and end circles, H(λ)
  double ceiling_z = 1.0;               ///< depth of the cushion ceiling below the c.g. [ft]
  double cushion_volume = 2.0;          ///< V_c0, cushion volume outside the model [ft³] (>= 0)
  double trunk_volume = 1.0;            ///< V_t0, plenum volume of the trunk [ft³] (>= 0)
  T polytropic_n = 1.4;                 ///< n, 1 (isothermal) .. 1.67 [-]
  double side_jet_area = 1.0;           ///< jet holes into the cushion per ft of side segment [in²/ft]
  double end_jet_area = 1.0;            ///< ... per ft of end segment [in²/ft]
  double hole_density = 0;              ///< footprint holes per ft² of flattened membrane [in²/ft²]
  T cd_jet = 0.6;                       ///< discharge coefficient of the jets [-] (0..1)
  T cd_gap = 0.6;                       ///< of the daylight gap [-] (0..1)
  T cd_footprint = 0.3;                 ///< of the footprint holes through the film [-] (0..1)
  T cd_relief = 0.6;                    ///< of the relief valve [-] (0..1)
  T film_gap = 0.002;                   ///< air-film clearance added to every segment's gap [ft] (>= 0)
  std::vector<double> fan_static{45.0, -0.225};       ///< FMFAN a_k: W = Σ a_k p^k [lb/min, psf]
  std::vector<double> fan_dynamic{200.0, -200.0 / 45};///< DYNFAN b_k: p = Σ b_k W^k [psf, lb/min]
  double duct_length = 4.0;             ///< L_d, fan duct length [ft] (> 0, dynamic fan)
  double duct_area = 0.5;               ///< A_d, fan duct area [ft²] (> 0, dynamic fan)
  foster_miller::relief_valve valve{};  ///< VALVE: poppet dimensions (diameter 0: none)
  T damping = 500;                      ///< trunk damping per ft² of footprint [lb·s/ft³] (>= 0)
  T friction = 0;                       ///< μ, runway friction of the footprint [-] (0..2)
  T friction_speed = 0.5;               ///< u_s, friction fade speed [ft/s] (> 0)
  terrain_params<double> ground{};      ///< PROFILE: the runway (TERRA), flat by default
};
}  // namespace foster_miller

template <class T = double, bool DynamicFan = false>
class basic_foster_miller_trunk {
 public:
  static constexpr component_info info{"foster_miller_trunk", "FM"};

  static constexpr input<"h", "ft"> h{};
  static constexpr input<"zd", "ft/s"> zd{};
  static constexpr input<"pit", "deg"> pit{};
  static constexpr input<"pitd", "deg/s"> pitd{};
  static constexpr input<"rol", "deg", defaults_to(0)> rol{};
  static constexpr input<"rold", "deg/s", defaults_to(0)> rold{};
  static constexpr input<"x", "ft", defaults_to(0)> x{};
  static constexpr input<"u", "ft/s", defaults_to(0)> u{};
  static constexpr input<"fan_speed", "-", defaults_to(1)> fan_speed{};
  static constexpr input<"t_fan", "degR", defaults_to(518.67)> t_fan{};
  static constexpr input<"p_amb", "psia", defaults_to(14.696)> p_amb{};

  static constexpr state<"pt", "psfg"> pt{};
  static constexpr state<"pc", "psfg"> pc{};
  static constexpr state<"wf", "lb/min"> wf{};

  using motion = feedthrough<"h", "zd", "pit", "pitd", "rol", "rold", "x", "u", "fan_speed", "t_fan", "p_amb">;
  static constexpr output<"pt_abs", "psia", feedthrough<"p_amb">> pt_abs{};
  static constexpr output<"pc_abs", "psia", feedthrough<"p_amb">> pc_abs{};
  static constexpr output<"vt", "ft^3", motion> vt{};
  static constexpr output<"vc", "ft^3", motion> vc{};
  static constexpr output<"vt_rate", "ft^3/s", motion> vt_rate{};
  static constexpr output<"vc_rate", "ft^3/s", motion> vc_rate{};
  static constexpr output<"dvt_dlambda", "ft^3", motion> dvt_dlambda{};
  static constexpr output<"dvc_dlambda", "ft^3", motion> dvc_dlambda{};
  static constexpr output<"fx", "lb", motion> fx{};
  static constexpr output<"fy", "lb", motion> fy{};
  static constexpr output<"fz", "lb", motion> fz{};
  static constexpr output<"mx", "ft*lb", motion> mx{};
  static constexpr output<"my", "ft*lb", motion> my{};
  static constexpr output<"mz", "ft*lb", motion> mz{};
  static constexpr output<"lift", "lb", motion> lift{};
  static constexpr output<"a_fp", "ft^2", motion> a_fp{};
  static constexpr output<"a_c", "ft^2", motion> a_c{};
  static constexpr output<"lambda", "-", no_feedthrough> lambda{};
  static constexpr output<"h_side", "ft", no_feedthrough> h_side{};
  static constexpr output<"w_supply", "lb/min", feedthrough<"fan_speed">> w_supply{};
  static constexpr output<"p_fan", "psfg", feedthrough<"fan_speed">> p_fan{};
  static constexpr output<"w_jet", "lb/min", motion> w_jet{};
  static constexpr output<"w_leak", "lb/min", motion> w_leak{};
  static constexpr output<"w_perf", "lb/min", motion> w_perf{};
  static constexpr output<"w_relief", "lb/min", feedthrough<"t_fan", "p_amb">> w_relief{};
  static constexpr output<"valve_area", "in^2", no_feedthrough> valve_area{};
  static constexpr output<"fan_power", "hp", motion> fan_power{};

  static constexpr auto ports = [] {
    if constexpr (DynamicFan)
      return port_list{h,      zd,      pit,         pitd,        rol,  rold, x,  u,    fan_speed, t_fan,
                       p_amb,  pt,      pc,          wf,          pt_abs, pc_abs, vt, vc, vt_rate, vc_rate,
                       dvt_dlambda, dvc_dlambda, fx, fy, fz, mx, my, mz, lift, a_fp, a_c, lambda, h_side,
                       w_supply, p_fan, w_jet, w_leak, w_perf, w_relief, valve_area, fan_power};
    else
      return port_list{h,      zd,      pit,         pitd,        rol,  rold, x,  u,    fan_speed, t_fan,
                       p_amb,  pt,      pc,          pt_abs, pc_abs, vt, vc, vt_rate, vc_rate,
                       dvt_dlambda, dvc_dlambda, fx, fy, fz, mx, my, mz, lift, a_fp, a_c, lambda, h_side,
                       w_supply, p_fan, w_jet, w_leak, w_perf, w_relief, valve_area, fan_power};
  }();

  /// PARAMS (shared by the static- and dynamic-fan variants).
  using params = foster_miller::trunk_params<T>;
  static constexpr parameter_table<23> parameter_info{{{"plan", "table"},
                                                       {"shape", "table"},
                                                       {"ceiling_z", "ft"},
                                                       {"cushion_volume", "ft^3"},
                                                       {"trunk_volume", "ft^3"},
                                                       {"polytropic_n", "-"},
                                                       {"side_jet_area", "in^2/ft"},
                                                       {"end_jet_area", "in^2/ft"},
                                                       {"hole_density", "in^2/ft^2"},
                                                       {"cd_jet", "-"},
                                                       {"cd_gap", "-"},
                                                       {"cd_footprint", "-"},
                                                       {"cd_relief", "-"},
                                                       {"film_gap", "ft"},
                                                       {"fan_static", "table"},
                                                       {"fan_dynamic", "table"},
                                                       {"duct_length", "ft"},
                                                       {"duct_area", "ft^2"},
                                                       {"valve", "table"},
                                                       {"damping", "lb*s/ft^3"},
                                                       {"friction", "-"},
                                                       {"friction_speed", "ft/s"},
                                                       {"ground", "table"}}};
  /// One short meaning per parameter, in parameter_info's order (the FMWRIT input listing).
  static constexpr std::array<std::string_view, 23> parameter_meaning{
      "racetrack planform: centre, side length, half-width, attachment depth, segments (SEGMNT)",
      "side and end circle radii, end centre depth, side height polynomial H(lambda) (TRUNK, HYCURV)",
      "depth of the cushion ceiling below the c.g.",
      "cushion volume outside the model",
      "trunk plenum volume outside the segments",
      "polytropic exponent of both chambers",
      "jet area into the cushion per foot of side segment",
      "jet area into the cushion per foot of end segment",
      "footprint hole area per square foot of flattened trunk",
      "discharge coefficient of the jets",
      "discharge coefficient of the daylight gap",
      "discharge coefficient of the footprint holes",
      "discharge coefficient of the relief valve",
      "air-film clearance added to every segment's daylight gap",
      "static fan polynomial, flow from pressure (FMFAN)",
      "dynamic fan polynomial, pressure from flow (DYNFAN)",
      "fan duct length (dynamic fan inertia)",
      "fan duct area (dynamic fan inertia)",
      "relief valve: seat diameter, cracking pressure, spring rate, largest lift (VALVE)",
      "trunk damping per square foot of footprint",
      "runway friction coefficient of the footprint",
      "speed below which runway friction fades",
      "runway profile (PROFILE, TERRA)"};

  explicit basic_foster_miller_trunk(const params& p = {}) : p_(p) {
    foster_miller::check_planform(info, p.plan);
    foster_miller::check_trunk_shape(info, p.shape);
    ring_ = detail::cushion::periphery(info, foster_miller::segmnt(p.plan), 2, 1e-6);
    ground_ = terrain_profile<double>(p.ground);
    require(info, std::isfinite(p.ceiling_z), "ceiling_z", p.ceiling_z, "must be a finite number");
    require(info, std::isfinite(p.cushion_volume) && p.cushion_volume >= 0, "cushion_volume", p.cushion_volume,
            "the extra cushion volume must be a non-negative number of ft³");
    require(info, std::isfinite(p.trunk_volume) && p.trunk_volume >= 0, "trunk_volume", p.trunk_volume,
            "the trunk plenum volume must be a non-negative number of ft³");
    require(info, value_of(p.polytropic_n) >= 1 && value_of(p.polytropic_n) <= 1.67, "polytropic_n",
            p.polytropic_n, "the polytropic exponent must lie in [1, 1.67]");
    for (const auto& [nm, v] : {std::pair{"side_jet_area", p.side_jet_area}, std::pair{"end_jet_area", p.end_jet_area}})
      require(info, std::isfinite(v) && v >= 0, nm, v, "the jet area per foot must be a non-negative number of in²/ft");
    require(info, std::isfinite(p.hole_density) && p.hole_density >= 0 && p.hole_density <= 144, "hole_density",
            p.hole_density, "the footprint hole area per ft² must lie in [0, 144] in²/ft²");
    const std::pair<const char*, T> cds[] = {{"cd_jet", p.cd_jet}, {"cd_gap", p.cd_gap},
                                             {"cd_footprint", p.cd_footprint}, {"cd_relief", p.cd_relief}};
    for (const auto& [nm, v] : cds)
      require(info, value_of(v) >= 0 && value_of(v) <= 1, nm, v, "a discharge coefficient must lie in [0, 1]");
    require(info, value_of(p.film_gap) >= 0 && value_of(p.film_gap) < 1, "film_gap", p.film_gap,
            "the film clearance must lie in [0, 1) ft");
    foster_miller::check_fan_polynomial(info, "fan_static", p.fan_static);
    foster_miller::check_fan_polynomial(info, "fan_dynamic", p.fan_dynamic);
    require(info, std::isfinite(p.duct_length) && p.duct_length > 0, "duct_length", p.duct_length,
            "the fan duct length must be positive");
    require(info, std::isfinite(p.duct_area) && p.duct_area > 0, "duct_area", p.duct_area,
            "the fan duct area must be positive");
    foster_miller::check_relief_valve(info, p.valve);
    require(info, value_of(p.damping) >= 0 && is_finite(p.damping), "damping", p.damping,
            "the trunk damping must be a non-negative number of lb·s/ft³");
    require(info, value_of(p.friction) >= 0 && value_of(p.friction) <= 2, "friction", p.friction,
            "the friction coefficient must lie in [0, 2]");
    require(info, value_of(p.friction_speed) > 0 && is_finite(p.friction_speed), "friction_speed",
            p.friction_speed, "the friction fade speed must be positive");
  }
  [[nodiscard]] const params& parameters() const { return p_; }
  [[nodiscard]] const detail::cushion::periphery& periphery() const { return ring_; }

  /// One evaluation at the given pose (angles in rad), gauge pressures [psf], fan state wf
  /// [lb/min] (ignored by the static-fan variant), fan speed ratio, supply temperature [deg R]
  /// and ambient pressure [psia]: SHAPE2, FLOW, FORCE and STEQU. Throws easy::fatal_error
  /// naming `instance` when a volume is not positive.
  [[nodiscard]] foster_miller::trunk_point<T> evaluate(const foster_miller::vehicle_pose<T>& v, const T& ptg,
                                                       const T& pcg, const T& wfan, const T& speed, const T& temp,
                                                       const T& pa, std::string_view instance = "") const {
    namespace dc = detail::cushion;
    namespace fm = foster_miller;
    fm::trunk_point<T> r;
    r.lambda = value_of(ptg) > 0 ? T(pcg / ptg) : T(0);
    using std::cos;
    using std::sin;
    const dc::attitude<T> a{T(sin(v.theta)), T(cos(v.theta)), T(sin(v.phi)), T(cos(v.phi))};
    const T fade = v.u / sqrt_of(T(v.u * v.u + p_.friction_speed * p_.friction_speed));
    T jet = 0, holes = 0, trunk_lift = 0;
    r.shape = fm::shape2(ring_, p_.shape, p_.ceiling_z, p_.cushion_volume, p_.trunk_volume, ground_, v, r.lambda,
                         [&](const fm::segment_view<T>& s) {
                           const double w = s.element.width;
                           jet += w * (s.element.type == 0 ? p_.side_jet_area : p_.end_jet_area);
                           holes += w * s.s.footprint * p_.hole_density;
                           trunk_lift += fm::force(r.loads, a, s.s.footprint, w, ptg, s.local.hdot, p_.damping,
                                                   p_.friction, fade, s.element.x, s.element.y,
                                                   s.element.attach_z, s.local.h);
                           if (!(value_of(s.s.area) > 0) || !is_finite(s.s.area)) crushed(instance, s.index, s.local.h);
                         });
    if (!(value_of(r.shape.vc) > 0) || !(value_of(r.shape.vt) > 0)) crushed(instance, ring_.size(), r.shape.ceiling_h);
    fm::force_cushion(r.loads, a, pcg, r.shape.a_c, r.shape.ac_x, r.shape.ac_y);
    r.lift = trunk_lift + pcg * r.shape.a_c;
    r.h_side = fm::hycurv(p_.shape.side_height, r.lambda).height;
    // Fan: FMFAN (static) or DYNFAN (dynamic).
    if constexpr (DynamicFan) {
      r.w_supply = wfan;
      r.p_fan = fm::fan_dynamic_pressure(p_.fan_dynamic, wfan, speed);
      r.wf_rate = fm::fan_flow_rate(p_.duct_length, p_.duct_area, T(r.p_fan - ptg), fm::gravity_ft_s2);
    } else {
      r.w_supply = fm::fan_static_flow(p_.fan_static, ptg, speed);
      r.p_fan = ptg;
    }
    r.valve_area = fm::valve_area(p_.valve, ptg);
    const T ptp = pa + ptg / dc::psf_per_psi, pcp = pa + pcg / dc::psf_per_psi;
    const T gap = r.shape.gap_area + p_.film_gap * ring_.perimeter();
    r.flow = fm::flow(ptp, pcp, pa, temp, T(p_.cd_jet * jet), T(p_.cd_gap * gap), T(p_.cd_footprint * holes),
                      T(p_.cd_relief * r.valve_area));
    const T rho_a = pa * dc::psf_per_psi / (gas_constant_dry_air * temp);
    r.fan_power = r.w_supply / (60.0 * rho_a) * r.p_fan / 550.0;
    const T wt = (r.w_supply - r.flow.w_jet - r.flow.w_perf - r.flow.w_relief) / 60.0;
    const T wc = (r.flow.w_jet - r.flow.w_leak) / 60.0;
    const auto rates = fm::stequ(p_.polytropic_n, T(ptp * dc::psf_per_psi), T(pcp * dc::psf_per_psi), ptg, r.lambda,
                                 r.shape.vt, r.shape.vc, r.shape.vt_rate, r.shape.vc_rate, r.shape.dvt_dlambda,
                                 r.shape.dvc_dlambda, wt, wc, temp, gas_constant_dry_air);
    r.pt_rate = rates.pt;
    r.pc_rate = rates.pc;
    return r;
  }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const auto r = evaluate_at(c);
    c[pt_abs] = c[p_amb] + c[pt] / detail::cushion::psf_per_psi;
    c[pc_abs] = c[p_amb] + c[pc] / detail::cushion::psf_per_psi;
    c[vt] = r.shape.vt;
    c[vc] = r.shape.vc;
    c[vt_rate] = r.shape.vt_rate;
    c[vc_rate] = r.shape.vc_rate;
    c[dvt_dlambda] = r.shape.dvt_dlambda;
    c[dvc_dlambda] = r.shape.dvc_dlambda;
    c[fx] = r.loads.fx;
    c[fy] = r.loads.fy;
    c[fz] = r.loads.fz;
    c[mx] = r.loads.mx;
    c[my] = r.loads.my;
    c[mz] = r.loads.mz;
    c[lift] = r.lift;
    c[a_fp] = r.shape.a_fp;
    c[a_c] = r.shape.a_c;
    c[lambda] = r.lambda;
    c[h_side] = r.h_side;
    c[w_supply] = r.w_supply;
    c[p_fan] = r.p_fan;
    c[w_jet] = r.flow.w_jet;
    c[w_leak] = r.flow.w_leak;
    c[w_perf] = r.flow.w_perf;
    c[w_relief] = r.flow.w_relief;
    c[valve_area] = r.valve_area;
    c[fan_power] = r.fan_power;
  }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    const auto r = evaluate_at(c);
    c.derivative(pt) = r.pt_rate;
    c.derivative(pc) = r.pc_rate;
    if constexpr (DynamicFan) c.derivative(wf) = r.wf_rate;
  }

 private:
  template <class Ctx>
  foster_miller::trunk_point<T> evaluate_at(Ctx& c) const {
    const foster_miller::vehicle_pose<T> v{c[h],
                                           c[zd],
                                           T(c[pit] * rad_per_deg),
                                           T(c[rol] * rad_per_deg),
                                           T(c[pitd] * rad_per_deg),
                                           T(c[rold] * rad_per_deg),
                                           c[x],
                                           c[u]};
    T wfan = T(0);
    if constexpr (DynamicFan) wfan = c[wf];
    return evaluate(v, T(c[pt]), T(c[pc]), wfan, T(c[fan_speed]), T(c[t_fan]), T(c[p_amb]), c.instance());
  }

  static T sqrt_of(const T& v) {
    using std::sqrt;
    return sqrt(v);
  }

  [[noreturn]] void crushed(std::string_view instance, std::size_t j, const T& hh) const {
    const std::string where = j < ring_.size() ? "segment " + std::to_string(j) : std::string("the cushion");
    throw fatal_error(std::string(info.name) + " \"" + std::string(instance) + "\": " + where +
                      " is crushed (local height " + detail::format_number(value_of(hh)) +
                      " ft): its volume is not positive; the model is outside its range");
  }

  params p_;
  detail::cushion::periphery ring_;
  terrain_profile<double> ground_;
};

/// FM with the static fan (FMFAN): states pt, pc.
template <class T = double>
using foster_miller_trunk = basic_foster_miller_trunk<T, false>;
/// FM with the dynamic fan (DYNFAN and the duct): states pt, pc, wf.
template <class T = double>
using foster_miller_trunk_dynamic_fan = basic_foster_miller_trunk<T, true>;

}  // namespace easy
