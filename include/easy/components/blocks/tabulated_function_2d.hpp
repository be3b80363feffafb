#pragma once
/// EASY FV: an arbitrary two-dimensional table z = f(x, y), with the degree of interpolation
/// (per variable) and extrapolation (or not) chosen by the user (seed Vol. II §3.5.14).
///
///   z = f(x, y)   by binary search and Lagrange interpolation of degree 1..7 in each variable
///                 (easy::table2d, TBLU2; see easy/components/tables/grid_table.hpp), data
///                 row-major f[i*ny + j] = f(x_i, y_j)
///
/// The seed's options are the table's own: `{.degree = {px, py}, .extrapolation = ...}`.
/// Under out_of_range::clamp (the default) each variable is held at its end of the table;
/// under out_of_range::extrapolate the end intervals' polynomials are continued. A variable
/// outside its breakpoints raises the throttled non-fatal warning "table_range" (the seed's
/// IERR).
///
/// ports   in: x, y [any]    out: z [any] (direct feedthrough of x and y)
/// params  table (easy::table2d) [table]

#include "easy/components/tables/grid_table.hpp"
#include "easy/components/tables/table_range.hpp"
#include "easy/core/component.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class tabulated_function_2d {
 public:
  static constexpr component_info info{"tabulated_function_2d", "FV", "easy"};

  static constexpr input<"x", "any"> x{};
  static constexpr input<"y", "any"> y{};
  static constexpr output<"z", "any"> z{};
  static constexpr port_list ports{x, y, z};

  struct params {
    table2d table{};  ///< z = f(x, y): breakpoints, values, degrees, extrapolation policy
  };
  static constexpr parameter_table<1> parameter_info{{{"table", "table"}}};

  explicit tabulated_function_2d(const params& p = {}) : p_(p) {}
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[z] = p_.table(c[x], c[y], warn_on_range(c, "table_range", "FV table"));
  }

 private:
  params p_;
};

}  // namespace easy
