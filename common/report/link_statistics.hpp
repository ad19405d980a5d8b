#pragma once
// The links table of a report: per directed UAV-to-UAV link, what its receiver measured of the
// states its sender wrote (messages.hpp LinkReceipt, carried in the belief snapshots).
#include "messages.hpp"

#include <cstdint>
#include <vector>

namespace uavcov {

struct LinkReport {
  UavId from = 0;
  UavId to = 0;
  std::int64_t sent = 0;        // states the sender numbered from the first received to the newest
  std::int64_t received = 0;    // of those, distinct states that reached the receiver's decisions
  double delivery_ratio = 0.0;  // received / sent
  double longest_outage = 0.0;  // s: the longest wait for a new state
  double median_age = 0.0;      // s: median over the receiver's ticks of its newest state's age
  std::int64_t ticks = 0;       // receiver's ticks counted

  bool operator==(const LinkReport&) const = default;
};

// One row from the receipt `to` measured of `from`. Ages in the last bin (kAgeBins - 1 ticks or
// more) count as kAgeBins - 1 ticks.
LinkReport link_report(const LinkReceipt& receipt, UavId to, double dt);

// The median of an age histogram, in ticks: the smallest age at which half the ticks are counted.
std::int64_t median_age_ticks(const std::vector<std::uint32_t>& histogram);

}  // namespace uavcov
