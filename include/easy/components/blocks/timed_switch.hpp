#pragma once
/// EASY SW, SX, SY, SZ: switch N variables at TC1 and back at TC2 (seed Vol. II §3.5.1-3.5.4;
/// call lists SX(V01, V02, VA1, VA2, VB1, VB2, SW1, TC1, TC2) and SZ(...)).
///
///   VOk = VAk or VBk, chosen by the initial switch control SW1 (0: VA, 1: VB);
///   at TC1 every output switches to the other input, at TC2 (> TC1) it switches back.
///
/// The switch times are time events: a simulation lands on TC1 and TC2 exactly, and the output
/// changes there and nowhere else. TC2 may be +infinity (never switch back).
/// `timed_switch<T, 1>` is SW, `<T, 2>` SX, `<T, 3>` SY, `<T, 4>` SZ; any N >= 1 works.
///
/// ports   in: va1..vaN, vb1..vbN [any]    out: vo1..voN [any] (the seed's V01..V04)
/// params  start_on_b (SW1) [0/1], tc1 [s], tc2 [s]

#include <cmath>
#include <cstddef>
#include <utility>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T, std::size_t N>
class timed_switch {
  static_assert(N >= 1, "easy::timed_switch: N must be at least 1");

 public:
  static constexpr component_info info{"timed_switch", N == 1   ? "SW"
                                                      : N == 2 ? "SX"
                                                      : N == 3 ? "SY"
                                                      : N == 4 ? "SZ"
                                                               : "",
                                       "easy"};

  template <std::size_t K>
  static constexpr input<indexed_name<"va", K>, "any"> va{};
  template <std::size_t K>
  static constexpr input<indexed_name<"vb", K>, "any"> vb{};
  template <std::size_t K>
  static constexpr output<indexed_name<"vo", K>, "any",
                          feedthrough<indexed_name<"va", K>, indexed_name<"vb", K>>>
      vo{};

  static constexpr auto ports = []<std::size_t... K>(std::index_sequence<K...>) {
    return port_list{va<K + 1>..., vb<K + 1>..., vo<K + 1>...};
  }(std::make_index_sequence<N>{});

  struct params {
    bool start_on_b = false;  ///< SW1: false (0) starts on the VA inputs, true (1) on VB
    double tc1 = 0;           ///< TC1, time of the first switch [s]
    double tc2 = 1;           ///< TC2, time of the switch back [s], > TC1 (may be +inf)
  };
  static constexpr parameter_table<3> parameter_info{
      {{"start_on_b", "0/1"}, {"tc1", "s"}, {"tc2", "s"}}};

  explicit timed_switch(const params& p = {}) : p_(p) {
    require_finite(info, "tc1", p.tc1);
    require(info, !std::isnan(p.tc2), "tc2", p.tc2, "must be a number");
    require(info, p.tc2 > p.tc1, "tc2", p.tc2,
            "the switch-back time TC2 must be later than the switch time TC1");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  /// True while the outputs follow the VB inputs.
  template <class Ctx>
  [[nodiscard]] bool on_b(const Ctx& c) const {
    const bool switched = c.reached(p_.tc1) && !c.reached(p_.tc2);
    return p_.start_on_b != switched;
  }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const bool b = on_b(c);
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((c[vo<K + 1>] = b ? c[vb<K + 1>] : c[va<K + 1>]), ...);
    }(std::make_index_sequence<N>{});
  }

  template <class Sink>
  void time_events(Sink&& at) const {
    at(p_.tc1);
    if (std::isfinite(p_.tc2)) at(p_.tc2);
  }

 private:
  params p_;
};

/// SW: one variable.
template <class T = double>
using timed_switch_1 = timed_switch<T, 1>;
/// SX: two variables.
template <class T = double>
using timed_switch_2 = timed_switch<T, 2>;
/// SY: three variables.
template <class T = double>
using timed_switch_3 = timed_switch<T, 3>;
/// SZ: four variables.
template <class T = double>
using timed_switch_4 = timed_switch<T, 4>;

}  // namespace easy
