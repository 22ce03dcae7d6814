#pragma once
/// Proven, not sampled: whether a direct singularity (det(Phi_q) = 0, docs/model.md
/// "Singularities") exists anywhere in the workspace with the platform's rotation angle within
/// a limit, by branch and bound over boxes of positions and orientations in interval
/// arithmetic rounded outward (Boost.Interval; docs/commands.md "certify"). Offline analysis:
/// allocates, runs seconds to minutes on worker threads; no I/O.
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hexaglide/certify/pose_box.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/progress.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// The certifier's three answers.
enum class CertifyAnswer : std::uint8_t {
  certified,  ///< proven: det(Phi_q) has the reference pose's sign at every pose of the set
  singular,   ///< proven: a singular pose lies on a segment of the set (CertifySegment)
  unknown,    ///< the budget ran out, or boxes too small to split stayed undecided
};

/// "certified", "singular" or "unknown" (the JSON values of docs/interface.md).
std::string_view describe(CertifyAnswer answer);

/// The positions of the platform centre C that are examined: an x, y box (mm), any height.
struct CertifyRegion {
  Range x, y;
};

/// The default region: the bounding box of the base hexagon (C is the centroid of the
/// triangle, so inside the hexagon whenever the platform is).
CertifyRegion base_region(const Robot& robot);

/// The most worker threads a certification takes.
inline constexpr int kMaxCertifyThreads = 256;

/// What to certify and the budget.
struct CertifyOptions {
  /// Rotation-angle limit (rad, about any axis), in (0, pi).
  double max_angle = std::numbers::pi / 6.0;
  /// Positions examined; default base_region().
  std::optional<CertifyRegion> region;
  /// Restrict the workspace to poses where every bar is at least this far from horizontal
  /// (rad, in [0, pi/2)); PoseCheckOptions::min_bar_angle is the same condition at a point.
  double min_bar_angle = 0.0;
  /// Budget: boxes examined at most, and seconds of wall time at most (both > 0).
  std::int64_t max_boxes = 2'000'000'000;
  double time_limit = 600.0;
  /// Worker threads, at most kMaxCertifyThreads; 0: one per hardware thread.
  int threads = 0;
  /// Random poses tried as witnesses before the search (cheap; finds most singular answers).
  int samples = 20000;
  std::uint64_t seed = 1;
  /// Move a witness towards smaller rotation angles (keeping it in the workspace and of the
  /// other sign), so that it lies close to the singularity nearest to the reference.
  bool polish_witness = true;
  /// Keep the boxes' (x, y) projections for a picture (CertifyResult::tiles).
  bool record_tiles = true;
  /// A box whose every side moves a joint by less than this (mm) is not split further: it is
  /// left undecided.
  double min_box_width = 1e-6;
};

/// Why `options` cannot be certified (a limit out of (0, pi), an empty or inverted region, a
/// zero budget, ...), or nothing when they can.
std::optional<std::string> find_certify_option_error(const CertifyOptions& options);

/// Why the certifier cannot treat `robot`, or nothing when it can. Its boxes are of (x, y, g)
/// alone: with every rail vertical, moving C up or down moves every slider by as much and leaves
/// Phi_q unchanged (docs/model.md "Singularities"), so the height is not a coordinate of the
/// search. A tilted rail (docs/model.md "The machine as built") makes Phi_q depend on the
/// height, and such a robot is refused rather than certified as if its rails were vertical.
/// Each leg's own rail point, bar length, platform joint and encoder offset are used.
std::optional<std::string> find_certify_robot_error(const Robot& robot);

/// What the boxes projected on (x, y) were found to be; a tile shows the worst of the boxes
/// over it, in this order from best to worst.
enum class TileVerdict : std::uint8_t {
  outside,     ///< pruned: no pose of the box is in the workspace within the limit
  certified,   ///< det(Phi_q) has the reference sign over the whole box
  unexamined,  ///< left when the search stopped (budget, or a witness found)
  undecided,   ///< too small to split and still undecided
  witness,     ///< holds the witness
};

/// One box's projection on the (x, y) plane.
struct CertifyTile {
  Range x, y;
  TileVerdict verdict = TileVerdict::outside;
};

