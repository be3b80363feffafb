#pragma once
/// The evaluation context a component sees in `outputs(c)`, `derivatives(c)` and `update(c)`.
///
///   c[fin]              the value of input `fin` (wired source, external input or default)
///   c[fo]               the value of state `fo` (const), or a writable output variable
///   c.derivative(fo)    the Output Derivative of state `fo` (write it in derivatives())
///   c.time()            simulation time, s
///   c.reached(tc)       true once time has reached the switch time tc; exact at an event
///   c.frozen(fo)        the Integrator Control of `fo` (true while frozen)
///   c.warn(code, f)     a throttled non-fatal warning; f() returns the message text
///   c.reset(fo, v)      in update() only: set state `fo` to v (a discrete jump, e.g. a limit)
///   c.instance()        the instance name, for messages
///
/// Every port access resolves at compile time to one load or store at a fixed offset.

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/fixed_string.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/warnings.hpp"
#include "easy/detail/wiring.hpp"

namespace easy {

/// Run-time environment shared by the components of one system (replaces the seed's COMMON
/// blocks CTIME and ERMESS): the warning log and the current integration window.
struct run_context {
  warning_log* log = nullptr;
  /// End of the current integration segment. At t == segment_end an event at that time has
  /// not happened yet (the integrator approaches it from the left).
  double segment_end = std::numeric_limits<double>::infinity();
};

namespace detail {

/// What the context of one instance needs of the wiring plan, as a value small enough to be a
/// template argument: the offsets of its states and outputs, the sources of its inputs and its
/// name. The context is templated on this, not on the model: a model's type spells out every
/// instance and wire, so a context per instance carrying it made O(N) functions with mangled
/// names of length O(N) each, an O(N^2) cost in the compiler and in the object file (35 MB for
/// 60 components at -O0).
template <std::size_t NInputs, std::size_t NameCapacity>
struct instance_binding {
  std::size_t state_offset = 0;
  std::size_t output_offset = 0;
  std::array<input_source, NInputs + 1> sources{};
  fixed_string<NameCapacity> name{};
};

/// Instance i's binding, read from the wiring plan.
template <std::size_t NInputs, std::size_t NameCapacity, class Plan>
constexpr instance_binding<NInputs, NameCapacity> make_binding(const Plan& plan, std::size_t i) {
  instance_binding<NInputs, NameCapacity> b{};
  b.state_offset = plan.state_offset[i];
  b.output_offset = plan.output_offset[i];
  for (std::size_t k = 0; k < NInputs; ++k) b.sources[k] = plan.sources[plan.input_offset[i] + k];
  const std::string_view name = plan.instance_names[i];
  for (std::size_t k = 0; k + 1 < NameCapacity; ++k) b.name.data[k] = name[k];
  return b;
}

}  // namespace detail

template <class Scalar, auto Binding, class Component>
class context {
 public:
  using scalar = Scalar;
  using ports = detail::ports_of<Component>;

  constexpr context(const Scalar* x, Scalar* dx, Scalar* y, const Scalar* u, double t,
                    const run_context* run, const bool* frozen, Scalar* x_reset = nullptr)
      : x_(x), dx_(dx), y_(y), u_(u), t_(t), run_(run), frozen_(frozen), x_reset_(x_reset) {}

  template <class P>
  decltype(auto) operator[](const P&) const {
    constexpr std::size_t k = index_of<P>();
    if constexpr (P::kind == port_kind::input) {
      constexpr detail::input_source src = Binding.sources[k];
      if constexpr (src.kind == detail::source_kind::state) {
        return static_cast<const Scalar&>(x_[src.index]);
      } else if constexpr (src.kind == detail::source_kind::output) {
        return static_cast<const Scalar&>(y_[src.index]);
      } else if constexpr (src.kind == detail::source_kind::external) {
        return static_cast<const Scalar&>(u_[src.index]);
      } else {
        return Scalar(src.value);
      }
    } else if constexpr (P::kind == port_kind::state) {
      return static_cast<const Scalar&>(x_[Binding.state_offset + k]);
    } else {
      return static_cast<Scalar&>(y_[Binding.output_offset + k]);
    }
  }

  template <class P>
  Scalar& derivative(const P&) const {
    static_assert(P::kind == port_kind::state,
                  "easy::context::derivative: only an easy::state has an Output Derivative");
    return dx_[Binding.state_offset + index_of<P>()];
  }

  /// Sets a state of this component to `value`: only in the update() hook, where a discrete
  /// jump is allowed (the integrator restarts when update() returns true).
  template <class P>
  void reset(const P&, const Scalar& value) const {
    static_assert(P::kind == port_kind::state,
                  "easy::context::reset: only an easy::state can be reset");
    if (x_reset_ == nullptr)
      throw fatal_error("easy::context::reset: a state may only be reset in update()");
    x_reset_[Binding.state_offset + index_of<P>()] = value;
  }

  template <class P>
  bool frozen(const P&) const {
    static_assert(P::kind == port_kind::state,
                  "easy::context::frozen: only an easy::state has an Integrator Control");
    return frozen_ != nullptr && frozen_[Binding.state_offset + index_of<P>()];
  }

  [[nodiscard]] double time() const { return t_; }

  /// True once the time has reached `switch_time`. While integrating a segment that ends at
  /// `switch_time`, the end point still belongs to "before" (the left limit), so a switch
  /// happens exactly at the event and never inside a step.
  [[nodiscard]] bool reached(double switch_time) const {
    if (t_ < switch_time) return false;
    return !(t_ == switch_time && run_ != nullptr && run_->segment_end == switch_time);
  }

  [[nodiscard]] std::string_view instance() const {
    return Binding.name.view();
  }

  template <class Compose>
  void warn(std::string_view code, Compose&& compose) const {
    if (run_ != nullptr && run_->log != nullptr)
      run_->log->report(instance(), code, t_, static_cast<Compose&&>(compose));
  }

 private:
  template <class P>
  static constexpr std::size_t index_of() {
    constexpr std::size_t k = detail::local_index<std::remove_cvref_t<P>, ports>::value;
    static_assert(k != detail::npos,
                  "easy::context: this port is not one of the component's ports (is it listed "
                  "in `ports`?)");
    return k;
  }

  const Scalar* x_;
  Scalar* dx_;
  Scalar* y_;
  const Scalar* u_;
  double t_;
  const run_context* run_;
  const bool* frozen_;
  Scalar* x_reset_;
};

}  // namespace easy
