// The two combo enumerators: brute force over all quadruples of face ids, and the paper's range
// search (core/combo_range_search.h) whose candidates are decided by the same exact predicate.
#include "core/combos.h"

#include "core/combo_range_search.h"
#include "core/theta_spanning.h"

#include <algorithm>

namespace regrasp {

void for_each_combo(const std::vector<Vec3q>& normals, const Rational& mu, ComboMethod method,
                    const std::function<void(const Combo&)>& visit) {
  ThetaSpanning spans(normals, mu);
  const std::size_t n = normals.size();
  if (method == ComboMethod::brute_force) {
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b)
        for (std::size_t c = b + 1; c < n; ++c)
          for (std::size_t d = c + 1; d < n; ++d)
            if (spans(a, b, c, d)) visit({a, b, c, d});
    return;
  }
  for_each_range_candidate(normals, [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
    if (!spans(a, b, c, d)) return;
    Combo combo{a, b, c, d};
    std::sort(combo.begin(), combo.end());
    visit(combo);
  });
}

std::vector<Combo> enumerate_combos(const std::vector<Vec3q>& normals, const Rational& mu,
                                    ComboMethod method) {
  std::vector<Combo> combos;
  for_each_combo(normals, mu, method, [&](const Combo& c) { combos.push_back(c); });
  std::sort(combos.begin(), combos.end());
  return combos;
}

}  // namespace regrasp
