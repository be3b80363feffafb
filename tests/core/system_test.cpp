// The fused system: evaluation order, split evaluation of a component with state-only outputs,
// named access, Integrator Control, rebinding to an AD scalar, and odeint's system concept.
#include "easy/core/system.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <cmath>
#include <functional>
#include <string_view>
#include <typeinfo>
#include <type_traits>

#include "easy/analysis/simulate.hpp"
#include "easy/components/blocks/first_order_lag.hpp"
#include "easy/components/blocks/lead_lag.hpp"
#include "easy/detail/odeint.hpp"
#include "test_components.hpp"

namespace {

// Instances listed consumer-first: the order of evaluation must come from the wiring.
using chain = easy::model<easy::instance<"third", easy_test::gain>,
                          easy::instance<"second", easy_test::gain>,
                          easy::instance<"first", easy_test::gain>,
                          easy::instance<"lag", easy::first_order_lag>, easy::external<"u">,
                          easy::connect<"u", "first.u">, easy::connect<"first.y", "second.u">,
                          easy::connect<"second.y", "third.u">, easy::connect<"third.y", "lag.fin">>;

TEST(System, EvaluationOrderFollowsTheWiringNotTheDeclarationOrder) {
  easy::system<chain> sys;
  sys.set_params<"first">({.k = 2});
  sys.set_params<"second">({.k = 3});
  sys.set_params<"third">({.k = 5});
  sys.set_params<"lag">({.gain = 1, .tc = 0.5});
  sys.set_input("u", 1.0);
  const auto snap = sys.evaluate(sys.initial_state(), 0.0);
  EXPECT_DOUBLE_EQ(snap[sys.signal("third.y")], 30.0);
  EXPECT_DOUBLE_EQ(snap.dxdt[0], 30.0 / 0.5);
}

// The same model named by a class derived from easy::model<...>: the same system, under a
// name that no longer spells out every instance and wire.
struct named_chain : chain {};

TEST(System, ANamedModelIsTheSameSystemUnderAShortName) {
  static_assert(std::is_same_v<easy::model_traits<named_chain>::instances,
                               easy::model_traits<chain>::instances>);
  static_assert(std::is_same_v<easy::model_traits<named_chain>::connects,
                               easy::model_traits<chain>::connects>);
  easy::system<named_chain> named;
  easy::system<chain> plain;
  ASSERT_EQ(named.layout().size(), 1u);
  EXPECT_EQ(named.layout()[0].name, plain.layout()[0].name);
  named.set_params<"first">({.k = 2});
  plain.set_params<"first">({.k = 2});
  named.set_params<"lag">({.gain = 1, .tc = 0.5});
  plain.set_params<"lag">({.gain = 1, .tc = 0.5});
  named.set_input("u", 1.0);
  plain.set_input("u", 1.0);
  const auto a = named.evaluate(named.initial_state(), 0.0);
  const auto b = plain.evaluate(plain.initial_state(), 0.0);
  EXPECT_DOUBLE_EQ(a[named.signal("third.y")], b[plain.signal("third.y")]);
  EXPECT_DOUBLE_EQ(a.dxdt[0], b.dxdt[0]);
  // The mangled name of the system type: the named model's is a few dozen characters, the
  // plain one's carries every entry.
  const std::string_view short_name = typeid(easy::system<named_chain>).name();
  const std::string_view long_name = typeid(easy::system<chain>).name();
  EXPECT_LT(short_name.size(), 80u) << short_name;
  EXPECT_GT(long_name.size(), 4 * short_name.size()) << long_name;
}

// A mass whose position (a state-only output) feeds a spring whose force feeds back into the
// mass's acceleration (a feedthrough output): a cycle of instances, not of ports. The mass is
// evaluated twice: its position before the spring, its acceleration after.
using spring_mass = easy::model<easy::instance<"body", easy_test::mass>,
                                easy::instance<"spring", easy_test::gain>,
                                easy::connect<"body.position_out", "spring.u">,
                                easy::connect<"spring.y", "body.f">>;

TEST(System, InstanceLevelCycleWithoutPortLevelLoopIsEvaluatedInTwoCalls) {
  easy::system<spring_mass> sys;
  sys.set_params<"body">({.m = 2.0});
  sys.set_params<"spring">({.k = -8.0});  // F = -k x with k = 8: omega = sqrt(8/2) = 2
  sys.set_initial("body.x", 1.0);
  const auto snap = sys.evaluate(sys.initial_state(), 0.0);
  EXPECT_DOUBLE_EQ(snap[sys.signal("body.acceleration")], -4.0);
  const auto run = easy::simulate(sys, {.t1 = 2.0, .rtol = 1e-11, .atol = 1e-13});
  EXPECT_NEAR(run.history.final("body.x"), std::cos(2.0 * 2.0), 1e-8);
}

TEST(System, NamedAccessAndItsErrors) {
  easy::system<chain> sys;
  sys.set_parameter("lag.tc", 0.25);
  EXPECT_DOUBLE_EQ(sys.parameter("lag.tc"), 0.25);
  EXPECT_DOUBLE_EQ(sys.params<"lag">().tc, 0.25);
  EXPECT_EQ(sys.state_index("lag.fo"), 0u);
  EXPECT_EQ(decltype(sys)::state_names(), std::vector<std::string>{"lag.fo"});
  EXPECT_EQ(decltype(sys)::output_names().size(), 3u);
  sys.set_initial("lag.fo", 4.0);
  EXPECT_DOUBLE_EQ(sys.initial_state()[0], 4.0);
  try {
    (void)sys.state_index("lag.f0");
    FAIL();
  } catch (const easy::name_error& e) {
    EXPECT_NE(std::string(e.what()).find("'lag.fo'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sys.set_parameter("lag.gian", 1.0), easy::name_error);
  EXPECT_THROW(sys.set_parameter("nolag.tc", 1.0), easy::name_error);
  EXPECT_THROW(sys.set_input("v", 1.0), easy::name_error);
  const auto report = decltype(sys)::layout_report();
  EXPECT_NE(report.find("lag.fo"), std::string::npos);
  const auto params = sys.parameters();
  ASSERT_EQ(params.size(), 5u);  // three gains' k, the lag's gain and tc
  EXPECT_EQ(params[4].name, "lag.tc");
  EXPECT_EQ(params[4].unit, "s");
}

TEST(System, ParameterErrorsNameTheInstance) {
  easy::system<chain> sys;
  try {
    sys.set_parameter("lag.tc", 0.0);
    FAIL();
  } catch (const easy::parameter_error& e) {
    EXPECT_EQ(e.instance(), "lag");
    EXPECT_EQ(e.parameter(), "tc");
    EXPECT_EQ(std::string(e.what()),
              "easy::first_order_lag (LA) \"lag\": parameter tc = 0 is invalid: the time constant "
              "TC must be nonzero");
  }
  EXPECT_DOUBLE_EQ(sys.parameter("lag.tc"), 1.0);  // unchanged after the refusal
  EXPECT_THROW(sys.set_params<"second">({.k = NAN}), easy::parameter_error);
  // A component outside namespace easy is named with its own namespace.
  try {
    sys.set_params<"second">({.k = NAN});
  } catch (const easy::parameter_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("easy_test::gain \"second\": parameter k", 0), 0u) << e.what();
  }
  try {
    sys.set_parameter("second.k", NAN);
  } catch (const easy::parameter_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("easy_test::gain \"second\"", 0), 0u) << e.what();
  }
  static_assert(easy::detail::namespace_of<easy::first_order_lag<double>>() == "easy");
  static_assert(easy::detail::namespace_of<easy_test::gain<double>>() == "easy_test");
  static_assert(easy::detail::namespace_of<int>().empty());
}

// Built alone, outside a model, a component's error names the namespace its info states, and no
// namespace when the info states none: never "easy::" for a user's component.
TEST(System, ParameterErrorsOfAComponentBuiltAloneNameTheNamespaceItsInfoStates) {
  auto message = [](auto make) {
    try {
      make();
    } catch (const easy::parameter_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([] { easy_test::gain<double> g({.k = NAN}); }),
            "gain: parameter k = nan is invalid: must be a finite number");
  EXPECT_EQ(message([] { easy::first_order_lag<double> lag({.gain = 1, .tc = 0}); }),
            "easy::first_order_lag (LA): parameter tc = 0 is invalid: the time constant TC must be nonzero");
  static constexpr easy::component_info stated{"valve", "VL", "acme::hydraulics"};
  EXPECT_EQ(message([] { easy::require(stated, false, "area", -1.0, "the area must be positive"); }),
            "acme::hydraulics::valve (VL): parameter area = -1 is invalid: the area must be positive");
}

// A generic block's "any" takes the unit of the signal that drives it, through chains of
// blocks; mixed or unknown units leave "any".
using unit_chain = easy::model<easy::external<"pitch", "deg">, easy::external<"force", "lb">,
                               easy::instance<"lag", easy::first_order_lag>, easy::instance<"ll", easy::lead_lag>,
                               easy::instance<"g", easy_test::gain>, easy::instance<"loose", easy::first_order_lag>,
                               easy::connect<"pitch", "lag.fin">, easy::connect<"lag.fo", "ll.fin">,
                               easy::connect<"force", "g.u">, easy::connect<"loose.fo", "loose.fin">>;

// A model gives a port its unit where a gain converts units (or nothing drives the block).
using unit_set = easy::model<easy::external<"pitch", "deg">, easy::instance<"stick", easy::lead_lag>,
                             easy::instance<"loose", easy::first_order_lag>, easy::connect<"pitch", "stick.fin">,
                             easy::connect<"loose.fo", "loose.fin">, easy::port_unit<"stick.fo", "in">,
                             easy::port_unit<"loose.fo", "psia">>;

TEST(System, AModelGivesAPortItsUnit) {
  using sys_t = easy::system<unit_set>;
  EXPECT_EQ(sys_t::signal("stick.fo").unit, "in");
  EXPECT_EQ(sys_t::signal("stick.x").unit, "deg");  // not set: from the source
  EXPECT_EQ(sys_t::signal("loose.fo").unit, "psia");
  EXPECT_EQ(sys_t::signal("d(loose.fo)").unit, "psia/s");
  sys_t sys;  // builds: every port_unit names a port
  EXPECT_EQ(sys.state_names().size(), 2u);
}

TEST(System, GenericPortsTakeTheUnitOfTheirSource) {
  using sys_t = easy::system<unit_chain>;
  EXPECT_EQ(sys_t::signal("lag.fo").unit, "deg");
  EXPECT_EQ(sys_t::signal("d(lag.fo)").unit, "deg/s");
  EXPECT_EQ(sys_t::signal("ll.fo").unit, "deg");  // through the lag
  EXPECT_EQ(sys_t::signal("ll.x").unit, "deg");
  EXPECT_EQ(sys_t::signal("g.y").unit, "lb");
  EXPECT_EQ(sys_t::signal("loose.fo").unit, "any");  // fed by itself: nothing to go by
  EXPECT_NE(sys_t::layout_report().find("deg"), std::string::npos);
}

TEST(System, FrozenStateHoldsAndResumesWhenReleased) {
  easy::system<chain> sys;
  sys.set_input("u", 1.0);
  sys.set_params<"lag">({.gain = 1, .tc = 1});
  sys.freeze("lag.fo");
  EXPECT_TRUE(sys.is_frozen("lag.fo"));
  auto held = easy::simulate(sys, {.t1 = 1.0});
  EXPECT_DOUBLE_EQ(held.history.final("lag.fo"), 0.0);
  sys.release("lag.fo");
  auto run = easy::simulate(sys, held.final_state, {.t0 = 1.0, .t1 = 2.0, .rtol = 1e-10, .atol = 1e-12});
  EXPECT_NEAR(run.history.final("lag.fo"), 1.0 - std::exp(-1.0), 1e-8);
}

TEST(System, RebindsToAnAutomaticDifferentiationScalar) {
  using ad = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  easy::system<spring_mass> sys;
  sys.set_params<"body">({.m = 2.0});
  sys.set_params<"spring">({.k = -8.0});
  auto sys_ad = sys.rebind<ad>();
  EXPECT_DOUBLE_EQ(easy::value_of(sys_ad.params<"body">().m), 2.0);
  decltype(sys_ad)::state_type x, dx;
  x[0] = ad(0.5, 2, 0);  // d/dx
  x[1] = ad(0.1, 2, 1);  // d/dv
  sys_ad(x, dx, 0.0);
  // dx/dt = v, dv/dt = -k x / m: the Jacobian is [[0, 1], [-4, 0]].
  EXPECT_DOUBLE_EQ(dx[0].derivatives()[0], 0.0);
  EXPECT_DOUBLE_EQ(dx[0].derivatives()[1], 1.0);
  EXPECT_DOUBLE_EQ(dx[1].derivatives()[0], -4.0);
  EXPECT_DOUBLE_EQ(dx[1].derivatives()[1], 0.0);
}

TEST(System, IsAValueTypeWithoutVirtualFunctions) {
  static_assert(!std::is_polymorphic_v<easy::system<chain>>);
  static_assert(!std::is_polymorphic_v<easy::system<spring_mass>>);
  static_assert(!std::is_polymorphic_v<easy::first_order_lag<double>>);
  static_assert(std::is_copy_constructible_v<easy::system<chain>>);
  static_assert(easy::system<spring_mass>::n_states == 2);
  static_assert(std::is_same_v<easy::system<spring_mass>::state_type, Eigen::Matrix<double, 2, 1>>);
}

TEST(System, CopiesAndAssignmentsHoldTheirOwnComponents) {
  easy::system<chain> sys;
  sys.set_params<"first">({.k = 2});
  sys.set_params<"lag">({.gain = 3, .tc = 0.5});
  easy::system<chain> copy(sys);
  copy.set_params<"first">({.k = 7});
  easy::system<chain> assigned;
  assigned = copy;
  assigned.set_params<"lag">({.gain = 4, .tc = 0.25});
  EXPECT_DOUBLE_EQ(sys.params<"first">().k, 2.0);
  EXPECT_DOUBLE_EQ(copy.params<"first">().k, 7.0);
  EXPECT_DOUBLE_EQ(assigned.params<"first">().k, 7.0);
  EXPECT_DOUBLE_EQ(copy.params<"lag">().tc, 0.5);
  EXPECT_DOUBLE_EQ(assigned.params<"lag">().tc, 0.25);
  // components() holds the instances in the model's order (chain lists "first" third).
  const auto& all = sys.components();
  EXPECT_EQ(&easy::detail::get_component<2>(all), &sys.component<"first">());
  EXPECT_EQ(&easy::detail::get_component<3>(all), &sys.component_at<3>());
  static_assert(std::is_same_v<std::remove_cvref_t<decltype(easy::detail::get_component<3>(all))>,
                               easy::first_order_lag<double>>);
  // A default system value-initializes its components: the same as a default component.
  const easy::system<chain> fresh;
  EXPECT_DOUBLE_EQ(fresh.params<"first">().k, easy_test::gain<double>().parameters().k);
}

TEST(System, IntegratesWithOdeintSteppersDirectly) {
  namespace odeint = boost::numeric::odeint;
  easy::system<spring_mass> sys;
  sys.set_params<"body">({.m = 1.0});
  sys.set_params<"spring">({.k = -1.0});  // omega = 1
  using state = easy::system<spring_mass>::state_type;
  const double t1 = 1.5;

  state x(1.0, 0.0);
  odeint::runge_kutta4<state, double, state, double> rk4;
  for (int i = 0; i < 1500; ++i) rk4.do_step(std::ref(sys), x, i * 1e-3, 1e-3);
  EXPECT_NEAR(x[0], std::cos(t1), 1e-10);

  state y(1.0, 0.0);
  auto controlled = odeint::make_controlled(1e-11, 1e-11, odeint::runge_kutta_dopri5<state, double, state, double>());
  double t = 0, dt = 1e-3;
  while (t < t1) {
    dt = std::min(dt, t1 - t);
    controlled.try_step(std::ref(sys), y, t, dt);
  }
  EXPECT_NEAR(y[0], std::cos(t1), 1e-9);

  auto dense = odeint::make_dense_output(1e-11, 1e-11, odeint::runge_kutta_dopri5<state, double, state, double>());
  dense.initialize(state(1.0, 0.0), 0.0, 1e-3);
  while (dense.current_time() < t1) dense.do_step(std::ref(sys));
  state z;
  dense.calc_state(t1, z);
  EXPECT_NEAR(z[0], std::cos(t1), 1e-9);
}

}  // namespace
