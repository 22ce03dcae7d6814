// The one way each kind of number and message is written (io/report_format.hpp,
// input/text.hpp): shortest round-trip text, %g figures, rounded titles, trimming.
#include "io/report_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "hexaglide/workspace/pose_check.hpp"
#include "io/text.hpp"

namespace hexaglide::io {
namespace {

TEST(ReportFormat, TypedNumbersReadBackExactlyWithAnUnpaddedExponent) {
  EXPECT_EQ(typed_number(1e-9), "1e-9");
  EXPECT_EQ(typed_number(1e6), "1e6");
  EXPECT_EQ(typed_number(-2.5e-300), "-2.5e-300");
  EXPECT_EQ(typed_number(1e100), "1e100");
  EXPECT_EQ(typed_number(0.001), "0.001");
  EXPECT_EQ(typed_number(600.0), "600");
  EXPECT_EQ(typed_number(0.0), "0");
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0);
  for (int k = 0; k < 1000; ++k) {
    const double v = std::pow(10.0, exponent(rng));
    const std::string t = typed_number(v);
    double back = 0.0;
    std::from_chars(t.data(), t.data() + t.size(), back);
    ASSERT_EQ(back, v) << t;
    ASSERT_EQ(t.find("e+"), std::string::npos) << t;
    ASSERT_EQ(t.find("e-0"), std::string::npos) << t;
  }
}

TEST(ReportFormat, TypedAnglesNamePiFractions) {
  EXPECT_EQ(typed_angle(std::numbers::pi), "pi");
  EXPECT_EQ(typed_angle(std::numbers::pi / 2.0), "pi/2");
  EXPECT_EQ(typed_angle(std::numbers::pi / 6.0), "pi/6");
  EXPECT_EQ(typed_angle(0.01), "0.01");
  EXPECT_EQ(typed_angle(0.0), "0");
  EXPECT_EQ(typed_angle(std::nextafter(std::numbers::pi / 6.0, 1.0)),
            typed_number(std::nextafter(std::numbers::pi / 6.0, 1.0)));
}

TEST(ReportFormat, ShortestReadsBackExactly) {
  EXPECT_EQ(shortest(30.0), "30");
  EXPECT_EQ(shortest(0.001), "0.001");
  EXPECT_EQ(shortest(-4.905), "-4.905");
  EXPECT_EQ(shortest(-std::numeric_limits<double>::denorm_min()), "-5e-324");
  const double longest = -2.2250738585072014e-308;
  EXPECT_EQ(shortest(longest).size(), 24u);
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int k = 0; k < 10000; ++k) {
    const std::uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    char text[kShortestChars];
    char* end = write_shortest(text, v);
    ASSERT_LE(static_cast<std::size_t>(end - text), kShortestChars);
    double back = 0.0;
    std::from_chars(text, end, back);
    ASSERT_EQ(back, v) << std::string(text, end);
    ASSERT_EQ(std::string(text, end), shortest(v));
  }
}

TEST(ReportFormat, RateTextIsTheTicksRate) {
  EXPECT_EQ(rate_text(0.001), "1 kHz");
  EXPECT_EQ(rate_text(0.002), "500 Hz");
  EXPECT_EQ(rate_text(0.0004), "2.5 kHz");
  EXPECT_EQ(rate_text(1.0 / 3.0), "3 Hz");
  EXPECT_EQ(rate_text(0.3), "3.3333333333333335 Hz");
}

TEST(ReportFormat, SignificantIsPercentG) {
  EXPECT_EQ(significant(-35960893.6), "-3.59609e+07");  // option 4's det(Phi_q) at Fig. 5.2's pose
  EXPECT_EQ(significant(0.5235987755982988), "0.523599");
  EXPECT_EQ(significant(100000.0), "100000");
  EXPECT_EQ(significant(1e9), "1e+09");
  EXPECT_EQ(significant(2.5, 3), "2.5");
}

// A report's "[0.0000, -0.0000, ...]" read as two different values: zero has no sign.
TEST(ReportFormat, FixedWritesNoMinusZero) {
  EXPECT_EQ(fixed(-0.00001, 4), "0.0000");
  EXPECT_EQ(fixed(-0.0, 2), "0.00");
  EXPECT_EQ(fixed(-0.4, 0), "0");
  EXPECT_EQ(fixed(-0.00006, 4), "-0.0001") << "a value that rounds away from zero keeps its sign";
  EXPECT_EQ(fixed(-10.00001, 4), "-10.0000");
  EXPECT_EQ(format_vector(Vector3(0.0, -1e-9, -2.5), 4), "[0.0000, 0.0000, -2.5000]");
}

TEST(ReportFormat, RoundedDropsTrailingZerosAndMinusZero) {
  EXPECT_EQ(rounded(1540.9, 2), "1540.9");
  EXPECT_EQ(rounded(200.0, 2), "200");
  EXPECT_EQ(rounded(0.5235987755982988, 4), "0.5236");
  EXPECT_EQ(rounded(-0.00001, 2), "0");
  EXPECT_EQ(rounded(-12.5, 0), "-12");  // %.0f rounds half to even
  EXPECT_EQ(rounded(1e300, 2), "1e+300") << "not cut at the buffer's end";
}

