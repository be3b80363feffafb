#pragma once
// Compile-time analysis of a model: resolves every wire by name, gives every input a source,
// orders the output evaluations by direct feedthrough, and finds the first error, with a message
// that names the ports. Everything here runs in constant evaluation, once per model type.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "easy/core/component.hpp"
#include "easy/core/model.hpp"

namespace easy::detail {

enum class source_kind : unsigned char { none, state, output, external, constant };

struct input_source {
  source_kind kind = source_kind::none;
  std::size_t index = 0;  // state, output or external index
  double value = 0;       // for constants (input defaults)
};

enum class wiring_error : unsigned char {
  none,
  duplicate_instance,
  duplicate_external,
  external_named_like_instance,
  unknown_source,
  unknown_target_instance,
  unknown_target_port,
  target_not_input,
  driven_twice,
  unconnected,
  algebraic_loop,
  bad_feedthrough,
};

/// A fixed-capacity string builder for diagnostics.
struct message_buffer {
  static constexpr std::size_t capacity = 2048;
  std::array<char, capacity> text{};
  std::size_t length = 0;
  constexpr message_buffer& operator<<(std::string_view s) {
    for (char ch : s)
      if (length + 1 < capacity) text[length++] = ch;
    return *this;
  }
  constexpr message_buffer& quoted(std::string_view instance, std::string_view port) {
    *this << "`" << instance;
    if (!port.empty()) *this << "." << port;
    return *this << "`";
  }
};

/// FNV-1a hash of a name. Name lookups compare hashes first: resolving W wires among N instances
/// is then O(W N) integer comparisons in constant evaluation, not O(W N) string comparisons (g++
/// evaluates and caches each string_view comparison as a call of its own: O(N^2) time and memory).
constexpr std::uint64_t name_hash(std::string_view name) {
  const char* p = name.data();
  const std::size_t n = name.size();
  std::uint64_t h = 14695981039346656037ULL;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(p[k]);
    h *= 1099511628211ULL;
  }
  return h;
}

/// Equality of two names by characters, without a library call.
constexpr bool same_name(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  if (n != b.size()) return false;
  const char* pa = a.data();
  const char* pb = b.data();
  for (std::size_t k = 0; k < n; ++k)
    if (pa[k] != pb[k]) return false;
  return true;
}

struct split_name {
  std::string_view instance, port;
  bool dotted = false;
};
constexpr split_name split(std::string_view full) {
  // A plain loop, not string_view::find: g++ 12 with -fsanitize=undefined refuses find()'s
  // null-pointer test on a template parameter object in a constant expression.
  for (std::size_t dot = 0; dot < full.size(); ++dot)
    if (full[dot] == '.') return {full.substr(0, dot), full.substr(dot + 1), true};
  return {full, {}, false};
}

template <class Inst>
using component_of = typename Inst::template type<double>;
template <class Inst>
using table_of = port_table<ports_of<component_of<Inst>>>;

/// One row per (output, input) pair of the same instance that could feed through.
template <class Inst>
inline constexpr std::size_t feedthrough_capacity =
    table_of<Inst>::n_outputs * table_of<Inst>::n_inputs;

struct global_port {
  std::size_t instance = 0;
  port_descriptor port{};
};

template <std::size_t NI, std::size_t NIN, std::size_t NOUT, std::size_t NST, std::size_t NW,
          std::size_t NE, std::size_t NFT>
struct wiring_plan {
  static constexpr std::size_t n_instances = NI, n_inputs = NIN, n_outputs = NOUT,
                               n_states = NST, n_wires = NW, n_externals = NE;

  std::array<std::string_view, NI + 1> instance_names{};
  std::array<std::uint64_t, NI + 1> instance_hashes{};
  // Open-addressing hash table of the instance names: slot -> instance index + 1 (0: empty).
  static constexpr std::size_t n_slots = 2 * NI + 1;
  std::array<std::size_t, n_slots> instance_slots{};
  std::array<std::string_view, NI + 1> component_names{};
  std::array<std::size_t, NI + 1> input_offset{}, output_offset{}, state_offset{};

  std::array<global_port, NIN + 1> inputs{};
  std::array<global_port, NOUT + 1> outputs{};
  std::array<global_port, NST + 1> states{};
  std::array<std::string_view, NE + 1> external_names{};
  std::array<std::string_view, NE + 1> external_units{};
  std::array<double, NE + 1> external_defaults{};

