#pragma once
/// EASY ICB: the air bag's initial-condition package (seed Vol. II §3.7.2): "solves membrane
/// geometry and force-balance equations for even increments of Z0 (the vertical distance
/// between aircraft hard structure and bottom of the air bag) and MUT (the bag-runway interface
/// friction) and stores parameter values for table look-up arrays", read by AB during the run.
///
///   easy::air_bag_element_table t({.section = {.length = 2, .outer_y = 0.5, .inner_y = -0.5,
///                                              .name = "bag"}});
///   auto v = t.at_friction(T(z0), T(mut));   // b, A_x, footprint centre, ... at (Z0, MUT)
///   auto w = t.at(T(z0), T(g));              // the same, MUT from the footprint's anchor g
///
/// Our reading of Z0 and MUT (air_bag_section.hpp): Z0 is the ground's depth below the hard
/// structure at the element (the bag's free bottom is at Z0 = H, the free height, a constant
/// of the element since a bag's free shape does not depend on its pressure); MUT is the
/// friction the footprint uses, lateral over normal ground force, |MUT| <= mu.
///
/// Stored arrays, nondimensional (lengths / l, areas / l^2), degree-3 Lagrange tables
/// (easy::table2d) over even increments of Z0 (rows: from the deepest tabulated depth
/// Z0_min = H − max_compression·(H − z_low), z_low the lower attachment, up to H) and of MUT
/// (columns: friction_points from −max_friction to +max_friction):
///   b, A_x, footprint centre y_c, s_begin, s_end, R_o, anchor g        over (Z0, MUT)
/// where the anchor g = y_o + s_begin (y_o the footprint's outer end) is where the membrane's
/// arc-length origin would lie on the ground: the ground position of the membrane's material
/// in the footprint, relative to the hard structure. A footprint that does not slip keeps its
/// material in place, so g changes only by the structure's lateral motion and by slip.
/// The row Z0 = H is the free shape (b = 0, every MUT), so the look-ups are continuous
/// through touchdown. ICLSB solves each row by continuation in depth at MUT = 0 and then in
/// MUT outwards from 0, each from its neighbour.
///
/// Lateral compliance, the inverse arrays: the anchor moves outboard monotonically with MUT
/// (checked at IC); with g_0(Z0) = g(Z0, 0) and the reach d_±(Z0) = |g(Z0, ±max_friction) − g_0|
/// (1-D tables), a footprint anchored at g is at the normalized shift xi = (g − g_0)/d_± in
/// [−1, 1] (d_+ for a shift outboard), and MUT(Z0, xi) is a further 2-D table, inverted at IC by
/// bisection on the cubic rows. At the
/// touchdown row the reach is zero (a bag that barely touches has no lateral stiffness): there
/// the run-time xi uses d_± + 1e-6 l and is clamped to [−1, 1], so a footprint off its
/// frictionless position saturates the friction (MUT = ±max_friction).
///
/// Out of range: Z0 at or above H gives the free shape (contact false, b = 0, MUT = 0); Z0
/// below Z0_min is held at Z0_min (values frozen, zero derivative; `compression` reports the
/// unclamped (H − Z0)/(H − z_low) so that AB can warn); MUT is clamped to ±max_friction.
/// Accuracy (tested at cell centres against direct ICLSB solves): see the test.
/// Virtual work (inextensible membrane, footprint not slipping: friction does no work):
///     dA_x = b·dZ0 − MUT·b·dg,  i.e. ∂A_x/∂Z0|_g = b,  ∂A_x/∂g|_Z0 = −MUT·b           eq. B2
/// (verified on direct solves to 1e-8 by central differences, and on the tables to their
/// interpolation error: tested). `at` returns both partials (values only on a dual scalar), so
/// AB's volume rate is consistent with its forces and a sealed bag is a conservative spring to
/// that error. (At fixed MUT or fixed footprint centre eq. B2 does not hold: the material
/// rolls and the friction works.)
///
/// Validation (easy::parameter_error naming the element type, component "air_bag_element_table
/// (ICB)"): the section (air_bag_section.hpp); depth_points >= 4; max_compression in (0, 1);
/// friction_points odd and >= 5 (MUT = 0 a breakpoint); max_friction in (0, 1]. A shape that
/// cannot be solved at a grid point throws easy::trunk_shape_error (see air_bag_section.hpp's
/// limit on deep compressions of baggy bags).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "easy/components/cushion/air_bag_section.hpp"
#include "easy/components/cushion/trunk_element_tables.hpp"
#include "easy/core/dual.hpp"
#include "easy/components/tables/grid_table.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

