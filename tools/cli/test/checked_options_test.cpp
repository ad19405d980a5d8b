// Numbers on the command line (tools/shell/checked_options.hpp): every executable's options go
// through these, so a NaN, a sign on a count or an overflow is refused with the option named.
#include "checked_options.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace uavcov::options {
namespace {

namespace po = boost::program_options;

// Parses `--n TEXT` into an Unsigned through Boost, as the tools do.
std::uint64_t parse_unsigned(const std::string& text) {
  po::options_description d;
  Unsigned n;
  d.add_options()("n", po::value(&n));
  const std::vector<std::string> args = {"--n", text};
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(d).run(), vm);
  po::notify(vm);
  return n.value;
}

TEST(CheckedOptions, AnUnsignedIsDigitsOnly) {
  EXPECT_EQ(parse_unsigned("42"), 42u);
  EXPECT_EQ(parse_unsigned("18446744073709551615"), 18446744073709551615u);
  for (const char* bad : {"-1", "+1", " 1", "1x", "", "18446744073709551616", "1e3"}) {
    EXPECT_THROW(parse_unsigned(bad), po::error) << bad;
  }
}

TEST(CheckedOptions, DoublesMustBeFiniteAndInRange) {
  const auto seconds = seconds_at_least_zero("--timeout");
  EXPECT_NO_THROW(seconds(0.0));
  EXPECT_NO_THROW(seconds(3.5));
  for (double bad : {-1.0, std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    EXPECT_THROW(seconds(bad), po::error) << bad;
  }
  const auto rate = positive("--rate");
  EXPECT_THROW(rate(0.0), po::error);
  try {
    rate(std::nan(""));
    FAIL() << "NaN accepted";
  } catch (const po::error& e) {
    EXPECT_NE(std::string(e.what()).find("--rate"), std::string::npos) << e.what();
  }
}

TEST(CheckedOptions, CountsStayWithinTheirBounds) {
  const auto jobs = count_in("--jobs", 1, kMaxJobs);
  EXPECT_NO_THROW(jobs(Unsigned{1}));
  EXPECT_NO_THROW(jobs(Unsigned{kMaxJobs}));
  EXPECT_THROW(jobs(Unsigned{0}), po::error);
  EXPECT_THROW(jobs(Unsigned{kMaxJobs + 1}), po::error);
}

TEST(CheckedOptions, ANumberKeptAsTextIsCheckedTheSameWay) {
  EXPECT_TRUE(is_positive_number("2"));
  EXPECT_TRUE(is_positive_number("0.5"));
  for (const char* bad : {"0", "-1", "nan", "inf", "1s", "", " 1"}) {
    EXPECT_FALSE(is_positive_number(bad)) << bad;
  }
}

}  // namespace
}  // namespace uavcov::options
