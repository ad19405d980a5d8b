#include "scenario.hpp"

#include <cmath>

namespace uavcov {

// The loader guarantees duration / dt is an integer to within 1e-9 relative, so rounding
// recovers it exactly instead of losing the last tick to a truncation like 499.99999.
Tick Scenario::tick_count() const { return static_cast<Tick>(std::llround(duration / dt)); }

}  // namespace uavcov