/// A pose of the set whose det(Phi_q) has the sign opposite to the reference pose's: another
/// assembly mode, so that any motion inside the set from the reference pose to it passes a
/// direct singularity.
struct CertifyWitness {
  Pose pose;           ///< passes check_pose (with min_bar_angle); angle within the limit
  Vector3 gibbs;       ///< its orientation's Gibbs vector
  double angle = 0.0;  ///< its rotation angle (rad)
  /// An enclosure of det(Phi_q) (raw, mm^3) over a small box around the pose that covers the
  /// rounding of its roll-pitch-yaw angles: the other sign than the reference's; or, when the
  /// reference pose itself is the witness, an enclosure that contains 0.
  Range det_phi_q;
  double scaled_det_phi_q = 0.0;  ///< analyse_jacobian's figure at the pose (unit-free)
  /// The reference pose's own det(Phi_q) cannot be told from 0: it is the witness.
  bool is_reference = false;
};

/// The proof of a direct singularity: a straight segment of poses, from `from` to `to` in the
/// coordinates (x, y, z, Gibbs vector) with z constant, every pose of which is in the workspace
/// (proven over boxes that cover it, in interval arithmetic, not by checking a few poses), and
/// whose ends have det(Phi_q) of opposite signs (each proven). det(Phi_q) is continuous on
/// the segment, so by the intermediate value theorem it vanishes at some pose between them.
struct CertifySegment {
  Pose from, to;                 ///< the ends (each also passes check_pose)
  Vector3 gibbs_from, gibbs_to;  ///< their orientations' Gibbs vectors: the segment is straight in these
  /// An upper bound on the rotation angle of every pose of the segment (rad): the larger of
  /// the ends' (|g| is convex along a segment, and the angle is 2 atan |g|), rounded up.
  double angle = 0.0;
  Range det_from, det_to;  ///< det(Phi_q) (raw, mm^3) at the ends, enclosed: of opposite signs
  int boxes = 0;           ///< boxes that cover the segment in the proof that it is inside
};

/// Counts of the search.
struct CertifyStatistics {
  std::int64_t boxes = 0;          ///< boxes examined
  std::int64_t outside = 0;        ///< leaves pruned
  std::int64_t certified = 0;      ///< leaves proven of the reference sign
  std::int64_t undecided = 0;      ///< leaves too small to split
  std::int64_t unexamined = 0;     ///< boxes left when the search stopped
  std::int64_t by_regularity = 0;  ///< signs told by the regularity test
  std::int64_t by_mean_value = 0;  ///< signs told by the determinant's mean-value form
  std::int64_t samples = 0;        ///< random poses tried before the search
  int depth = 0;                   ///< deepest bisection
};

/// The outcome of certify_no_direct_singularity.
struct CertifyResult {
  CertifyAnswer answer = CertifyAnswer::unknown;
  double max_angle = 0.0;
  double min_bar_angle = 0.0;
  CertifyRegion region;
  /// det(Phi_q) at the reference pose (0, 0, z, 0, 0, 0), enclosed (raw, mm^3), and its sign
  /// (0 when it cannot be told from 0).
  Range reference_det;
  int reference_sign = 0;
  std::optional<CertifyWitness> witness;
  /// For a singular answer: the proof (the segment of smallest angle found, near the witness).
  std::optional<CertifySegment> singular_segment;
  CertifyStatistics stats;
  double seconds = 0.0;
  bool out_of_budget = false;  ///< stopped by max_boxes or time_limit
  /// One sentence on why the answer is what it is when it is not obvious (empty otherwise).
  std::string note;
  /// The boxes' projections on (x, y), each rectangle once with the worst verdict over it
  /// (record_tiles), best verdicts first.
  std::vector<CertifyTile> tiles;
};

/// Decides whether det(Phi_q) can vanish at a pose q with C's (x, y) in the region, rotation
/// angle at most max_angle, in the workspace (docs/model.md's conditions 1-4 as the interval
/// tests of box_may_hold_workspace_pose, plus min_bar_angle):
/// CERTIFIED proves that it cannot (its sign is the reference pose's at every such pose);
/// SINGULAR proves that it does (a witness of the other sign, and a segment of the set across
/// the sign change: singular_segment); UNKNOWN says which boxes stayed open, or that a
/// witness was found but no segment to it could be proven inside the workspace. Throws
/// std::invalid_argument with find_certify_option_error's message for bad options, and with
/// find_certify_robot_error's for a robot it cannot treat. `progress`: told the boxes examined so
/// far ("certify, angle 0.5236 rad: boxes", no total: the search ends when it has proven), every
/// 256 boxes the calling thread examines (the other workers report nothing).
CertifyResult certify_no_direct_singularity(const Robot& robot, const CertifyOptions& options,
                                            const ProgressSink& progress = {});

}  // namespace hexaglide
