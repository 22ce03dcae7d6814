#pragma once
/// Witnesses of a sign change (internal to the certifier): a point (x, y, g) is turned into a
/// workspace pose (checked by check_pose, the project's one pose check) whose det(Phi_q) has
/// the wanted sign, evaluated rigorously over a small box that covers the rounding of the
/// pose's roll-pitch-yaw angles. These functions switch the rounding mode themselves: call
/// them without a RoundingUpward in scope (check_pose runs in the default rounding).
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "certify/box_model_detail.hpp"
#include "hexaglide/certify/certify.hpp"

namespace hexaglide::detail {

using Point = std::array<double, kBoxDims>;

/// The rigorous sign of det(Phi_q) at p: +1, -1, or 0 when it cannot be told from 0.
int rigorous_sign_at(const BoxModel& m, const Point& p);

/// The pose at (x, y, g) with C's height in the middle of the heights the conditions linear
/// in z allow, when check_pose (with the model's min_bar_angle) accepts it.
std::optional<Pose> workspace_pose_at(const BoxModel& m, const Point& p);

/// A witness at p: p's workspace pose, its rotation angle strictly within the limit, and
/// det(Phi_q) of sign `sign` over the small box around it. Nothing when any of it fails.
std::optional<CertifyWitness> confirm_witness(const BoxModel& m, const Point& p, int sign);

/// The witness moved, by a seeded random search, to a smaller rotation angle while staying a
/// witness with C in the region (every accepted step confirmed as confirm_witness does): the
/// rotation shrunk along its own axis, then a random walk in all five coordinates that shrinks
/// it a little with every step (a walk, not a line search: the first singularities lie at the
/// workspace's edge, where a bar is almost horizontal, and rays leave the workspace there).
CertifyWitness polish_witness(const BoxModel& m, const CertifyRegion& region, const CertifyWitness& w, int sign,
                              std::uint64_t seed, int iterations = 1500);

/// Up to `wanted` witnesses among `samples` seeded random points of the region and the ball of
/// allowed Gibbs vectors (half of them near its surface, where singularities appear first);
/// `tried`: how many points were tried.
std::vector<CertifyWitness> sample_for_witnesses(const BoxModel& m, const CertifyRegion& region, int sign, int samples,
                                                 std::uint64_t seed, std::size_t wanted, int& tried);

}  // namespace hexaglide::detail
