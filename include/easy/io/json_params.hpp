#pragma once
// easy-header-requires: nlohmann_json::nlohmann_json
/// Parameters from a human-editable JSON file, set by name on any system (optional: needs
/// nlohmann-json; the core does not).
///
///   easy::apply_json_file(sys, "jindivik.json", "parameters");
/// or, to read the file's other parts too:
///   const nlohmann::json data = easy::read_json_file("jindivik.json");
///   easy::apply_json_parameters(sys, easy::json_member(data, "parameters", "jindivik.json"), "parameters");
///
/// The object holds one entry per quantity. An entry is either a number, with the key naming
/// the parameter ("ol.mass": 99.4), or an object:
///
///   "mass": {"value": 99.4, "unit": "slug", "apply_to": ["ol.mass", "dl.mass"],
///            "source": "...", "note": "..."}
///
/// "value" (a number) is required. "apply_to" lists the parameters ("instance.parameter") that
/// take the value; without it the key itself is the parameter's name. "unit", if present, must
/// equal the unit the component declares for every target (so a file in the wrong units is
/// rejected, not silently used). "source" and "note" are documentation; any other member is an
/// error (a misspelt "unti" would skip the unit check). The values of one instance are set together and the component validates them
/// together (as `set_params` does), so the order of the entries does not matter.
///
/// Every error is an easy::data_error whose message names the offending key, e.g.
///   easy::apply_json_parameters: parameters.mass: unit "kg" does not match "slug" of ol.mass
/// and, through read_json_file and apply_json_file, the file. Conflicts are errors, not "the
/// last one wins": a key written twice in one object (read_json_file), and one parameter set by
/// two entries (apply_json_parameters). A number that does not fit its parameter (an integer,
/// enumeration or 0/1 parameter given 2.5 or 1e10, a number beyond the range of a double) is an
/// error, with the message of set_parameter's parameter_error.
///
///   easy::apply_json_file(sys, "jindivik.json", "parameters");   // read, take the key, apply
///
/// docs/json_parameters.md describes the format, the errors and the conflicts.

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "easy/core/errors.hpp"
#include "easy/core/nearest_name.hpp"
#include "easy/core/model.hpp"
#include "easy/detail/aggregate.hpp"
#include "easy/detail/numeric_field.hpp"

