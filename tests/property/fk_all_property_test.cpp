// all_assembly_modes (`fk --all`) against an oracle written here: for a pose drawn from the
// reachable set or from a family that is hard for the search or for its bookkeeping (the pitch
// within 1e-9 .. 1e-5 rad of +-pi/2, a bar within 1e-5 .. 1e-2 mm of horizontal, symmetric
// poses, upside-down platforms), the pose's own heights are solved. Whenever the answer says
// `complete`, the generating pose is among its modes (compared by rotation matrix and
// position) and its modes are exactly those of a many-start Newton enumeration of the bar
// equations, which shares nothing with the code under test but the robot's points. The robot
// as built (docs/model.md "The machine as built") too: each leg's rail point and direction,
// bar length, platform joint and encoder offset drawn here at the spec's scales, the oracle's
// equations written here per leg from those drawn values (not from the Robot's legs), for
// reachable poses and a bar within 1e-5 .. 1e-2 mm of perpendicular to its tilted rail (where
// a slider's side of its joint is told along the rail, not by height), and the answer must
// then be complete (unless a wall-clock budget ran out). Breakages tried: the search telling
// that side by d_z as on vertical rails (the as-built bar family misses the generating pose),
// and the slider placed without the encoder offset (every as-built case fails).
#include <rapidcheck.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "generated_values.hpp"
#include "hexaglide/certify/assembly_modes.hpp"
#include "long_rotation.hpp"
#include "property_cases.hpp"

namespace hexaglide {
namespace {

using property::kSanitized;
using property::pick;
using property::unit;
using property::within;

constexpr long double kPi = std::numbers::pi_v<long double>;

/// The robot's points as the oracle uses them (docs/model.md "The robot", "The machine as
/// built"): rail i the line through P_i (its lower end) along the unit a_i, h_g long; joint B'_i
/// in the platform frame; bar length l_i; encoder offset o_i (the reading minus the slider's
/// travel added to P_i,z). The thesis' robot: P_i = (G_i,x, G_i,y, z_g), a_i = (0, 0, 1), o_i = 0.
struct Geometry {
  std::array<Vector3, kLegs> rail, joint;
  std::array<LongVector3, kLegs> direction;
  std::array<double, kLegs> l{}, offset{};
  double rail_length = 0.0;
  bool vertical = true;
  explicit Geometry(const Robot& robot) : rail_length(robot.parameters().rail_length) {
    for (int i = 0; i < kLegs; ++i) {
      rail[i] = robot.rail_feet_W()[i];
      joint[i] = robot.joints_P()[i];
      direction[i] = LongVector3(0, 0, 1);
      l[i] = robot.bar_length(0);
    }
  }
  Geometry() = default;

