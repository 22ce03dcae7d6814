// accuracy.png: the position RMS over x-y sections of the workspace at four heights.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "commands/calibration/accuracy.hpp"
#include "io/report_format.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {

namespace {

/// Sections drawn at the most: a 2 x 2 figure.
constexpr int kSections = 4;

/// Micrometres per millimetre: the colours are in um, whose values (tens to hundreds for
/// tolerances of hundredths of a mm) read without leading zeros.
constexpr double kMicrometres = 1000.0;

/// The heights of the sections: layers of the grid evenly inside the map's range of z.
std::vector<double> section_heights(const AccuracyMap& map) {
  double lo = map.points.front().position.z(), hi = lo;
  for (const AccuracyPoint& p : map.points) {
    lo = std::min(lo, p.position.z());
    hi = std::max(hi, p.position.z());
  }
  std::vector<double> z;
  for (int k = 0; k < kSections; ++k) {
    const double layer = std::round((lo + (hi - lo) * (k + 0.5) / kSections) / map.step) * map.step;
    if (z.empty() || layer > z.back()) z.push_back(layer);
  }
  return z;
}

}  // namespace

void write_accuracy_picture(Context& ctx, const AccuracyMap& map, const Tolerances& tolerances) {
  render::AccuracyPicture picture;
  picture.cell = map.step;
  std::vector<double> all;
  all.reserve(map.points.size());
  for (const AccuracyPoint& p : map.points) all.push_back(kMicrometres * p.error.position_rms);
  for (const double z : section_heights(map)) {
    render::AccuracySection section;
    section.z = z;
    for (const AccuracyPoint& p : map.points)
      if (std::abs(p.position.z() - z) < 1e-6 * map.step) {
        section.cells.emplace_back(p.position.x(), p.position.y());
        section.values.push_back(kMicrometres * p.error.position_rms);
      }
    picture.sections.push_back(std::move(section));
  }
  // The colours span the whole map (every height), so that the sections compare.
  picture.scale = render::ColourScale::spanning(all);
  picture.scale_clamped = false;
  picture.scale_label = "position RMS of C (\u00b5m, log scale)";
  picture.unit = "\u00b5m";
  const Vector3& r = map.orientation;
  picture.title = "accuracy: RMS position error of the platform centre, orientation (" + fixed(r[0], 4) + ", " +
                  fixed(r[1], 4) + ", " + fixed(r[2], 4) + ") rad";
  picture.subtitle = "standard deviations (how many parameters): " + tolerances_text(tolerances);
  picture.caption[0] = std::to_string(map.points.size()) + " grid points (step " + shortest(map.step) +
                       " mm): position RMS over the map " + fixed(map.position_rms, 4) + " mm, worst " +
                       fixed(map.position_worst.value, 4) + " mm (3\u03c3 along the worst direction) at (" +
                       fixed(map.position_worst.pose[0], 0) + ", " + fixed(map.position_worst.pose[1], 0) + ", " +
                       fixed(map.position_worst.pose[2], 0) + ") mm";
  picture.caption[1] = "angle RMS over the map " + format_error(map.angle_rms) + " rad, worst " +
                       format_error(map.angle_worst.value) + " rad; each cell: a grid point of the section, " +
                       "its colour the RMS of |dC| there";
  write_png(ctx, "accuracy.png", renderer(ctx).draw_accuracy_map(ctx.robot, picture));
}

}  // namespace hexaglide::app
