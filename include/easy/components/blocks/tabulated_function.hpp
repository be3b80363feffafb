#pragma once
/// EASY FU: an arbitrary one-dimensional table y = f(x), with the degree of interpolation and
/// extrapolation (or not) chosen by the user (seed Vol. II §3.5.9).
///
///   y = f(x)   by binary search and Lagrange interpolation of degree 1..7 (easy::table1d,
///              TBLU1; see easy/components/tables/grid_table.hpp)
///
/// The seed's degree and extrapolation options are the table's own options:
///   easy::harness<easy::tabulated_function> h({.table = easy::table1d(
///       {0, 1, 2, 3}, {0, 1, 8, 27},
///       {.degree = {3}, .extrapolation = easy::out_of_range::extrapolate})});
/// Under out_of_range::clamp ("extrapolation not permitted", the default) the end values are
/// held beyond the table; under out_of_range::extrapolate the end interval's polynomial is
/// continued. Either way an x outside the breakpoints raises the non-fatal warning
/// "table_range" (the seed's IERR), throttled: reported once, then counted.
///
/// The table's data are validated when the table is built (easy::parameter_error naming the
/// entry, e.g. parameter "x[3]" of "table1d (TBLU1)").
///
/// ports   in: x [any]    out: y [any] (direct feedthrough of x)
/// params  table (easy::table1d) [table]

#include "easy/components/tables/grid_table.hpp"
#include "easy/components/tables/table_range.hpp"
#include "easy/core/component.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class tabulated_function {
 public:
  static constexpr component_info info{"tabulated_function", "FU", "easy"};

  static constexpr input<"x", "any"> x{};
  static constexpr output<"y", "any"> y{};
  static constexpr port_list ports{x, y};

  struct params {
    table1d table{};  ///< y = f(x): breakpoints, values, degree, extrapolation policy
  };
  static constexpr parameter_table<1> parameter_info{{{"table", "table"}}};

  explicit tabulated_function(const params& p = {}) : p_(p) {}
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[y] = p_.table(c[x], warn_on_range(c, "table_range", "FU table"));
  }

 private:
  params p_;
};

}  // namespace easy
