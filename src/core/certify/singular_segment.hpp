#pragma once
/// Proofs of a direct singularity (internal to the certifier): a segment of poses, straight in
/// (x, y, z, g) at one height, inside the workspace, whose ends have det(Phi_q) of opposite
/// proven signs (docs/commands.md "certify"). These functions switch the rounding mode themselves: call
/// them without a RoundingUpward in scope.
#include <cstdint>
#include <optional>

#include "certify/witness.hpp"

namespace hexaglide::detail {

/// The segment from a to b (points (x, y, g) of opposite proven signs), first shortened by
/// bisection on the sign to about 1e-5 mm of joint motion around one sign change, then
/// proven: covered by boxes over which every pose is inside the workspace at one common
/// height, and both ends accepted by check_pose. Nothing when a part of it fails.
std::optional<CertifySegment> prove_segment(const BoxModel& m, const Point& a, const Point& b);

/// The proven segment of smallest rotation angle found from the witness `w` (of the sign
/// opposite to `reference_sign`), its (x, y) in the region: first across the sign change
/// between the witness and the same rotation scaled down, then moved along the singular
/// surface det = 0 to smaller rotation angles (a projected descent that follows the
/// workspace's edge where a bar gets horizontal, keeping it a hundredth of a millimetre
/// above). Nothing when no segment could be proven.
std::optional<CertifySegment> smallest_singular_segment(const BoxModel& m, const CertifyRegion& region,
                                                        const CertifyWitness& w, int reference_sign);

/// A segment through the reference pose's neighbourhood when its det(Phi_q) cannot be told
/// from 0: seeded random pairs of nearby points of opposite proven signs, within the angle
/// limit and the region.
std::optional<CertifySegment> segment_near_reference(const BoxModel& m, const CertifyRegion& region,
                                                     std::uint64_t seed);

}  // namespace hexaglide::detail
