#pragma once
/// EASY AB, air bags (seed Vol. II §4.6.4): "two parallel inelastic airbags ... described by a
/// finite number of elements which need not be uniform in cross section, width, or location on
/// the vehicle. The air bag elements have unconstrained lateral movement subject to ground
/// friction forces in the Y-axis and are represented by a membrane model. The basic design
/// concepts for the air bag model are identical to those for the trunk model." The seed's
/// Volume I Section VII (the equations) and its flowchart (Table 2) are lost; this is our model,
/// built on the trunk's machinery (docs/cushion.md, "Air bags"; ../shared/acls_modeling.md §5).
///
/// Bags k = left, right, each a polytropic chamber (detail/chamber.hpp, eq. C1), gauge p_k
/// [psf] a state:
///   dp_k/dt = (n/V_k)·(R·T·(W_supply,k − W_perf,k)/60 − P_k·dV_k/dt),  P_k = P_a + p_k
/// with the supply temperature T (no heat balance). A bag is a row of elements j (the ICB
/// types of air_bag_element_tables.hpp) of width w_j along the bag, each a section whose hard
/// structure lies at body point (x_j, y_j, attach_z_j) and whose section y axis points outboard
/// (body +y for the right bag, −y for the left: `outboard`). Local depth of the ground below the
/// hard structure Z0_j from heave, pitch, roll and the terrain (detail/periphery.hpp,
/// height_of). The footprint's material anchor (air_bag_element_tables.hpp) of element j is
/// g_j = g_free,j + d_k, with d_k [ft], a state per bag, the lateral displacement of the bag's
/// footprint material relative to its hard structure (outboard +, 0 at a free bag's rest).
///   V_k = V_0,k + Σ w_j A_x,j(Z0_j, g_j)
///   dV_k/dt = Σ w_j (∂A/∂Z0·dZ0_j/dt + ∂A/∂g·dd_k/dt) = Σ w_j b_j (dZ0_j/dt − MUT_j dd_k/dt)
/// (eq. B2: the rates come from the tables' own partials, so the volume work p·dV equals the
/// work of the ground forces below, to the tables' interpolation error).
/// Footprint friction (seed: "lateral movement subject to ground friction forces in the
/// Y-axis"): the footprint sticks to the ground unless it slides, with a regularized Coulomb law
/// on the bag's load-weighted friction ratio MUT_k = Σ MUT_j b_j w_j / Σ b_j w_j:
///   MUT_k = −mu·s/sqrt(s² + v_s²),  s the footprint's slip velocity (outboard +), so
///   dd_k/dt = s − v_out,k,   s = −v_s·r/sqrt(1 − r²),  r = MUT_k/mu (clamped to ±(1 − 1e-6)),
/// v_out,k = ±v the hard structure's outboard velocity (body lateral velocity input v; the roll
/// rate's contribution is neglected). Each element's MUT_j is capped at ±mu (a footprint
/// anchored beyond the reach of mu has slid: its shape is that at mu, air_bag_element_table::at
/// with limit mu). So |MUT| <= mu: the friction law limits the lateral force
/// to mu times the ground load, and under a steady lateral speed the footprint slides with
/// MUT -> −mu·sign(v_out). A bag with no footprint returns to its rest shape:
/// dd_k/dt = −d_k/tau_free (tau_free = 0.01 s: the massless membrane's spring-back,
/// regularized). mu = 0 (friction off): MUT = 0 and d_k is held.
/// Perforations (PERFB, air_bag_perforation.hpp): the bag's bands on each element, to the
/// atmosphere through FNFLOW (detail/orifice.hpp), W_perf,k = Cd_perf·144·Σ A_atm·q(P_k, P_a).
/// Loads (detail/periphery.hpp), element j of bag k:
///   vertical   F_j = p_k·b_j·w_j (up) at the footprint centre (x_j, y_j ± y_c,j)
///   lateral    ±MUT_j·p_k·b_j·w_j along body y at the ground point (depth attach_z_j + Z0_j)
///   runway     −mu·p_k·b_j·w_j·u/sqrt(u² + u_s²) along the runway at the ground point (as TK)
/// summed into body-axis fx..mz about the c.g.; lift = Σ F_j.
///
/// ports   in:  h [ft] c.g. height over the terrain datum; zd [ft/s] earth-down velocity;
///              pit [deg]; pitd [deg/s]; rol [deg] (default 0); rold [deg/s] (default 0);
///              x [ft] runway position (default 0); u [ft/s] runway speed (default 0);
///              v [ft/s] body lateral velocity (default 0);
///              w_left, w_right [lb/min] supply flows into the bags (default 0: sealed);
///              t_supply [deg R] (default 518.67); p_amb [psia] (default 14.696)
///         state: p_left, p_right [psfg] bag gauge pressures; d_left, d_right [ft] footprint
///              displacements (outboard +)
///         out: pl_abs, pr_abs [psia]; vl, vr [ft³]; vl_rate, vr_rate [ft³/s];
///              fx, fy, fz [lb]; mx, my, mz [ft·lb]; lift [lb]; a_fp [ft²] footprint area;
///              w_perf_left, w_perf_right [lb/min]; mut_left, mut_right [-] bag friction
///              ratios; dl_rate, dr_rate [ft/s] footprint displacement rates;
///              mon_h1..6 [ft], mon_b1..6 [ft], mon_f1..6 [lb]: local depth Z0, footprint and
///              vertical ground reaction of the monitored elements (VPRINB time histories)
/// params  see `params` (units on each field)
///
/// Assumptions: those of the membrane (air_bag_section.hpp); elements of a bag share one
/// footprint displacement (a bag slides as a whole); the section is taken normal to the ground
/// (small pitch and roll); the shape's change with d at fixed Z0 is quasi-static; no hard-
/// structure contact (a depth beyond the tables is held there: the bag is bottomed, outside the
/// model; a warning is issued); no membrane damping.

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "easy/components/cushion/air_bag_element_tables.hpp"
#include "easy/components/cushion/air_bag_perforation.hpp"
#include "easy/components/cushion/detail/chamber.hpp"
#include "easy/components/cushion/detail/orifice.hpp"
#include "easy/components/cushion/detail/periphery.hpp"
#include "easy/components/environment/terrain.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

