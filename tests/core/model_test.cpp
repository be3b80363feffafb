// The model's type lists and the wiring plan's name lookups on a model large enough to cross the
// filter's sixteen-entry steps: entries of every kind interleaved, instances declared out of
// evaluation order, lookups by name through the plan's hash table, duplicate names, and the
// component type and instance name each context sees.
#include "easy/core/model.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <string_view>
#include <type_traits>
#include <utility>

#include "easy/core/system.hpp"
#include "test_components.hpp"

namespace {

constexpr std::size_t n_gains = 40;

// Instance "gK" multiplies by its gain; g0 reads the external "u", gK reads g(K-1). The
// instances are declared last-first, and the wires, two externals and a port_unit are
// interleaved with them, so every kind of entry falls on both sides of each 16-entry step.
template <class Seq = std::make_index_sequence<n_gains>>
struct gain_chain;
template <std::size_t... I>
struct gain_chain<std::index_sequence<I...>> {
  template <std::size_t K>
  static constexpr auto name = easy::indexed_name<"g", K>;
  template <std::size_t K>
  static constexpr auto in = easy::detail::concat<easy::indexed_name<"g", K>, ".u">();
  template <std::size_t K>
  static constexpr auto out = easy::detail::concat<easy::indexed_name<"g", K>, ".y">();
  // Entry for position K of the chain: its instance (declared in reverse) and the wire into it.
  template <std::size_t K>
  using inst = easy::instance<name<n_gains - 1 - K>, easy_test::gain>;
  template <std::size_t K>
  using wire = std::conditional_t<K == 0, easy::connect<"u", "g0.u">,
                                  easy::connect<out<(K == 0 ? 0 : K - 1)>, in<K>>>;
  using type = easy::model<easy::external<"spare">, inst<I>..., easy::port_unit<"g39.y", "ft">,
                           wire<I>..., easy::external<"u", "ft">>;
};
using chain_model = typename gain_chain<>::type;
using traits = easy::model_traits<chain_model>;

template <std::size_t... K>
constexpr bool instances_in_declared_order(std::index_sequence<K...>) {
  return ((easy::detail::at_t<K, traits::instances>::name.view() ==
           easy::indexed_name<"g", n_gains - 1 - K>.view()) &&
          ...);
}

TEST(Model, TypeListsKeepTheDeclaredOrderAcrossTheFilterSteps) {
  static_assert(traits::instances::size == n_gains);
  static_assert(traits::connects::size == n_gains);
  static_assert(traits::externals::size == 2);
  static_assert(traits::port_units::size == 1);
  static_assert(instances_in_declared_order(std::make_index_sequence<n_gains>{}));
  static_assert(easy::detail::at_t<0, traits::connects>::to.view() == "g0.u");
  static_assert(easy::detail::at_t<n_gains - 1, traits::connects>::from.view() == "g38.y");
  static_assert(easy::detail::at_t<0, traits::externals>::name.view() == "spare");
  static_assert(easy::detail::at_t<1, traits::externals>::name.view() == "u");
  SUCCEED();
}

TEST(Model, ThePlanFindsEveryInstanceByName) {
  constexpr const auto& plan = easy::detail::plan_of<chain_model>::value;
  static_assert(plan.ok());
  for (std::size_t i = 0; i < n_gains; ++i) {
    const std::string name = "g" + std::to_string(n_gains - 1 - i);
    EXPECT_EQ(plan.find_instance(name), i) << name;
  }
  EXPECT_EQ(plan.find_instance("g40"), easy::detail::npos);
  EXPECT_EQ(plan.find_instance("g"), easy::detail::npos);
  EXPECT_EQ(plan.find_instance(""), easy::detail::npos);
  EXPECT_EQ(plan.find_instance("u"), easy::detail::npos);  // an external, not an instance
  static_assert(plan.find_instance("g7") == n_gains - 1 - 7);
}

TEST(Model, TheChainEvaluatesInWiringOrder) {
  easy::system<chain_model> sys;
  sys.set_params<"g0">({.k = 2});
  sys.set_params<"g20">({.k = 3});
  sys.set_params<"g39">({.k = 5});
  sys.set_input("u", 1.5);
  const auto snap = sys.evaluate(sys.initial_state(), 0.0);
  EXPECT_DOUBLE_EQ(snap[sys.signal("g39.y")], 1.5 * 2 * 3 * 5);
  EXPECT_DOUBLE_EQ(snap[sys.signal("g19.y")], 1.5 * 2);
  EXPECT_EQ(sys.signal("g39.y").unit, "ft");
}

// Each context carries its own instance's offsets, sources and name (detail::instance_binding).
using mixed = easy::model<easy::instance<"m", easy_test::mass>, easy::instance<"k", easy_test::gain>,
                          easy::instance<"second_mass", easy_test::mass>,
                          easy::connect<"m.position_out", "k.u">, easy::connect<"k.y", "m.f">,
                          easy::connect<"k.y", "second_mass.f">>;

TEST(Model, EachContextSeesItsComponentAndItsName) {
  using sys_t = easy::system<mixed>;
  static_assert(std::is_same_v<sys_t::component_type<0>, easy_test::mass<double>>);
  static_assert(std::is_same_v<sys_t::component_type<1>, easy_test::gain<double>>);
  static_assert(std::is_same_v<sys_t::component_type<2>, easy_test::mass<double>>);
  const double x[4] = {1, 2, 3, 4};
  double dx[4] = {}, y[4] = {};
  const sys_t::context_for<2> c(x, dx, y, nullptr, 0.0, nullptr, nullptr);
  EXPECT_EQ(c.instance(), "second_mass");
  EXPECT_DOUBLE_EQ(c[easy_test::mass<double>::x], 3.0);  // its states start at offset 2
  EXPECT_DOUBLE_EQ(c[easy_test::mass<double>::v], 4.0);
  const sys_t::context_for<0> c0(x, dx, y, nullptr, 0.0, nullptr, nullptr);
  EXPECT_EQ(c0.instance(), "m");
  EXPECT_DOUBLE_EQ(c0[easy_test::mass<double>::v], 2.0);
}

using duplicated = easy::model<easy::instance<"a", easy_test::gain>, easy::instance<"b", easy_test::gain>,
                               easy::instance<"a", easy_test::gain>, easy::external<"u">,
                               easy::connect<"u", "a.u">, easy::connect<"u", "b.u">>;

TEST(Model, ADuplicateInstanceNameIsFound) {
  constexpr auto plan = easy::detail::analyze_model<duplicated>();
  static_assert(plan.error == easy::detail::wiring_error::duplicate_instance);
  const std::string_view message(plan.message.text.data(), plan.message.length);
  EXPECT_NE(message.find("the name `a` is given to two instances"), std::string_view::npos) << message;
}

}  // namespace