  std::array<input_source, NIN + 1> sources{};
  std::array<std::size_t, NIN + 1> driver{};  // wire index driving each input

  // Direct feedthrough edges (output o reads input i), in CSR form by output.
  std::array<std::size_t, NOUT + 2> ft_begin{};
  std::array<std::size_t, NFT + 1> ft_input{};

  // Evaluation order: each entry is one call of an instance's outputs(); an instance may appear
  // more than once when a cycle at instance level is not a cycle at port level.
  std::array<std::size_t, NOUT + 1> schedule{};
  std::size_t n_groups = 0;

  wiring_error error = wiring_error::none;
  message_buffer message{};

  [[nodiscard]] constexpr bool ok() const { return error == wiring_error::none; }

  /// The instance of this name, or npos: O(1) expected (a model of N instances and W wires
  /// resolves its wires in O(W) steps of constant evaluation, not O(W N)).
  constexpr std::size_t find_instance(std::string_view name) const {
    const std::uint64_t h = name_hash(name);
    for (std::size_t slot = h % n_slots;; slot = (slot + 1) % n_slots) {
      const std::size_t entry = instance_slots[slot];
      if (entry == 0) return npos;
      if (instance_hashes[entry - 1] == h && same_name(instance_names[entry - 1], name))
        return entry - 1;
    }
  }
  constexpr std::size_t find_external(std::string_view name) const {
    for (std::size_t e = 0; e < NE; ++e)
      if (external_names[e] == name) return e;
    return npos;
  }
  template <std::size_t N>
  constexpr std::size_t find_port(const std::array<global_port, N>& ports, std::size_t begin,
                                  std::size_t end, std::string_view name) const {
    for (std::size_t k = begin; k < end; ++k)
      if (ports[k].port.name == name) return k;
    return npos;
  }

  constexpr void fail(wiring_error e) {
    if (error == wiring_error::none) error = e;
  }
};

template <class Plan, class Inst>
constexpr void add_instance(Plan& plan, std::size_t i, std::size_t& ft) {
  using table = table_of<Inst>;
  plan.instance_names[i] = Inst::name.view();
  plan.instance_hashes[i] = name_hash(plan.instance_names[i]);
  plan.component_names[i] = component_of<Inst>::info.name;
  plan.input_offset[i + 1] = plan.input_offset[i] + table::n_inputs;
  plan.output_offset[i + 1] = plan.output_offset[i] + table::n_outputs;
  plan.state_offset[i + 1] = plan.state_offset[i] + table::n_states;
  for (std::size_t k = 0; k < table::n_inputs; ++k)
    plan.inputs[plan.input_offset[i] + k] = {i, table::inputs[k]};
  for (std::size_t k = 0; k < table::n_states; ++k)
    plan.states[plan.state_offset[i] + k] = {i, table::states[k]};
  for (std::size_t o = 0; o < table::n_outputs; ++o) {
    const std::size_t go = plan.output_offset[i] + o;
    plan.outputs[go] = {i, table::outputs[o]};
    plan.ft_begin[go] = ft;
    for (std::size_t k = 0; k < table::n_inputs; ++k)
      if (table::feedthrough.feeds[o][k]) plan.ft_input[ft++] = plan.input_offset[i] + k;
    plan.ft_begin[go + 1] = ft;
  }
  if (!table::feedthrough.bad_output.empty() && plan.ok()) {
    plan.fail(wiring_error::bad_feedthrough);
    plan.message << "easy::output: component " << component_of<Inst>::info.name
                 << " declares output `" << table::feedthrough.bad_output
                 << "` to feed through from `" << table::feedthrough.bad_input
                 << "`, which is not one of its inputs; fix the feedthrough<...> list";
  }
}

template <class Plan, class Ext>
constexpr void add_external(Plan& plan, std::size_t e) {
  plan.external_names[e] = Ext::name.view();
  plan.external_units[e] = Ext::unit.view();
  plan.external_defaults[e] = Ext::default_value;
}

