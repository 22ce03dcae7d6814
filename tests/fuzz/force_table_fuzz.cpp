// A force file (`fd --forces-file`, `path --forces-file`: t,f1,...,f6, input/force_table.hpp) on
// arbitrary bytes. Every file is either a table or an InputError naming the file; a table has
// the rows the plain CSV reader reads (at least two), and its forces are exactly a row at that
// row's time and lie between the two rows around each midpoint (a straight line between them).
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "io/csv.hpp"
#include "io/errors.hpp"
#include "io/force_table.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& scratch_file() {
  static const fs::path path = hexaglide::fuzz::scratch_file_path("forces");
  return path;
}

/// The forces at t lie componentwise between the rows a and b around it (a straight line:
/// bounded by its ends, whatever their magnitudes).
bool between(const hexaglide::Vector6& f, const hexaglide::Vector6& a, const hexaglide::Vector6& b) {
  for (int i = 0; i < 6; ++i)
    if (!(f[i] >= std::min(a[i], b[i]) && f[i] <= std::max(a[i], b[i]))) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using hexaglide::Vector6;
  hexaglide::fuzz::write_file(scratch_file(), hexaglide::fuzz::as_text(data, size));
  try {
    hexaglide::io::ForceTable table = hexaglide::io::ForceTable::read(scratch_file());
    // The rows themselves, read again with the plain CSV reader: the oracle.
    std::vector<double> t;
    std::vector<Vector6> f;
    hexaglide::io::CsvReader in(scratch_file(), hexaglide::io::kForceColumns);
    std::array<double, 7> row{};
    while (in.next(row)) {
      t.push_back(row[0]);
      f.emplace_back(Eigen::Map<const Vector6>(row.data() + 1));
    }
    HEXAGLIDE_FUZZ_CHECK(t.size() == table.size() && t.size() >= 2);
    HEXAGLIDE_FUZZ_CHECK(table.start_time() == t.front() && table.end_time() == t.back());
    HEXAGLIDE_FUZZ_CHECK(table.forces(t.front() - 1.0) == f.front() || !(t.front() - 1.0 < t.front()));
    HEXAGLIDE_FUZZ_CHECK(table.forces(t.back() + 1.0) == f.back());
    // Forward, then backward (the table starts its search at the last segment it used):
    // exactly the row at each time of the table, between the two rows at each midpoint.
    const std::size_t n = t.size() - 1;
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = pass == 0 ? j : n - 1 - j;
        HEXAGLIDE_FUZZ_CHECK(table.forces(t[k]) == f[k]);
        const double mid = t[k] + 0.5 * (t[k + 1] - t[k]);
        if (mid > t[k] && mid < t[k + 1]) HEXAGLIDE_FUZZ_CHECK(between(table.forces(mid), f[k], f[k + 1]));
      }
    }
    HEXAGLIDE_FUZZ_CHECK(table.forces(t.back()) == f.back());
  } catch (const hexaglide::io::InputError& e) {
    const std::string message = e.what();
    HEXAGLIDE_FUZZ_CHECK(message.compare(0, scratch_file().string().size(), scratch_file().string()) == 0);
    HEXAGLIDE_FUZZ_CHECK(message.size() <= 600);
  }
  return 0;
}
