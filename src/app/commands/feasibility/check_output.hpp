#pragma once
/// What `check` shows of a trajectory however long it is: each limit's largest use over
/// at most kBuckets spans of time, kept in constant memory as the samples stream by, and
/// check.png drawn from them.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hexaglide/feasibility/trajectory_check.hpp"
#include "hexaglide/render/plot.hpp"

namespace hexaglide::app {

/// Each limit's largest use in each of at most kBuckets equal spans of time from the first
/// sample. When a sample falls past the last span, neighbouring spans merge pairwise (their
/// width doubles): exact for up to kBuckets samples, the envelope of the maxima beyond.
class UseEnvelope {
 public:
  static constexpr std::size_t kBuckets = 2048;
  explicit UseEnvelope(double first_span = 1e-3);
  /// Takes in the uses at time t (after the previous sample's). No allocation.
  void add(double t, const LimitUses& uses);

  struct Bucket {
    std::array<double, kLimitCount> use{};   ///< NaN where no sample defined it
    std::array<double, kLimitCount> t_of{};  ///< when each use was reached
  };
  const std::vector<Bucket>& buckets() const { return buckets_; }

 private:
  void merge_pairs();
  double start_ = 0.0, span_;
  bool started_ = false;
  std::vector<Bucket> buckets_;
};

/// check.png's plot: each checked limit's use against time (log scale), the limit line at 1,
/// the spans that break a limit in red, the first violation marked.
render::Plot check_plot(const std::string& file_name, const UseEnvelope& envelope, const FeasibilityRecord& record);

/// Adds point (x, y) to `stretches` when `on`, a gap (NaN) before it when the last point was
/// off: the stretches of a curve where something holds, drawn over it. `was_on` carries the
/// last point's state from call to call (false before the first).
void add_to_stretches(render::Series& stretches, double x, double y, bool on, bool& was_on);

/// A limit's legs as the JSON keys `legs` give them: [3], [1, 2].
nlohmann::json legs_json(const Legs& legs);

/// A figure of a limit with its unit, as the reports write it: "612.3 mm/s", "101.7" (a ratio).
std::string with_unit(Limit limit, double value);

/// The colour of limit k in check.png and check_retime.png.
render::Rgb limit_colour(Limit limit);

}  // namespace hexaglide::app