// A proven bound is printed on its side of the value (certify's certified and singular angles):
// where the nearest rounding would cross the value, the text goes one unit the other way.
TEST(ReportFormat, ProvenBoundsAreRoundedToTheirSide) {
  constexpr BoundSide lower = BoundSide::lower, upper = BoundSide::upper;
  EXPECT_EQ(fixed(0.32389, 4), "0.3239") << "the nearest rounding, which is above the value";
  EXPECT_EQ(fixed_bound(0.32389, 4, lower), "0.3238");
  EXPECT_EQ(fixed_bound(0.32389, 4, upper), "0.3239");
  EXPECT_EQ(fixed_bound(0.33199, 4, lower), "0.3319");
  EXPECT_EQ(fixed_bound(0.33199, 4, upper), "0.3320");
  EXPECT_EQ(fixed_bound(0.33291, 4, upper), "0.3330");
  EXPECT_EQ(fixed_bound(0.33291, 4, lower), "0.3329");
  // Exact decimals are printed as they are, on either side.
  for (const BoundSide side : {lower, upper}) {
    EXPECT_EQ(fixed_bound(0.5, 4, side), "0.5000");
    EXPECT_EQ(fixed_bound(0.125, 3, side), "0.125");
    EXPECT_EQ(fixed_bound(-2.25, 2, side), "-2.25");
    EXPECT_EQ(fixed_bound(19.0, 2, side), "19.00");
    EXPECT_EQ(fixed_bound(7.0, 0, side), "7");
    EXPECT_EQ(fixed_bound(0.0, 4, side), "0.0000");
    EXPECT_EQ(fixed_bound(-0.0, 4, side), "0.0000");
  }
  // Negative values: down is away from 0.
  EXPECT_EQ(fixed_bound(-0.32389, 4, lower), "-0.3239");
  EXPECT_EQ(fixed_bound(-0.32389, 4, upper), "-0.3238");
  EXPECT_EQ(fixed_bound(-0.00001, 4, lower), "-0.0001");
  EXPECT_EQ(fixed_bound(-0.00001, 4, upper), "0.0000") << "no minus zero";
  EXPECT_EQ(fixed_bound(0.00001, 4, lower), "0.0000");
  // The carry runs through the point and adds a digit.
  EXPECT_EQ(fixed_bound(0.99991, 4, upper), "1.0000");
  EXPECT_EQ(fixed_bound(9.99991, 4, upper), "10.0000");
  EXPECT_EQ(fixed_bound(-9.99991, 4, lower), "-10.0000");
  EXPECT_EQ(fixed_bound(99.5, 0, upper), "100");
  EXPECT_EQ(fixed_bound(99.5, 0, lower), "99");
  // From the double's exact value, not its shortest text: 0.3 is stored just below 0.3, 0.1
  // just above 0.1, and the double before 0.5 is below it by 5.6e-17.
  EXPECT_EQ(fixed_bound(0.3, 4, lower), "0.2999");
  EXPECT_EQ(fixed_bound(0.3, 4, upper), "0.3000");
  EXPECT_EQ(fixed_bound(0.1, 4, lower), "0.1000");
  EXPECT_EQ(fixed_bound(0.1, 4, upper), "0.1001");
  EXPECT_EQ(fixed_bound(std::nextafter(0.5, 0.0), 4, lower), "0.4999");
  EXPECT_EQ(fixed_bound(std::nextafter(0.5, 0.0), 4, upper), "0.5000");
  EXPECT_EQ(fixed_bound(std::numeric_limits<double>::denorm_min(), 2, upper), "0.01");
  EXPECT_EQ(fixed_bound(1e300, 0, lower).size(), 301u) << "every digit of a large double";
  EXPECT_EQ(fixed_bound(std::numeric_limits<double>::infinity(), 4, lower), "inf");
  // Seeded random values: lower <= value <= upper, one unit apart at most, one of them the
  // nearest rounding.
  std::mt19937_64 rng(30);
  std::uniform_real_distribution<double> value(-20.0, 20.0);
  for (int k = 0; k < 10000; ++k) {
    const double v = value(rng);
    const int decimals = k % 7;
    const std::string lo = fixed_bound(v, decimals, lower), up = fixed_bound(v, decimals, upper);
    ASSERT_LE(std::strtod(lo.c_str(), nullptr), v) << lo;
    ASSERT_GE(std::strtod(up.c_str(), nullptr), v) << up;
    const auto units = [](std::string t) {
      t.erase(std::remove(t.begin(), t.end(), '.'), t.end());
      return std::stoll(t);
    };
    ASSERT_EQ(units(up) - units(lo), 1) << v << ": " << lo << ", " << up;  // no random double is a decimal
    const std::string nearest = fixed(v, decimals);
    ASSERT_TRUE(nearest == lo || nearest == up) << nearest;  // never "-0.0000"
  }
}

TEST(ReportFormat, FaultsOfANonFinitePoseAreNamed) {
  const PoseCheck c = check_pose(Robot(), Pose(0, 0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0));
  EXPECT_EQ(describe_faults(c.ik), "legs 1, 2, 3, 4, 5, 6: the pose is not finite (NaN or infinite)");
  EXPECT_FALSE(unreachable_reason(c).empty());
}

TEST(Text, TrimBlanks) {
  EXPECT_EQ(trim_blanks("  q \r"), "q");
  EXPECT_EQ(trim_blanks("\t1, 2\t"), "1, 2");
  EXPECT_EQ(trim_blanks(" \t\r "), "");
  EXPECT_EQ(trim_blanks(""), "");
  EXPECT_EQ(trim_blanks("a b"), "a b");
}

}  // namespace
}  // namespace hexaglide::io
