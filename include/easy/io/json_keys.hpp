#pragma once
// easy-header-requires: nlohmann_json::nlohmann_json
/// The keys a data file may hold: a misspelt key is an error that names the file, the key and
/// the nearest known key, not a default silently used (optional: needs nlohmann-json).
///
///   easy::require_known_keys(run, {"sink_rate", "weight"}, "'landing.json': run");
///     -> 'landing.json': run.sink_rat: unknown key (did you mean "sink_rate"?)
///
/// A section read entry by entry records the keys it reads, so that its known keys are the ones
/// its reader reads (one list, not two to keep in step):
///
///   easy::json_section run(data, "run", "'landing.json'");   // data.run must be an object
///   const double sink = run.number("sink_rate", "ft/s");      // {"value": 8, "unit": "ft/s"}
///   const int seed = run.integer<int>("seed", "-", 1);        // a whole number >= 1
///   run.allow("note");                                        // documentation, not read
///   run.finish();                                             // any other key is an error
///
/// An entry is {"value": <number>, "unit": "<unit>", "source": "...", "note": "..."}: "value" is
/// required, "unit" (if present) must be the reader's, and no other member is allowed (a
/// misspelt "unti" would otherwise skip the unit check). Errors are easy::data_error.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "easy/core/nearest_name.hpp"
#include "easy/io/json_params.hpp"

namespace easy {

/// Throws a data_error unless every member of `object` is one of `known`: "<where>.<key>:
/// unknown key (did you mean "<nearest>"?)", or, with no near one, the list of known keys.
/// `where` names the file and the section, e.g. "'jindivik_acls.json': run", or, ending in
/// ':', a file's top level ("'jindivik_acls.json':" gives "'jindivik_acls.json': runn: ...").
inline void require_known_keys(const nlohmann::json& object, const std::vector<std::string>& known,
                               std::string_view where) {
  if (!object.is_object()) return;
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
    const std::string near = nearest_name(it.key(), known);
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "\"" : ", \"") + k + "\"";
    // "<file>: run" + "." + key; a file's top level, "<file>:" + " " + key
    const std::string at = std::string(where) + (!where.empty() && where.back() == ':' ? " " : ".") + it.key();
    throw data_error(at + ": unknown key " +
                     (near.empty() ? "(the known keys are " + list + ")" : "(did you mean \"" + near + "\"?)"));
  }
}

/// The member `key` of `data`, which must be an object (a section of a data file); a data_error
/// naming `where` and the key when `data` is not an object, the member is missing, or it is not
/// an object.
inline const nlohmann::json& json_object_member(const nlohmann::json& data, std::string_view key,
                                                std::string_view where) {
  if (!data.is_object())
    throw data_error(std::string(where) + ": expected an object of sections (\"" + std::string(key) +
                     "\", ...), found " + std::string(data.type_name()));
  const auto it = data.find(std::string(key));
  if (it == data.end())
    throw data_error(std::string(where) + ": the section \"" + std::string(key) + "\" is missing");
  if (!it->is_object())
    throw data_error(std::string(where) + ": " + std::string(key) + ": expected an object of entries, found " +
                     std::string(it->type_name()) + " " + it->dump());
  return *it;
}

/// The list of numbers at `key` of `object` (a table's "x" or "f"); a data_error naming
/// `where`.<key> when it is missing, not a list, or holds anything but finite numbers.
inline std::vector<double> json_numbers(const nlohmann::json& object, std::string_view key, std::string_view where) {
  const std::string here = std::string(where) + "." + std::string(key);
  if (!object.is_object())
    throw data_error(std::string(where) + ": expected an object with \"" + std::string(key) + "\", found " +
                     object.dump());
  const auto it = object.find(std::string(key));
  if (it == object.end()) throw data_error(here + ": the member is missing");
  if (!it->is_array()) throw data_error(here + ": expected a list of numbers, found " + it->dump());
  std::vector<double> out;
  for (const auto& v : *it) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw data_error(here + ": expected a list of numbers, found " + v.dump() + " in it");
    out.push_back(v.get<double>());
  }
  return out;
}

