// The branch and bound of certify_no_direct_singularity: boxes of (x, y, g) examined by worker
// threads from one shared stack, each pruned, certified, split or given up.
#include "hexaglide/certify/certify.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include "certify/examine_detail.hpp"
#include "certify/singular_segment.hpp"
#include "certify/witness.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "model/message_text.hpp"

namespace hexaglide {

std::string_view describe(CertifyAnswer answer) {
  switch (answer) {
    case CertifyAnswer::certified: return "certified";
    case CertifyAnswer::singular: return "singular";
    case CertifyAnswer::unknown: return "unknown";
  }
  return "unknown";
}

CertifyRegion base_region(const Robot& robot) {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  for (const Vector3& v : robot.base_vertices_W()) {
    x0 = std::min(x0, v.x());
    x1 = std::max(x1, v.x());
    y0 = std::min(y0, v.y());
    y1 = std::max(y1, v.y());
  }
  return {{x0, x1}, {y0, y1}};
}

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::optional<std::string> range_error(const char* name, const Range& r) {
  if (!std::isfinite(r.lower) || !std::isfinite(r.upper))
    return std::string("the region's ") + name + " range must be finite";
  if (r.lower > r.upper)
    return std::string("the region's ") + name + " range is inverted: from " + number(r.lower) + " to " +
           number(r.upper) + " mm";
  if (r.lower == r.upper)
    return std::string("the region's ") + name + " range is empty: from " + number(r.lower) + " to " + number(r.upper) +
           " mm";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> find_certify_option_error(const CertifyOptions& o) {
  if (!(o.max_angle > 0.0 && o.max_angle < std::numbers::pi))
    return "the rotation-angle limit must be in (0, pi) rad, got " + number(o.max_angle);
  if (o.region) {
    if (auto e = range_error("x", o.region->x)) return e;
    if (auto e = range_error("y", o.region->y)) return e;
  }
  if (!(o.min_bar_angle >= 0.0 && o.min_bar_angle < std::numbers::pi / 2.0))
    return "the minimum bar angle must be in [0, pi/2) rad, got " + number(o.min_bar_angle);
  if (o.max_boxes <= 0) return "the box budget must be at least 1, got " + std::to_string(o.max_boxes);
  if (!(o.time_limit > 0.0) || !std::isfinite(o.time_limit))
    return "the time limit must be a positive number of seconds, got " + number(o.time_limit);
  if (o.threads < 0 || o.threads > kMaxCertifyThreads)
    return "threads must be 0 (all) to " + std::to_string(kMaxCertifyThreads) + ", got " + std::to_string(o.threads);
  if (o.samples < 0) return "samples must not be negative, got " + std::to_string(o.samples);
  if (!(o.min_box_width > 0.0) || !std::isfinite(o.min_box_width))
    return "the smallest box width must be positive, got " + number(o.min_box_width);
  return std::nullopt;
}

std::optional<std::string> find_certify_robot_error(const Robot& robot) {
  for (int i = 0; i < kLegs; ++i) {
    const Vector3& a = robot.leg(i).rail_direction_W;
    if (a.x() == 0.0 && a.y() == 0.0) continue;
    return "certify needs vertical rails: rail " + std::to_string(i + 1) + " is tilted by " +
           number(std::atan2(std::hypot(a.x(), a.y()), a.z())) +
           " rad, which makes Phi_q depend on the platform's height, and the certifier's boxes leave the height out "
           "(docs/model.md \"Singularities\"); it does not certify such a robot as if its rails were vertical";
  }
  return std::nullopt;
}

namespace {

using Clock = std::chrono::steady_clock;

/// A tile's rectangle as a hash key (exact doubles: boxes come from the same bisections).
struct TileKey {
  double x0, x1, y0, y1;
  bool operator==(const TileKey&) const = default;
};
struct TileKeyHash {
  std::size_t operator()(const TileKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (double v : {k.x0, k.x1, k.y0, k.y1}) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};
using TileMap = std::unordered_map<TileKey, TileVerdict, TileKeyHash>;

void add_tile(TileMap& tiles, const PoseBox& box, TileVerdict v) {
  TileVerdict& slot = tiles.try_emplace(TileKey{box.x.lower, box.x.upper, box.y.lower, box.y.upper}, v).first->second;
  slot = std::max(slot, v);
}

struct Item {
  PoseBox box;
  int depth = 0;
};

/// Witnesses collected from the random poses, each polished (the smallest angle is kept).
constexpr std::size_t kSampledWitnesses = 8;

/// Boxes queued at the most before the search turns depth first (about 100 MB).
constexpr std::size_t kBreadthFirstQueue = 1'000'000;

/// What one worker gathers (merged at the end).
struct Local {
  CertifyStatistics stats;
  TileMap tiles;
};

class Search {
 public:
  Search(const detail::BoxModel& model, const CertifyOptions& options, const ProgressSink& progress,
         const CertifyRegion& region, int reference_sign, Clock::time_point deadline)
      : m_(model),
        o_(options),
        progress_(progress),
        region_(region),
        sign_(reference_sign),
        deadline_(deadline),
        progress_what_("certify, angle " + detail::short_text(options.max_angle) + " rad: boxes") {}

  void run(const PoseBox& root, int threads) {
    stack_.push_back({root, 0});
    locals_.resize(static_cast<std::size_t>(threads));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back([this, t] { worker(locals_[t]); });
    worker(locals_[0]);
    for (std::thread& t : pool) t.join();
  }

  /// Merges the workers' counts and tiles into `r` (after run).
  void report(CertifyResult& r) {
    TileMap merged;
    for (Local& l : locals_) {
      CertifyStatistics& s = r.stats;
      s.boxes += l.stats.boxes;
      s.outside += l.stats.outside;
      s.certified += l.stats.certified;
      s.undecided += l.stats.undecided;
      s.by_regularity += l.stats.by_regularity;
      s.by_mean_value += l.stats.by_mean_value;
      s.depth = std::max(s.depth, l.stats.depth);
      for (const auto& [key, v] : l.tiles) {
        TileVerdict& slot = merged.try_emplace(key, v).first->second;
        slot = std::max(slot, v);
      }
    }
    r.stats.unexamined = static_cast<std::int64_t>(stack_.size()) + unexamined_;
    if (o_.record_tiles) {
      for (const Item& item : stack_) add_tile(merged, item.box, TileVerdict::unexamined);
      for (const PoseBox& box : unexamined_boxes_) add_tile(merged, box, TileVerdict::unexamined);
      r.tiles.reserve(merged.size());
      for (const auto& [key, v] : merged) r.tiles.push_back({{key.x0, key.x1}, {key.y0, key.y1}, v});
      std::stable_sort(r.tiles.begin(), r.tiles.end(),
                       [](const CertifyTile& a, const CertifyTile& b) { return a.verdict < b.verdict; });
    }
    r.witness = witness_;
    r.out_of_budget = out_of_budget_;
  }

 private:
  void worker(Local& local) {
    std::vector<Item> children;
    // The calling thread's worker reports (a sink is called from the calling thread only).
    const bool reports = progress_ && &local == &locals_.front();
    for (std::int64_t examined = 0;; ++examined) {
      if (reports && examined % 256 == 0) progress_({progress_what_, boxes_.load(), 0});
      Item item;
      {
        std::unique_lock lock(mu_);
        cv_.wait(lock, [&] { return stop_ || !stack_.empty() || busy_ == 0; });
        if (stop_ || stack_.empty()) break;
        // Breadth first (the largest boxes first), so that an open set of the other sign is
        // found before the search sinks into one spot where undecided boxes only get smaller;
        // depth first once the queue is long, so that memory stays bounded.
        if (stack_.size() < kBreadthFirstQueue) {
          item = stack_.front();
          stack_.pop_front();
        } else {
          item = stack_.back();
          stack_.pop_back();
        }
        ++busy_;
      }
      if (boxes_.fetch_add(1) >= o_.max_boxes || Clock::now() > deadline_) {
        std::lock_guard lock(mu_);
        stop_ = true;
        out_of_budget_ = true;
        ++unexamined_;
        if (o_.record_tiles) unexamined_boxes_.push_back(item.box);
        --busy_;
        cv_.notify_all();
        break;
      }
      children.clear();
      process(item, local, children);
      {
        std::lock_guard lock(mu_);
        for (const Item& c : children) stack_.push_back(c);
        --busy_;
      }
      cv_.notify_all();
    }
  }

  void leaf(Local& local, const PoseBox& box, TileVerdict v) {
    if (o_.record_tiles) add_tile(local.tiles, box, v);
  }

  /// The witness, if p is one (the first one found wins and stops the search).
  bool found_witness(const detail::Point& p) {
    std::optional<CertifyWitness> w = detail::confirm_witness(m_, p, -sign_);
    if (!w) return false;
    std::lock_guard lock(mu_);
    if (!witness_) witness_ = std::move(w);
    stop_ = true;
    return true;
  }

  /// Points of a box of the other sign tried as witnesses: its middle and the middles of its
  /// 32 sub-boxes of half the size.
  bool box_has_witness(const PoseBox& box, const detail::Point& middle) {
    if (found_witness(middle)) return true;
    for (int corner = 0; corner < 32; ++corner) {
      detail::Point p{};
      for (int k = 0; k < detail::kBoxDims; ++k) {
        const Range& r = detail::coordinate(box, k);
        p[k] = r.lower + r.width() * ((corner >> k) & 1 ? 0.75 : 0.25);
      }
      if (found_witness(p)) return true;
    }
    return false;
  }

  /// Largest width of a box in mm of joint motion (the Gibbs vector's times 2 s_2).
  double motion_width(const PoseBox& box, int& widest) const {
    double largest = -1.0;
    for (int k = 0; k < detail::kBoxDims; ++k) {
      const double w = detail::coordinate(box, k).width() * (k < 2 ? 1.0 : 2.0 * m_.robot->joint_radius());
      if (w > largest) {
        largest = w;
        widest = k;
      }
    }
    return largest;
  }

  void split(const Item& item, int k, Local& local, std::vector<Item>& children) {
    const Range& r = detail::coordinate(item.box, k);
    const double mid = std::clamp(0.5 * (r.lower + r.upper), r.lower, r.upper);
    if (!(mid > r.lower && mid < r.upper)) {  // the width is down to an ulp
      ++local.stats.undecided;
      leaf(local, item.box, TileVerdict::undecided);
      return;
    }
    Item a = item, b = item;
    detail::coordinate(a.box, k).upper = mid;
    detail::coordinate(b.box, k).lower = mid;
    a.depth = b.depth = item.depth + 1;
    children.push_back(a);
    children.push_back(b);
  }

  void process(const Item& whole, Local& local, std::vector<Item>& children) {
    ++local.stats.boxes;
    local.stats.depth = std::max(local.stats.depth, whole.depth);
    detail::Examination e;
    // The box shrunk to what may be in the workspace within the limit first (the tiles keep
    // the whole box: what was cut off is outside).
    Item item = whole;
    bool left = true;
    {
      const detail::RoundingUpward guard;
      left = detail::contracted_to_workspace(m_, item.box);
      if (left) e = detail::examine_box(m_, item.box, true);
    }
    if (!left) {
      ++local.stats.outside;
      leaf(local, whole.box, TileVerdict::outside);
      return;
    }
    // What the shrinking cut off in (x, y) is outside: drawn so (under the rest), where it shows.
    if (item.box.x.width() < 0.98 * whole.box.x.width() || item.box.y.width() < 0.98 * whole.box.y.width())
      leaf(local, whole.box, TileVerdict::outside);
    if (e.decider == detail::Decider::regularity) ++local.stats.by_regularity;
    if (e.decider == detail::Decider::mean_value) ++local.stats.by_mean_value;
    int widest = 0;
    const double width = motion_width(item.box, widest);
    switch (e.finding) {
      case detail::Finding::outside:
        ++local.stats.outside;
        leaf(local, whole.box, TileVerdict::outside);
        return;
      case detail::Finding::sign_known:
        if (e.sign == sign_) {
          ++local.stats.certified;
          leaf(local, whole.box, TileVerdict::certified);
          return;
        }
        // The whole box has the other sign: a witness as soon as one of its poses is in the
        // workspace; else split it where it is widest until the pruning removes it.
        if (box_has_witness(item.box, e.middle)) {
          leaf(local, whole.box, TileVerdict::witness);
          return;
        }
        break;
      case detail::Finding::undecided:
        if (e.middle_sign == -sign_ && found_witness(e.middle)) {
          leaf(local, whole.box, TileVerdict::witness);
          return;
        }
        widest = static_cast<int>(std::max_element(e.weight.begin(), e.weight.end()) - e.weight.begin());
        break;
    }
    if (width < o_.min_box_width) {
      ++local.stats.undecided;
      leaf(local, whole.box, TileVerdict::undecided);
      return;
    }
    split(item, widest, local, children);
  }

  const detail::BoxModel& m_;
  const CertifyOptions& o_;
  const ProgressSink& progress_;
  const CertifyRegion region_;
  const int sign_;
  const Clock::time_point deadline_;
  const std::string progress_what_;

  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Item> stack_;
  int busy_ = 0;
  bool stop_ = false;
  bool out_of_budget_ = false;
  std::int64_t unexamined_ = 0;
  std::vector<PoseBox> unexamined_boxes_;
  std::atomic<std::int64_t> boxes_{0};
  std::optional<CertifyWitness> witness_;
  std::vector<Local> locals_;
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// The reference pose as a witness of its own singularity (its det cannot be told from 0).
std::optional<CertifyWitness> reference_witness(const detail::BoxModel& m, const CertifyRegion& region,
                                                const Range& det) {
  if (!region.x.contains(0.0) || !region.y.contains(0.0)) return std::nullopt;
  std::optional<Pose> q;
  PoseCheckOptions po;
  po.min_bar_angle = m.min_bar_angle;
  if (check_pose(*m.robot, reference_pose(), po).inside())
    q = reference_pose();
  else
    q = detail::workspace_pose_at(m, {0, 0, 0, 0, 0});
  if (!q) return std::nullopt;
  CertifyWitness w;
  w.pose = *q;
  w.gibbs = Vector3::Zero();
  w.det_phi_q = det;
  w.is_reference = true;
  return w;
}

}  // namespace

CertifyResult certify_no_direct_singularity(const Robot& robot, const CertifyOptions& options,
                                            const ProgressSink& progress) {
  if (std::optional<std::string> e = find_certify_option_error(options)) throw std::invalid_argument(*e);
  const Clock::time_point start = Clock::now();
  const Clock::time_point deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_limit));
  const detail::BoxModel model(robot, options.max_angle, options.min_bar_angle);
  CertifyResult r;
  r.max_angle = options.max_angle;
  r.min_bar_angle = options.min_bar_angle;
  r.region = options.region.value_or(base_region(robot));

  // No proof from a floating-point unit that does not round as the intervals assume (a library
  // that set flush-to-zero, a mode that did not take): say so rather than certify.
  {
    const detail::RoundingUpward guard;
    if (!detail::interval_rounding_is_sound()) {
      r.note =
          "refused: this processor's floating-point unit does not round upward as asked, or flushes "
          "subnormal numbers to zero, so no enclosure could be trusted";
      r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      return r;
    }
  }
  // The reference sign: det(Phi_q) at the reference pose (any height), enclosed.
  {
    const detail::RoundingUpward guard;
    const PoseBox reference{{0, 0}, {0, 0}, {{{0, 0}, {0, 0}, {0, 0}}}};
    const detail::Interval det = detail::scaled_determinant_enclosure(model, reference) / model.bar_length_product;
    r.reference_det = {det.lower(), det.upper()};
    r.reference_sign = detail::sign_at(model, {0, 0, 0, 0, 0});
  }
  if (r.reference_sign == 0) {
    r.witness = reference_witness(model, r.region, r.reference_det);
    if (r.witness) r.singular_segment = detail::segment_near_reference(model, r.region, options.seed);
    r.answer = r.singular_segment ? CertifyAnswer::singular : CertifyAnswer::unknown;
    r.note = r.singular_segment
                 ? "the reference pose itself is a direct singularity to within rounding: its det(Phi_q) cannot be "
                   "told from 0, and a segment beside it changes sign"
                 : "the reference pose's det(Phi_q) cannot be told from 0, so there is no reference sign to "
                   "certify against";
    r.seconds = seconds_since(start);
    return r;
  }

  // Cheap first: random poses of the set (a few witnesses, each polished: the best is kept).
  int tried = 0;
  std::vector<CertifyWitness> found = detail::sample_for_witnesses(model, r.region, -r.reference_sign, options.samples,
                                                                   options.seed, kSampledWitnesses, tried);
  r.stats.samples = tried;
  if (found.empty()) {
    const double t = std::sqrt(model.gibbs_max2);
    const PoseBox root{r.region.x, r.region.y, {{{-t, t}, {-t, t}, {-t, t}}}};
    int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, 256);
    Search search(model, options, progress, r.region, r.reference_sign, deadline);
    search.run(root, threads);
    search.report(r);
    if (r.witness) found.push_back(*r.witness);
  }
  if (!found.empty()) {
    // Each witness polished, then the proof across its sign change; the smallest angle wins
    // (a witness without a proven segment only when none has one).
    r.witness.reset();
    for (std::size_t k = 0; k < found.size(); ++k) {
      const CertifyWitness w = options.polish_witness ? detail::polish_witness(model, r.region, found[k],
                                                                               -r.reference_sign, options.seed + k)
                                                      : found[k];
      std::optional<CertifySegment> s = detail::smallest_singular_segment(model, r.region, w, r.reference_sign);
      const bool better = s ? !r.singular_segment || s->angle < r.singular_segment->angle
                            : !r.singular_segment && (!r.witness || w.angle < r.witness->angle);
      if (better) {
        r.witness = w;
        if (s) r.singular_segment = s;
      }
    }
    if (r.singular_segment) {
      r.answer = CertifyAnswer::singular;
    } else {
      r.answer = CertifyAnswer::unknown;
      r.note =
          "a pose of the other sign was found, but no segment from it across the sign change could be proven "
          "inside the workspace";
    }
  } else if (r.stats.undecided > 0 || r.stats.unexamined > 0) {
    r.answer = CertifyAnswer::unknown;
    r.note = r.out_of_budget ? "the budget ran out before every box was decided"
                             : "some boxes stayed undecided at the smallest width";
  } else {
    r.answer = CertifyAnswer::certified;
  }
  r.seconds = seconds_since(start);
  return r;
}

}  // namespace hexaglide
