#pragma once
/// Identification logs (docs/interface.md "Files"): `t,z1,...,z6,f1,...,f6` (s, mm, N; the
/// forces with id's sign convention), read by `identify --log` and `--validate`, written by
/// `identify --simulate`.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hexaglide/identification/log_simulation.hpp"
#include "output/output_files.hpp"

namespace hexaglide::app {

/// The leading columns of an identification log; further columns are ignored.
inline constexpr std::array<std::string_view, 13> kLogColumns{"t",  "z1", "z2", "z3", "z4", "z5", "z6",
                                                              "f1", "f2", "f3", "f4", "f5", "f6"};

/// A log read whole, with the file line of each sample.
struct LogFile {
  std::filesystem::path file;
  std::vector<double> t;
  std::vector<SliderHeights> z;
  std::vector<Vector6> forces;
  std::vector<std::size_t> lines;
  /// "FILE:LINE: " of sample k (0-based), "FILE: " for k < 0: a message about it.
  std::string where(int k) const;
};

/// Reads `file` with the checks of every timed CSV (input/timed_rows.hpp: a header starting
/// with kLogColumns, finite numbers, strictly increasing t) and at least 8 rows (what the
/// filter and the differentiation of the motion need); the even spacing of t is the motion's
/// to check (logged_motion). InputError "FILE:LINE: ..." otherwise.
LogFile read_log(const std::filesystem::path& file);

/// Writes `rows` to `file` as a log (kLogColumns, numbers that read back exactly) and commits it.
void write_log(AtomicFile& file, const std::vector<LogRow>& rows);

}  // namespace hexaglide::app
