// Uncertainty beta (13)-(14) and the weighted uncertainty gamma (15).
#include "uncertainty.hpp"

#include "pursuit_selection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace uavcov {
namespace {

UncertaintySpec spec(BetaShape shape, double hold = 10.0, double rate = 0.1) {
  UncertaintySpec s;
  s.shape = shape;
  s.hold = hold;
  s.rate = rate;
  return s;
}

class BetaShapeTest : public ::testing::TestWithParam<BetaShape> {};

TEST_P(BetaShapeTest, ZeroDuringTheHoldTime) {
  // (13): beta = 0 on [t1, t1 + T], T = 10 s.
  const UncertaintySpec s = spec(GetParam());
  for (double t : {0.0, 0.1, 5.0, 9.999, 10.0}) EXPECT_EQ(beta(s, t), 0.0) << "t = " << t;
}

TEST_P(BetaShapeTest, PositiveAndStrictlyIncreasingAfterTheHoldTime) {
  // (13): beta > 0 and beta' > 0 on (t1 + T, t2).
  const UncertaintySpec s = spec(GetParam());
  double previous = 0.0;
  for (double t : {10.000001, 10.01, 10.5, 11.0, 15.0, 20.0, 60.0, 160.0, 500.0}) {
    const double b = beta(s, t);
    EXPECT_GT(b, 0.0) << "t = " << t;
    EXPECT_GT(b, previous) << "t = " << t;
    previous = b;
  }
}

TEST_P(BetaShapeTest, ZeroHoldTimeRisesImmediately) {
  const UncertaintySpec s = spec(GetParam(), 0.0);
  EXPECT_EQ(beta(s, 0.0), 0.0);
  EXPECT_GT(beta(s, 0.1), 0.0);
  EXPECT_GT(beta(s, 0.2), beta(s, 0.1));
}

std::string shape_name(const ::testing::TestParamInfo<BetaShape>& p) { return to_string(p.param); }

INSTANTIATE_TEST_SUITE_P(AllShapes, BetaShapeTest,
                         ::testing::Values(BetaShape::linear, BetaShape::quadratic,
                                           BetaShape::exponential),
                         shape_name);

TEST(Beta, LinearIsEquation14) {
  // (14): beta = t - t1 - T with T = 10: 25 s after the visit, beta = 15; 10.5 s after, 0.5.
  const UncertaintySpec s = spec(BetaShape::linear);
  EXPECT_DOUBLE_EQ(beta(s, 25.0), 15.0);
  EXPECT_DOUBLE_EQ(beta(s, 10.5), 0.5);
  EXPECT_DOUBLE_EQ(beta(s, 110.0), 100.0);
  // The rate does not enter (14).
  EXPECT_DOUBLE_EQ(beta(spec(BetaShape::linear, 10.0, 7.0), 25.0), 15.0);
}

TEST(Beta, QuadraticAndExponentialFollowTheirDocumentedFormulas) {
  // quadratic: rate s^2 with s = t - T: 0.1 * (20 - 10)^2 = 10.
  EXPECT_NEAR(beta(spec(BetaShape::quadratic), 20.0), 10.0, 1e-12);
  // exponential: exp(rate s) - 1: exp(0.1 * 10) - 1 = e - 1 = 1.718281828459045.
  EXPECT_NEAR(beta(spec(BetaShape::exponential), 20.0), 1.718281828459045, 1e-12);
}

TEST(Gamma, IsBetaOverDistance) {
  // (15): 6 / 3 = 2; 0 / 5 = 0.
  EXPECT_DOUBLE_EQ(gamma(6.0, 3.0), 2.0);
  EXPECT_DOUBLE_EQ(gamma(0.0, 5.0), 0.0);
  EXPECT_DOUBLE_EQ(gamma(15.0, 30.0), 0.5);
}

TEST(Gamma, ZeroDistanceWithPositiveBetaRanksFirst) {
  // A target right under the UAV with a tiny beta beats any positive distance with a huge beta,
  // and is finite (no inf, no NaN); zero beta at zero distance is 0, not NaN.
  const double under = gamma(1e-3, 0.0);
  EXPECT_TRUE(std::isfinite(under));
  EXPECT_GT(under, gamma(1e6, 1e-6));
  EXPECT_EQ(gamma(0.0, 0.0), 0.0);

  // The same through Algorithm 1: target 2 under the UAV (beta 0.001) against target 1 at 1 mm
  // with beta 1000 (gamma 1e6).
  SelectionProblem p;
  p.self = 1;
  p.uavs = {{1, Vec2(5.0, 5.0), kNoTarget}};
  p.targets = {{1, Vec2(5.001, 5.0), 1000.0, true}, {2, Vec2(5.0, 5.0), 1e-3, true}};
  EXPECT_EQ(select_largest_gamma(p), 2);
}

}  // namespace
}  // namespace uavcov