/// One air-bag element type for ICB: its section and table grid.
struct air_bag_element_type {
  trunk_section section{};     ///< geometry (air_bag_section.hpp); section.name names the type
  int depth_points = 16;       ///< rows: even increments of Z0 from Z0_min to H (>= 4)
  double max_compression = 0.5;  ///< Z0_min = H − max_compression·(H − z_low), in (0, 1)
  int friction_points = 9;     ///< columns: even increments of MUT (odd, >= 5)
  double max_friction = 0.5;   ///< MUT range ±max_friction, in (0, 1]: at least the runway's mu
};

/// Dimensional values of one element at (Z0, MUT), on the scalar T.
template <class T>
struct air_bag_element_values {
  T footprint{};          ///< b [ft]
  T area{};               ///< A_x [ft^2]
  T area_rate{};          ///< ∂A_x/∂Z0 at fixed anchor g [ft] (`at` only; values only)
  T area_rate_anchor{};   ///< ∂A_x/∂g at fixed Z0 [ft] (`at` only; values only)
  T anchor{};             ///< g = y_o + s_begin [ft] (free: the lowest point's)
  T rest_anchor{};        ///< g_0(Z0) = g at MUT = 0 [ft]
  T friction_ratio{};     ///< MUT [-]
  T footprint_center{};   ///< y_c, footprint centre in the section plane (y outboard) [ft]
  T footprint_s_begin{};  ///< arc length from A to the footprint's outer end [ft]
  T footprint_s_end{};    ///< to its inner end [ft]
  T outer_radius{};       ///< R_o [ft]; the outer span's tension is p·R_o
  T compression{};        ///< (H − Z0)/(H − z_low), unclamped [-]
  bool contact = false;   ///< Z0 < H
};

/// The stored arrays of one air-bag element type (see the top).
class air_bag_element_table {
 public:
  enum quantity : std::size_t {
    footprint_q,
    area_q,
    center_q,
    s_begin_q,
    s_end_q,
    outer_radius_q,
    anchor_q,
    quantity_count
  };
  static constexpr std::array<std::string_view, quantity_count> quantity_names{
      "footprint/l", "area/l^2", "footprint_center_y/l", "footprint_s_begin/l",
      "footprint_s_end/l", "outer_radius/l", "anchor/l"};

  explicit air_bag_element_table(air_bag_element_type type) : type_(std::move(type)) {
    detail::air_bag::validate(type_.section);
    check();
    build();
  }

  [[nodiscard]] const air_bag_element_type& type() const noexcept { return type_; }
  [[nodiscard]] const std::string& name() const noexcept { return type_.section.name; }
  [[nodiscard]] double length() const noexcept { return l_; }
  /// H, the free bag's depth below the hard structure [ft].
  [[nodiscard]] double free_height() const noexcept { return H_ * l_; }
  /// The deepest tabulated Z0 [ft].
  [[nodiscard]] double min_height() const noexcept { return z_axis_.front() * l_; }
  /// The free section's anchor g (its lowest point's, air_bag_shape) [ft].
  [[nodiscard]] double free_anchor() const noexcept { return free_anchor_ * l_; }
  /// The free section's area [ft^2].
  [[nodiscard]] double free_area() const noexcept { return free_area_ * l_ * l_; }
  [[nodiscard]] const table2d& table(quantity q) const noexcept { return tables_[q]; }
  /// g_0(Z0)/l over Z0/l, and MUT over (Z0/l, xi).
  [[nodiscard]] const table1d& rest_anchor_table() const noexcept { return rest_; }
  [[nodiscard]] const table2d& friction_table() const noexcept { return inverse_; }
  [[nodiscard]] const std::vector<double>& depths() const noexcept { return z_axis_; }
  [[nodiscard]] const std::vector<double>& frictions() const noexcept { return mu_axis_; }
  [[nodiscard]] int iterations() const noexcept { return iterations_; }

  /// The values at depth z0 [ft] and friction ratio mut.
  template <class T>
  [[nodiscard]] air_bag_element_values<T> at_friction(const T& z0, const T& mut) const {
    air_bag_element_values<T> v;
    const T zn = T(z0 / l_);
    v.compression = T((H_ - zn) / (H_ - z_low_));
    v.contact = value_of(zn) < H_;
    if (!v.contact) {
      free_values(v);
      return v;
    }
    const T zc = easy::max(zn, z_axis_.front());
    const T mc = easy::clamp(mut, -type_.max_friction, type_.max_friction);
    fill(v, zc, mc);
    return v;
  }

