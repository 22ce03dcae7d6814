#pragma once
/// Actuator forces from a CSV file `t,f1,...,f6` (docs/interface.md "Files": s, N; the format `id`
/// writes), linearly interpolated in t: `fd --forces-file` and `path --forces-file`.
#include <array>
#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

#include "hexaglide/dynamics/forward_dynamics.hpp"

namespace hexaglide::io {

/// The columns of a force file.
inline constexpr std::array<std::string_view, 7> kForceColumns{"t", "f1", "f2", "f3", "f4", "f5", "f6"};

/// Most rows a force file may have: an hour at 1 kHz is 3.6 million (the table is kept in memory,
/// 56 bytes a row).
inline constexpr std::size_t kMaxForceRows = 10'000'000;

/// The forces of a table at its times, straight lines between them.
class ForceTable final : public ActuatorForceProfile {
 public:
  /// Reads `file`: the header must start with t,f1,...,f6 (more columns are ignored), every
  /// field a finite number, at least 2 rows, t strictly increasing. Throws InputError
  /// "FILE:LINE: ..." naming what is wrong.
  static ForceTable read(const std::filesystem::path& file);

  /// From times (strictly increasing, at least 2) and the forces at them (as many).
  ForceTable(std::vector<double> t, std::vector<Vector6> forces);

  double start_time() const { return t_.front(); }
  double end_time() const { return t_.back(); }
  std::size_t size() const { return t_.size(); }

  /// The forces at t (N): linear between the two rows around t, the first or last row's
  /// outside [start_time(), end_time()] (the commands refuse a simulation that would need
  /// them). Amortised O(1) when t moves forward a little at a time, as integration does; no
  /// allocation.
  Vector6 forces(double t) override;

 private:
  std::vector<double> t_;
  std::vector<Vector6> f_;
  std::size_t segment_ = 0;  // the last segment [t_k, t_k+1] used: the search starts there
};

}  // namespace hexaglide::io