  /// S_i = P_i + (z_i - o_i - P_i,z) a_i, in long double.
  LongVector3 slider(int i, double z) const {
    return rail[i].cast<long double>() + (static_cast<long double>(z) - offset[i] - rail[i].z()) * direction[i];
  }
};

/// A robot as built, drawn at the scales of docs/model.md "The machine as built": each rail's
/// point a fraction of a millimetre off its foot (up to 0.4 mm per coordinate), its direction a
/// few milliradians off vertical (up to 5 mrad in x and y), each bar within 0.1 mm of 1000, each
/// platform joint up to 0.4 mm off (z' too) and each encoder offset within 3 mm. Returns the
/// robot file's values (as a Robot) and the oracle's own geometry of them: a_i normalised here
/// in long double, nothing read back from the Robot's legs.
std::pair<Robot, Geometry> robot_as_built_for_fk() {
  const Robot nominal;
  RobotParameters p = nominal.parameters();
  Geometry g;
  g.rail_length = p.rail_length;
  g.vertical = false;
  for (int i = 0; i < kLegs; ++i) {
    LegOverrides& o = p.leg_overrides[static_cast<std::size_t>(i)];
    const Vector3 off(within(-0.4, 0.4), within(-0.4, 0.4), within(-0.4, 0.4));
    o.rail_point = nominal.rail_feet_W()[i] + off;
    o.rail_direction = Vector3(within(-5e-3, 5e-3), within(-5e-3, 5e-3), 1.0);
    o.bar_length = 1000.0 + within(-0.1, 0.1);
    o.platform_joint = nominal.joints_P()[i] + Vector3(within(-0.4, 0.4), within(-0.4, 0.4), within(-0.4, 0.4));
    o.encoder_offset = within(-3.0, 3.0);
    g.rail[i] = *o.rail_point;
    g.direction[i] = o.rail_direction->cast<long double>().normalized();
    g.l[i] = *o.bar_length;
    g.joint[i] = *o.platform_joint;
    g.offset[i] = *o.encoder_offset;
  }
  return {Robot(p), g};
}

/// A generating pose: C and R (as doubles: the pose the heights are computed from), the six
/// heights, and how far each bar rises from its joint up to its slider (mm).
struct Generated {
  Vector3 c;
  Matrix3 R;
  SliderHeights z;
  std::array<long double, kLegs> rise{};
  std::array<long double, kLegs> travel{};  ///< of each slider along its rail from P_i
  std::string family;
};

/// The readings of (c, R): each slider on its rail at the upper intersection of the bar's sphere
/// (docs/model.md "Inverse kinematics", "The machine as built": with d = B_i - P_i, the travel
/// u = a.d + sqrt(l^2 - |a x d|^2), the reading P_i,z + u + o_i), in long double and rounded
/// once, with each bar's rise (its extent along the rail, sqrt(l^2 - |a x d|^2)) and travel;
/// nothing when a bar does not reach its rail.
std::optional<Generated> heights_of(const Geometry& g, const Vector3& c, const LongMatrix3& R_long) {
  Generated out;
  out.c = c;
  out.R = R_long.cast<double>();
  for (int i = 0; i < kLegs; ++i) {
    const LongVector3 b = c.cast<long double>() + R_long * g.joint[i].cast<long double>();
    const LongVector3 d = b - g.rail[i].cast<long double>();
    // |a x d|: the joint's distance from the rail's axis (on a vertical rail, hypot(dx, dy)).
    const long double across = g.vertical ? std::hypot(d.x(), d.y()) : g.direction[i].cross(d).norm(), l = g.l[i];
    const long double radicand = (l - across) * (l + across);
    if (!(radicand > 0)) return std::nullopt;
    out.rise[i] = std::sqrt(radicand);
    out.travel[i] = g.direction[i].dot(d) + out.rise[i];
    // (The thesis' robot's reading b_z + rise is the same number, summed as it always was.)
    out.z[i] = static_cast<double>(g.vertical ? b.z() + out.rise[i] : g.rail[i].z() + out.travel[i] + g.offset[i]);
  }
  return out;
}

/// The first position on a grid over the base (x, y within 400 mm, z from 0 to 1500 mm; the
/// walk starts at the cell `start` picks, each position offset within its cell by `offset`)
/// at which every bar reaches its rail rising at least `min_rise` mm and, with `on_rails`,
/// every slider is on its rail (its travel from 0 to h_g). `keep_y0`: y = 0 only; `keep_axis`:
/// x = y = 0 only (the symmetric families).
std::optional<Generated> place(const Geometry& g, const LongMatrix3& R, double start, const Vector3& offset,
                               bool on_rails, double min_rise = 1.0, bool keep_y0 = false, bool keep_axis = false) {
  constexpr int nx = 41, ny = 41, nz = 38;
  constexpr double step = 20.0, zstep = 40.0;
  const int cells = nx * ny * nz;
  const int first = static_cast<int>(start * cells) % cells;
  for (int k = 0; k < cells; ++k) {
    const int cell = (first + k) % cells;
    const int ix = cell % nx, iy = (cell / nx) % ny, iz = cell / (nx * ny);
    if (keep_axis && (ix != nx / 2 || iy != ny / 2)) continue;
    if (keep_y0 && iy != ny / 2) continue;
    Vector3 c((ix - nx / 2 + offset.x()) * step, (iy - ny / 2 + offset.y()) * step, (iz + offset.z()) * zstep);
    if (keep_axis || keep_y0) c.y() = 0.0;
    if (keep_axis) c.x() = 0.0;
    const std::optional<Generated> h = heights_of(g, c, R);
    if (!h) continue;
    if (*std::min_element(h->rise.begin(), h->rise.end()) < min_rise) continue;
    if (on_rails &&
        std::any_of(h->travel.begin(), h->travel.end(), [&](long double u) { return u < 0 || u > g.rail_length; }))
      continue;
    return h;
  }
  return std::nullopt;
}

// --- The oracle: Newton's method on the bar equations from many starts ---------------------

/// A solution of the bar equations |B_i - S_i| = l_i with every slider above its joint along
/// its rail.
struct OracleMode {
  Vector3 c;
  Matrix3 R;
  int hits = 0;  ///< starts that converged to it
};

struct BarEquations {
  const Geometry* g;
  SliderHeights z;

