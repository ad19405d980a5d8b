#include "uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavcov {

double beta(const UncertaintySpec& spec, double since_last_visit) {
  const double s = since_last_visit - spec.hold;
  if (s <= 0.0) return 0.0;
  switch (spec.shape) {
    case BetaShape::linear:
      return s;  // (14)
    case BetaShape::quadratic:
      return spec.rate * s * s;
    case BetaShape::exponential:
      return std::expm1(spec.rate * s);
  }
  return s;
}

double gamma(double beta_value, double distance) {
  return beta_value / std::max(distance, std::numeric_limits<double>::min());
}

}  // namespace uavcov
