#pragma once
// The paper's collision rule (section 4.3): when two UAVs are closer than d_safe, the one with
// the smaller id carries on and the other yields (holds, or backs away) until they are d_safe
// apart again.
#include "pursuit_selection.hpp"
#include "types.hpp"

#include <vector>

namespace uavcov {

struct YieldDecision {
  bool yield = false;
  UavId to = 0;                 // the nearest teammate with a smaller id inside d_safe
  Vec2 away = Vec2::Zero();     // unit direction away from the teammates yielded to
};

// `team` holds the live teammates (the UAV itself may be in it; it is skipped).
YieldDecision collision_rule(UavId self, const Vec2& position, const std::vector<UavView>& team,
                             double d_safe);

}  // namespace uavcov
