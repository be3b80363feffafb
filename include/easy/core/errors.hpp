#pragma once
/// Errors (the seed's IFATAL): exceptions that name the component instance, the parameter, the
/// value and the rule.
///
///   parameter_error   an Input Parameter violates its rule when a component is built or changed
///   fatal_error       a condition during evaluation that must stop the run (e.g. MB divisor = 0)
///   simulation_error  the run itself failed (non-finite state, no progress, bad options)
///   name_error        a run-time name ("servo.fo") does not exist in the model

#include <charconv>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "easy/core/scalar.hpp"

namespace easy {

namespace detail {

/// Shortest round-trip text of a number, for error messages.
inline std::string format_number(double v) {
  char buf[64];
  auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

template <class V>
std::string format_value(const V& v) {
  if constexpr (std::is_convertible_v<const V&, std::string_view>) {
    return std::string(std::string_view(v));
  } else if constexpr (std::is_enum_v<V>) {
    return std::to_string(static_cast<long long>(v));
  } else if constexpr (std::is_integral_v<V>) {
    return std::to_string(v);
  } else {
    return format_number(value_of(v));
  }
}

/// The namespace of type C as the compiler spells it ("easy", "acme::hydraulics"; empty for the
/// global namespace; a leading anonymous namespace is dropped), for messages.
template <class C>
constexpr std::string_view namespace_of() {
#if defined(__GNUC__) || defined(__clang__)
  std::string_view p = __PRETTY_FUNCTION__;  // "... [with C = acme::valve<double>; ...]" (g++),
  const auto at = p.find("C = ");             // "... [C = acme::valve<double>]" (clang)
  if (at == std::string_view::npos) return "easy";
  p = p.substr(at + 4);
  p = p.substr(0, p.find_first_of(";]<"));
  for (bool again = true; again;) {  // g++ writes "{anonymous}::", clang "(anonymous namespace)::"
    again = false;
    for (std::string_view anonymous : {std::string_view("{anonymous}::"), std::string_view("(anonymous namespace)::")})
      if (p.starts_with(anonymous)) {
        p.remove_prefix(anonymous.size());
        again = true;
      }
  }
  const auto last = p.rfind("::");
  return last == std::string_view::npos ? std::string_view{} : p.substr(0, last);
#else
  return "easy";
#endif
}

}  // namespace detail

/// An Input Parameter violates its rule.
///
/// what(): `easy::first_order_lag (LA) "servo": parameter tc = 0 is invalid: the time constant
/// must be nonzero`. The instance is empty while the component is built alone; the model fills
/// it in when it rethrows.
class parameter_error : public std::invalid_argument {
 public:
  /// `scope`: the component's namespace, as the message names it ("easy::first_order_lag").
  parameter_error(std::string component, std::string instance, std::string parameter,
                  std::string value, std::string rule, std::string scope = "easy")
      : std::invalid_argument(compose(scope, component, instance, parameter, value, rule)),
        component_(std::move(component)),
        instance_(std::move(instance)),
        parameter_(std::move(parameter)),
        value_(std::move(value)),
        rule_(std::move(rule)),
        scope_(std::move(scope)) {}

  [[nodiscard]] const std::string& component() const noexcept { return component_; }
  [[nodiscard]] const std::string& instance() const noexcept { return instance_; }
  [[nodiscard]] const std::string& parameter() const noexcept { return parameter_; }
  [[nodiscard]] const std::string& value() const noexcept { return value_; }
  [[nodiscard]] const std::string& rule() const noexcept { return rule_; }

  [[nodiscard]] const std::string& scope() const noexcept { return scope_; }

  /// The same error, attributed to a named instance (and, if given, to a component's namespace:
  /// a model knows the component's type, a component's constructor does not).
  [[nodiscard]] parameter_error for_instance(std::string_view instance) const {
    return {component_, std::string(instance), parameter_, value_, rule_, scope_};
  }
  [[nodiscard]] parameter_error for_instance(std::string_view instance, std::string_view scope) const {
    return {component_, std::string(instance), parameter_, value_, rule_, std::string(scope)};
  }

 private:
  static std::string compose(const std::string& scope, const std::string& component,
                             const std::string& instance, const std::string& parameter,
                             const std::string& value, const std::string& rule) {
    std::string msg = (scope.empty() ? "" : scope + "::") + component;
    if (!instance.empty()) msg += " \"" + instance + "\"";
    msg += ": parameter " + parameter + " = " + value + " is invalid: " + rule;
    return msg;
  }

  std::string component_, instance_, parameter_, value_, rule_, scope_;
};

/// A fatal condition during evaluation (the seed's IFATAL = 1): the run stops.
class fatal_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A simulation or analysis could not proceed (non-finite state, no progress, bad options).
class simulation_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run-time name does not exist in the model.
class name_error : public std::out_of_range {
 public:
  using std::out_of_range::out_of_range;
};

/// Identity of a component type: its C++ name, the seed's two-to-six-letter code and its
/// namespace. The namespace is what an error names before the component when the component is
/// built alone, outside a model (a constructor cannot know its own type's namespace): easy's
/// components say "easy"; a user's component may say its own ("acme::hydraulics") or nothing,
/// and is then named without one. Inside a model the error always names the namespace the
/// compiler gives the type.
struct component_info {
  std::string_view name;     // e.g. "first_order_lag"
  std::string_view seed_id;  // e.g. "LA"; empty for easy's own components
  std::string_view scope{};  // e.g. "easy"; empty: unstated
  [[nodiscard]] std::string label() const {
    std::string s(name);
    if (!seed_id.empty()) s += " (" + std::string(seed_id) + ")";
    return s;
  }
};

/// Throws `parameter_error` unless `ok`. Used in component constructors:
///   easy::require(info, p.tc != 0, "tc", p.tc, "the time constant must be nonzero");
template <class V>
void require(const component_info& who, bool ok, std::string_view parameter, const V& value,
             std::string_view rule) {
  if (!ok) {
    throw parameter_error(who.label(), "", std::string(parameter), detail::format_value(value),
                          std::string(rule), std::string(who.scope));
  }
}

/// Throws `parameter_error` unless the value of `value` is finite.
template <class V>
void require_finite(const component_info& who, std::string_view parameter, const V& value) {
  require(who, is_finite(value), parameter, value, "must be a finite number");
}

}  // namespace easy
