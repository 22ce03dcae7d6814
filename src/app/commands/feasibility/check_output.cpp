#include "commands/feasibility/check_output.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/report_format.hpp"

namespace hexaglide::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The lowest use drawn on the log axis: below it a limit is far from mattering.
constexpr double kLowestUse = 1e-2;

UseEnvelope::Bucket empty_bucket() {
  UseEnvelope::Bucket b;
  b.use.fill(kNaN);
  b.t_of.fill(kNaN);
  return b;
}

}  // namespace

UseEnvelope::UseEnvelope(double first_span) : span_(first_span) { buckets_.reserve(kBuckets); }

void UseEnvelope::add(double t, const LimitUses& uses) {
  if (!started_) {
    start_ = t;
    started_ = true;
  }
  auto index = static_cast<std::size_t>(std::floor((t - start_) / span_));
  while (index >= kBuckets) {
    merge_pairs();
    index = static_cast<std::size_t>(std::floor((t - start_) / span_));
  }
  while (buckets_.size() <= index) buckets_.push_back(empty_bucket());
  Bucket& b = buckets_[index];
  for (std::size_t k = 0; k < kLimitCount; ++k) {
    const double u = uses[k].use;
    if (u > b.use[k] || (std::isnan(b.use[k]) && !std::isnan(u))) {
      b.use[k] = u;
      b.t_of[k] = t;
    }
  }
}

void UseEnvelope::merge_pairs() {
  std::vector<Bucket>& b = buckets_;
  const std::size_t merged = (b.size() + 1) / 2;
  for (std::size_t i = 0; i < merged; ++i) {
    Bucket m = b[2 * i];
    if (2 * i + 1 < b.size()) {
      const Bucket& o = b[2 * i + 1];
      for (std::size_t k = 0; k < kLimitCount; ++k)
        if (o.use[k] > m.use[k] || (std::isnan(m.use[k]) && !std::isnan(o.use[k]))) {
          m.use[k] = o.use[k];
          m.t_of[k] = o.t_of[k];
        }
    }
    b[i] = m;
  }
  b.resize(merged);
  span_ *= 2.0;
}

void add_to_stretches(render::Series& stretches, double x, double y, bool on, bool& was_on) {
  if (on) {
    if (!was_on && !stretches.x.empty()) {
      stretches.x.push_back(x);
      stretches.y.push_back(kNaN);
    }
    stretches.x.push_back(x);
    stretches.y.push_back(y);
  }
  was_on = on;
}

nlohmann::json legs_json(const Legs& legs) {
  nlohmann::json a = nlohmann::json::array();
  for (std::uint8_t i = 0; i < legs.count; ++i) a.push_back(legs.leg[i]);
  return a;
}

std::string with_unit(Limit limit, double value) {
  const std::string_view unit = limit_unit(limit);
  return significant(value, 6) + (unit.empty() ? "" : " " + std::string(unit));
}

render::Rgb limit_colour(Limit limit) {
  static constexpr std::array<render::Rgb, kLimitCount> colours{{{31, 119, 180},
                                                                 {255, 127, 14},
                                                                 {44, 160, 44},
                                                                 {140, 86, 75},
                                                                 {148, 103, 189},
                                                                 {23, 190, 207},
                                                                 {188, 189, 34},
                                                                 {227, 119, 194},
                                                                 {127, 127, 127},
                                                                 {57, 59, 121},
                                                                 {99, 121, 57},
                                                                 {140, 109, 49},
                                                                 {214, 39, 40}}};
  return colours[static_cast<std::size_t>(limit)];
}

render::Plot check_plot(const std::string& file_name, const UseEnvelope& envelope, const FeasibilityRecord& record) {
  render::Plot plot;
  plot.title = "Feasibility check of " + file_name + (record.feasible() ? ": feasible" : ": not feasible");
  plot.x_label = "t (s)";
  plot.y_label = "use of each limit (value / bound; 1 is the limit)";
  plot.log_y = true;
  plot.legend = render::Plot::Corner::outside_right;
  const std::vector<UseEnvelope::Bucket>& buckets = envelope.buckets();
  const bool dots = buckets.size() <= 60;
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  // Each limit its own colour; where it is broken, the same colour drawn thick (NaN between
  // stretches: a gap), after every curve so that no other covers it.
  std::vector<render::Series> broken;
  for (int k = 0; k < kLimitCount; ++k) {
    const Limit limit = limit_at(k);
    if (!record.checked()[static_cast<std::size_t>(k)]) continue;
    render::Series s;
    s.name = std::string(limit_name(limit));
    s.colour = limit_colour(limit);
    s.markers = dots;
    render::Series past{"", {}, {}, s.colour, dots, true, 2.2};
    bool was_broken = false;
    for (const UseEnvelope::Bucket& b : buckets) {
      const double u = b.use[static_cast<std::size_t>(k)], t = b.t_of[static_cast<std::size_t>(k)];
      if (std::isnan(u)) continue;
      s.x.push_back(t);
      s.y.push_back(std::max(u, kLowestUse));
      t_min = std::min(t_min, t);
      t_max = std::max(t_max, t);
      add_to_stretches(past, t, u, exceeds(limit, u), was_broken);
    }
    if (!past.x.empty()) {
      s.name += ": broken (thick)";
      broken.push_back(std::move(past));
    }
    plot.series.push_back(std::move(s));
  }
  if (t_min <= t_max) {
    plot.series.push_back({"the limit (use 1)", {t_min, t_max}, {1.0, 1.0}, render::Rgb{0, 0, 0}, false, true});
    // Not drawn (no line, no dot): takes the axis a decade past the limit, so that the line
    // is not lost in the frame's top edge.
    plot.series.push_back({"", {t_min}, {2.0}, std::nullopt, false, false});
  }
  plot.bands.push_back({1.0, 1e300, render::Rgb{253, 232, 232}});
  for (render::Series& s : broken) plot.series.push_back(std::move(s));
  if (const std::optional<Violation>& first = record.first_violation()) {
    render::Series mark;
    mark.name = "first: " + std::string(limit_name(first->limit)) + " at " + rounded(first->t, 4) + " s";
    mark.x = {first->t};
    mark.y = {std::max(first->use.use, kLowestUse)};
    mark.colour = render::Rgb{0, 0, 0};
    mark.line = false;
    plot.series.push_back(std::move(mark));
  }
  return plot;
}

}  // namespace hexaglide::app