template <class Plan>
constexpr void check_names(Plan& plan) {
  constexpr std::size_t NI = Plan::n_instances, NE = Plan::n_externals;
  // The instance names into their hash table; a name met twice is an error.
  for (std::size_t a = 0; a < NI && plan.ok(); ++a) {
    if (plan.find_instance(plan.instance_names[a]) != npos) {
      plan.fail(wiring_error::duplicate_instance);
      plan.message << "easy::instance: the name `" << plan.instance_names[a]
                   << "` is given to two instances; rename one of them";
      break;
    }
    std::size_t slot = plan.instance_hashes[a] % Plan::n_slots;
    while (plan.instance_slots[slot] != 0) slot = (slot + 1) % Plan::n_slots;
    plan.instance_slots[slot] = a + 1;
  }
  for (std::size_t a = 0; a < NE && plan.ok(); ++a) {
    for (std::size_t b = a + 1; b < NE && plan.ok(); ++b)
      if (plan.external_names[a] == plan.external_names[b]) {
        plan.fail(wiring_error::duplicate_external);
        plan.message << "easy::external: the external input `" << plan.external_names[a]
                     << "` is declared twice; remove one declaration";
      }
    if (plan.ok() && plan.find_instance(plan.external_names[a]) != npos) {
      plan.fail(wiring_error::external_named_like_instance);
      plan.message << "easy::external: the external input `" << plan.external_names[a]
                   << "` has the name of an instance; rename one of them";
    }
  }
}

/// One wire, by name. (A plain function over names, not a template per wire: a model with 180
/// wires instantiates it once.)
template <class Plan>
constexpr void add_wire(Plan& plan, std::size_t w, std::string_view from, std::string_view to) {
  if (!plan.ok()) return;
  // Source: an external, an instance's output, or an instance's state.
  input_source src{};
  const split_name s = split(from);
  if (!s.dotted) {
    const std::size_t e = plan.find_external(from);
    if (e != npos) src = {source_kind::external, e, 0};
  } else if (const std::size_t i = plan.find_instance(s.instance); i != npos) {
    const std::size_t o = plan.find_port(plan.outputs, plan.output_offset[i],
                                         plan.output_offset[i + 1], s.port);
    const std::size_t x = plan.find_port(plan.states, plan.state_offset[i],
                                         plan.state_offset[i + 1], s.port);
    if (o != npos) {
      src = {source_kind::output, o, 0};
    } else if (x != npos) {
      src = {source_kind::state, x, 0};
    }
  }
  if (src.kind == source_kind::none) {
    plan.fail(wiring_error::unknown_source);
    plan.message << "easy::connect: the wire `" << from << "` -> `" << to << "` starts at `"
                 << from << "`, ";
    if (!s.dotted) {
      plan.message << "which is not an easy::external of the model; declare it, or name an "
                      "output as `instance.port`";
    } else if (const std::size_t i = plan.find_instance(s.instance); i == npos) {
      plan.message << "but the model has no instance named `" << s.instance
                   << "`; check the spelling or add the instance";
    } else {
      plan.message << "but instance `" << s.instance << "` (" << plan.component_names[i]
                   << ") has no output or state named `" << s.port << "`";
      if (plan.find_port(plan.inputs, plan.input_offset[i], plan.input_offset[i + 1], s.port) !=
          npos)
        plan.message << " (it is an input; a wire goes from an output to an input)";
    }
    return;
  }
  // Target: an input of an instance.
  const split_name t = split(to);
  const std::size_t ti = t.dotted ? plan.find_instance(t.instance) : npos;
  if (ti == npos) {
    plan.fail(wiring_error::unknown_target_instance);
    plan.message << "easy::connect: the wire `" << from << "` -> `" << to << "` ends at `" << to
                 << "`, ";
    if (!t.dotted)
      plan.message << "which is not an `instance.input` name";
    else
      plan.message << "but the model has no instance named `" << t.instance
                   << "`; check the spelling or add the instance";
    return;
  }
  const std::size_t k =
      plan.find_port(plan.inputs, plan.input_offset[ti], plan.input_offset[ti + 1], t.port);
  if (k == npos) {
    const bool is_out = plan.find_port(plan.outputs, plan.output_offset[ti],
                                       plan.output_offset[ti + 1], t.port) != npos ||
                        plan.find_port(plan.states, plan.state_offset[ti],
                                       plan.state_offset[ti + 1], t.port) != npos;
    plan.fail(is_out ? wiring_error::target_not_input : wiring_error::unknown_target_port);
    plan.message << "easy::connect: the wire `" << from << "` -> `" << to << "` ends at `" << to
                 << "`, but instance `" << t.instance << "` (" << plan.component_names[ti]
                 << ") has no input named `" << t.port << "`";
    if (is_out) plan.message << " (`" << t.port << "` is an output; wires end at inputs)";
    return;
  }
  if (plan.sources[k].kind != source_kind::none) {
    plan.fail(wiring_error::driven_twice);
    plan.message << "easy::connect: input `" << to << "` is driven twice, by `";
    const input_source& f = plan.sources[k];
    if (f.kind == source_kind::external) {
      plan.message << plan.external_names[f.index];
    } else if (f.kind == source_kind::output) {
      plan.message << plan.instance_names[plan.outputs[f.index].instance] << "."
                   << plan.outputs[f.index].port.name;
    } else {
      plan.message << plan.instance_names[plan.states[f.index].instance] << "."
                   << plan.states[f.index].port.name;
    }
    plan.message << "` and by `" << from << "`; remove one of the two wires";
    return;
  }
  plan.sources[k] = src;
  plan.driver[k] = w;
}

