#pragma once
/// The largest rotation-angle limit that certify_no_direct_singularity proves, found by
/// bisection: [certified angle, singular angle], the second the largest rotation angle on a
/// proven singular segment. Offline analysis: allocates; no I/O.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hexaglide/certify/certify.hpp"

namespace hexaglide {

/// Options of find_certified_limit: those of each certification (max_angle is ignored; the
/// budget is for the whole search) and the width wanted.
struct LimitOptions {
  CertifyOptions certify;
  /// Stop when singular angle - certified angle is at most this (rad, > 0).
  double tolerance = 0.01;
};

/// One certification of the search.
struct LimitStep {
  double max_angle = 0.0;
  CertifyAnswer answer = CertifyAnswer::unknown;
  std::int64_t boxes = 0;
  double seconds = 0.0;
  double singular_angle = 0.0;  ///< for singular: the largest rotation angle on its segment
};

/// [certified_angle, singular_segment->angle]: every rotation angle up to the first is proven
/// free of direct singularities over the region's workspace; a direct singularity is proven
/// on a segment of the workspace whose rotation angles are at most the second.
struct LimitResult {
  std::optional<double> certified_angle;
  std::optional<CertifySegment> singular_segment;
  std::optional<CertifyWitness> witness;  ///< the pose of the other sign the segment was found from
  std::vector<LimitStep> steps;
  std::int64_t boxes = 0;  ///< over all steps
  double seconds = 0.0;
  bool converged = false;  ///< singular angle - certified angle <= tolerance
  std::string note;
  /// The last certification that was CERTIFIED (for its picture), else the last one.
  CertifyResult last;
};

/// Bisects on the rotation-angle limit (each step a certify_no_direct_singularity) until the
/// interval [certified_angle, singular angle] is at most `tolerance` wide or the budget runs
/// out. Throws std::invalid_argument for bad options.
/// `progress`: each certification's (certify_no_direct_singularity), the angle it tries in its text.
LimitResult find_certified_limit(const Robot& robot, const LimitOptions& options, const ProgressSink& progress = {});

}  // namespace hexaglide
