#pragma once
/// What a component is. A component is a value type templated on its scalar `T` that declares:
///
///   static constexpr easy::component_info info{"first_order_lag", "LA", "easy"};
///   static constexpr easy::port_list ports{fin, fo};          // its ports (easy/core/ports.hpp)
///   struct params { T gain = 1; T tc = 1; };                  // its Input Parameters
///   static constexpr easy::parameter_table<2> parameter_info{{{"gain", "-"}, {"tc", "s"}}};
///   explicit first_order_lag(const params& p = {});          // validates, throws parameter_error
///   const params& parameters() const;
///
/// and, as its ports require,
///
///   template <class Ctx> void outputs(Ctx& c) const;      // writes every output variable
///   template <class Ctx> void derivatives(Ctx& c) const;  // writes every state's derivative
///
/// Optional hooks:
///
///   template <class Sink> void time_events(Sink&& at) const;  // at(t) for each switch time
///   template <class Ctx> bool update(Ctx& c);  // discrete update after each accepted step;
///                                              // returns true if the discrete state changed
///
/// `parameter_info` names every field of `params` in declaration order, with its unit; fields
/// that are not numbers (tables, codes) are named too, with unit "table" or "code".

#include <array>
#include <concepts>
#include <cstddef>
#include <string_view>
#include <type_traits>

#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/detail/aggregate.hpp"

namespace easy {

/// Name and unit of one Input Parameter.
struct parameter_entry {
  std::string_view name;
  std::string_view unit;
};

template <std::size_t N>
using parameter_table = std::array<parameter_entry, N>;

namespace detail {

template <class L>
struct is_port_list : std::false_type {};
template <class... P>
struct is_port_list<port_list<P...>> : std::true_type {};

template <class C>
using ports_of = std::remove_cvref_t<decltype(C::ports)>;

}  // namespace detail

/// The compile-time interface every component satisfies. A failure here names the missing
/// member; see the comment at the top of this header for what each member is.
template <class C>
concept Component = requires {
  { C::info } -> std::convertible_to<component_info>;
  requires detail::is_port_list<detail::ports_of<C>>::value;
  typename C::params;
  requires std::is_aggregate_v<typename C::params>;
  C::parameter_info;
  requires std::is_constructible_v<C, const typename C::params&>;
  requires std::is_copy_constructible_v<C>;
  requires !std::is_polymorphic_v<C>;
} && requires(const C& c) {
  { c.parameters() } -> std::convertible_to<const typename C::params&>;
};

namespace detail {

template <class P>
inline constexpr bool is_input = P::kind == port_kind::input;
template <class P>
inline constexpr bool is_output = P::kind == port_kind::output;
template <class P>
inline constexpr bool is_state = P::kind == port_kind::state;

/// Index of port P among the ports of the same kind in the list, or npos.
inline constexpr std::size_t npos = static_cast<std::size_t>(-1);

template <class P, class List>
struct local_index;
template <class P, class... Q>
struct local_index<P, port_list<Q...>> {
  static constexpr std::size_t value = [] {
    constexpr bool same[] = {false, std::is_same_v<P, Q>...};
    constexpr port_kind kinds[] = {port_kind::input, Q::kind...};
    std::size_t idx = 0;
    for (std::size_t k = 1; k <= sizeof...(Q); ++k) {
      if (same[k]) return idx;
      if (kinds[k] == P::kind) ++idx;
    }
    return npos;
  }();
};

struct port_descriptor {
  port_kind kind{};
  std::string_view name;
  std::string_view unit;
  default_spec default_value{};
};

template <class F>
struct feedthrough_traits;
template <>
struct feedthrough_traits<all_inputs> {
  static constexpr bool all = true;
  static constexpr std::array<std::string_view, 0> names{};
};
template <>
struct feedthrough_traits<no_feedthrough> {
  static constexpr bool all = false;
  static constexpr std::array<std::string_view, 0> names{};
};
template <fixed_string... N>
struct feedthrough_traits<feedthrough<N...>> {
  static constexpr bool all = false;
  static constexpr std::array<std::string_view, sizeof...(N)> names{N.view()...};
};

template <class P>
constexpr port_descriptor describe() {
  port_descriptor d{P::kind, P::name.view(), P::unit.view(), {}};
  if constexpr (is_input<P>) d.default_value = P::default_value;
  return d;
}

template <class List>
struct port_table;
template <class... P>
struct port_table<port_list<P...>> {
  static constexpr std::size_t size = sizeof...(P);
  static constexpr std::size_t n_inputs = (std::size_t{0} + ... + (is_input<P> ? 1 : 0));
  static constexpr std::size_t n_outputs = (std::size_t{0} + ... + (is_output<P> ? 1 : 0));
  static constexpr std::size_t n_states = (std::size_t{0} + ... + (is_state<P> ? 1 : 0));
  static constexpr std::array<port_descriptor, size> all{describe<P>()...};

