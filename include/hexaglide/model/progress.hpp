#pragma once
/// How far a long offline computation (the workspace grid, certify's boxes, the assembly
/// modes' search, the excitation's candidates) has got, for a caller that shows it. The core
/// knows nothing of terminals: it calls the sink, when there is one, from the calling thread
/// only, every so many units of work (not per pose). The 1 kHz paths (inverse and forward
/// kinematics, the Jacobian, a dynamics step) take none.
#include <cstdint>
#include <functional>
#include <string_view>

namespace hexaglide {

/// One report: `done` of `total` units of `what` ("grid columns", "boxes at angle 0.5236 rad").
struct Progress {
  std::string_view what;  ///< valid during the call only
  std::int64_t done = 0;
  std::int64_t total = 0;  ///< 0: not known beforehand (a search that ends when it has proven)
};

/// Receives Progress reports; an empty sink (the default everywhere) costs a test per report.
using ProgressSink = std::function<void(const Progress&)>;

}  // namespace hexaglide
