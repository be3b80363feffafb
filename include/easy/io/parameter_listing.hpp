#pragma once
/// EASY FMWRIT, the input listing (seed Vol. II §3.8.7): every Input Parameter of a model, with
/// its value, its unit and, where the component gives one, its meaning.
///
///   easy::write_parameter_listing(std::cout, sys);                        // every instance
///   easy::write_parameter_listing(std::cout, sys.component<"fm">(), "fm"); // one instance
///
/// The seed's FMWRIT prints "a list which describes each ACLS input variable and the
/// corresponding value input by the user" for its Foster-Miller trunk FM. Here it serves every
/// component: the names and units come from the component's `parameter_info`, the meanings
/// from an optional `static constexpr` array `parameter_meaning` of the same length (one
/// sentence per parameter, in order); a component without it gets no meaning column.
///
/// Output, one block per instance (columns padded to the widest entry of the block):
///
///   lag: first_order_lag (LA)
///     parameter  value  unit    meaning
///     gain       2      out/in  steady-state gain GAIN
///     tc         0.5    s       time constant TC
///
/// Values: numbers (double or the model's scalar) in the shortest form that reads back exactly
/// (easy::detail::format_number), integers and codes (enumerations) as whole numbers, a list of
/// numbers (std::vector, std::array) as "[1, 2, 3]" (at most `max_values` of them, then
/// "... (N values)"), a table (anything with `values()`) as "table of N values", a plain struct
/// of parameters (an aggregate: a planform, a valve) as its field values in braces, "{1.5, 2}",
/// a list of other things as "N entries", anything else as "-". Nothing here runs during a
/// simulation.

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <ostream>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/model.hpp"
#include "easy/core/scalar.hpp"
#include "easy/core/system.hpp"
#include "easy/detail/aggregate.hpp"

namespace easy {

/// A component that explains its parameters: `parameter_meaning[j]` is the meaning of
/// `parameter_info[j]`.
template <class C>
concept HasParameterMeaning = requires {
  { C::parameter_meaning[0] } -> std::convertible_to<std::string_view>;
  std::tuple_size<std::remove_cvref_t<decltype(C::parameter_meaning)>>::value;
};

struct parameter_listing_options {
  std::size_t max_values = 0;  ///< numbers shown of a list parameter (0: all); the rest are counted
  bool meanings = true;        ///< the meaning column, for components that give parameter_meaning
};

namespace detail::listing {

template <class F>
concept number_like = std::is_arithmetic_v<F> || requires(const F& f) {
  { f.value() } -> std::convertible_to<double>;
};

template <class F>
concept list_like = requires(const F& f) {
  std::begin(f);
  std::end(f);
  std::size(f);
} && !std::is_convertible_v<const F&, std::string_view>;

template <class F>
concept table_like = requires(const F& f) { std::size(f.values()); };

/// A plain struct of parameters (a planform, a valve): listed as its field values in braces.
template <class F>
concept record_like = std::is_class_v<F> && std::is_aggregate_v<F> && !list_like<F> && !table_like<F> &&
                      field_count<F> > 0;

template <class F>
std::string value_text(const F& v, std::size_t max_values) {
  if constexpr (std::is_convertible_v<const F&, std::string_view>) {
    return std::string(std::string_view(v));
  } else if constexpr (std::is_enum_v<F> || std::is_integral_v<F>) {
    return format_value(v);
  } else if constexpr (number_like<F>) {
    return format_number(value_of(v));
  } else if constexpr (list_like<F>) {
    using E = std::remove_cvref_t<decltype(*std::begin(v))>;
    const std::size_t n = std::size(v);
    if constexpr (number_like<E> || std::is_enum_v<E>) {
      std::string s = "[";
      std::size_t k = 0;
      for (const auto& e : v) {
        if (max_values != 0 && k == max_values) {
          s += ", ... (" + std::to_string(n) + " values)";
          break;
        }
        if (k++ > 0) s += ", ";
        s += value_text(e, max_values);
      }
      return s + "]";
    } else {
      return std::to_string(n) + (n == 1 ? " entry" : " entries");
    }
  } else if constexpr (table_like<F>) {
    return "table of " + std::to_string(std::size(v.values())) + " values";
  } else if constexpr (record_like<F>) {
    std::string s = "{";
    for_each_field(v, [&](auto idx, const auto& field) {
      if (idx() > 0) s += ", ";
      s += value_text(field, max_values);
    });
    return s + "}";
  } else {
    return "-";
  }
}

/// Left-aligned columns, two spaces apart; the last column is not padded.
inline void write_columns(std::ostream& os, const std::vector<std::vector<std::string>>& rows,
                          std::string_view indent) {
  if (rows.empty()) return;
  std::vector<std::size_t> width(rows.front().size(), 0);
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  for (const auto& r : rows) {
    std::string line(indent);
    for (std::size_t c = 0; c < r.size(); ++c) {
      line += r[c];
      if (c + 1 < r.size()) line.append(width[c] - r[c].size() + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    os << line << '\n';
  }
}

}  // namespace detail::listing

/// Writes the parameters of one component: a heading "instance: name (seed id)" (without
/// "instance: " when `instance` is empty), then one row per parameter.
template <Component C>
void write_parameter_listing(std::ostream& os, const C& component, std::string_view instance = {},
                             const parameter_listing_options& options = {}) {
  constexpr bool meaning = HasParameterMeaning<C>;
  if constexpr (meaning)
    static_assert(std::tuple_size_v<std::remove_cvref_t<decltype(C::parameter_meaning)>> ==
                      C::parameter_info.size(),
                  "easy::write_parameter_listing: the component's parameter_meaning must give one "
                  "meaning per entry of parameter_info, in the same order");
  const bool with_meaning = meaning && options.meanings;
  if (!instance.empty()) os << instance << ": ";
  os << C::info.label() << '\n';
  if constexpr (C::parameter_info.size() == 0) {
    os << "  (no parameters)\n";
  } else {
    std::vector<std::vector<std::string>> rows;
    rows.push_back({"parameter", "value", "unit"});
    if (with_meaning) rows.front().emplace_back("meaning");
    const auto& p = component.parameters();
    detail::for_each_field(p, [&](auto idx, const auto& field) {
      const parameter_entry& e = C::parameter_info[idx()];
      rows.push_back({std::string(e.name), detail::listing::value_text(field, options.max_values),
                      std::string(e.unit)});
      if constexpr (meaning)
        if (with_meaning) rows.back().emplace_back(C::parameter_meaning[idx()]);
    });
    detail::listing::write_columns(os, rows, "  ");
  }
}

/// Writes the parameters of every instance of the model, in the model's order, one block per
/// instance, blocks separated by an empty line.
template <class Model, class T>
void write_parameter_listing(std::ostream& os, const system<Model, T>& sys,
                             const parameter_listing_options& options = {}) {
  using instances = typename model_traits<Model>::instances;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((os << (I == 0 ? "" : "\n"),
      write_parameter_listing(os, sys.template component_at<I>(), detail::at_t<I, instances>::name.view(),
                              options)),
     ...);
  }(std::make_index_sequence<system<Model, T>::n_instances>{});
}

}  // namespace easy
