#pragma once
/// The largest rotation-angle limit that certify_no_direct_singularity proves, found by
/// bisection: [certified angle, witness angle]. Offline analysis: allocates; no I/O.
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
  /// Stop when witness angle - certified angle is at most this (rad, > 0).
  double tolerance = 0.01;
};

/// One certification of the search.
struct LimitStep {
  double max_angle = 0.0;
  CertifyAnswer answer = CertifyAnswer::unknown;
  std::int64_t boxes = 0;
  double seconds = 0.0;
  double witness_angle = 0.0;  ///< for singular: the witness' rotation angle
};

/// [certified_angle, witness_angle]: every rotation angle up to the first is proven free of
/// direct singularities over the region's workspace; a pose of the other sign exists at the
/// second.
struct LimitResult {
  std::optional<double> certified_angle;
  std::optional<CertifyWitness> witness;  ///< at witness->angle
  std::vector<LimitStep> steps;
  std::int64_t boxes = 0;  ///< over all steps
  double seconds = 0.0;
  bool converged = false;  ///< witness angle - certified angle <= tolerance
  std::string note;
  /// The last certification that was CERTIFIED (for its picture), else the last one.
  CertifyResult last;
};

/// Bisects on the rotation-angle limit (each step a certify_no_direct_singularity) until the
/// interval [certified_angle, witness_angle] is at most `tolerance` wide or the budget runs
/// out. Throws std::invalid_argument for bad options.
LimitResult find_certified_limit(const Robot& robot, const LimitOptions& options);

}  // namespace hexaglide
