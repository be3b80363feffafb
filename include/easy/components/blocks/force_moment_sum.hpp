#pragma once
/// EASY S2, S3: summing junction for N sets of three-axis forces and moments (seed Vol. II
/// §3.5.17-3.5.18: "sum two (three) sets of 3 axis forces and moments"):
///
///   FX = Σk FXk,  FY = Σk FYk,  FZ = Σk FZk,  MX = Σk MXk,  MY = Σk MYk,  MZ = Σk MZk
///
/// The seed: "The two sets of forces must be in the same axis i.e. body, stability, or wind"
/// (and the moments about the same point); the sum does not transform them (see XT, TG).
/// `force_moment_sum<T, 2>` is S2, `<T, 3>` S3; any N >= 1 works. An input left unconnected
/// is 0, so an S3 may sum two sets.
///
/// ports   in: fx1..fxN, fy1..fyN, fz1..fzN [lb]; mx1..mxN, my1..myN, mz1..mzN [ft*lb]
///             (default 0)
///         out: fx, fy, fz [lb]; mx, my, mz [ft*lb] (each depends only on its own inputs)
/// params  none

#include <cstddef>
#include <utility>

#include "easy/core/component.hpp"
#include "easy/core/fixed_string.hpp"
#include "easy/core/ports.hpp"

namespace easy {

namespace detail {
/// feedthrough<"fx1", ..., "fxN">.
template <fixed_string Prefix, class Seq>
struct indexed_feedthrough;
template <fixed_string Prefix, std::size_t... K>
struct indexed_feedthrough<Prefix, std::index_sequence<K...>> {
  using type = feedthrough<indexed_name<Prefix, K + 1>...>;
};
template <fixed_string Prefix, std::size_t N>
using indexed_feedthrough_t =
    typename indexed_feedthrough<Prefix, std::make_index_sequence<N>>::type;
}  // namespace detail

template <class T, std::size_t N>
class force_moment_sum {
  static_assert(N >= 1, "easy::force_moment_sum: N (the number of sets) must be at least 1");

 public:
  static constexpr component_info info{"force_moment_sum", N == 2 ? "S2" : N == 3 ? "S3" : "", "easy"};

  template <std::size_t K>
  static constexpr input<indexed_name<"fx", K>, "lb", defaults_to(0)> fx_in{};
  template <std::size_t K>
  static constexpr input<indexed_name<"fy", K>, "lb", defaults_to(0)> fy_in{};
  template <std::size_t K>
  static constexpr input<indexed_name<"fz", K>, "lb", defaults_to(0)> fz_in{};
  template <std::size_t K>
  static constexpr input<indexed_name<"mx", K>, "ft*lb", defaults_to(0)> mx_in{};
  template <std::size_t K>
  static constexpr input<indexed_name<"my", K>, "ft*lb", defaults_to(0)> my_in{};
  template <std::size_t K>
  static constexpr input<indexed_name<"mz", K>, "ft*lb", defaults_to(0)> mz_in{};

  static constexpr output<"fx", "lb", detail::indexed_feedthrough_t<"fx", N>> fx{};
  static constexpr output<"fy", "lb", detail::indexed_feedthrough_t<"fy", N>> fy{};
  static constexpr output<"fz", "lb", detail::indexed_feedthrough_t<"fz", N>> fz{};
  static constexpr output<"mx", "ft*lb", detail::indexed_feedthrough_t<"mx", N>> mx{};
  static constexpr output<"my", "ft*lb", detail::indexed_feedthrough_t<"my", N>> my{};
  static constexpr output<"mz", "ft*lb", detail::indexed_feedthrough_t<"mz", N>> mz{};

  static constexpr auto ports = []<std::size_t... K>(std::index_sequence<K...>) {
    return port_list{fx_in<K + 1>..., fy_in<K + 1>..., fz_in<K + 1>..., mx_in<K + 1>...,
                     my_in<K + 1>..., mz_in<K + 1>..., fx, fy, fz, mx, my, mz};
  }(std::make_index_sequence<N>{});

  struct params {};
  static constexpr parameter_table<0> parameter_info{};

  explicit force_moment_sum(const params& p = {}) : p_(p) {}
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      c[fx] = (T(0) + ... + c[fx_in<K + 1>]);
      c[fy] = (T(0) + ... + c[fy_in<K + 1>]);
      c[fz] = (T(0) + ... + c[fz_in<K + 1>]);
      c[mx] = (T(0) + ... + c[mx_in<K + 1>]);
      c[my] = (T(0) + ... + c[my_in<K + 1>]);
      c[mz] = (T(0) + ... + c[mz_in<K + 1>]);
    }(std::make_index_sequence<N>{});
  }

 private:
  params p_;
};

/// S2: two sets.
template <class T = double>
using force_moment_sum_2 = force_moment_sum<T, 2>;
/// S3: three sets.
template <class T = double>
using force_moment_sum_3 = force_moment_sum<T, 3>;

}  // namespace easy