  Vector3 slider(int i) const { return g->slider(i, z[i]).cast<double>(); }

  /// a_i . (B_i - S_i): below 0 when the slider is above its joint along its rail.
  double joint_along_rail(int i, const Vector3& c, const Matrix3& R) const {
    const LongVector3 b = (c + R * g->joint[i]).cast<long double>();
    return static_cast<double>(g->direction[i].dot(b - g->slider(i, z[i])));
  }

  /// r_i = |C + R B'_i - S_i| - l_i and its derivative with respect to C and to a rotation
  /// vector w applied on the left (R -> exp([w]x) R): d r_i = n_i . dC + (R B'_i x n_i) . w.
  Eigen::Matrix<double, 6, 1> residual(const Vector3& c, const Matrix3& R, Matrix6* jacobian = nullptr) const {
    Eigen::Matrix<double, 6, 1> r;
    for (int i = 0; i < kLegs; ++i) {
      const Vector3 rb = R * g->joint[i];
      const Vector3 d = c + rb - slider(i);
      const double n = d.norm();
      r[i] = n - g->l[i];
      if (jacobian) {
        const Vector3 u = d / n;
        jacobian->block<1, 3>(i, 0) = u.transpose();
        jacobian->block<1, 3>(i, 3) = rb.cross(u).transpose();
      }
    }
    return r;
  }
};

Matrix3 exp_rotation(const Vector3& w) {
  const double a = w.norm();
  if (a == 0.0) return Matrix3::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

/// Damped Newton from (c, R): true when it converges (every |r_i| below 1e-10 mm).
bool newton(const BarEquations& eq, Vector3& c, Matrix3& R) {
  Matrix6 J;
  Eigen::Matrix<double, 6, 1> r = eq.residual(c, R, &J);
  double norm = r.norm();
  for (int it = 0; it < 80; ++it) {
    if (r.cwiseAbs().maxCoeff() < 1e-10) {
      // Two more steps: the last bits.
      for (int polish = 0; polish < 2; ++polish) {
        const Eigen::Matrix<double, 6, 1> step = J.partialPivLu().solve(-r);
        if (!step.allFinite()) break;
        c += step.head<3>();
        R = exp_rotation(step.tail<3>()) * R;
        r = eq.residual(c, R, &J);
      }
      return r.cwiseAbs().maxCoeff() < 1e-9;
    }
    Eigen::Matrix<double, 6, 1> step = J.partialPivLu().solve(-r);
    if (!step.allFinite()) return false;
    // At most 200 mm and half a radian per step.
    const double scale = std::min({1.0, 200.0 / step.head<3>().norm(), 0.5 / step.tail<3>().norm()});
    step *= scale;
    double t = 1.0;
    bool lowered = false;
    for (int halving = 0; halving < 30; ++halving, t *= 0.5) {
      const Vector3 c_try = c + t * step.head<3>();
      const Matrix3 R_try = exp_rotation(t * step.tail<3>()) * R;
      Matrix6 J_try;
      const Eigen::Matrix<double, 6, 1> r_try = eq.residual(c_try, R_try, &J_try);
      if (r_try.norm() < (1.0 - 1e-4 * t) * norm) {
        c = c_try;
        R = R_try;
        r = r_try;
        J = J_try;
        norm = r.norm();
        lowered = true;
        break;
      }
    }
    if (!lowered) return false;
  }
  return false;
}

/// Every solution with the sliders above their joints that Newton reaches from `starts` random
/// starts: C uniform in the box the bars allow around the sliders, the orientation a uniform
/// random rotation (upside-down ones included), clustered by position and rotation matrix.
std::vector<OracleMode> newton_modes(const Geometry& g, const SliderHeights& z, int starts, std::uint64_t seed) {
  const BarEquations eq{&g, z};
  Vector3 lo = Vector3::Constant(-1e300), hi = Vector3::Constant(1e300);
  for (int i = 0; i < kLegs; ++i) {
    // Above the slider by at most |B'_i| along the rail, so by at most that and the rail's
    // tilt times the reach in z.
    const double reach = g.l[i] + g.joint[i].norm();
    const double tilt = static_cast<double>(std::hypot(g.direction[i].x(), g.direction[i].y()));
    lo = lo.cwiseMax(eq.slider(i) - Vector3::Constant(reach));
    hi = hi.cwiseMin(eq.slider(i) + Vector3(reach, reach, g.joint[i].norm() + tilt * reach));
  }
  std::vector<OracleMode> modes;
  if ((lo.array() > hi.array()).any()) return modes;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> normal;
  for (int s = 0; s < starts; ++s) {
    Vector3 c;
    for (int k = 0; k < 3; ++k) c[k] = lo[k] + u(rng) * (hi[k] - lo[k]);
    Matrix3 R = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
    if (!newton(eq, c, R)) continue;
    bool above = true;
    for (int i = 0; i < kLegs; ++i) above = above && eq.joint_along_rail(i, c, R) < 0.0;
    if (!above) continue;  // the other root: a slider below its joint
    const auto same = std::find_if(modes.begin(), modes.end(), [&](const OracleMode& m) {
      return (m.c - c).norm() < 1e-6 && (m.R - R).norm() < 1e-8;
    });
    if (same != modes.end())
      ++same->hits;
    else
      modes.push_back({c, R, 1});
  }
  return modes;
}

// --- The property ---------------------------------------------------------------------------

Vector3 cell_offset() { return Vector3(unit(), unit(), unit()); }

/// The pose of a case of `family`, or nothing (the case is discarded) when no position of the
/// grid reaches.
std::optional<Generated> generate(const Geometry& g, int family) {
  switch (family) {
    case 0: {  // the reachable set: tilted up to 0.45 rad about each axis, every slider on its rail
      const LongMatrix3 R = long_rpy_rotation(within(-0.45, 0.45), within(-0.45, 0.45), within(-0.45, 0.45));
      std::optional<Generated> h = place(g, R, unit(), cell_offset(), true);
      if (h) h->family = "reachable";
      return h;
    }
    case 1: {  // the pitch within 1e-9 .. 1e-5 rad of +-pi/2 (either side), any roll and yaw
      const long double sign = pick(2) ? -1 : 1, side = pick(2) ? -1 : 1;
      const long double eps = std::pow(10.0L, -9.0L + 4.0L * unit());
      const LongMatrix3 R =
          long_rpy_rotation(within(-3.14159, 3.14159), sign * (kPi / 2 + side * eps), within(-3.14159, 3.14159));
      const double start = unit();
      const Vector3 offset = cell_offset();
      std::optional<Generated> h = place(g, R, start, offset, true);
      if (!h) h = place(g, R, start, offset, false);
      if (h) h->family = "pitch near +-pi/2";
      return h;
    }
    case 2: {  // a bar within 1e-5 .. 1e-2 mm of horizontal (of perpendicular to its rail)
      const LongMatrix3 R = long_rpy_rotation(within(-0.3, 0.3), within(-0.3, 0.3), within(-0.3, 0.3));
      std::optional<Generated> h = place(g, R, unit(), cell_offset(), true, 20.0);
      if (!h) return h;
      const int leg = pick(kLegs);
      const long double target = std::pow(10.0L, -5.0L + 3.0L * unit());
      // Move C across rail `leg` (horizontally on a vertical rail), away from it, until that
      // joint's distance from the rail's axis is sqrt(l^2 - target^2); then step x by units in
      // the last place until the rise (in long double) is within a factor of 2 of the target
      // (a double position resolves it coarsely).
      const LongVector3 b = h->c.cast<long double>() + R * g.joint[leg].cast<long double>();
      const LongVector3 d = b - g.rail[leg].cast<long double>();
      LongVector3 away = d - g.direction[leg].dot(d) * g.direction[leg];
      const long double reach = away.norm();
      away /= reach;
      const long double l = g.l[leg];
      const long double move = std::sqrt((l - target) * (l + target)) - reach;
      Vector3 c = (h->c.cast<long double>() + move * away).cast<double>();
      const double toward = away.x() > 0 ? 1e300 : -1e300;
      for (int k = 0; k < 4096; ++k) {
        const std::optional<Generated> moved = heights_of(g, c, R);
        const long double rise = moved ? moved->rise[leg] : 0.0L;
        if (moved && rise > target / 2 && rise < 2 * target) {
          Generated out = *moved;
          for (int i = 0; i < kLegs; ++i)
            if (i != leg && out.rise[i] < 1.0L) return std::nullopt;  // one bar nearly horizontal, not two
          const int decade = static_cast<int>(std::floor(std::log10(static_cast<double>(rise))));
          out.family = "a bar rising 1e" + std::to_string(decade) + " .. 1e" + std::to_string(decade + 1) + " mm";
          return out;
        }
        // Too high a rise: move away from the rail; too low (or none): towards it.
        c.x() = std::nextafter(c.x(), (moved && rise >= 2 * target) ? toward : -toward);
      }
      return std::nullopt;
    }
    case 3:
    case 4:
    case 5: {  // symmetric: under the mirror y -> -y, the third of a turn about z, or upside down and mirrored
      const int kind = family - 3;
      LongMatrix3 R;
      if (kind == 0) R = long_rpy_rotation(0, within(-0.4, 0.4), 0);        // (x, 0, z, 0, ry, 0)
      if (kind == 1) R = long_rpy_rotation(0, 0, within(-0.6, 0.6));        // (0, 0, z, 0, 0, rz)
      if (kind == 2) R = long_rpy_rotation(0, kPi + within(-0.3, 0.3), 0);  // (x, 0, z, 0, pi + a, 0)
      std::optional<Generated> h = place(g, R, unit(), Vector3(0.5, 0.5, unit()), kind != 2, 1.0, kind != 1, kind == 1);
      if (h) h->family = kind == 0 ? "mirror-symmetric" : kind == 1 ? "three-fold symmetric" : "upside-down mirror";
      return h;
    }
    default: {  // upside down: a half turn about x or y, tilted up to 0.6 rad more
      const bool about_x = pick(2) == 0;
      const LongMatrix3 flip = long_rpy_rotation(about_x ? kPi : 0, about_x ? 0 : kPi, 0);
      const LongMatrix3 R = flip * long_rpy_rotation(within(-0.6, 0.6), within(-0.6, 0.6), within(-kPi, kPi));
      std::optional<Generated> h = place(g, R, unit(), cell_offset(), false);
      if (h) h->family = "upside down";
      return h;
    }
  }
}

bool has_mode(const AssemblyModes& r, const Vector3& c, const Matrix3& R) {
  return std::any_of(r.solutions.begin(), r.solutions.end(), [&](const AssemblyMode& m) {
    return (m.pose.position() - c).norm() < 1e-6 && (m.R_WP - R).norm() < 1e-8;
  });
}

/// The property for one family: `cases` poses (none: skipped); with `as_built`, each case on a
/// robot of its own (robot_as_built_for_fk), whose answer must be complete unless the time
/// budget ran out.
void check_family(int family, int cases, bool as_built = false) {
  if (cases == 0) GTEST_SKIP() << "its searches take 5 to 15 s each under the sanitizers; the other families run";
  const Robot thesis;
  property::check_cases(cases, [&] {
    const auto [robot, g] = as_built ? robot_as_built_for_fk() : std::pair<Robot, Geometry>(thesis, Geometry(thesis));
    const std::optional<Generated> pose = generate(g, family);
    RC_PRE(pose.has_value());
    RC_TAG(pose->family);
    RC_LOG() << "generating pose: C = " << pose->c.transpose() << ", R =\n"
             << pose->R << "\nheights " << pose->z.transpose();
    AssemblyModeOptions options;
    options.time_limit = 30.0;
    const AssemblyModes r = all_assembly_modes(robot, pose->z, options);
    RC_LOG() << r.solutions.size() << " modes, complete " << r.complete << " (" << r.note << "), " << r.boxes
             << " boxes, " << r.seconds << " s";
    if (!r.complete) {
      RC_TAG("not complete");
      RC_ASSERT(!r.note.empty());
      // A robot as built is decided as completely as the thesis' (only a wall-clock budget spent
      // on a loaded machine excuses it).
      RC_ASSERT(!as_built || r.out_of_budget);
    }
    // Every mode reported is a solution with the sliders above their joints, by the oracle's
    // own equations.
    const BarEquations eq{&g, pose->z};
    for (const AssemblyMode& m : r.solutions) {
      RC_ASSERT(eq.residual(m.pose.position(), m.R_WP).cwiseAbs().maxCoeff() < 1e-8);
      for (int i = 0; i < kLegs; ++i) RC_ASSERT(eq.joint_along_rail(i, m.pose.position(), m.R_WP) < 1e-9);
    }
    if (!r.complete) return;
    RC_ASSERT(has_mode(r, pose->c, pose->R));
    const std::vector<OracleMode> oracle = newton_modes(g, pose->z, kSanitized ? 1500 : 3000, 7);
    for (const OracleMode& m : oracle) RC_LOG() << "Newton: C = " << m.c.transpose() << " (" << m.hits << " starts)";
    for (const OracleMode& m : oracle) RC_ASSERT(has_mode(r, m.c, m.R));
    RC_ASSERT(r.solutions.size() == oracle.size());
  });
}

// Under the sanitizers (about eight times slower) the cheaper families run one case each and the
// three whose searches take longest (5 to 15 s there) none: the others run the same code.
TEST(FkAllProperty, ReachablePosesAreAmongTheModesAndTheModesAreNewtons) { check_family(0, kSanitized ? 1 : 6); }
TEST(FkAllProperty, PitchWithin1e5OfHalfPi) { check_family(1, kSanitized ? 0 : 4); }
TEST(FkAllProperty, ABarWithin1e2MmOfHorizontal) { check_family(2, kSanitized ? 1 : 6); }
TEST(FkAllProperty, PosesSymmetricUnderTheMirror) { check_family(3, kSanitized ? 0 : 2); }
TEST(FkAllProperty, PosesSymmetricUnderAThirdOfATurn) { check_family(4, kSanitized ? 0 : 2); }
TEST(FkAllProperty, UpsideDownPosesSymmetricUnderTheMirror) { check_family(5, kSanitized ? 1 : 2); }
TEST(FkAllProperty, UpsideDownPlatforms) { check_family(6, kSanitized ? 1 : 4); }
// The robot as built: each case a robot of its own, a reachable pose or a bar nearly
// perpendicular to its tilted rail.
TEST(FkAllProperty, AsBuiltRobotsReachablePosesAreCompleteAndNewtons) { check_family(0, kSanitized ? 1 : 4, true); }
TEST(FkAllProperty, AsBuiltRobotsABarWithin1e2MmOfPerpendicularToItsRail) { check_family(2, kSanitized ? 1 : 3, true); }

}  // namespace
}  // namespace hexaglide
