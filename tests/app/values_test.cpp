// Values as users type them (docs/interface.md "What a value may be"): MATLAB's results and
// spacing rules, and the exact messages (with columns) of bad values.
#include "input/values.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "thesis_values.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define HEXAGLIDE_VALUES_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HEXAGLIDE_VALUES_TEST_SANITIZED 1
#endif
#endif

#ifndef HEXAGLIDE_VALUES_TEST_SANITIZED
// Counts this thread's operator new calls, to check that ForceProfile::evaluate allocates
// nothing. (The sanitizers own operator new, so the check is skipped under them.) The
// replacement is process-wide but only counts; delete stays the matching free.
namespace {
thread_local std::size_t g_news = 0;
}
void* operator new(std::size_t size) {
  ++g_news;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// GCC inlines these into the test's own delete expressions and then flags free() on memory
// from new, not seeing that new above is malloc.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
#endif

namespace hexaglide::app {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kE = std::numbers::e;

/// The message of the ValueError that `parse` throws, or "no error".
template <typename Parse>
std::string message_of(Parse&& parse) {
  try {
    parse();
  } catch (const ValueError& error) {
    return error.what();
  }
  return "no error";
}

std::string vector_error(const std::string& text, std::size_t expected = 0) {
  return message_of([&] { parse_vector(text, expected); });
}

std::string scalar_error(const std::string& text) {
  return message_of([&] { parse_scalar(text); });
}

std::string profile_error(const std::string& text, std::size_t expected = 6) {
  return message_of([&] { ForceProfile::parse(text, expected); });
}

void expect_values(const std::string& text, const std::vector<double>& expected) {
  SCOPED_TRACE(text);
  const std::vector<double> got = parse_vector(text, 0);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_DOUBLE_EQ(got[i], expected[i]) << "element " << i;
}

TEST(ParseScalar, Numbers) {
  EXPECT_EQ(parse_scalar("1410"), 1410.0);
  EXPECT_EQ(parse_scalar("1540.9"), 1540.9);
  EXPECT_EQ(parse_scalar("-1e3"), -1000.0);
  EXPECT_EQ(parse_scalar("+2.5E-3"), 0.0025);
  EXPECT_EQ(parse_scalar(".5"), 0.5);
  EXPECT_EQ(parse_scalar("5."), 5.0);
  EXPECT_EQ(parse_scalar("  7 \t"), 7.0);
  EXPECT_EQ(parse_scalar("[8]"), 8.0);
  EXPECT_EQ(parse_scalar("1e-400"), 0.0);  // underflow is 0, as in MATLAB
}

TEST(ParseScalar, Constants) {
  EXPECT_EQ(parse_scalar("pi"), kPi);
  EXPECT_EQ(parse_scalar("e"), kE);
  EXPECT_DOUBLE_EQ(parse_scalar("pi/6"), kPi / 6);
  EXPECT_DOUBLE_EQ(parse_scalar("2*e"), 2 * kE);
  EXPECT_DOUBLE_EQ(parse_scalar("-e"), -kE);
  EXPECT_DOUBLE_EQ(parse_scalar("2e3*e"), 2000 * kE);  // 2e3 is a number, e a constant
}

TEST(ParseScalar, EveryFunction) {
  EXPECT_DOUBLE_EQ(parse_scalar("sin(pi/6)"), 0.5);
  EXPECT_DOUBLE_EQ(parse_scalar("cos(pi/3)"), 0.5);
  EXPECT_DOUBLE_EQ(parse_scalar("tan(pi/4)"), 1.0);
  EXPECT_DOUBLE_EQ(parse_scalar("asin(1)"), kPi / 2);
  EXPECT_DOUBLE_EQ(parse_scalar("acos(-1)"), kPi);
  EXPECT_DOUBLE_EQ(parse_scalar("atan(1)"), kPi / 4);
  EXPECT_DOUBLE_EQ(parse_scalar("atan2(1,1)"), kPi / 4);
  EXPECT_DOUBLE_EQ(parse_scalar("atan2(-1, -1)"), -3 * kPi / 4);  // (y, x) as in MATLAB
  EXPECT_DOUBLE_EQ(parse_scalar("atan2(1, 0)"), kPi / 2);
  EXPECT_DOUBLE_EQ(parse_scalar("sqrt(2)"), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(parse_scalar("exp(1)"), kE);
  EXPECT_DOUBLE_EQ(parse_scalar("log(e)"), 1.0);  // natural log, as in MATLAB
  EXPECT_DOUBLE_EQ(parse_scalar("log(100)"), 4.605170185988092);
  EXPECT_EQ(parse_scalar("abs(-3.5)"), 3.5);
  EXPECT_EQ(parse_scalar("min(2, -3)"), -3.0);
  EXPECT_EQ(parse_scalar("max(2, -3)"), 2.0);
  EXPECT_EQ(parse_scalar("floor(-1.5)"), -2.0);
  EXPECT_EQ(parse_scalar("ceil(-1.5)"), -1.0);
  EXPECT_EQ(parse_scalar("floor(2.7)"), 2.0);
  EXPECT_EQ(parse_scalar("ceil(2.2)"), 3.0);
}

TEST(ParseScalar, ModHasTheSignOfTheDivisor) {
  EXPECT_EQ(parse_scalar("mod(-1,3)"), 2.0);
  EXPECT_EQ(parse_scalar("mod(1,-3)"), -2.0);
  EXPECT_EQ(parse_scalar("mod(-1,-3)"), -1.0);
  EXPECT_EQ(parse_scalar("mod(5,3)"), 2.0);
  EXPECT_EQ(parse_scalar("mod(-6,3)"), 0.0);
  EXPECT_EQ(parse_scalar("mod(5,0)"), 5.0);  // MATLAB: mod(x, 0) = x
  EXPECT_DOUBLE_EQ(parse_scalar("mod(7.5,2)"), 1.5);
  EXPECT_DOUBLE_EQ(parse_scalar("mod(-pi, 2*pi)"), kPi);
}

TEST(ParseScalar, PrecedenceAsInMatlab) {
  EXPECT_EQ(parse_scalar("-2^2"), -4.0);
  EXPECT_EQ(parse_scalar("2^-1"), 0.5);
  EXPECT_EQ(parse_scalar("-2^-2"), -0.25);
  EXPECT_EQ(parse_scalar("2^3^2"), 64.0);  // left-associative
  EXPECT_EQ(parse_scalar("2*3^2"), 18.0);
  EXPECT_EQ(parse_scalar("1+2*3"), 7.0);
  EXPECT_EQ(parse_scalar("(1+2)*3"), 9.0);
  EXPECT_EQ(parse_scalar("8/2/2"), 2.0);
  EXPECT_EQ(parse_scalar("1-2-3"), -4.0);
  EXPECT_EQ(parse_scalar("2*-3"), -6.0);
  EXPECT_EQ(parse_scalar("2*+3"), 6.0);
  EXPECT_EQ(parse_scalar("1 - -2"), 3.0);
  EXPECT_EQ(parse_scalar("--2"), 2.0);
  EXPECT_EQ(parse_scalar("-+-2"), 2.0);
  EXPECT_EQ(parse_scalar("1 - - -2"), -1.0);
  EXPECT_EQ(parse_scalar("2^--3"), 8.0);
  EXPECT_EQ(parse_scalar("-(1+2)^2"), -9.0);
  EXPECT_DOUBLE_EQ(parse_scalar("2^0.5"), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(parse_scalar("e^2"), kE * kE);
  EXPECT_DOUBLE_EQ(parse_scalar("2^pi"), std::pow(2.0, kPi));
}

TEST(ParseVector, ExamplesOfTheInterfaceDocument) {
  expect_values("[1410 1540.9 1510.3 1019.1 931 1297.9]", {1410, 1540.9, 1510.3, 1019.1, 931, 1297.9});
  expect_values("[200, 100, 400]", {200, 100, 400});
  expect_values("200,100,400,pi/6,0,0", {200, 100, 400, kPi / 6, 0, 0});
  expect_values("[200 100 400 pi/6 0 0]", {200, 100, 400, kPi / 6, 0, 0});
  expect_values("[pi/6 -pi/6 0]", {kPi / 6, -kPi / 6, 0});
  expect_values("[1410, 1540.9, 1510.3, 1019.1, 931, 1297.9]", {1410, 1540.9, 1510.3, 1019.1, 931, 1297.9});
}

TEST(ParseVector, MatlabSpacingRules) {
  expect_values("[1 -2]", {1, -2});
  expect_values("[1 - 2]", {-1});
  expect_values("[1 -  2]", {-1});
  expect_values("[1- 2]", {-1});
  expect_values("[1-2]", {-1});
  expect_values("[1 +2]", {1, 2});
  expect_values("[1 + 2]", {3});
  expect_values("[1 , 2]", {1, 2});
  expect_values("[1 ,2]", {1, 2});
  expect_values("[pi, -e]", {kPi, -kE});
  expect_values("[pi -e]", {kPi, -kE});
  expect_values("[1\t-2\t3]", {1, -2, 3});
  expect_values("[1\t-\t2]", {-1});
  expect_values("[2 *3]", {6});
  expect_values("[2 * 3]", {6});
  expect_values("[2 ^2]", {4});
  expect_values("[sin(1 +2) 3]", {std::sin(3.0), 3});  // no splitting inside parentheses
  expect_values("[(1) (2)]", {1, 2});
  expect_values("[1 +(2)]", {1, 2});
  expect_values("[1 --2]", {1, 2});
  expect_values("[1 - -2]", {3});
  expect_values("[atan2(1, 1) 2]", {kPi / 4, 2});
  expect_values("[sin (pi/2) 2]", {1, 2});  // MATLAB rejects this; here the call is plain
  expect_values("sin  (pi/2) + atan2 (1, 1)", {1 + kPi / 4});
  expect_values("  [ 1  2 ]  ", {1, 2});
  expect_values("200 100 400", {200, 100, 400});  // without brackets the same rules
  expect_values("1 -2", {1, -2});
  expect_values("[]", {});
}

TEST(ParseVector, FixedSizes) {
  EXPECT_EQ(parse_vector3("[200, 100, 400]"), Vector3(200, 100, 400));
  const Vector6 pose = thesis::fig_5_2_pose();
  EXPECT_EQ(parse_vector6(thesis::kFig5_2PoseText), pose);
  EXPECT_EQ(parse_vector6("[200 100 400 pi/6 0 0]"), pose);
  EXPECT_EQ(parse_vector("[1 2 3]", 3), (std::vector<double>{1, 2, 3}));
}

TEST(BadValues, UnknownNamesWithTheirColumn) {
  EXPECT_EQ(vector_error("[1 pj]"), "unknown name 'pj' at column 4");
  EXPECT_EQ(scalar_error("pi/pj"), "unknown name 'pj' at column 4");
  EXPECT_EQ(scalar_error("abc"), "unknown name 'abc' at column 1");
  EXPECT_EQ(scalar_error("_pi"), "unknown name '_pi' at column 1");  // muParser's name for pi
  EXPECT_EQ(scalar_error("ln(2)"), "unknown name 'ln' at column 1");
  EXPECT_EQ(scalar_error("2*t"), "unknown name 't' at column 3");  // t only in force profiles
  EXPECT_EQ(vector_error("[200, 100, 400, x]", 4), "unknown name 'x' at column 17");
  EXPECT_EQ(vector_error("[1 2 3 pj 5]", 6), "unknown name 'pj' at column 8");  // before the count
}

TEST(BadValues, NotFinite) {
  EXPECT_EQ(scalar_error("1/0"), "value at column 1 is not finite: '1/0'");
  EXPECT_EQ(vector_error("[1 1/0]"), "value at column 4 is not finite: '1/0'");
  EXPECT_EQ(scalar_error("nan"), "value at column 1 is not finite: 'nan'");
  EXPECT_EQ(scalar_error("NaN"), "value at column 1 is not finite: 'NaN'");
  EXPECT_EQ(scalar_error("inf"), "value at column 1 is not finite: 'inf'");
  EXPECT_EQ(scalar_error("-Inf"), "value at column 1 is not finite: '-Inf'");
  EXPECT_EQ(scalar_error("1e400"), "value at column 1 is not finite: '1e400'");
  EXPECT_EQ(vector_error("[1 2*1e400]"), "value at column 6 is not finite: '1e400'");
  EXPECT_EQ(scalar_error("sqrt(-1)"), "value at column 1 is not finite: 'sqrt(-1)'");
  EXPECT_EQ(scalar_error("log(0)"), "value at column 1 is not finite: 'log(0)'");
  EXPECT_EQ(scalar_error("10^400"), "value at column 1 is not finite: '10^400'");
  EXPECT_EQ(scalar_error("0*inf"), "value at column 1 is not finite: '0*inf'");
}

TEST(BadValues, Counts) {
  EXPECT_EQ(vector_error("[1 2 3 4 5]", 6), "expected 6 values, got 5");
  EXPECT_EQ(vector_error("[1 2 3 4 5 6 7]", 6), "expected 6 values, got 7");
  EXPECT_EQ(vector_error("1,2,3,4,5", 6), "expected 6 values, got 5");
  EXPECT_EQ(vector_error("[]", 6), "expected 6 values, got 0");
  EXPECT_EQ(vector_error("[1 -2]", 1), "expected 1 value, got 2");
  EXPECT_EQ(scalar_error("1 2"), "expected 1 value, got 2");  // a vector for a scalar
  EXPECT_EQ(scalar_error("[1, 2]"), "expected 1 value, got 2");
  EXPECT_EQ(scalar_error("[]"), "expected 1 value, got 0");
  EXPECT_EQ(message_of([] { parse_vector6("[1 2 3]"); }), "expected 6 values, got 3");
  EXPECT_THROW(parse_vector3("1 2"), ValueError);
}

TEST(BadValues, Empty) {
  EXPECT_EQ(scalar_error(""), "empty value");
  EXPECT_EQ(vector_error(" \t "), "empty value");
  EXPECT_EQ(profile_error(""), "empty value");
}

TEST(BadValues, Brackets) {
  EXPECT_EQ(vector_error("[1 2"), "missing ']' at column 5");
  EXPECT_EQ(vector_error("[1 2   "), "missing ']' at column 5");
  EXPECT_EQ(vector_error("1 2]"), "missing '[' for the ']' at column 4");
  EXPECT_EQ(vector_error("[1 2] 3"), "unexpected '3' after ']' at column 7");
  EXPECT_EQ(vector_error("[1 2]]"), "unexpected ']' after ']' at column 6");
  EXPECT_EQ(vector_error("[[1 2]]"), "unexpected '[' at column 2");
  EXPECT_EQ(vector_error("1 [2]"), "unexpected '[' at column 3");
  EXPECT_EQ(vector_error("[1;2]"), "unexpected ';' at column 3");
  EXPECT_EQ(vector_error("[1,,2]"), "missing value before ',' at column 4");
  EXPECT_EQ(vector_error(",1"), "missing value before ',' at column 1");
  EXPECT_EQ(vector_error("[1,2,]"), "missing value after ',' at column 5");
  EXPECT_EQ(vector_error("1,2,"), "missing value after ',' at column 4");
}

TEST(BadValues, Parentheses) {
  EXPECT_EQ(scalar_error("(1+2"), "missing ')' at column 5");
  EXPECT_EQ(vector_error("[sin(1 2]"), "missing ')' at column 9");
  EXPECT_EQ(scalar_error("1+2)"), "missing '(' for the ')' at column 4");
  EXPECT_EQ(scalar_error("()"), "unexpected ')' at column 2");
  EXPECT_EQ(scalar_error("(1,2)"), "unexpected ',' at column 3");
  EXPECT_EQ(scalar_error("pi(2)"), "unexpected '(' at column 3");
  EXPECT_EQ(scalar_error("(1 2)"), "unexpected '2' at column 4");
  EXPECT_EQ(scalar_error("(2 sin(1))"), "unexpected 'sin' at column 4");
  EXPECT_EQ(scalar_error("(2 sin (1))"), "unexpected 'sin' at column 4");
}

TEST(BadValues, Functions) {
  EXPECT_EQ(scalar_error("atan2(1)"), "wrong number of arguments to 'atan2' (expected 2, got 1) at column 1");
  EXPECT_EQ(scalar_error("1+sin(1,2)"), "wrong number of arguments to 'sin' (expected 1, got 2) at column 3");
  EXPECT_EQ(scalar_error("sin()"), "wrong number of arguments to 'sin' (expected 1, got 0) at column 1");
  EXPECT_EQ(scalar_error("mod(1,)"), "missing argument at column 7");
  EXPECT_EQ(scalar_error("mod(,1)"), "missing argument at column 5");
  EXPECT_EQ(scalar_error("sin 1"), "missing '(' after 'sin' at column 1");
  EXPECT_EQ(vector_error("[1 sqrt]"), "missing '(' after 'sqrt' at column 4");
}

TEST(BadValues, Syntax) {
  EXPECT_EQ(scalar_error("1 +* 2"), "unexpected '*' at column 4");
  EXPECT_EQ(scalar_error("*2"), "unexpected '*' at column 1");
  EXPECT_EQ(scalar_error("1+"), "expression at column 1 is incomplete: '1+'");
  EXPECT_EQ(vector_error("[1 2*]"), "expression at column 4 is incomplete: '2*'");
  EXPECT_EQ(scalar_error("-"), "expression at column 1 is incomplete: '-'");
  EXPECT_EQ(scalar_error("2pi"), "unexpected 'pi' at column 2");
  EXPECT_EQ(scalar_error("1.2.3"), "unexpected '.3' at column 4");
  EXPECT_EQ(scalar_error("1e3e"), "unexpected 'e' at column 4");
  EXPECT_EQ(scalar_error("1 == 1"), "unexpected '=' at column 3");
  EXPECT_EQ(scalar_error("1 # 2"), "unexpected '#' at column 3");
  EXPECT_EQ(scalar_error("\xCF\x80/6"),
            "unexpected '\xCF\x80' at column 1");  // pi as a Greek letter
  EXPECT_EQ(scalar_error("1\x01"), "unexpected '\\x01' at column 2");
  EXPECT_EQ(scalar_error("a'"), "unknown name 'a' at column 1");
}

// A whole megabyte on one line: linear time, and a short message when it is bad.
class MegabyteLine : public ::testing::Test {
 protected:
  static constexpr std::size_t kSize = std::size_t{1} << 20;
  void SetUp() override { start_ = std::chrono::steady_clock::now(); }
  void TearDown() override {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    // Generous for loaded sanitizer builds (7 s seen); a quadratic scan of 1 MB takes hours.
    EXPECT_LT(seconds, 30.0);
  }
  static std::string repeated(const std::string& unit) {
    std::string line;
    line.reserve(kSize);
    while (line.size() + unit.size() <= kSize) line += unit;
    return line;
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

TEST_F(MegabyteLine, NumbersWithTheWrongCount) {
  std::string text = repeated("1 ");
  text.insert(text.begin(), '[');  // piecewise: GCC 12's false -Wrestrict on "[" + std::string
  text.push_back(']');
  EXPECT_EQ(vector_error(text, 6), "expected 6 values, got 524288");
}

TEST_F(MegabyteLine, NumbersParsed) {
  const std::vector<double> values = parse_vector(repeated("1.5 "), 0);
  ASSERT_EQ(values.size(), kSize / 4);
  EXPECT_EQ(values.front(), 1.5);
  EXPECT_EQ(values.back(), 1.5);
}

TEST_F(MegabyteLine, ExpressionsParsed) {
  const std::vector<double> values = parse_vector(repeated("pi/8 "), 0);
  ASSERT_EQ(values.size(), kSize / 5);
  EXPECT_DOUBLE_EQ(values.back(), kPi / 8);
}

TEST_F(MegabyteLine, OneLongExpression) {
  const std::string line = repeated("1+") + "1";
  EXPECT_EQ(scalar_error(line),
            "expression at column 1 is too long: " + std::to_string(line.size()) + " characters, at most 19999");
}

TEST_F(MegabyteLine, DeepParentheses) {
  EXPECT_EQ(scalar_error(std::string(kSize, '(')), "missing ')' at column " + std::to_string(kSize + 1));
  EXPECT_EQ(scalar_error(std::string(kSize, '-') + "1"),
            "expression at column 1 is too long: " + std::to_string(kSize + 1) + " characters, at most 19999");
}

TEST_F(MegabyteLine, LongNameIsCutInTheMessage) {
  const std::string message = scalar_error(std::string(kSize, 'x'));
  EXPECT_EQ(message, "unknown name '" + std::string(60, 'x') + "...' at column 1");
}

TEST_F(MegabyteLine, ForceProfile) { EXPECT_EQ(profile_error(repeated("t ")), "expected 6 values, got 524288"); }

TEST(ForceProfile, EvaluatesAgainstHandValues) {
  const std::string text = "[100*sin(2*pi*t) 200 -t^2 mod(t,0.3) t/2 exp(-t)]";
  const ForceProfile profile = ForceProfile::parse(text);
  EXPECT_EQ(profile.size(), 6u);
  EXPECT_EQ(profile.text(), text);

  const Vector6 at_quarter = profile.evaluate(0.25);
  EXPECT_DOUBLE_EQ(at_quarter[0], 100.0);
  EXPECT_EQ(at_quarter[1], 200.0);
  EXPECT_EQ(at_quarter[2], -0.0625);
  EXPECT_EQ(at_quarter[3], 0.25);
  EXPECT_EQ(at_quarter[4], 0.125);
  EXPECT_DOUBLE_EQ(at_quarter[5], 0.7788007830714049);

  const Vector6 at_two = profile.evaluate(2.0);
  EXPECT_NEAR(at_two[0], 0.0, 1e-12);
  EXPECT_EQ(at_two[1], 200.0);
  EXPECT_EQ(at_two[2], -4.0);
  EXPECT_NEAR(at_two[3], 0.2, 1e-15);
  EXPECT_EQ(at_two[4], 1.0);
  EXPECT_DOUBLE_EQ(at_two[5], 0.1353352832366127);

  // Evaluating again at an earlier t gives the same values: no state but t.
  EXPECT_EQ(profile.evaluate(0.25), at_quarter);
}

TEST(ForceProfile, ConstantsAndSpacing) {
  const ForceProfile constants = ForceProfile::parse("9.81*3/6, 1 -2, 3,4,5");
  Vector6 expected;
  expected << 9.81 * 3 / 6, 1, -2, 3, 4, 5;
  EXPECT_EQ(constants.evaluate(0.0), expected);
  EXPECT_EQ(constants.evaluate(1e6), expected);
  EXPECT_EQ(profile_error("9.81*3/6, 1 -2, 3,4,5,6"), "expected 6 values, got 7");

  const ForceProfile spaced = ForceProfile::parse("[t -t t^2 -2*t 1 - t 0]");
  Vector6 at_three;
  at_three << 3, -3, 9, -6, -2, 0;
  EXPECT_EQ(spaced.evaluate(3.0), at_three);
}

TEST(ForceProfile, FewerThanSix) {
  const ForceProfile profile = ForceProfile::parse("[t, 2*t, 3]", 3);
  EXPECT_EQ(profile.size(), 3u);
  Vector6 expected;
  expected << 2, 4, 3, 0, 0, 0;
  EXPECT_EQ(profile.evaluate(2.0), expected);
  EXPECT_THROW(ForceProfile::parse("[t]", 0), std::invalid_argument);
  EXPECT_THROW(ForceProfile::parse("[t]", 7), std::invalid_argument);
}

TEST(ForceProfile, NotFiniteAtSomeT) {
  const ForceProfile profile = ForceProfile::parse("[0 0 1/(t-0.5) 0 0 0]");
  EXPECT_EQ(profile.evaluate(0.25)[2], -4.0);
  EXPECT_EQ(message_of([&] { profile.evaluate(0.5); }), "force 3 is not finite at t = 0.5: '1/(t-0.5)'");
  const ForceProfile root = ForceProfile::parse("sqrt(t-1),0,0,0,0,0");
  EXPECT_EQ(root.evaluate(5.0)[0], 2.0);
  EXPECT_EQ(message_of([&] { root.evaluate(0.001); }), "force 1 is not finite at t = 0.001: 'sqrt(t-1)'");
}

// As the core's force callback it returns what it computed, never throws (the simulation stops
// on the NaN with a status), and keeps the first fault's message for the report.
TEST(ForceProfile, ForcesGiveTheNonFiniteValueAndKeepTheFirstFault) {
  ForceProfile profile = ForceProfile::parse("[0 0 1/(t-0.5) 0 sqrt(t-1) 0]");
  EXPECT_FALSE(profile.non_finite_message());
  Vector6 at_half = Vector6::Zero();
  EXPECT_NO_THROW(at_half = profile.forces(0.5));
  EXPECT_TRUE(std::isinf(at_half[2]));
  EXPECT_TRUE(std::isnan(at_half[4]));
  EXPECT_EQ(profile.non_finite_message(), "force 3 is not finite at t = 0.5: '1/(t-0.5)'");
  EXPECT_TRUE(std::isnan(profile.forces(0.75)[4]));
  EXPECT_EQ(profile.non_finite_message(), "force 3 is not finite at t = 0.5: '1/(t-0.5)'");
  EXPECT_EQ(profile.forces(2.0)[4], 1.0);
}

TEST(ForceProfile, BadTexts) {
  EXPECT_EQ(profile_error("[1/0 0 0 0 0 0]"), "value at column 2 is not finite: '1/0'");
  EXPECT_EQ(profile_error("[t t]"), "expected 6 values, got 2");
  EXPECT_EQ(profile_error("[tt 0 0 0 0 0]"), "unknown name 'tt' at column 2");
  EXPECT_EQ(profile_error("[t 0 0 0 0 t*]"), "expression at column 12 is incomplete: 't*'");
  EXPECT_EQ(profile_error("[t 0 0 0 0 (t 2)]"), "unexpected '2' at column 15");
  EXPECT_EQ(profile_error("[t 0 0 0 0 t(2)]"), "unexpected '(' at column 13");
}

TEST(ForceProfile, Moves) {
  ForceProfile a = ForceProfile::parse("[t 0 0 0 0 0]");
  ForceProfile b = std::move(a);
  EXPECT_EQ(b.evaluate(4.0)[0], 4.0);
  ForceProfile c = ForceProfile::parse("[1 1 1 1 1 1]");
  c = std::move(b);
  EXPECT_EQ(c.evaluate(5.0)[0], 5.0);
  EXPECT_EQ(c.text(), "[t 0 0 0 0 0]");
}

TEST(ForceProfile, EvaluateAllocatesNothing) {
#ifdef HEXAGLIDE_VALUES_TEST_SANITIZED
  GTEST_SKIP() << "the sanitizers own operator new";
#else
  const std::size_t before_guard = g_news;
  std::vector<double>* guard = new std::vector<double>(10);
  delete guard;
  ASSERT_GE(g_news - before_guard, 2u) << "the counter does not see allocations";

  const ForceProfile profile = ForceProfile::parse("[100*sin(2*pi*t) 200 -t^2 mod(t,0.3) t/2 exp(-t)]");
  profile.evaluate(0.0);
  double sum = 0.0;
  const std::size_t before = g_news;
  for (int i = 0; i < 1000; ++i) sum += profile.evaluate(i * 1e-3).sum();
  EXPECT_EQ(g_news - before, 0u);
  EXPECT_TRUE(std::isfinite(sum));
#endif
}

}  // namespace
}  // namespace hexaglide::app
