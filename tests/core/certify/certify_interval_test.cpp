// The certifier's interval layer (internal, src/core/certify): outward rounding that holds
// under the sanitizers too, derivative enclosures, rigorous determinants. Compiled with
// -frounding-math, as the certifier is.
#include <cfenv>
#include <cmath>
#include <random>
#include <string>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include <gtest/gtest.h>

#include "central_difference.hpp"
#include "certify/box_model_detail.hpp"
#include "certify/determinant.hpp"
#include "certify/interval.hpp"
#include "certify_reference.hpp"
#include "hexaglide/certify/certify.hpp"

namespace hexaglide::detail {
namespace {

// Without the guard the same enclosures are wrong: the probe the certifier starts with says so,
// and 1/3 falls outside the "interval" [nearest, nearest] that rounding to nearest makes.
TEST(CertifyInterval, WithoutTheRoundingGuardTheEnclosuresFailAndTheProbeSaysSo) {
  ASSERT_EQ(std::fegetround(), FE_TONEAREST);
  EXPECT_FALSE(interval_rounding_is_sound());
  const Interval third = Interval(1.0) / Interval(3.0);
  EXPECT_FALSE(3.0L * third.lower() <= 1.0L && 3.0L * third.upper() >= 1.0L) << "a point, not an enclosure";
  {
    const RoundingUpward guard;
    EXPECT_TRUE(interval_rounding_is_sound());
    // sqrt_upward in the upward mode: its square is at least its argument, for every root.
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(1e-300, 1e300);
    for (int k = 0; k < 1000; ++k) {
      const double v = u(rng), r = sqrt_upward(v);
      ASSERT_GE(static_cast<long double>(r) * r, static_cast<long double>(v)) << v;
    }
  }
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
}

#if defined(__SSE__)
// Flush-to-zero and denormals-are-zero (MXCSR bits 15 and 6), as a library may leave them:
// the probe refuses, and so does the certifier.
TEST(CertifyInterval, FlushToZeroMakesTheCertifierRefuse) {
  const unsigned saved = _mm_getcsr();
  for (unsigned bits : {0x8000u, 0x0040u}) {
    _mm_setcsr(saved | bits);
    bool sound = true;
    {
      const RoundingUpward guard;
      sound = interval_rounding_is_sound();
    }
    const CertifyResult r = certify_no_direct_singularity(Robot(), CertifyOptions{});
    _mm_setcsr(saved);
    EXPECT_FALSE(sound) << bits;
    EXPECT_EQ(r.answer, CertifyAnswer::unknown) << bits;
    EXPECT_NE(r.note.find("refused"), std::string::npos) << r.note;
  }
}
#endif

TEST(CertifyInterval, RoundsOutwardWhileTheGuardLivesAndRestoresAfter) {
  ASSERT_EQ(std::fegetround(), FE_TONEAREST);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  Interval third, root;
  {
    const RoundingUpward guard;
    EXPECT_EQ(std::fegetround(), FE_UPWARD);
    third = Interval(1.0) / Interval(3.0);
    root = sqrt(Interval(2.0));  // thin: Boost's own sqrt got its upper end wrong here
  }
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
  // The references in long double, rounded to nearest: the products of two doubles are exact.
  EXPECT_LT(third.lower(), third.upper());
  EXPECT_LE(3.0L * third.lower(), 1.0L);
  EXPECT_GE(3.0L * third.upper(), 1.0L);
  EXPECT_LT(root.lower(), root.upper());
  EXPECT_LE(static_cast<long double>(root.lower()) * root.lower(), 2.0L);
  EXPECT_GE(static_cast<long double>(root.upper()) * root.upper(), 2.0L);
  for (int k = 0; k < 10000; ++k) {
    const double a = u(rng), b = u(rng), c = u(rng);
    Interval r;
    {
      const RoundingUpward guard;
      r = Interval(a) * Interval(b) - Interval(c) / Interval(b) + sqrt(Interval(std::abs(c)));
    }
    const long double exact = static_cast<long double>(a) * b - static_cast<long double>(c) / b +
                              std::sqrt(static_cast<long double>(std::abs(c)));
    ASSERT_LE(static_cast<long double>(r.lower()), exact);
    ASSERT_GE(static_cast<long double>(r.upper()), exact);
  }
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
}

TEST(CertifyInterval, DerivativeEnclosuresContainFiniteDifferences) {
  const Robot robot;
  const BoxModel m(robot, 1.0, 0.0);
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> xy(-300, 300), gg(-0.2, 0.2);
  for (int k = 0; k < 200; ++k) {
    double p[5] = {xy(rng), xy(rng), gg(rng), gg(rng), gg(rng)};
    const double h[5] = {1e-3, 1e-3, 1e-6, 1e-6, 1e-6};
    // Rows at a point (double, round to nearest) for central differences.
    const auto rows_at = [&](const double* q) {
      const LongMatrix3 R = long_rotation_from_gibbs(LongVector3(q[2], q[3], q[4]));
      std::array<std::array<long double, 6>, 6> a{};
      for (int i = 0; i < kLegs; ++i) {
        const LongVector3 r = R * robot.joints_P()[i].cast<long double>();
        const long double dx = q[0] + r.x() - robot.rail_feet_W()[i].x(),
                          dy = q[1] + r.y() - robot.rail_feet_W()[i].y();
        const long double rad = robot.bar_length(0) * robot.bar_length(0) - dx * dx - dy * dy;
        const LongVector3 d(dx, dy, -std::sqrt(std::max(rad, 0.0L)));
        const LongVector3 mom = r.cross(d);
        a[i] = {d.x(), d.y(), d.z(), mom.x(), mom.y(), mom.z()};
      }
      return a;
    };
    // The box: 2h wide around p, so that the central difference's mean-value point is in it.
    const RoundingUpward guard;
    const Dual x = Dual::variable(Interval(p[0] - h[0], p[0] + h[0]), 0),
               y = Dual::variable(Interval(p[1] - h[1], p[1] + h[1]), 1);
    const Rotation<Dual> R = rotation_from_gibbs(Dual::variable(Interval(p[2] - h[2], p[2] + h[2]), 2),
                                                 Dual::variable(Interval(p[3] - h[3], p[3] + h[3]), 3),
                                                 Dual::variable(Interval(p[4] - h[4], p[4] + h[4]), 4));
    const Legs<Dual> legs = evaluate_legs(m, x, y, R, true);
    std::fesetround(FE_TONEAREST);
    for (int c = 0; c < 5; ++c) {
      // The rows with coordinate c moved to s, leg by leg.
      const auto rows_along = [&](double s) {
        double q[5];
        std::copy(p, p + 5, q);
        q[c] = s;
        const auto a = rows_at(q);
        Eigen::Matrix<long double, 6, 6> m;
        for (int i = 0; i < 6; ++i)
          for (int l = 0; l < 6; ++l) m(i, l) = a[i][l];
        return m;
      };
      const Eigen::Matrix<long double, 6, 6> fd_rows = hexaglide::testing::central_difference(rows_along, p[c], h[c]);
      for (int i = 0; i < 6; ++i) {
        if (legs.decoupled[i]) continue;  // w is a variable of its own there
        for (int l = 0; l < 6; ++l) {
          const long double fd = fd_rows(i, l);
          const Interval& d = legs.rows[i][l].d[c];
          // The difference quotient is a derivative at a point of the box (mean-value theorem),
          // up to the rounding of the long-double rows.
          const long double slack = 1e-9L * (1 + std::abs(fd));
          ASSERT_LE(d.lower() - slack, fd) << "leg " << i << " column " << l << " coordinate " << c;
          ASSERT_GE(d.upper() + slack, fd) << "leg " << i << " column " << l << " coordinate " << c;
        }
      }
    }
    std::fesetround(FE_UPWARD);
  }
}

TEST(CertifyInterval, DeterminantsContainTheLongDoubleDeterminant) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 500; ++k) {
    Eigen::Matrix<long double, 6, 6> a;
    Matrix6Of<Interval> ai;
    const RoundingUpward guard;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const double v = u(rng) * std::pow(10.0, 3 * (j / 3));  // columns of mm and mm^2, as Phi_q's
        a(i, j) = v;
        ai[i][j] = Interval(v);
      }
    std::fesetround(FE_TONEAREST);
    const long double d = a.determinant();
    std::fesetround(FE_UPWARD);
    const std::optional<Interval> e = determinant_by_elimination(ai);
    ASSERT_TRUE(e);
    const Interval l = determinant_by_laplace(ai);
    const long double slack = 1e-15L * std::abs(d);  // the long-double LU's own rounding
    ASSERT_LE(e->lower() - slack, d);
    ASSERT_GE(e->upper() + slack, d);
    ASSERT_LE(l.lower() - slack, d);
    ASSERT_GE(l.upper() + slack, d);
  }
}

}  // namespace
}  // namespace hexaglide::detail
