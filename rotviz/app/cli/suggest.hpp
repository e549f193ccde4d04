// SPDX-License-Identifier: MIT
#pragma once
/// "did you mean 'render'?": the known name nearest to a mistyped one, by edit distance with
/// transpositions (optimal string alignment: `--widht` is one step from `--width`).

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotviz::app {

/// Insertions, deletions, substitutions and swaps of two neighbours needed to turn a into b.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

/// The nearest of `known` to `typed`, when it is near enough to be a typo: at most 2 edits, and
/// fewer than half of the typed name's letters (so `--x` suggests nothing). Ties: the first listed.
inline std::optional<std::string> nearest_name(std::string_view typed, const std::vector<std::string>& known) {
  const std::string_view core = typed.substr(typed.find_first_not_of('-') == std::string_view::npos ? 0 : typed.find_first_not_of('-'));
  std::optional<std::string> best;
  std::size_t best_distance = 3;
  for (const auto& name : known) {
    const std::size_t d = edit_distance(typed, name);
    if (d < best_distance && 2 * d < core.size()) {
      best = name;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace rotviz::app
