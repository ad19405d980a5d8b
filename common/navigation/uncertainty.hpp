#pragma once
// Uncertainty beta (13) of a target since its last visit, and the weighted uncertainty gamma (15).
#include "scenario.hpp"

namespace uavcov {

// beta as a function of the time since the last visit. Every shape is 0 on [0, T] and strictly
// increasing after T, which is condition (13).
double beta(const UncertaintySpec& spec, double since_last_visit);

// (15): beta / d. A target at zero horizontal distance is at the smallest distance the
// arithmetic allows, so that a positive beta still ranks it first.
double gamma(double beta_value, double distance);

}  // namespace uavcov
