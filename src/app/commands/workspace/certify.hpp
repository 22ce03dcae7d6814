#pragma once
/// `hexaglide certify [--max-angle RAD | --find-limit] [--region ...] [--min-bar-angle RAD]`:
/// proves, or disproves with a witness, that no direct singularity exists in the workspace
/// within a rotation-angle limit (issue 11, README "certify").
#include <cstdint>
#include <numbers>
#include <optional>

#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/certify/find_limit.hpp"

namespace hexaglide::app {

struct CertifyCommandOptions {
  double max_angle = std::numbers::pi / 6.0;  ///< `--max-angle` (rad, in (0, pi))
  bool find_limit = false;                    ///< `--find-limit`: bisect on the angle instead
  double tolerance = 0.01;                    ///< `--tolerance` of --find-limit (rad)
  std::optional<CertifyRegion> region;        ///< `--region XMIN,XMAX,YMIN,YMAX` (mm); default the base's box
  double min_bar_angle = 0.0;                 ///< `--min-bar-angle` (rad, in [0, pi/2))
  std::int64_t max_boxes = 2'000'000'000;     ///< `--max-boxes`
  double time_limit = 600.0;                  ///< `--time-limit` (s)
  int threads = 0;                            ///< `--threads` (0: every core)
};

/// Runs the certifier (or the search for the limit) and prints the boxes examined, the time
/// and the answer (or the JSON object of interface.md "JSON keys"), and writes certify.png.
/// Every answer is a result (status 0); bad options are InputError (status 2).
ExitStatus run_certify(const CertifyCommandOptions& options, Context& ctx);

}  // namespace hexaglide::app