/// One air-bag element on the vehicle (body axes, ft).
struct air_bag_element {
  double x = 0;         ///< body x of the section's hard-structure origin [ft]
  double y = 0;         ///< body y [ft]
  double attach_z = 0;  ///< depth of the hard structure below the c.g. [ft]
  double width = 1;     ///< w, length of the element along the bag [ft] (> 0)
  int type = 0;         ///< index into params.ic
};

/// One bag: its elements, orientation, extra volume and perforations.
struct air_bag {
  std::string name{};                          ///< for messages and reports
  int outboard = 1;                            ///< +1: section y is body +y (right bag); −1 (left)
  std::vector<air_bag_element> elements{};     ///< >= 1
  double extra_volume = 0;                     ///< V_0, plenum volume outside the elements [ft³]
  std::vector<trunk_perforation> holes{};      ///< PERFB bands on every element of the bag
};

/// Number of monitored elements (VPRINB time histories).
inline constexpr std::size_t air_bag_monitor_slots = 6;

template <class T = double>
class air_bags {
 public:
  static constexpr component_info info{"air_bags", "AB"};

  static constexpr input<"h", "ft"> h{};
  static constexpr input<"zd", "ft/s"> zd{};
  static constexpr input<"pit", "deg"> pit{};
  static constexpr input<"pitd", "deg/s"> pitd{};
  static constexpr input<"rol", "deg", defaults_to(0)> rol{};
  static constexpr input<"rold", "deg/s", defaults_to(0)> rold{};
  static constexpr input<"x", "ft", defaults_to(0)> x{};
  static constexpr input<"u", "ft/s", defaults_to(0)> u{};
  static constexpr input<"v", "ft/s", defaults_to(0)> v{};
  static constexpr input<"w_left", "lb/min", defaults_to(0)> w_left{};
  static constexpr input<"w_right", "lb/min", defaults_to(0)> w_right{};
  static constexpr input<"t_supply", "degR", defaults_to(518.67)> t_supply{};
  static constexpr input<"p_amb", "psia", defaults_to(14.696)> p_amb{};