/// One section of a data file (an object of entries), read entry by entry; finish() refuses the
/// keys that were neither read nor allowed.
class json_section {
 public:
  /// `data`'s member `name`, which must be an object; `file` names the file in messages.
  json_section(const nlohmann::json& data, std::string name, std::string file)
      : object_(&json_object_member(data, name, file)), where_(file + ": " + name) {}
  /// An object that is not a member of a larger one (e.g. a file's top level): `where` names it.
  json_section(const nlohmann::json& object, std::string where)
      : object_(&object), where_(std::move(where)), top_(true) {
    if (!object.is_object())
      throw data_error(where_ + ": expected an object, found " + std::string(object.type_name()));
  }

  /// "<file>: <section>", the prefix of this section's messages.
  [[nodiscard]] const std::string& where() const noexcept { return where_; }
  /// Whether the section holds `key` (recorded as known either way).
  [[nodiscard]] bool contains(std::string_view key) {
    allow(key);
    return object_->contains(std::string(key));
  }
  /// A key that may be present and is not read (documentation).
  void allow(std::string_view key) {
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
  }
  /// The entry `key`, as it is (recorded as read).
  [[nodiscard]] const nlohmann::json& entry(std::string_view key) {
    allow(key);
    const auto it = object_->find(std::string(key));
    if (it == object_->end()) throw data_error(where_ + "." + std::string(key) + ": the entry is missing");
    return *it;
  }
  /// The entry `key`'s "value", a number, in `unit` (its "unit", if given, must be `unit`).
  [[nodiscard]] double number(std::string_view key, std::string_view unit) {
    const nlohmann::json& v = value(key, unit);
    if (!v.is_number()) throw data_error(here(key) + ".value: expected a number, found " + v.dump());
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw data_error(here(key) + ".value: " + v.dump() + " is not finite");
    return x;
  }
  /// The entry `key`'s "value", a whole number within [lo, hi] (by default Int's range).
  template <std::integral Int = int>
    requires(sizeof(Int) < sizeof(long long) || std::is_signed_v<Int>)
  [[nodiscard]] Int integer(std::string_view key, std::string_view unit, Int lo = std::numeric_limits<Int>::lowest(),
                            Int hi = std::numeric_limits<Int>::max()) {
    const nlohmann::json& v = value(key, unit);
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (v.is_number_integer()) {
      // exact: compared as the integer JSON holds, not through a double
      const bool big = v.is_number_unsigned() && v.get<unsigned long long>() > std::numeric_limits<long long>::max();
      const long long x = big ? 0 : v.get<long long>();
      if (big || x < static_cast<long long>(lo) || x > static_cast<long long>(hi))
        throw data_error(here(key) + ".value: " + v.dump() + " is outside " + range);
      return static_cast<Int>(x);
    }
    if (v.is_number_float())
      throw data_error(here(key) + ".value: " + v.dump() + " is not a whole number (write the digits of an integer in " +
                       range + ")");
    throw data_error(here(key) + ".value: expected a whole number, found " + v.dump());
  }
  /// Refuses every key that was not read or allowed, naming the nearest known one.
  void finish() const { require_known_keys(*object_, known_, top_ ? where_ + ":" : where_); }
  /// The keys read or allowed so far.
  [[nodiscard]] const std::vector<std::string>& known() const noexcept { return known_; }

 private:
  std::string here(std::string_view key) const { return where_ + "." + std::string(key); }
  const nlohmann::json& value(std::string_view key, std::string_view unit) {
    const nlohmann::json& e = entry(key);
    if (!e.is_object())
      throw data_error(here(key) + ": expected an entry {\"value\": ..., \"unit\": \"" + std::string(unit) +
                       "\"}, found " + e.dump());
    require_known_keys(e, {"value", "unit", "source", "note"}, here(key));
    if (const auto u = e.find("unit"); u != e.end() && !(u->is_string() && u->get<std::string>() == unit))
      throw data_error(here(key) + ".unit: " + u->dump() + " must be \"" + std::string(unit) + "\"");
    const auto v = e.find("value");
    if (v == e.end()) throw data_error(here(key) + ": the member \"value\" is missing");
    return *v;
  }

  const nlohmann::json* object_;
  std::string where_;
  std::vector<std::string> known_{};
  bool top_ = false;
};

}  // namespace easy
