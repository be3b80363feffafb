#pragma once
/// EASY TA, TB: N variables as functions of time, each from a one-dimensional table with time
/// as the independent variable (seed Vol. II §3.5.5, 3.5.6: TA has four tables A2TAB..D2TAB
/// and outputs A2..D2, TB two; time comes from the common block CTIME).
///
///   yk = tables[k-1](t),   k = 1..N,   t = the simulation time (c.time())
///
/// Each table is an easy::table1d (TBLU1: binary search, Lagrange degree 1..7, clamp or
/// extrapolate beyond its ends; see easy/components/tables/grid_table.hpp). Between two
/// breakpoints each output is one polynomial, and at a breakpoint its slope (and, for degree
/// >= 2, a higher derivative) may jump: every breakpoint of every table is a time event, so a
/// simulation lands on it exactly and restarts the integrator there (typical use, seed: bleed
/// and fan air pressures and temperatures during a throttle burst or chop).
/// A time outside a table's breakpoints raises the throttled non-fatal warning
/// "table_range_k" for table k (the seed's IERR); under out_of_range::clamp the end value is
/// held.
///
/// `time_tables<T, 4>` is TA, `<T, 2>` TB; any N >= 1 works. For TA with three variables, as
/// the seed suggests, leave one table at its default (the constant 0).
///
/// ports   out: y1..yN [any] (the seed's A2, B2, C2, D2; no inputs)
/// params  tables (std::array<easy::table1d, N>) [table]: y1 = tables[0](t), ...

#include <array>
#include <cstddef>
#include <string>
#include <utility>

#include "easy/components/tables/grid_table.hpp"
#include "easy/components/tables/table_range.hpp"
#include "easy/core/component.hpp"
#include "easy/core/fixed_string.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T, std::size_t N>
class time_tables {
  static_assert(N >= 1, "easy::time_tables: N must be at least 1");

 public:
  static constexpr component_info info{"time_tables", N == 4 ? "TA" : N == 2 ? "TB" : "", "easy"};

  template <std::size_t K>
  static constexpr output<indexed_name<"y", K>, "any", no_feedthrough> y{};

  static constexpr auto ports = []<std::size_t... K>(std::index_sequence<K...>) {
    return port_list{y<K + 1>...};
  }
  (std::make_index_sequence<N>{});

  struct params {
    std::array<table1d, N> tables{};  ///< yk = tables[k-1](t), time in s
  };
  static constexpr parameter_table<1> parameter_info{{{"tables", "table"}}};

  explicit time_tables(const params& p = {}) : p_(p) {}
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const T t(c.time());
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((c[y<K + 1>] = p_.tables[K](t, range_warning<K + 1>(c))), ...);
    }
    (std::make_index_sequence<N>{});
  }

  /// Every breakpoint of every table.
  template <class Sink>
  void time_events(Sink&& at) const {
    for (const table1d& tab : p_.tables)
      for (double tb : tab.breakpoints()) at(tb);
  }

 private:
  template <std::size_t K, class Ctx>
  static auto range_warning(const Ctx& c) {
    return [&c](const range_event& e) {
      c.warn(indexed_name<"table_range_", K>.view(),
             [&] { return e.message("time_tables table " + std::to_string(K), "t"); });
    };
  }

  params p_;
};

/// TA: four variables vs time.
template <class T = double>
using time_tables_4 = time_tables<T, 4>;
/// TB: two variables vs time.
template <class T = double>
using time_tables_2 = time_tables<T, 2>;

}  // namespace easy