  static constexpr state<"p_left", "psfg"> p_left{};
  static constexpr state<"p_right", "psfg"> p_right{};
  static constexpr state<"d_left", "ft"> d_left{};
  static constexpr state<"d_right", "ft"> d_right{};

  using motion = feedthrough<"h", "zd", "pit", "pitd", "rol", "rold", "x", "u", "v", "t_supply", "p_amb">;
  static constexpr output<"pl_abs", "psia", feedthrough<"p_amb">> pl_abs{};
  static constexpr output<"pr_abs", "psia", feedthrough<"p_amb">> pr_abs{};
  static constexpr output<"vl", "ft^3", motion> vl{};
  static constexpr output<"vr", "ft^3", motion> vr{};
  static constexpr output<"vl_rate", "ft^3/s", motion> vl_rate{};
  static constexpr output<"vr_rate", "ft^3/s", motion> vr_rate{};
  static constexpr output<"fx", "lb", motion> fx{};
  static constexpr output<"fy", "lb", motion> fy{};
  static constexpr output<"fz", "lb", motion> fz{};
  static constexpr output<"mx", "ft*lb", motion> mx{};
  static constexpr output<"my", "ft*lb", motion> my{};
  static constexpr output<"mz", "ft*lb", motion> mz{};
  static constexpr output<"lift", "lb", motion> lift{};
  static constexpr output<"a_fp", "ft^2", motion> a_fp{};
  static constexpr output<"w_perf_left", "lb/min", motion> w_perf_left{};
  static constexpr output<"w_perf_right", "lb/min", motion> w_perf_right{};
  static constexpr output<"mut_left", "-", motion> mut_left{};
  static constexpr output<"mut_right", "-", motion> mut_right{};
  static constexpr output<"dl_rate", "ft/s", motion> dl_rate{};
  static constexpr output<"dr_rate", "ft/s", motion> dr_rate{};
  template <std::size_t K>
  static constexpr output<indexed_name<"mon_h", K>, "ft", motion> mon_h{};
  template <std::size_t K>
  static constexpr output<indexed_name<"mon_b", K>, "ft", motion> mon_b{};
  template <std::size_t K>
  static constexpr output<indexed_name<"mon_f", K>, "lb", motion> mon_f{};

  static constexpr auto ports = []<std::size_t... K>(std::index_sequence<K...>) {
    return port_list{h,      zd,      pit,     pitd,        rol,          rold,      x,         u,
                     v,      w_left,  w_right, t_supply,    p_amb,        p_left,    p_right,   d_left,
                     d_right, pl_abs, pr_abs,  vl,          vr,           vl_rate,   vr_rate,   fx,
                     fy,     fz,      mx,      my,          mz,           lift,      a_fp,      w_perf_left,
                     w_perf_right, mut_left, mut_right, dl_rate, dr_rate,
                     mon_h<K + 1>..., mon_b<K + 1>..., mon_f<K + 1>...};
  }(std::make_index_sequence<air_bag_monitor_slots>{});

