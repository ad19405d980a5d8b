// append_fixed prints exactly what printf's "%.*f" prints: the report files' bytes depend on it.
#include "report_format.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace uavcov {
namespace {

std::string printf_fixed(double value, int decimals) {
  char buffer[400];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// Counts the values where fixed() and printf differ (and shows the first few).
int mismatches(const std::vector<double>& values, int decimals) {
  int bad = 0;
  for (const double v : values) {
    const std::string expected = printf_fixed(v, decimals);
    const std::string got = fixed(v, decimals);
    if (got != expected && ++bad <= 3) {
      ADD_FAILURE() << "fixed(" << printf_fixed(v, 25) << ", " << decimals << ") = " << got
                    << ", printf: " << expected;
    }
  }
  return bad;
}

TEST(ReportFormat, FixedIsPrintfOnExactHalvesWhichRoundToEven) {
  // k / 2^m: every one whose last printed digit is followed by exactly 5 is a tie.
  std::vector<double> ties;
  for (int k = -4096; k <= 4096; ++k) {
    for (int m = 0; m <= 12; ++m) ties.push_back(std::ldexp(static_cast<double>(k), -m));
  }
  for (int decimals = 0; decimals <= 9; ++decimals) {
    EXPECT_EQ(mismatches(ties, decimals), 0) << decimals << " decimals";
  }
  EXPECT_EQ(fixed(0.5, 0), "0");
  EXPECT_EQ(fixed(1.5, 0), "2");
  EXPECT_EQ(fixed(2.5, 0), "2");
  EXPECT_EQ(fixed(0.125, 2), "0.12");
  EXPECT_EQ(fixed(0.375, 2), "0.38");
  EXPECT_EQ(fixed(-0.125, 2), "-0.12");
}

TEST(ReportFormat, FixedIsPrintfNearRoundingBoundariesAndAtTheEdges) {
  std::vector<double> values = {0.0, -0.0, 1e-300, -1e-300, 1e-201, 5e-5, -5e-5, 0.00005,
                                0.0005, 1.0005, 2.675, 1.005, 1e11, 1.0995e12, 1.1e12, 1e15,
                                -1e15, 123456789.123456789, 4.35, 0.045, 1e300,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  // Decimal midpoints x.yyy5 and their neighbours one ulp either side: the product's rounding
  // error decides them.
  for (int i = 0; i < 20000; ++i) {
    const double mid = (static_cast<double>(i) + 0.5) / 1000.0 + 3.0 * i;
    values.push_back(mid);
    values.push_back(std::nextafter(mid, 0.0));
    values.push_back(std::nextafter(mid, 1e9));
    values.push_back(-mid);
  }
  for (int decimals = 0; decimals <= 12; ++decimals) {
    EXPECT_EQ(mismatches(values, decimals), 0) << decimals << " decimals";
  }
}

TEST(ReportFormat, FixedIsPrintfOnRandomValuesOfEveryScale) {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 45);
  std::uniform_int_distribution<std::uint64_t> bits;
  std::vector<double> values;
  for (int i = 0; i < 200000; ++i) {
    values.push_back(std::ldexp(mantissa(rng), exponent(rng)));
  }
  for (int i = 0; i < 20000; ++i) {  // any bit pattern, NaN and infinities included
    values.push_back(std::bit_cast<double>(bits(rng)));
  }
  for (const int decimals : {0, 1, 2, 3, 4, 5, 6, 9, 10, 17}) {
    EXPECT_EQ(mismatches(values, decimals), 0) << decimals << " decimals";
  }
}

}  // namespace
}  // namespace uavcov