template <class Plan>
constexpr void fill_defaults(Plan& plan) {
  for (std::size_t k = 0; k < Plan::n_inputs && plan.ok(); ++k) {
    if (plan.sources[k].kind != source_kind::none) continue;
    const auto& in = plan.inputs[k];
    if (in.port.default_value.present) {
      plan.sources[k] = {source_kind::constant, 0, in.port.default_value.value};
    } else {
      plan.fail(wiring_error::unconnected);
      plan.message << "easy::model: input `" << plan.instance_names[in.instance] << "."
                   << in.port.name << "` of " << plan.component_names[in.instance]
                   << " is not connected and has no default; wire it with easy::connect or "
                      "feed it from an easy::external";
    }
  }
}

/// The outputs that output o reads directly, through its feedthrough inputs.
template <class Plan, class F>
constexpr void for_each_dependency(const Plan& plan, std::size_t o, F&& f) {
  for (std::size_t e = plan.ft_begin[o]; e < plan.ft_begin[o + 1]; ++e) {
    const std::size_t k = plan.ft_input[e];
    if (plan.sources[k].kind == source_kind::output) f(plan.sources[k].index, k);
  }
}

template <class Plan>
constexpr void find_loop(Plan& plan) {
  constexpr std::size_t N = Plan::n_outputs;
  if (!plan.ok() || N == 0) return;
  // Iterative depth-first search; colour 1 = on the current path, 2 = finished.
  std::array<unsigned char, N + 1> colour{};
  std::array<std::size_t, N + 1> path{}, via{}, next_edge{};
  for (std::size_t root = 0; root < N; ++root) {
    if (colour[root] != 0) continue;
    std::size_t depth = 0;
    path[0] = root;
    next_edge[0] = plan.ft_begin[root];
    colour[root] = 1;
    while (true) {
      const std::size_t o = path[depth];
      bool descended = false;
      while (next_edge[depth] < plan.ft_begin[o + 1]) {
        const std::size_t k = plan.ft_input[next_edge[depth]++];
        if (plan.sources[k].kind != source_kind::output) continue;
        const std::size_t dep = plan.sources[k].index;
        if (colour[dep] == 1) {
          // Loop found: dep ... o on the path, and o reads dep through input k.
          std::size_t start = 0;
          while (path[start] != dep) ++start;
          via[depth] = k;
          plan.fail(wiring_error::algebraic_loop);
          plan.message << "easy::model: algebraic loop through direct-feedthrough ports ";
          // Signal-flow order: path[j] reads path[j + 1] through input via[j], and path[depth]
          // reads path[start] through input k.
          const auto& first = plan.outputs[dep];
          plan.message.quoted(plan.instance_names[first.instance], first.port.name);
          for (std::size_t j = depth + 1; j-- > start;) {
            const auto& in = plan.inputs[via[j]];
            const auto& out = plan.outputs[path[j]];
            plan.message << " -> ";
            plan.message.quoted(plan.instance_names[in.instance], in.port.name);
            plan.message << " -> ";
            plan.message.quoted(plan.instance_names[out.instance], out.port.name);
          }
          plan.message << "; break it with a state (e.g. a first-order lag) or remove a wire";
          return;
        }
        if (colour[dep] == 0) {
          via[depth] = k;
          ++depth;
          path[depth] = dep;
          next_edge[depth] = plan.ft_begin[dep];
          colour[dep] = 1;
          descended = true;
          break;
        }
      }
      if (descended) continue;
      colour[o] = 2;
      if (depth == 0) break;
      --depth;
    }
  }
}