  struct params {
    std::vector<air_bag_element_type> ic{air_bag_element_type{
        .section = {.length = 2.0, .outer_y = 0.5, .outer_z = 0, .inner_y = -0.5, .inner_z = 0,
                    .name = "bag"}}};  ///< ICB element types (1..6), solved at construction
    std::array<air_bag, 2> bags{
        air_bag{.name = "left", .outboard = -1, .elements = {{.x = 0, .y = -2, .attach_z = 1, .width = 6}}},
        air_bag{.name = "right", .outboard = 1, .elements = {{.x = 0, .y = 2, .attach_z = 1, .width = 6}}}};
    T polytropic_n = 1.4;          ///< n, 1 (isothermal) .. 1.67 [-]
    T cd_perf = 0.6;               ///< discharge coefficient of the perforations [-] (0..1)
    T friction = 0.3;              ///< mu, bag-runway friction coefficient [-] (0 .. every max_friction)
    T friction_speed = 0.5;        ///< u_s, runway-direction fade speed [ft/s] (> 0)
    T slip_speed = 0.01;           ///< v_s, lateral slip regularization speed [ft/s] (> 0)
    terrain_params<double> ground{};  ///< TERRA: the runway under the elements
    std::vector<int> monitor{};    ///< up to 6 element indices (left bag's first, then right's)
  };
  static constexpr parameter_table<9> parameter_info{{{"ic", "table"},
                                                      {"bags", "table"},
                                                      {"polytropic_n", "-"},
                                                      {"cd_perf", "-"},
                                                      {"friction", "-"},
                                                      {"friction_speed", "ft/s"},
                                                      {"slip_speed", "ft/s"},
                                                      {"ground", "table"},
                                                      {"monitor", "table"}}};

