#pragma once
// A synthetic model of N coupled oscillators, generated at compile time: instance "oK" has two
// states (x, v), three inputs and one output; it is driven by oK-1, oK-2 and oK+N/2 (3N wires).
// N = 60 gives 60 components, 120 states and 180 wires: the size of a landing model. Used to
// measure how compile time and right-hand-side cost scale with model size.

#include <array>
#include <cstddef>
#include <utility>

#include "easy/core/component.hpp"
#include "easy/core/fixed_string.hpp"
#include "easy/core/model.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/system.hpp"

namespace bench {

/// x'' = -w2 x - c x' + k1 f1 + k2 f2 + k3 f3, output y = x (no feedthrough).
template <class T = double>
class oscillator {
 public:
  static constexpr easy::component_info info{"oscillator", ""};
  static constexpr easy::input<"f1", "ft"> f1{};
  static constexpr easy::input<"f2", "ft"> f2{};
  static constexpr easy::input<"f3", "ft"> f3{};
  static constexpr easy::state<"x", "ft"> x{};
  static constexpr easy::state<"v", "ft/s"> v{};
  static constexpr easy::output<"y", "ft", easy::no_feedthrough> y{};
  static constexpr easy::port_list ports{f1, f2, f3, x, v, y};
  struct params {
    T w2 = 4, c = 0.2, k1 = 0.1, k2 = 0.05, k3 = 0.02;
  };
  static constexpr easy::parameter_table<5> parameter_info{
      {{"w2", "1/s^2"}, {"c", "1/s"}, {"k1", "1/s^2"}, {"k2", "1/s^2"}, {"k3", "1/s^2"}}};
  explicit oscillator(const params& p = {}) : p_(p) {}
  const params& parameters() const { return p_; }
  template <class Ctx>
  void outputs(Ctx& ctx) const {
    ctx[y] = ctx[x];
  }
  template <class Ctx>
  void derivatives(Ctx& ctx) const {
    ctx.derivative(x) = ctx[v];
    ctx.derivative(v) = -p_.w2 * ctx[x] - p_.c * ctx[v] + p_.k1 * ctx[f1] + p_.k2 * ctx[f2] + p_.k3 * ctx[f3];
  }

 private:
  params p_;
};

/// "oK.y" and "oK.Port". (Namespace-scope variable templates: members of `network` below would
/// be named with its whole index sequence, which made generating the model's names cost O(N^2):
/// 926 M -> 2,152 M compiler instructions for 60 -> 120 components, against 755 M -> 1,508 M
/// this way; a model written out by hand costs 152 M -> 306 M to read.)
template <std::size_t K>
inline constexpr auto output_name = easy::detail::concat<easy::indexed_name<"o", K>, ".y">();
template <std::size_t K, easy::fixed_string Port>
inline constexpr auto input_name = easy::detail::concat<easy::indexed_name<"o", K>, ".", Port>();

template <std::size_t N, class Seq = std::make_index_sequence<N>>
struct network;
template <std::size_t N, std::size_t... I>
struct network<N, std::index_sequence<I...>> {
  using type = easy::model<easy::instance<easy::indexed_name<"o", I>, oscillator>...,
                           easy::connect<output_name<(I + N - 1) % N>, input_name<I, "f1">>...,
                           easy::connect<output_name<(I + N - 2) % N>, input_name<I, "f2">>...,
                           easy::connect<output_name<(I + N / 2) % N>, input_name<I, "f3">>...>;
};

template <std::size_t N>
using network_model = typename network<N>::type;

/// The same model under a name of its own (a class derived from it): what a large model should
/// be (easy/core/model.hpp); the compiler's messages and symbols then carry this short name.
template <std::size_t N>
struct named_network_model : network_model<N> {};

/// The same network written by hand: one loop over the oscillators, parameters and the
/// neighbour indices in arrays.
template <std::size_t N>
struct network_by_hand {
  std::array<double, N> w2, c, k1, k2, k3;
  std::array<std::size_t, N> n1, n2, n3;
  network_by_hand() {
    w2.fill(4);
    c.fill(0.2);
    k1.fill(0.1);
    k2.fill(0.05);
    k3.fill(0.02);
    for (std::size_t i = 0; i < N; ++i) {
      n1[i] = 2 * ((i + N - 1) % N);
      n2[i] = 2 * ((i + N - 2) % N);
      n3[i] = 2 * ((i + N / 2) % N);
    }
  }
  template <class State>
  void operator()(const State& s, State& ds, double) const {
    for (std::size_t i = 0; i < N; ++i) {
      const double f1 = s[n1[i]], f2 = s[n2[i]], f3 = s[n3[i]];
      ds[2 * i] = s[2 * i + 1];
      ds[2 * i + 1] = -w2[i] * s[2 * i] - c[i] * s[2 * i + 1] + k1[i] * f1 + k2[i] * f2 + k3[i] * f3;
    }
  }
};

}  // namespace bench