namespace easy {

/// A data file is malformed or does not fit the model; the message names the key.
class data_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {

/// Parses JSON text, refusing a key written twice in one object (nlohmann keeps the last one
/// silently). `source` names the text in messages.
inline nlohmann::json parse_json_strict(const std::string& text, const std::string& source) {
  using json = nlohmann::json;
  struct level {
    std::string name;              // the key (or "[]" for an array) that opened this level
    std::vector<std::string> keys; // an object's keys so far
    bool object = false;
  };
  std::vector<level> stack;
  std::string pending_key;  // the key just read: it names the value that follows
  auto path = [&](const std::string& last) {
    std::string p;
    for (std::size_t k = 1; k < stack.size(); ++k) p += (p.empty() ? "" : ".") + stack[k].name;
    return p + (p.empty() ? "" : ".") + last;
  };
  json::parser_callback_t check = [&](int, json::parse_event_t event, json& parsed) -> bool {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        const bool in_array = !stack.empty() && !stack.back().object;
        stack.push_back({in_array ? "[]" : pending_key, {}, event == json::parse_event_t::object_start});
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!stack.empty()) stack.pop_back();
        break;
      case json::parse_event_t::key: {
        pending_key = parsed.get<std::string>();
        auto& keys = stack.back().keys;
        for (const auto& k : keys)
          if (k == pending_key)
            throw data_error("easy::read_json_file: " + source + ": the key '" + path(pending_key) +
                             "' is written twice (JSON keeps only one of them; remove the other)");
        keys.push_back(pending_key);
        break;
      }
      case json::parse_event_t::value: break;
    }
    return true;
  };
  try {
    return json::parse(text, check, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {
    // parse errors, and numbers beyond the range of a double (out_of_range.406)
    throw data_error("easy::read_json_file: " + source + " is not valid JSON: " + e.what());
  }
}

}  // namespace detail

/// Reads and parses a JSON file (comments allowed); errors name the file. A directory, a key
/// written twice in one object, and a number beyond the range of a double, are errors.
inline nlohmann::json read_json_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw data_error("easy::read_json_file: '" + path + "' is a directory, not a JSON file");
  std::ifstream in(path);
  if (!in) throw data_error("easy::read_json_file: cannot open '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return detail::parse_json_strict(text.str(), "'" + path + "'");
}

/// The member `key` of `object`, or a data_error naming `where` (e.g. the file) and the key.
inline const nlohmann::json& json_member(const nlohmann::json& object, std::string_view key,
                                         std::string_view where) {
  if (!object.is_object())
    throw data_error(std::string(where) + ": expected an object with the member \"" + std::string(key) +
                     "\", found " + std::string(object.type_name()));
  const auto it = object.find(std::string(key));
  if (it == object.end()) {
    std::string known;
    for (auto m = object.begin(); m != object.end(); ++m) known += (known.empty() ? "\"" : "\", \"") + m.key();
    throw data_error(std::string(where) + ": the member \"" + std::string(key) + "\" is missing (" +
                     (known.empty() ? std::string("the object is empty") : "it has " + known + "\"") + ")");
  }
  return *it;
}

/// The number at `key` of `object` (a member named "value" etc.), or a data_error naming it.
inline double json_number(const nlohmann::json& object, std::string_view key,
                          std::string_view where) {
  const auto it = object.find(std::string(key));
  if (it == object.end())
    throw data_error(std::string(where) + ": the member \"" + std::string(key) + "\" is missing");
  if (!it->is_number())
    throw data_error(std::string(where) + "." + std::string(key) + ": expected a number, found " +
                     it->dump());
  return it->get<double>();
}

namespace detail {

struct json_assignment {
  std::string key;     // where it came from, e.g. "parameters.mass"
  std::string target;  // "instance.parameter"
  double value = 0;
};

/// The params of one component with the numeric fields that `group` names changed (all of
/// instance `instance`). Templated on the component, not on the system and the instance's
/// index: its lambdas and field visits are then compiled once per component type, with short
/// names (a function per instance of a system would spell out the whole model in every name).
template <class Component, class Scalar>
typename Component::params assigned_parameters(typename Component::params p, const std::string& instance,
                                               const std::vector<const json_assignment*>& group,
                                               const std::string& api) {
  for (const json_assignment* a : group) {
    const std::string name = a->target.substr(instance.size() + 1);
    std::size_t slot = Component::parameter_info.size();
    for (std::size_t j = 0; j < Component::parameter_info.size(); ++j)
      if (Component::parameter_info[j].name == name) slot = j;
    bool set = false;
    // An integer, a code or a switch takes only a whole number within its type's range, a float
    // only a number within its range (as set_parameter: easy/detail/numeric_field.hpp).
    for_each_field(p, [&](auto idx, auto& field) {
      using F = std::remove_cvref_t<decltype(field)>;
      if (idx() != slot) return;
      if constexpr (std::is_arithmetic_v<F> || std::is_enum_v<F> || std::is_same_v<F, Scalar>) {
        try {
          store_number<Component>(field, a->value, instance, name);
        } catch (const parameter_error& e) {
          throw data_error(api + a->key + ": " + e.what());
        }
        set = true;
      }
    });
    if (!set)
      throw data_error(api + a->key + ": parameter '" + a->target + "' is not a number");
  }
  return p;
}

/// Sets the numeric parameters in `group` (all of instance `instance`) in one step: the
/// instance's params are copied, the fields changed, and the component rebuilt once.
template <class System, std::size_t I>
bool set_instance_parameters_at(System& sys, const std::string& instance,
                                const std::vector<const json_assignment*>& group,
                                const std::string& api) {
  using instances = typename model_traits<typename System::model_type>::instances;
  using entry = at_t<I, instances>;
  if (entry::name.view() != instance) return false;
  using component = typename System::template component_type<I>;
  const auto p = assigned_parameters<component, typename System::scalar>(
      sys.template params<entry::name>(), instance, group, api);
  try {
    sys.template set_params<entry::name>(p);
  } catch (const parameter_error& e) {
    const json_assignment* culprit = group.front();
    for (const json_assignment* a : group)
      if (a->target == instance + "." + e.parameter()) culprit = a;
    throw data_error(api + culprit->key + ": " + e.what());
  }
  return true;
}

template <class System, class Group>
void set_instance_parameters(System& sys, const std::string& instance, const Group& group,
                             const std::string& api) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (set_instance_parameters_at<System, I>(sys, instance, group, api) || ...);
  }(std::make_index_sequence<System::n_instances>{});
}

}  // namespace detail

