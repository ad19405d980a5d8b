// The links table's rows from receipts, checked against hand-counted values.
#include "link_statistics.hpp"

#include <gtest/gtest.h>

namespace uavcov {
namespace {

TEST(LinkStatistics, RatioOutageAndMedianAgeOfAReceipt) {
  LinkReceipt receipt;
  receipt.from = 2;
  receipt.first_sequence = 11;
  receipt.newest_sequence = 110;  // 100 states numbered
  receipt.received = 70;
  receipt.longest_outage = 6;
  receipt.age_ticks.assign(kAgeBins, 0);
  receipt.age_ticks[0] = 40;  // 100 ticks: the 50th is of age 1
  receipt.age_ticks[1] = 20;
  receipt.age_ticks[4] = 40;
  const LinkReport row = link_report(receipt, 1, 0.1);
  EXPECT_EQ(row.from, 2);
  EXPECT_EQ(row.to, 1);
  EXPECT_EQ(row.sent, 100);
  EXPECT_EQ(row.received, 70);
  EXPECT_DOUBLE_EQ(row.delivery_ratio, 0.7);
  EXPECT_DOUBLE_EQ(row.longest_outage, 0.6);
  EXPECT_DOUBLE_EQ(row.median_age, 0.1);
  EXPECT_EQ(row.ticks, 100);
}

TEST(LinkStatistics, MedianAgeOfEvenAndOverflowingHistograms) {
  std::vector<std::uint32_t> h(kAgeBins, 0);
  EXPECT_EQ(median_age_ticks(h), 0);  // nothing counted
  h[2] = 5;
  h[7] = 5;
  EXPECT_EQ(median_age_ticks(h), 2);  // the 5th of 10 is of age 2
  h[kAgeBins - 1] = 11;
  EXPECT_EQ(median_age_ticks(h), static_cast<std::int64_t>(kAgeBins) - 1);
}

TEST(LinkStatistics, NothingReceivedIsNothingSent) {
  LinkReceipt receipt;
  receipt.from = 3;
  const LinkReport row = link_report(receipt, 1, 0.1);
  EXPECT_EQ(row.sent, 0);
  EXPECT_EQ(row.delivery_ratio, 0.0);
}

}  // namespace
}  // namespace uavcov
