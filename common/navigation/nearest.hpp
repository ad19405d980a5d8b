#pragma once
// The paper's rule for cells (20), for anything with an `id` and a `position`: the nearest to a
// point wins, ties to the smaller id, then to the one listed first. Algorithm 3's cells, the team
// search's owners and helpers and the front search's shares all split by it.
#include "types.hpp"

#include <cstddef>
#include <vector>

namespace uavcov {

// Index into `items` of the nearest to `point` among those `eligible` accepts; -1 when none is.
template <typename Item, typename Eligible>
int nearest_by_id(const std::vector<Item>& items, const Vec2& point, Eligible eligible) {
  int best = -1;
  double best_distance = 0.0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!eligible(items[i])) continue;
    const double d = (point - items[i].position).squaredNorm();
    if (best < 0 || d < best_distance ||
        (d == best_distance && items[i].id < items[static_cast<std::size_t>(best)].id)) {
      best = static_cast<int>(i);
      best_distance = d;
    }
  }
  return best;
}

template <typename Item>
int nearest_by_id(const std::vector<Item>& items, const Vec2& point) {
  return nearest_by_id(items, point, [](const Item&) { return true; });
}

}  // namespace uavcov
