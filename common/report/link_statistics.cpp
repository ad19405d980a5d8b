#include "link_statistics.hpp"

namespace uavcov {

std::int64_t median_age_ticks(const std::vector<std::uint32_t>& histogram) {
  std::uint64_t total = 0;
  for (std::uint32_t n : histogram) total += n;
  if (total == 0) return 0;
  std::uint64_t below = 0;
  for (std::size_t age = 0; age < histogram.size(); ++age) {
    below += histogram[age];
    if (2 * below >= total) return static_cast<std::int64_t>(age);
  }
  return static_cast<std::int64_t>(histogram.size()) - 1;
}

LinkReport link_report(const LinkReceipt& receipt, UavId to, double dt) {
  LinkReport r;
  r.from = receipt.from;
  r.to = to;
  r.received = static_cast<std::int64_t>(receipt.received);
  r.sent = receipt.received == 0
               ? 0
               : static_cast<std::int64_t>(receipt.newest_sequence - receipt.first_sequence + 1);
  r.delivery_ratio =
      r.sent > 0 ? static_cast<double>(r.received) / static_cast<double>(r.sent) : 0.0;
  r.longest_outage = static_cast<double>(receipt.longest_outage) * dt;
  r.median_age = static_cast<double>(median_age_ticks(receipt.age_ticks)) * dt;
  for (std::uint32_t n : receipt.age_ticks) r.ticks += n;
  return r;
}

}  // namespace uavcov
