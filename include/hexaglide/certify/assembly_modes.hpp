#pragma once
/// Every assembly mode: all poses whose inverse kinematics gives six slider heights, by an
/// interval branch and prune over every pose the bars allow (upside-down platforms included),
/// each solution proven by the Krawczyk test and the search proven complete, in the
/// certifier's outward-rounded interval arithmetic (docs/commands.md "fk --all"). Offline analysis:
/// allocates, runs up to seconds; no I/O.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/progress.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide {

/// The budget of all_assembly_modes.
struct AssemblyModeOptions {
  std::int64_t max_boxes = 50'000'000;  ///< boxes examined at most (> 0)
  double time_limit = 120.0;            ///< seconds at most (> 0)
  /// A box whose every side moves a joint by less than this (mm) is not split further: it is
  /// left undecided (> 0).
  double min_box_width = 1e-9;
  /// Keep every leaf of the search (AssemblyModes::leaves), for find_completeness_gap: tens of
  /// megabytes.
  bool record_leaves = false;
};

/// A leaf of the search, as it was split off (before it was contracted), and how it ended.
struct AssemblyLeaf {
  enum class Kind : std::uint8_t { excluded, solution, undecided };
  std::array<double, 6> lower, upper;  ///< C's x, y, z (mm), the chart's Gibbs vector
  int chart = 0;
  Kind kind = Kind::excluded;
};

/// One assembly mode.
struct AssemblyMode {
  /// Roll-pitch-yaw (docs/model.md "Pose"), any rotation. Near ry = +-pi/2 the angles are
  /// ill-conditioned: R_WP is the orientation, and poses are compared by it.
  Pose pose;
  Matrix3 R_WP;  ///< its orientation
  /// The largest | |B_i - S_i| - l_i | of the six bars at (C, R_WP) (mm), S_i the slider.
  double residual = 0.0;
  /// The side (mm of joint motion) of the box proven by the Krawczyk test to hold this
  /// solution and no other.
  double box_width = 0.0;
  PoseCheck check;  ///< the one pose check at `pose`: reachable or why not
  /// The scaled Phi_q's condition number (+infinity at a direct singularity).
  double condition_number = 0.0;
};

/// The outcome of all_assembly_modes.
struct AssemblyModes {
  std::vector<AssemblyMode> solutions;
  /// Zeros of the bar equations, each proven unique in its box, with a bar horizontal to within
  /// rounding: the enclosure of some a_i . (B_i - S_i) over the box (B_i,z - S_i,z on a
  /// vertical rail) holds 0, so whether the slider is above its joint along its rail (a mode)
  /// or below it (the other root) is not proven. Each makes the
  /// answer not complete; none is dropped silently.
  std::vector<AssemblyMode> undecided_zeros;
  /// Every box of the domain was either excluded or holds one zero of the bar equations,
  /// proven to be one of the solutions or the other root (a slider below its joint): no other
  /// pose has these heights. False when a box or a zero stayed undecided, the budget ran out,
  /// or the floating-point unit failed the rounding probe.
  bool complete = false;
  std::int64_t boxes = 0;             ///< boxes examined
  std::int64_t undecided_boxes = 0;   ///< too small to split, neither excluded nor proven
  std::int64_t unexamined_boxes = 0;  ///< left when the budget ran out (or nothing was searched)
  bool out_of_budget = false;
  /// The rounding probe (the certifier's: upward rounding, no flush-to-zero, no
  /// denormals-are-zero) failed in the search's rounding mode: nothing was searched.
  bool unsound_arithmetic = false;
  double seconds = 0.0;
  /// Why it is not complete, when it is not (empty otherwise).
  std::string note;
  std::vector<AssemblyLeaf> leaves;  ///< with AssemblyModeOptions::record_leaves
};

/// The largest |height| all_assembly_modes takes (mm): a kilometre, far beyond any rail.
inline constexpr double kMaxAssemblyModeHeight = 1e6;

/// What is wrong with `z` (not six finite heights within kMaxAssemblyModeHeight) or
/// `options`, or nothing.
std::optional<std::string> find_assembly_mode_error(const SliderHeights& z, const AssemblyModeOptions& options);

/// Every pose q with inverse_kinematics(robot, q).z = z (each bar of its own length l_i from its
/// joint up its rail to its slider S_i at reading z_i: docs/model.md "The machine as built"),
/// over the domain: C within l_i + |B'_i| of every slider S_i (so within the bars' reach), any orientation (four charts
/// of the Gibbs vector, R = D_k R(g) with D_k the identity or a half turn about x, y or z and g in a cube of half side
/// 17/16: every rotation has a quaternion whose largest component is the k-th, and then its Gibbs vector in that chart
/// lies in [-1, 1]^3). A zero of the bar equations proven in a box is a mode when every a_i . (B_i - S_i) is proven <=
/// 0 over that box, the other root when one is proven > 0, else undecided (AssemblyModes::undecided_zeros). Solutions
/// in two charts are told apart by their positions and rotation matrices (1e-7 mm, 1e-7 in each entry), never by
/// angles. Refuses (nothing searched, not complete, a note) when the floating-point unit fails
/// the rounding probe. Throws std::invalid_argument with find_assembly_mode_error's message.
/// `progress`: told the boxes examined so far ("assembly modes: boxes", no total: the search ends
/// when every box is decided), every 1024 boxes.
AssemblyModes all_assembly_modes(const Robot& robot, const SliderHeights& z, const AssemblyModeOptions& options = {},
                                 const ProgressSink& progress = {});

/// The index in modes.solutions of the mode at `pose` (C within 1e-6 mm of it, the same
/// rotation within 1e-6 rad): the one a local solver's answer is, e.g. Newton's forward
/// kinematics from the reference pose ("Newton's" in `fk --all`); nothing when none is.
std::optional<std::size_t> solution_at(const AssemblyModes& modes, const Pose& pose);

/// The completeness proof checked again from the record of a search run with record_leaves:
/// the search replayed from the domain's boxes, each box met either split as recorded, or a
/// recorded leaf whose verdict is proven again (excluded, or holding one zero that is proven
/// again the other root, or is a reported mode or undecided zero). The first gap, or nothing when the proof holds: a
/// leaf removed from the record or recorded with a verdict that cannot be proven is found.
std::optional<std::string> find_completeness_gap(const Robot& robot, const SliderHeights& z, const AssemblyModes& modes,
                                                 const AssemblyModeOptions& options);

}  // namespace hexaglide