  template <port_kind K>
  static constexpr auto of_kind() {
    std::array<port_descriptor, (std::size_t{0} + ... + (P::kind == K ? 1 : 0))> out{};
    std::size_t k = 0;
    for (const auto& d : all)
      if (d.kind == K) out[k++] = d;
    return out;
  }
  static constexpr auto inputs = of_kind<port_kind::input>();
  static constexpr auto outputs = of_kind<port_kind::output>();
  static constexpr auto states = of_kind<port_kind::state>();

  /// feeds[o][i]: output o depends directly on input i. An unknown input name in a
  /// `feedthrough<...>` list is recorded in `bad_feedthrough`.
  struct feedthrough_matrix {
    std::array<std::array<bool, n_inputs == 0 ? 1 : n_inputs>, n_outputs == 0 ? 1 : n_outputs>
        feeds{};
    std::string_view bad_output, bad_input;
  };
  template <class Q>
  static constexpr void fill_row(feedthrough_matrix& m, std::size_t& o) {
    if constexpr (is_output<Q>) {
      using ft = feedthrough_traits<typename Q::feedthrough_type>;
      for (std::size_t i = 0; i < n_inputs; ++i) m.feeds[o][i] = ft::all;
      for (std::string_view want : ft::names) {
        bool found = false;
        for (std::size_t i = 0; i < n_inputs; ++i)
          if (inputs[i].name == want) m.feeds[o][i] = found = true;
        if (!found && m.bad_output.empty()) {
          m.bad_output = Q::name.view();
          m.bad_input = want;
        }
      }
      ++o;
    }
  }
  static constexpr feedthrough_matrix feedthrough = [] {
    feedthrough_matrix m{};
    std::size_t o = 0;
    (fill_row<P>(m, o), ...);
    return m;
  }();
};

template <class Ctx, class C>
concept has_outputs_hook = requires(const C& c, Ctx& ctx) { c.outputs(ctx); };
template <class Ctx, class C>
concept has_derivatives_hook = requires(const C& c, Ctx& ctx) { c.derivatives(ctx); };
template <class Ctx, class C>
concept has_update_hook = requires(C& c, Ctx& ctx) {
  { c.update(ctx) } -> std::convertible_to<bool>;
};
template <class C>
concept has_time_events_hook = requires(const C& c) { c.time_events([](double) {}); };
template <class C>
concept has_sample_time_hook = requires(const C& c, double t) {
  { c.next_sample_time(t) } -> std::convertible_to<double>;
};

}  // namespace detail

/// Compile-time facts about a component type.
template <Component C>
struct component_traits {
  using ports = detail::ports_of<C>;
  using table = detail::port_table<ports>;
  static constexpr std::size_t n_inputs = table::n_inputs;
  static constexpr std::size_t n_outputs = table::n_outputs;
  static constexpr std::size_t n_states = table::n_states;
  static constexpr std::size_t n_parameters = detail::field_count<typename C::params>;
  static_assert(std::tuple_size_v<std::remove_cvref_t<decltype(C::parameter_info)>> ==
                    n_parameters,
                "easy::Component: parameter_info must name every field of params, in order");
};

}  // namespace easy
