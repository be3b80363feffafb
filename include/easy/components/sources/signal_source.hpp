#pragma once
/// easy::signal_source: a forcing function of time as a component (step, ramp, pulse, sine,
/// table; see easy/components/sources/time_function.hpp). The single-component harness drives
/// every input of the component under test with one of these.
///
/// ports   out: y [any] (no inputs)
/// params  function (a time_function; default: the constant 0)

#include "easy/components/sources/time_function.hpp"
#include "easy/core/component.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T = double>
class signal_source {
 public:
  static constexpr component_info info{"signal_source", "", "easy"};

  static constexpr output<"y", "any", no_feedthrough> y{};
  static constexpr port_list ports{y};

  struct params {
    time_function function{};  ///< the forcing function
  };
  static constexpr parameter_table<1> parameter_info{{{"function", "function"}}};

  explicit signal_source(const params& p = {}) : p_(p) {}
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[y] = T(p_.function.value(c.time(), [&](double te) { return c.reached(te); }));
  }

  template <class Sink>
  void time_events(Sink&& at) const {
    p_.function.time_events(at);
  }

 private:
  params p_;
};

}  // namespace easy