template <class Plan>
constexpr void make_schedule(Plan& plan) {
  constexpr std::size_t N = Plan::n_outputs, NI = Plan::n_instances;
  if (!plan.ok() || N == 0) return;
  std::array<bool, N + 1> done{};
  std::size_t remaining = N;
  auto ready = [&](std::size_t o) {
    bool r = !done[o];
    for_each_dependency(plan, o, [&](std::size_t dep, std::size_t) { r = r && done[dep]; });
    return r;
  };
  std::size_t first = 0;  // instances before it have no pending output
  std::array<bool, N + 1> now{};
  while (remaining > 0) {
    while (first < NI && [&] {
      for (std::size_t o = plan.output_offset[first]; o < plan.output_offset[first + 1]; ++o)
        if (!done[o]) return false;
      return true;
    }())
      ++first;
    // Prefer an instance whose pending outputs are all ready: one call finishes it.
    std::size_t pick = npos, partial = npos;
    for (std::size_t i = first; i < NI && pick == npos; ++i) {
      bool any = false, all = true;
      for (std::size_t o = plan.output_offset[i]; o < plan.output_offset[i + 1]; ++o) {
        if (done[o]) continue;
        if (ready(o))
          any = true;
        else
          all = false;
      }
      if (any && all) pick = i;
      if (any && partial == npos) partial = i;
    }
    if (pick == npos) pick = partial;
    if (pick == npos) return;  // unreachable once find_loop passed
    for (std::size_t o = plan.output_offset[pick]; o < plan.output_offset[pick + 1]; ++o)
      now[o] = ready(o);
    for (std::size_t o = plan.output_offset[pick]; o < plan.output_offset[pick + 1]; ++o)
      if (now[o]) {
        done[o] = true;
        --remaining;
      }
    plan.schedule[plan.n_groups++] = pick;
  }
}

template <class... Inst, class... Conn, class... Ext>
constexpr auto analyze(type_list<Inst...>, type_list<Conn...>, type_list<Ext...>) {
  constexpr std::size_t NI = sizeof...(Inst), NW = sizeof...(Conn), NE = sizeof...(Ext);
  constexpr std::size_t NIN = (std::size_t{0} + ... + table_of<Inst>::n_inputs);
  constexpr std::size_t NOUT = (std::size_t{0} + ... + table_of<Inst>::n_outputs);
  constexpr std::size_t NST = (std::size_t{0} + ... + table_of<Inst>::n_states);
  constexpr std::size_t NFT = (std::size_t{0} + ... + feedthrough_capacity<Inst>);
  wiring_plan<NI, NIN, NOUT, NST, NW, NE, NFT> plan{};
  std::size_t i = 0, ft = 0;
  (add_instance<decltype(plan), Inst>(plan, i++, ft), ...);
  std::size_t e = 0;
  (add_external<decltype(plan), Ext>(plan, e++), ...);
  check_names(plan);
  constexpr std::array<std::string_view, NW + 1> from{Conn::from.view()..., {}};
  constexpr std::array<std::string_view, NW + 1> to{Conn::to.view()..., {}};
  for (std::size_t w = 0; w < NW; ++w) add_wire(plan, w, from[w], to[w]);
  fill_defaults(plan);
  find_loop(plan);
  make_schedule(plan);
  return plan;
}

template <class Model>
constexpr auto analyze_model() {
  using traits = model_traits<Model>;
  return analyze(typename traits::instances{}, typename traits::connects{},
                 typename traits::externals{});
}

/// The diagnostic as a fixed string of exactly its length, so that the compiler prints it.
template <std::size_t L>
constexpr fixed_string<L + 1> shrink(const message_buffer& m) {
  fixed_string<L + 1> out;
  for (std::size_t k = 0; k < L; ++k) out.data[k] = m.text[k];
  out.data[L] = '\0';
  return out;
}

/// Instantiated with the model's first error; the text of `Message` is the diagnostic.
template <fixed_string Message>
struct model_error {
  static constexpr bool ok = false;
};

template <bool Ok, fixed_string Message>
struct check_model {
  static_assert(Ok || model_error<Message>::ok,
                "easy::system: the model is ill-formed; the sentence in model_error<...> above "
                "says what is wrong and how to fix it");
  static constexpr bool value = Ok;
};

}  // namespace easy::detail