  /// The values at depth z0 [ft] with the footprint anchored at g [ft] (section plane): MUT
  /// from the inverse arrays (see the top), and the area's partials of eq. B2 (the same
  /// look-up on a two-direction dual, values only; zero where the look-up is held or free).
  /// `limit` (default: the table's max_friction) caps |MUT|: a footprint anchored beyond the
  /// reach of the limit has slid; the shape is that at the limit (zero derivative in g).
  template <class T>
  [[nodiscard]] air_bag_element_values<T> at(const T& z0, const T& g, double limit = HUGE_VAL) const {
    auto v = anchored(z0, g, limit);
    if (v.contact && value_of(z0) >= z_axis_.front() * l_) {
      const auto d = anchored(dual<2>(value_of(z0), 0), dual<2>(value_of(g), 1), limit);
      v.area_rate = T(d.area.derivative(0));
      v.area_rate_anchor = T(d.area.derivative(1));
    }
    return v;
  }

 private:
  static inline const component_info info{"air_bag_element_table", "ICB"};

  template <class T>
  air_bag_element_values<T> anchored(const T& z0, const T& g, double limit) const {
    const T zn = T(z0 / l_);
    if (!(value_of(zn) < H_)) return at_friction(z0, T(0.0));
    const T zc = easy::max(zn, z_axis_.front());
    const T shift = T(g - T(rest_(zc) * l_));
    const bool out = value_of(shift) >= 0;
    const T reach = T((out ? reach_out_(zc) : reach_in_(zc)) * l_ + 1e-6 * l_);
    const T xi = easy::clamp(T(shift / reach), -1.0, 1.0);
    const double cap = std::min(limit, type_.max_friction);
    return at_friction(z0, easy::clamp(T(inverse_(zc, xi)), -cap, cap));
  }

  [[noreturn]] void fail(const std::string& parameter, double value, const std::string& rule) const {
    throw parameter_error(info.label(), type_.section.name, parameter, detail::format_number(value),
                          rule);
  }

  void check() const {
    if (!(type_.depth_points >= 4))
      fail("depth_points", type_.depth_points, "the cubic tables need at least 4 depths");
    if (!(type_.max_compression > 0 && type_.max_compression < 1))
      fail("max_compression", type_.max_compression,
           "the deepest tabulated compression must lie strictly between 0 and 1");
    if (!(type_.friction_points >= 5 && type_.friction_points % 2 == 1))
      fail("friction_points", type_.friction_points,
           "the friction grid needs an odd number (MUT = 0 a breakpoint), at least 5");
    if (!(type_.max_friction > 0 && type_.max_friction <= 1))
      fail("max_friction", type_.max_friction, "the friction range must lie in (0, 1]");
  }

  template <class T>
  void free_values(air_bag_element_values<T>& v) const {
    v.footprint = v.area_rate = v.area_rate_anchor = v.friction_ratio = T(0.0);
    v.anchor = v.rest_anchor = T(free_anchor_ * l_);
    v.area = T(free_area_ * l_ * l_);
    v.footprint_center = T(free_center_ * l_);
    v.footprint_s_begin = v.footprint_s_end = T(free_s_ * l_);
    v.outer_radius = T(free_radius_ * l_);
  }

  template <class T>
  void fill(air_bag_element_values<T>& v, const T& zc, const T& mc) const {
    v.footprint = T(easy::max(T(tables_[footprint_q](zc, mc)), 0.0) * l_);
    v.area = T(tables_[area_q](zc, mc) * (l_ * l_));
    v.footprint_center = T(tables_[center_q](zc, mc) * l_);
    v.footprint_s_begin = T(tables_[s_begin_q](zc, mc) * l_);
    v.footprint_s_end = T(tables_[s_end_q](zc, mc) * l_);
    v.outer_radius = T(tables_[outer_radius_q](zc, mc) * l_);
    v.anchor = T(tables_[anchor_q](zc, mc) * l_);
    v.rest_anchor = T(rest_(zc) * l_);
    v.friction_ratio = mc;
  }

