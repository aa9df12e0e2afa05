// The one "did you mean" of every unknown-key message (a section's unread key, --set, a
// study's set/list, a sweep's keys): the closest of the keys the reader knows for that
// place, by Levenshtein distance, so 'degre_of_curve' finds 'degree_of_curve' and
// 'super_elevation' finds 'superelevation'. Header-only: pure functions on strings.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace truckopt {

// Levenshtein distance (insertions, deletions, substitutions).
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return d[b.size()];
}

// The known key closest to `typed` within `max_distance` edits (the first of equals), or ""
// when none is that close.
inline std::string closest_key(const std::string& typed, const std::vector<std::string>& known,
                               std::size_t max_distance = 3) {
  std::string best;
  std::size_t best_distance = max_distance + 1;
  for (const std::string& k : known) {
    if (k == typed) continue;
    const std::size_t d = edit_distance(typed, k);
    if (d < best_distance) best = k, best_distance = d;
  }
  return best;
}

// " (did you mean 'KEY'?)" for the closest known key, or "" when none is close.
inline std::string did_you_mean(const std::string& typed, const std::vector<std::string>& known) {
  const std::string best = closest_key(typed, known);
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

}  // namespace truckopt