  explicit air_bags(const params& p = {}) : p_(p), ground_(p.ground) {
    require(info, !p.ic.empty() && p.ic.size() <= 6, "ic", p.ic.size(),
            "the air bags need one to six element types");
    for (std::size_t i = 0; i < p.ic.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        require(info, p.ic[i].section.name != p.ic[j].section.name,
                "ic[" + std::to_string(i) + "].section.name", p.ic[i].section.name,
                "element type names must be distinct");
    tables_.reserve(p.ic.size());
    for (const auto& t : p.ic) tables_.emplace_back(t);
    require(info, value_of(p.polytropic_n) >= 1 && value_of(p.polytropic_n) <= 1.67, "polytropic_n",
            p.polytropic_n, "the polytropic exponent must lie in [1, 1.67]");
    require(info, value_of(p.cd_perf) >= 0 && value_of(p.cd_perf) <= 1, "cd_perf", p.cd_perf,
            "a discharge coefficient must lie in [0, 1]");
    require(info, value_of(p.friction_speed) > 0 && is_finite(p.friction_speed), "friction_speed",
            p.friction_speed, "the friction fade speed must be positive");
    require(info, value_of(p.slip_speed) > 0 && is_finite(p.slip_speed), "slip_speed", p.slip_speed,
            "the lateral slip regularization speed must be positive");
    std::size_t count = 0;
    for (std::size_t k = 0; k < 2; ++k) {
      const auto& b = p.bags[k];
      const std::string nm = "bags[" + std::to_string(k) + "]";
      require(info, b.outboard == 1 || b.outboard == -1, nm + ".outboard", b.outboard,
              "the outboard direction must be +1 (section y = body +y) or -1");
      require(info, !b.elements.empty(), nm + ".elements", b.elements.size(),
              "a bag needs at least one element");
      require(info, std::isfinite(b.extra_volume) && b.extra_volume >= 0, nm + ".extra_volume",
              b.extra_volume, "the extra volume must be a non-negative number of ft³");
      for (std::size_t j = 0; j < b.elements.size(); ++j) {
        const auto& e = b.elements[j];
        const std::string en = nm + ".elements[" + std::to_string(j) + "]";
        for (double val : {e.x, e.y, e.attach_z, e.width})
          require(info, std::isfinite(val), en, val, "every coordinate and width must be finite");
        require(info, e.width > 0, en + ".width", e.width, "the element width must be positive");
        require(info, e.type >= 0 && static_cast<std::size_t>(e.type) < p.ic.size(), en + ".type", e.type,
                "the element type must index one of the ICB types (params.ic)");
        const auto& ty = p.ic[static_cast<std::size_t>(e.type)];
        for (const auto& band : b.holes) check_perforation(band, ty.section.length);
        require(info, value_of(p.friction) >= 0 && value_of(p.friction) <= ty.max_friction, "friction",
                p.friction,
                "the friction coefficient must lie in [0, max_friction] of every element type used (" +
                    detail::format_number(ty.max_friction) + " for \"" + ty.section.name + "\")");
      }
      count += b.elements.size();
    }
    require(info, p.monitor.size() <= air_bag_monitor_slots, "monitor", p.monitor.size(),
            "at most six elements can be monitored");
    slot_.assign(count, -1);
    for (std::size_t k = 0; k < p.monitor.size(); ++k) {
      const int j = p.monitor[k];
      require(info, j >= 0 && static_cast<std::size_t>(j) < count, "monitor[" + std::to_string(k) + "]", j,
              "a monitored element must index an element (left bag's first, then the right's)");
      slot_[static_cast<std::size_t>(j)] = static_cast<int>(k);
    }
  }
  [[nodiscard]] const params& parameters() const { return p_; }
  /// The ICB arrays built from params.ic.
  [[nodiscard]] const std::vector<air_bag_element_table>& ic_tables() const { return tables_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    namespace dc = detail::cushion;
    const T pa = c[p_amb];
    c[pl_abs] = pa + c[p_left] / dc::psf_per_psi;
    c[pr_abs] = pa + c[p_right] / dc::psf_per_psi;
    const dc::body_motion<T> m{c[h], c[zd], c[pitd] * rad_per_deg, c[rold] * rad_per_deg, c[x], c[u],
                               dc::make_attitude(T(c[pit]), T(c[rol]))};
    const T fade = c[u] / sqrt_of(c[u] * c[u] + p_.friction_speed * p_.friction_speed);
    const bool has_friction = value_of(p_.friction) > 0;
    dc::body_loads<T> loads;
    T fp_total = 0, lift_total = 0;
    clear_monitors(c);
    const T temp = c[t_supply];
    std::size_t index = 0;
    for (std::size_t k = 0; k < 2; ++k) {
      const auto& bag = p_.bags[k];
      const T pg = k == 0 ? T(c[p_left]) : T(c[p_right]);
      const T d = k == 0 ? T(c[d_left]) : T(c[d_right]);
      const double side = bag.outboard;
      T vol = bag.extra_volume, vol_z = 0, vol_d = 0, load = 0, mut_load = 0, holes = 0;
      for (const auto& e : bag.elements) {
        const auto& table = tables_[static_cast<std::size_t>(e.type)];
        const auto lh = dc::height_of(m, e.x, e.y, e.attach_z, ground_);
        const T g = has_friction ? T(table.free_anchor() + d)
                                 : T(table.rest_anchor_table()(T(lh.h / table.length())) * table.length());
        const auto s = table.at(lh.h, g, value_of(p_.friction));
        if (value_of(lh.h) < table.min_height())
          c.warn("bottomed", [&] {
            return "an element of bag \"" + bag.name + "\" is deeper (Z0 = " +
                   detail::format_number(value_of(lh.h)) + " ft) than its tables (" +
                   detail::format_number(table.min_height()) + " ft): its values are held there";
          });
        const double w = e.width;
        vol += w * s.area;
        vol_z += w * s.area_rate * lh.hdot;
        vol_d += w * s.area_rate_anchor;
        const T fa = w * s.footprint;
        fp_total += fa;
        load += fa;
        mut_load += s.friction_ratio * fa;
        for (const auto& band : bag.holes)
          holes += air_bag_perforation_areas(band, s.footprint_s_begin, s.footprint_s_end, w).to_atmosphere;
        const T f = pg * fa;
        lift_total += f;
        const T px = T(e.x), py = T(e.y + side * s.footprint_center);
        loads.add_vertical(m.a, f, px, py);
        const T zg = T(e.attach_z + lh.h);
        if (has_friction && value_of(fa) > 0) {
          const T fl = side * s.friction_ratio * f;  // along body y at the ground point
          loads.fy += fl;
          loads.mx -= zg * fl;
          loads.mz += px * fl;
          loads.add_along_runway(m.a, T(-p_.friction * f * fade), px, py, zg);
        }
        if (slot_[index] >= 0) write_monitor(c, static_cast<std::size_t>(slot_[index]), lh.h, s.footprint, f);
        ++index;
      }
      // The footprint displacement rate (the friction law) and the volume rate through it.
      T mut_bag = 0, d_rate = 0;
      if (!has_friction) {
        d_rate = T(0);
      } else if (value_of(load) > 0) {
        mut_bag = mut_load / load;
        const T r = easy::clamp(T(mut_bag / p_.friction), -(1 - 1e-6), 1 - 1e-6);
        d_rate = -p_.slip_speed * r / sqrt_of(1 - r * r) - side * c[v];
      } else {
        d_rate = -d / free_relaxation;
      }
      const T vol_rate = vol_z + vol_d * d_rate;
      const T pabs = k == 0 ? T(c[pl_abs]) : T(c[pr_abs]);
      const T w_perf = value_of(holes) > 0
                           ? T(p_.cd_perf * dc::psf_per_psi * holes * dc::flow_per_area(pabs, pa, temp, T(1.4)))
                           : T(0);
      if (!(value_of(vol) > 0)) throw_crushed(c, bag.name);
      if (k == 0) {
        c[vl] = vol;
        c[vl_rate] = vol_rate;
        c[w_perf_left] = w_perf;
        c[mut_left] = mut_bag;
        c[dl_rate] = d_rate;
      } else {
        c[vr] = vol;
        c[vr_rate] = vol_rate;
        c[w_perf_right] = w_perf;
        c[mut_right] = mut_bag;
        c[dr_rate] = d_rate;
      }
    }
    c[fx] = loads.fx;
    c[fy] = loads.fy;
    c[fz] = loads.fz;
    c[mx] = loads.mx;
    c[my] = loads.my;
    c[mz] = loads.mz;
    c[lift] = lift_total;
    c[a_fp] = fp_total;
  }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    namespace dc = detail::cushion;
    const T temp = c[t_supply];
    c.derivative(p_left) = dc::polytropic_pressure_rate(
        p_.polytropic_n, T(c[pl_abs] * dc::psf_per_psi), T(c[vl]), T(c[vl_rate]),
        T((c[w_left] - c[w_perf_left]) / 60.0), temp, gas_constant_dry_air);
    c.derivative(p_right) = dc::polytropic_pressure_rate(
        p_.polytropic_n, T(c[pr_abs] * dc::psf_per_psi), T(c[vr]), T(c[vr_rate]),
        T((c[w_right] - c[w_perf_right]) / 60.0), temp, gas_constant_dry_air);
    c.derivative(d_left) = c[dl_rate];
    c.derivative(d_right) = c[dr_rate];
  }