  void build() {
    namespace tr = detail::trunk;
    namespace ab = detail::air_bag;
    const trunk_section& s = type_.section;
    l_ = s.length;
    const tr::unit_section u(s);
    z_low_ = std::max(s.outer_z, s.inner_z) / l_;
    tr::unknowns x = ab::free_unknowns(s, u, H_);
    const air_bag_shape free = ab::make_shape(s, u, x, 1.0, false, H_, H_, 0.0);
    free_area_ = free.area / (l_ * l_);
    free_center_ = free.footprint_center_y / l_;
    free_s_ = free.footprint_s_begin / l_;
    free_radius_ = free.outer_radius / l_;
    free_anchor_ = (free.outer_edge_y + free.footprint_s_begin) / l_;
    const auto nz = static_cast<std::size_t>(type_.depth_points);
    const auto nm = static_cast<std::size_t>(type_.friction_points);
    const double zmin = H_ - type_.max_compression * (H_ - z_low_);
    z_axis_ = detail::trunk::even_grid(zmin, H_, type_.depth_points);
    z_axis_.back() = H_;
    mu_axis_ = detail::trunk::even_grid(-type_.max_friction, type_.max_friction,
                                        type_.friction_points);
    mu_axis_[nm / 2] = 0.0;
    std::array<std::vector<double>, quantity_count> f;
    for (auto& q : f) q.assign(nz * nm, 0.0);
    auto store = [&](std::size_t i, std::size_t k, const air_bag_shape& sh) {
      const std::size_t j = i * nm + k;
      f[footprint_q][j] = sh.footprint / l_;
      f[area_q][j] = sh.area / (l_ * l_);
      f[center_q][j] = sh.footprint_center_y / l_;
      f[s_begin_q][j] = sh.footprint_s_begin / l_;
      f[s_end_q][j] = sh.footprint_s_end / l_;
      f[outer_radius_q][j] = sh.outer_radius / l_;
      f[anchor_q][j] = (sh.outer_edge_y + sh.footprint_s_begin) / l_;
    };
    for (std::size_t k = 0; k < nm; ++k) store(nz - 1, k, free);
    int iterations = 0;
    double h_prev = H_;
    for (std::size_t r = 1; r < nz; ++r) {  // rows from the touchdown row downwards
      const std::size_t i = nz - 1 - r;
      const double h = z_axis_[i];
      tr::continue_loaded(s, u, 0.0, h_prev, h, x, iterations);
      h_prev = h;
      store(i, nm / 2, ab::make_shape(s, u, x, 1.0, true, h, H_, 0.0));
      for (int dir : {+1, -1}) {
        tr::unknowns y = x;
        double at = 0.0;
        for (std::size_t step = 1; step <= nm / 2; ++step) {
          const std::size_t k = dir > 0 ? nm / 2 + step : nm / 2 - step;
          ab::continue_friction(s, u, h, at, mu_axis_[k], y, iterations);
          at = mu_axis_[k];
          store(i, k, ab::make_shape(s, u, y, ab::curvature_ratio(y, at), true, h, H_, at));
        }
      }
    }
    iterations_ = iterations;
    for (std::size_t q = 0; q < quantity_count; ++q)
      tables_[q] = table2d(z_axis_, mu_axis_, f[q], {.degree = {3, 3}});
    // The inverse arrays: rest centre, reach each way, and MUT over (Z0, xi).
    std::vector<double> rest(nz), reach_out(nz), reach_in(nz), inv(nz * nm);
    for (std::size_t i = 0; i < nz; ++i) {
      const double* row = f[anchor_q].data() + i * nm;
      for (std::size_t k = 1; i + 1 < nz && k < nm; ++k)
        if (!(row[k] > row[k - 1]))
          throw trunk_shape_error(s.name, 0.0, z_axis_[i] * l_,
                                  "the footprint's anchor does not move outboard monotonically "
                                  "with MUT at this depth (the bag has lost its lateral "
                                  "stiffness): reduce max_compression");
      rest[i] = row[nm / 2];
      reach_out[i] = std::max(row[nm - 1] - rest[i], 0.0);
      reach_in[i] = std::max(rest[i] - row[0], 0.0);
      for (std::size_t k = 0; k < nm; ++k) {
        const double xi = mu_axis_[k] / type_.max_friction;
        if (i == nz - 1 || k == nm / 2) {
          inv[i * nm + k] = xi * type_.max_friction;  // touchdown: any MUT; xi = 0: MUT = 0
          continue;
        }
        const double target = rest[i] + xi * (xi > 0 ? reach_out[i] : reach_in[i]);
        double lo = xi > 0 ? 0.0 : -type_.max_friction, hi = xi > 0 ? type_.max_friction : 0.0;
        for (int it = 0; it < 100; ++it) {
          const double mid = 0.5 * (lo + hi);
          (tables_[anchor_q](z_axis_[i], mid) < target ? lo : hi) = mid;
        }
        inv[i * nm + k] = 0.5 * (lo + hi);
      }
    }
    rest_ = table1d(z_axis_, rest, {.degree = {3}});
    reach_out_ = table1d(z_axis_, reach_out, {.degree = {3}});
    reach_in_ = table1d(z_axis_, reach_in, {.degree = {3}});
    std::vector<double> xi_axis(nm);
    for (std::size_t k = 0; k < nm; ++k) xi_axis[k] = mu_axis_[k] / type_.max_friction;
    inverse_ = table2d(z_axis_, xi_axis, inv, {.degree = {3, 3}});
  }

  air_bag_element_type type_;
  double l_ = 1, H_ = 0, z_low_ = 0;
  double free_area_ = 0, free_center_ = 0, free_s_ = 0, free_radius_ = 0, free_anchor_ = 0;
  std::vector<double> z_axis_{}, mu_axis_{};
  std::array<table2d, quantity_count> tables_{};
  table1d rest_{}, reach_out_{}, reach_in_{};
  table2d inverse_{};
  int iterations_ = 0;
};

}  // namespace easy
