#pragma once
/// The known name nearest to a misspelt one, for error messages that say what was meant
/// ("did you mean 'tk.film_gap'?"): the optimal-string-alignment edit distance and the nearest
/// of a list of names within a third of the name's length. Used by easy/io/json_keys.hpp and
/// easy/io/json_params.hpp.

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace easy {

/// The optimal-string-alignment distance: insertions, deletions, substitutions and swaps of
/// two neighbouring characters, each 1 ("sink_rat" -> "sink_rate" 1, "wiegth" -> "weight" 1).
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  return at(n, m);
}

/// The known name nearest to `name` when it is a plausible misspelling (an edit distance of at
/// most a third of the name's length, at least 1, and the first known one of the nearest), or
/// "" when none is that near.
inline std::string nearest_name(std::string_view name, const std::vector<std::string>& known) {
  const std::size_t most = std::max<std::size_t>(1, name.size() / 3);
  std::size_t best = most + 1;
  std::string out;
  for (const auto& k : known) {
    const std::size_t dist = edit_distance(name, k);
    if (dist < best) best = dist, out = k;
  }
  return out;
}

}  // namespace easy