 private:
  static constexpr double free_relaxation = 0.01;  // tau_free [s]

  static T sqrt_of(const T& val) {
    using std::sqrt;
    return sqrt(val);
  }

  template <class Ctx>
  void write_monitor(Ctx& c, std::size_t slot, const T& hh, const T& b, const T& f) const {
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((slot == K ? (void)(c[mon_h<K + 1>] = hh, c[mon_b<K + 1>] = b, c[mon_f<K + 1>] = f) : (void)0), ...);
    }(std::make_index_sequence<air_bag_monitor_slots>{});
  }

  template <class Ctx>
  void clear_monitors(Ctx& c) const {
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((c[mon_h<K + 1>] = T(0), c[mon_b<K + 1>] = T(0), c[mon_f<K + 1>] = T(0)), ...);
    }(std::make_index_sequence<air_bag_monitor_slots>{});
  }

  template <class Ctx>
  [[noreturn]] void throw_crushed(Ctx& c, const std::string& bag) const {
    throw fatal_error(std::string(info.name) + " \"" + std::string(c.instance()) + "\": bag \"" + bag +
                      "\" has no volume left; the model is outside its range");
  }

  params p_;
  terrain_profile<double> ground_;
  std::vector<air_bag_element_table> tables_;
  std::vector<int> slot_;
};

}  // namespace easy
