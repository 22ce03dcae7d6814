#include "io/force_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "io/csv.hpp"
#include "io/errors.hpp"
#include "io/report_format.hpp"

namespace hexaglide::io {

ForceTable ForceTable::read(const std::filesystem::path& file) {
  CsvReader in(file, kForceColumns);
  std::vector<double> t;
  std::vector<Vector6> f;
  std::array<double, 7> row{};
  while (in.next(row)) {
    if (t.size() == kMaxForceRows)
      throw InputError(in.where() + "more than " + std::to_string(kMaxForceRows) + " rows of forces");
    if (!t.empty() && !(row[0] > t.back()))
      throw InputError(in.where() + "t = " + shortest(row[0]) + " s does not come after the previous row's t = " +
                       shortest(t.back()) + " s: the times must increase strictly");
    t.push_back(row[0]);
    f.emplace_back(Eigen::Map<const Vector6>(row.data() + 1));
  }
  if (t.size() < 2)
    throw InputError(file.string() + ": " + (t.empty() ? "no rows of forces" : "only one row of forces") +
                     ": at least two are needed to interpolate between");
  return ForceTable(std::move(t), std::move(f));
}

ForceTable::ForceTable(std::vector<double> t, std::vector<Vector6> forces) : t_(std::move(t)), f_(std::move(forces)) {
  if (t_.size() < 2 || f_.size() != t_.size())
    throw std::invalid_argument("ForceTable: at least two times and as many force rows are needed");
}

Vector6 ForceTable::forces(double t) {
  if (!(t > t_.front())) return f_.front();  // NaN too: the simulation reports it as its own t
  if (t >= t_.back()) return f_.back();
  // Walk from the last segment: integration asks for nearby, mostly increasing times.
  std::size_t k = std::min(segment_, t_.size() - 2);
  if (t < t_[k] || t > t_[k + 2 < t_.size() ? k + 2 : k + 1]) {
    k = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  } else {
    while (t > t_[k + 1]) ++k;
  }
  segment_ = k;
  // std::lerp: exactly the row at its own time and never outside the two rows, whatever their
  // magnitudes (f_k + s (f_k+1 - f_k) overflows between forces of opposite signs near DBL_MAX).
  // Times spanning more than a double holds are halved first (exact for all but subnormals).
  const double span = t_[k + 1] - t_[k];
  double s = std::isfinite(span) ? (t - t_[k]) / span : (0.5 * t - 0.5 * t_[k]) / (0.5 * t_[k + 1] - 0.5 * t_[k]);
  if (!(s > 0.0)) s = 0.0;
  if (s > 1.0) s = 1.0;
  Vector6 f;
  for (int i = 0; i < 6; ++i) f[i] = std::lerp(f_[k][i], f_[k + 1][i], s);
  return f;
}

}  // namespace hexaglide::io
