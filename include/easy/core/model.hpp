#pragma once
/// A model: named component instances, wires and external inputs, all named at compile time.
///
///   using servo_loop = easy::model<
///       easy::instance<"demand", easy::weighted_sum>,
///       easy::instance<"servo", easy::lead_lag>,
///       easy::external<"theta_error", "deg">,
///       easy::connect<"theta_error", "demand.fin">,   // external -> input
///       easy::connect<"demand.fo", "servo.fin">>;     // output (or state) -> input
///
/// A model is only a description: `easy::system<servo_loop, T>` fuses it, for any scalar T.
/// Names are `instance.port`; an external input is named without a dot.

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "easy/core/component.hpp"
#include "easy/core/fixed_string.hpp"
#include "easy/core/ports.hpp"

namespace easy {

namespace detail {
template <fixed_string Name>
constexpr bool plain_name() {
  if (Name.size() == 0) return false;
  for (char ch : Name.view())
    if (ch == '.' || ch == ' ' || ch == '\'' || ch == '"') return false;
  return true;
}
}  // namespace detail

/// A named instance of component template C (C<T> for the system's scalar T). Templates with
/// more parameters are adapted with an alias, e.g. `template <class T> using s4 = switch_n<T, 4>`.
template <fixed_string Name, template <class> class C>
  requires Component<C<double>>
struct instance {
  static_assert(detail::plain_name<Name>(),
                "easy::instance: an instance name must be non-empty and contain no '.', space or "
                "quote");
  static constexpr auto name = Name;
  template <class T>
  using type = C<T>;
};

/// A wire from a source ("instance.output", "instance.state" or an external's name) to an
/// input ("instance.input").
template <fixed_string From, fixed_string To>
struct connect {
  static constexpr auto from = From;
  static constexpr auto to = To;
};

/// An external input of the model: a value set at run time (`sys.set_input("name", v)`) and
/// an input of the linear model. Default value `Default` (0 unless given).
template <fixed_string Name, fixed_string Unit = "any", double Default = 0.0>
struct external {
  static_assert(detail::plain_name<Name>(),
                "easy::external: an external input's name must be non-empty and contain no '.', "
                "space or quote");
  static constexpr auto name = Name;
  static constexpr auto unit = Unit;
  static constexpr double default_value = Default;
};

/// Gives one port of one instance its unit in this model, e.g. a generic block's "any":
///   easy::port_unit<"servo.fo", "deg">
/// Without it a port declared "any" ("any*s", "any/s") takes the unit of the signals that drive
/// its block when they agree (system::resolved_unit); a block whose gain converts units needs
/// this entry. The unit is used in recordings (CSV headers, plot legends) and reports.
template <fixed_string Port, fixed_string Unit>
struct port_unit {
  static constexpr auto port = Port;
  static constexpr auto unit = Unit;
};

template <class... Entries>
struct model {};

namespace detail {

template <class E>
struct is_instance_entry : std::false_type {};
template <fixed_string N, template <class> class C>
struct is_instance_entry<instance<N, C>> : std::true_type {};

template <class E>
struct is_connect_entry : std::false_type {};
template <fixed_string F, fixed_string T>
struct is_connect_entry<connect<F, T>> : std::true_type {};

template <class E>
struct is_external_entry : std::false_type {};
template <fixed_string N, fixed_string U, double D>
struct is_external_entry<external<N, U, D>> : std::true_type {};

template <class E>
struct is_port_unit_entry : std::false_type {};
template <fixed_string P, fixed_string U>
struct is_port_unit_entry<port_unit<P, U>> : std::true_type {};

template <class... T>
struct type_list {
  static constexpr std::size_t size = sizeof...(T);
};

// Type-list utilities in O(N) instantiations. (A recursive filter or index, peeling one type
// at a time, instantiates a class per position with the rest of the pack as its arguments: O(N^2)
// template arguments to build, hash and compare for a model of N entries.)

/// The types of a pack, each as the base `indexed_entry<I, T>` of one class: `entry_at<I>`
/// picks one by overload deduction against the bases, without a recursion.
template <std::size_t I, class T>
struct indexed_entry {
  using type = T;
};
template <class Seq, class... T>
struct indexed_entries;
template <std::size_t... I, class... T>
struct indexed_entries<std::index_sequence<I...>, T...> : indexed_entry<I, T>... {};
template <std::size_t I, class T>
indexed_entry<I, T> entry_at(const indexed_entry<I, T>&);  // declared only: for decltype

/// Two type lists joined.
template <class A, class B>
struct join2;
template <class... A, class... B>
struct join2<type_list<A...>, type_list<B...>> {
  using type = type_list<A..., B...>;
};

/// A few short lists joined (each step copies only the short lists).
template <class... L>
struct join_short {
  using type = type_list<>;
};
template <class L>
struct join_short<L> {
  using type = L;
};
template <class L1, class L2, class... Rest>
struct join_short<L1, L2, Rest...> {
  using type = typename join_short<typename join2<L1, L2>::type, Rest...>::type;
};

template <template <class> class Pred, class E>
using keep_t = std::conditional_t<Pred<E>::value, type_list<E>, type_list<>>;

/// The entries that satisfy Pred, in order: sixteen entries a step, so that the kept list and
/// the rest of the pack, both O(N) long, are copied N/16 times rather than N times.
template <template <class> class Pred, class Kept, class... E>
struct filter_impl {
  using type = typename join2<Kept, typename join_short<keep_t<Pred, E>...>::type>::type;
};
template <template <class> class Pred, class Kept, class E0, class E1, class E2, class E3,
          class E4, class E5, class E6, class E7, class E8, class E9, class E10, class E11,
          class E12, class E13, class E14, class E15, class... Rest>
struct filter_impl<Pred, Kept, E0, E1, E2, E3, E4, E5, E6, E7, E8, E9, E10, E11, E12, E13, E14,
                   E15, Rest...> {
  using step = typename join_short<
      keep_t<Pred, E0>, keep_t<Pred, E1>, keep_t<Pred, E2>, keep_t<Pred, E3>, keep_t<Pred, E4>,
      keep_t<Pred, E5>, keep_t<Pred, E6>, keep_t<Pred, E7>, keep_t<Pred, E8>, keep_t<Pred, E9>,
      keep_t<Pred, E10>, keep_t<Pred, E11>, keep_t<Pred, E12>, keep_t<Pred, E13>,
      keep_t<Pred, E14>, keep_t<Pred, E15>>::type;
  using type = typename filter_impl<Pred, typename join2<Kept, step>::type, Rest...>::type;
};
template <template <class> class Pred, class... E>
using filter = typename filter_impl<Pred, type_list<>, E...>::type;

template <class E>
struct is_model_entry
    : std::bool_constant<is_instance_entry<E>::value || is_connect_entry<E>::value ||
                         is_external_entry<E>::value || is_port_unit_entry<E>::value> {};

template <std::size_t I, class List>
struct at;
template <std::size_t I, class... T>
struct at<I, type_list<T...>> {
  static_assert(I < sizeof...(T), "easy: type-list index out of range");
  using type = typename decltype(entry_at<I>(
      std::declval<indexed_entries<std::index_sequence_for<T...>, T...>>()))::type;
};
template <std::size_t I, class List>
using at_t = typename at<I, List>::type;

/// The easy::model<...> a model is or derives from (declared only: for decltype).
template <class... E>
model<E...> model_base(const model<E...>&);

template <class M>
concept names_a_model = requires(const M& m) { detail::model_base(m); };

}  // namespace detail

/// The parts of a model, as type lists. A model is an easy::model<...>, or a class derived from
/// one that names it:
///
///   struct servo_loop : easy::model<...> {};
///
/// The named form is the one to prefer for large models: compiler messages, symbol names and the
/// compiler's work on them then carry the short name instead of every instance and wire (for a
/// model of 120 components the names of system's members are 41 kB each, and g++ mangles each
/// name in time that grows with the square of its length; docs/build_time.md).
template <class Model>
struct model_traits {
  static_assert(detail::names_a_model<Model>,
                "easy::model_traits: a model is an easy::model<...> or a class derived from one");
};
template <detail::names_a_model Model>
struct model_traits<Model>
    : model_traits<decltype(detail::model_base(std::declval<const Model&>()))> {};
template <class... E>
struct model_traits<model<E...>> {
  static_assert((detail::is_model_entry<E>::value && ...),
                "easy::model: every entry must be an easy::instance, easy::connect, "
                "easy::external or easy::port_unit");
  using instances = detail::filter<detail::is_instance_entry, E...>;
  using connects = detail::filter<detail::is_connect_entry, E...>;
  using externals = detail::filter<detail::is_external_entry, E...>;
  using port_units = detail::filter<detail::is_port_unit_entry, E...>;
};

}  // namespace easy
