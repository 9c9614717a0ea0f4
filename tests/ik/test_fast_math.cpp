// The private math kernels of the closed forms (src/ik/kernels/fast_math.hpp) against libm: the atan table,
// atan2 on special values and on a million seeded random pairs spanning 600 decades, lane
// independence of the two-lane call, and the angle wrap.
#include "src/ik/kernels/fast_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

namespace kuka_kdl::ik {
namespace {

using core::kPi;

// atan2(y, x) in both lanes of fastAtan2x2, lane 0 returned.
double fastAtan2(double y, double x) {
  const double ys[2] = {y, y}, xs[2] = {x, x};
  double r[2];
  fastAtan2x2(ys, xs, r);
  return r[0];
}

TEST(FastMath, TableIsAtan) {
  EXPECT_EQ(detail::kAtanTable[0], 0.0);
  EXPECT_EQ(detail::kAtanTable[16], kPi / 4);  // the double nearest π/4
  for (int k = 1; k < 16; ++k) {
    const double ref = std::atan(k / 16.0);
    // The table holds the nearest doubles (mpmath); libm's atan is within an ulp of them.
    EXPECT_LE(std::abs(detail::kAtanTable[k] - ref), std::nextafter(ref, 1.0) - ref) << "k = " << k;
  }
}

TEST(FastMath, Atan2SpecialValues) {
  const double z = 0.0, nz = -0.0, tiny = std::numeric_limits<double>::denorm_min();
  const double big = std::numeric_limits<double>::max();
  const double cases[][2] = {{z, z},      {nz, z},  {z, nz},     {nz, nz},     {z, 1},       {nz, 1},
                             {z, -1},     {nz, -1}, {1, z},      {-1, z},      {1, nz},      {-1, nz},
                             {1, 1},      {1, -1},  {-1, 1},     {-1, -1},     {tiny, 1},    {1, tiny},
                             {-tiny, -1}, {big, 1}, {1, big},    {big, -big},  {tiny, tiny}, {1e-300, 1e300},
                             {3, 4},      {-4, 3},  {1e-17, -1}, {-1e-17, -1}, {0.5, 1},     {1.0 / 32, 1}};
  for (const auto& c : cases) {
    const double got = fastAtan2(c[0], c[1]), ref = std::atan2(c[0], c[1]);
    EXPECT_NEAR(got, ref, 5e-16) << "atan2(" << c[0] << ", " << c[1] << ")";
    EXPECT_EQ(std::signbit(got), std::signbit(ref)) << "atan2(" << c[0] << ", " << c[1] << ")";
  }
  // Exact where the result is a table entry or its reflection.
  EXPECT_EQ(fastAtan2(0.0, 2.0), 0.0);
  EXPECT_EQ(fastAtan2(0.0, -2.0), kPi);
  EXPECT_EQ(fastAtan2(-0.0, -2.0), -kPi);
  EXPECT_EQ(fastAtan2(2.0, 0.0), kPi / 2);
  EXPECT_EQ(fastAtan2(-2.0, 0.0), -kPi / 2);
  EXPECT_EQ(fastAtan2(2.0, 2.0), kPi / 4);
  // Outside the contract (finite input), still no out-of-range table index: NaN in, NaN out.
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(fastAtan2(nan, 1.0)));
  EXPECT_TRUE(std::isnan(fastAtan2(1.0, nan)));
  EXPECT_TRUE(std::isnan(fastAtan2(inf, inf)));
}

TEST(FastMath, Atan2MatchesLibmOnRandomPairs) {
  std::mt19937_64 rng(424242);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0), unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300), spread(-20, 20);
  double worst = 0;
  for (int i = 0; i < 1000000; ++i) {
    double y, x;
    if (i % 2 == 0) {  // angles of all sizes: components of comparable and very different magnitude
      const int e = exponent(rng);
      y = std::ldexp(mantissa(rng), e);
      x = std::ldexp(mantissa(rng), e + spread(rng));
    } else {  // the kernels' range: unit-scale components
      y = unit(rng);
      x = unit(rng);
    }
    const double ys[2] = {y, -x}, xs[2] = {x, y};
    double got[2];
    fastAtan2x2(ys, xs, got);
    for (int lane = 0; lane < 2; ++lane) {
      const double err = std::abs(got[lane] - std::atan2(ys[lane], xs[lane]));
      worst = std::max(worst, err);
      ASSERT_LE(err, 5e-16) << "atan2(" << ys[lane] << ", " << xs[lane] << ")";
    }
    ASSERT_EQ(got[0], fastAtan2(y, x));  // the lanes are independent
    ASSERT_EQ(got[1], fastAtan2(-x, y));
  }
  std::ostringstream os;
  os << worst;
  RecordProperty("max_error_rad", os.str());
}

TEST(FastMath, WrapAngle) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-1e4, 1e4);
  for (int i = 0; i < 100000; ++i) {
    const double a = d(rng), r = wrapAngle(a);
    ASSERT_GT(r, -kPi);
    ASSERT_LE(r, kPi);
    ASSERT_NEAR(std::remainder(a - r, 2 * kPi), 0.0, 1e-11) << a;
  }
  EXPECT_EQ(wrapAngle(kPi), kPi);
  EXPECT_EQ(wrapAngle(-kPi), kPi);  // (−π, π]
  EXPECT_EQ(wrapAngle(0.0), 0.0);
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-15);
}

}  // namespace
}  // namespace kuka_kdl::ik