/// Sets the parameters described by `entries` (an object, see the top of this header) on
/// `sys`. `where` names the object in messages (e.g. "parameters"). Returns the names set.
template <class System>
std::vector<std::string> apply_json_parameters(System& sys, const nlohmann::json& entries,
                                               std::string_view where = "parameters") {
  const std::string api = "easy::apply_json_parameters: ";
  if (!entries.is_object())
    throw data_error(api + std::string(where) + ": expected an object of parameters, found " +
                     std::string(entries.type_name()));
  const auto declared = sys.parameters();
  auto unit_of = [&](const std::string& name) -> const std::string* {
    for (const auto& e : declared)
      if (e.name == name) return &e.unit;
    return nullptr;
  };
  using assignment = detail::json_assignment;
  std::vector<assignment> pending;
  std::vector<std::string> done;
  for (auto it = entries.begin(); it != entries.end(); ++it) {
    const std::string key = it.key();
    const nlohmann::json& entry = it.value();
    const std::string here = std::string(where) + "." + key;
    double value = 0;
    std::vector<std::string> targets;
    std::string unit;
    if (entry.is_number()) {
      value = entry.get<double>();
      targets.push_back(key);
    } else if (entry.is_object()) {
      // a misspelt member ("unti") would otherwise skip its check silently
      for (auto m = entry.begin(); m != entry.end(); ++m)
        if (m.key() != "value" && m.key() != "unit" && m.key() != "apply_to" && m.key() != "source" &&
            m.key() != "note")
          throw data_error(api + here + "." + m.key() +
                           ": unknown member (an entry has \"value\", \"unit\", \"apply_to\", \"source\", \"note\")");
      value = json_number(entry, "value", api + here);
      if (const auto a = entry.find("apply_to"); a != entry.end()) {
        if (!a->is_array() || a->empty())
          throw data_error(api + here + ".apply_to: expected a non-empty list of names");
        for (const auto& t : *a) {
          if (!t.is_string())
            throw data_error(api + here + ".apply_to: expected names, found " + t.dump());
          targets.push_back(t.get<std::string>());
        }
      } else {
        targets.push_back(key);
      }
      if (const auto u = entry.find("unit"); u != entry.end()) {
        if (!u->is_string()) throw data_error(api + here + ".unit: expected a string");
        unit = u->get<std::string>();
      }
    } else {
      throw data_error(api + here + ": expected a number or an object with a \"value\", found " +
                       entry.dump());
    }
    for (const auto& target : targets) {
      const std::string* declared_unit = unit_of(target);
      if (declared_unit == nullptr) {
        std::vector<std::string> names;
        names.reserve(declared.size());
        for (const auto& e : declared) names.push_back(e.name);
        const std::string near = nearest_name(target, names);
        throw data_error(api + here + ": the model has no parameter named '" + target + "'" +
                         (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
      }
      if (!unit.empty() && unit != *declared_unit)
        throw data_error(api + here + ": unit \"" + unit + "\" does not match \"" +
                         *declared_unit + "\" of " + target);
      pending.push_back({here, target, value});
    }
  }
  // One parameter set by two entries is a conflict, whatever their values.
  for (std::size_t k = 0; k < pending.size(); ++k)
    for (std::size_t j = 0; j < k; ++j)
      if (pending[j].target == pending[k].target)
        throw data_error(api + pending[k].key + ": parameter '" + pending[k].target + "' is also set by " +
                         pending[j].key + " (one entry per parameter: remove one, or drop it from apply_to)");
  // A component validates all its parameters together (e.g. the triangle inequality of three
  // moments of inertia), so the values of one instance are set in one step.
  std::vector<bool> used(pending.size(), false);
  for (std::size_t first = 0; first < pending.size(); ++first) {
    if (used[first]) continue;
    const std::string instance = pending[first].target.substr(0, pending[first].target.find('.'));
    std::vector<const assignment*> group;
    for (std::size_t k = first; k < pending.size(); ++k) {
      if (!used[k] &&
          pending[k].target.compare(0, pending[k].target.find('.'), instance) == 0 &&
          pending[k].target.find('.') == instance.size()) {
        used[k] = true;
        group.push_back(&pending[k]);
      }
    }
    detail::set_instance_parameters(sys, instance, group, api);
    for (const assignment* a : group) done.push_back(a->target);
  }
  return done;
}

/// Reads the JSON file `path` and sets the parameters of its member `key` (see
/// apply_json_parameters); every error names the file and the key.
template <class System>
std::vector<std::string> apply_json_file(System& sys, const std::string& path, std::string_view key = "parameters") {
  const nlohmann::json data = read_json_file(path);
  const nlohmann::json& entries = json_member(data, key, "easy::apply_json_file: '" + path + "'");
  try {
    return apply_json_parameters(sys, entries, key);
  } catch (const data_error& e) {
    throw data_error(std::string(e.what()) + " (in '" + path + "')");
  }
}

}  // namespace easy
