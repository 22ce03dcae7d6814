#include "commands/dynamics/fd.hpp"

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "commands/kinematics/video.hpp"
#include "input/values.hpp"
#include "io/force_table.hpp"
#include "io/report_format.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {

namespace {

/// Decimals that show a time on the grid of dt: 3 for 1 ms, 4 for 0.5 ms, at least 3.
int time_decimals(double dt) {
  for (int d = 3; d < 9; ++d) {
    const double scaled = dt * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) <= 1e-6 * scaled) return d;
  }
  return 9;
}

std::string seconds(double t, double dt) { return rounded(t, time_decimals(dt)) + " s"; }

/// Picks the samples shown as frames: at j / fps for j = 0, 1, ... the sample nearest that time,
/// and the last sample kept (where the motion ended) when it is not the last frame already.
class FrameSampler {
 public:
  explicit FrameSampler(double fps) : fps_(fps) {}

  void offer(const DynamicsSample& s) {
    while (static_cast<double>(next_) / fps_ <= s.t) {
      const double at = static_cast<double>(next_) / fps_;
      const bool previous_nearer = have_previous_ && at - previous_.t < s.t - at;
      push(previous_nearer ? previous_ : s);
      ++next_;
    }
    previous_ = s;
    have_previous_ = true;
  }

  /// The frames' poses and times, the last sample included.
  const std::vector<DynamicsSample>& frames() {
    if (have_previous_ && (frames_.empty() || frames_.back().step != previous_.step)) push(previous_);
    return frames_;
  }

 private:
  void push(const DynamicsSample& s) { frames_.push_back(s); }

  double fps_;
  long long next_ = 0;
  DynamicsSample previous_;
  bool have_previous_ = false;
  std::vector<DynamicsSample> frames_;
};

void put_row(BufferedWriter& csv, const DynamicsSample& s) {
  csv.put(s.t);
  const Vector6 twist = s.state.twist();
  const auto put6 = [&csv](const Vector6& v) {
    for (int k = 0; k < 6; ++k) {
      csv.put(',');
      csv.put(v[k]);
    }
  };
  put6(s.pose);
  put6(twist);
  put6(s.z);
  csv.put('\n');
}

}  // namespace

std::optional<OptionError> find_fd_option_error(const FdOptions& options) {
  if (options.forces.empty() && options.forces_file.empty())
    return OptionError{"", "--forces F6 or --forces-file FILE is required", ""};
  if (options.forces_file.empty()) {
    try {
      ForceProfile::parse(options.forces, kLegs);
    } catch (const ValueError& e) {
      return OptionError{"forces", e.what(), ""};
    }
  }
  if (options.time)
    if (auto e = check_positive("time", *options.time, kMaxSimulationTime)) return e;
  // Without --time a forces file's length is known only once it is read: set_up_simulation
  // checks dt against it then.
  if (auto e = check_positive("dt", options.dt, options.time.value_or(kMaxSimulationTime))) return e;
  return check_positive("fps", options.fps, kMaxFramesPerSecond);
}

Simulation set_up_simulation(const FdOptions& options) {
  Simulation sim;
  double duration = 0.0;
  if (!options.forces_file.empty()) {
    auto table = std::make_unique<ForceTable>(ForceTable::read(options.forces_file));
    const std::string file = options.forces_file.string();
    const double start = table->start_time(), end = table->end_time();
    duration = options.time.value_or(end);
    // Interpolation only: the file must cover [0, T].
    if (start > 0.0)
      throw InputError(file + ": the forces start at t = " + shortest(start) +
                       " s, after the simulation's start at t = 0 s (the file must cover t = 0 to the end)");
    if (!(end > 0.0))
      throw InputError(file + ": the forces end at t = " + shortest(end) + " s: nothing to simulate after t = 0 s");
    if (duration > end)
      throw InputError(file + ": the forces end at t = " + shortest(end) +
                       " s, before the simulation's end at --time " + shortest(duration) +
                       " s (without --time the whole file is simulated)");
    sim.forces_text = "the forces of " + file + " (" + std::to_string(table->size()) + " rows, t = " + shortest(start) +
                      " to " + shortest(end) + " s)";
    sim.profile = std::move(table);
  } else {
    auto profile = std::make_unique<ForceProfile>(ForceProfile::parse(options.forces, kLegs));
    sim.expressions = profile.get();
    sim.profile = std::move(profile);
    duration = options.time.value_or(kDefaultSimulationTime);
    sim.forces_text = "forces " + options.forces + " N";
  }
  if (options.dt > duration)
    throw InputError("--dt: " + shortest(options.dt) + " s is longer than the simulation time " + shortest(duration) +
                     " s");
  sim.options.duration = duration;
  sim.options.dt = options.dt;
  const long long steps = step_count(sim.options);
  if (steps > kMaxSteps) {
    // The time step's, which the menu asks for again, in its words (docs/interface.md "The menu").
    const std::string count =
        std::to_string(steps) + " steps, more than the " + std::to_string(kMaxSteps) + " a run may take: ";
    throw OptionInputError(
        OptionError{"dt",
                    "a simulation time of " + shortest(duration) + " s at a time step of " + shortest(options.dt) +
                        " s is " + count + "a longer time step or a shorter simulation time",
                    ""},
        "--time " + shortest(duration) + " s at --dt " + shortest(options.dt) + " s is " + count +
            "a longer --dt or a shorter --time");
  }
  return sim;
}

bool initial_pose_inside(const Simulation& sim, const FdOptions& options, Context& ctx) {
  const PoseCheck start = check_pose(ctx.robot, options.initial_pose, sim.options.workspace);
  if (!start.inside())
    ctx.err << "Initial pose " << format_vector(options.initial_pose, 4)
            << " unreachable: " << unreachable_reason(start) << "; nothing simulated\n";
  return start.inside();
}

ForwardDynamicsSummary run_simulation(Simulation& sim, const FdOptions& options, Context& ctx,
                                      const std::function<void(const DynamicsSample&)>& on_sample) {
  const ForwardDynamicsSummary summary = simulate_forward_dynamics(
      ctx.robot, *sim.profile, PlatformState::at_rest(options.initial_pose), sim.options, on_sample);
  // One path for a force that is not finite, from expressions or a table: the core's status.
  if (summary.stop == DynamicsStop::non_finite_forces) {
    if (sim.expressions && sim.expressions->non_finite_message())
      throw OptionInputError(OptionError{
          "forces", *sim.expressions->non_finite_message() + " (the run stopped there; nothing written)", ""});
    throw InputError("a force is not finite at t = " + shortest(summary.exit_time) +
                     " s (the run stopped there; nothing written)");
  }
  return summary;
}

void report_simulation(const Simulation& sim, const FdOptions& options, const ForwardDynamicsSummary& summary,
                       Context& ctx) {
  const double dt = sim.options.dt;
  std::ostream& out = ctx.out;
  out << "Forward dynamics: " << sim.forces_text << ", from rest at " << format_vector(options.initial_pose, 4)
      << ", t = 0 to " << seconds(sim.options.duration, dt) << " in steps of " << shortest(dt) << " s.\n";
  out << "Final pose at t = " << seconds(summary.final_time, dt) << ": " << describe_pose(summary.final_state.pose())
      << '\n';
  if (summary.stop == DynamicsStop::completed) {
    out << "The platform stayed in the workspace.\n";
  } else {
    out << "The platform left the workspace at t = " << seconds(summary.exit_time, dt) << ": "
        << (summary.stop == DynamicsStop::left_workspace ? unreachable_reason(summary.exit_check)
                                                         : std::string(describe(summary.stop)))
        << "; the motion up to t = " << seconds(summary.final_time, dt) << " is kept.\n";
  }
  // A peak that prints as 0.0000 is rounding (holding forces leave speeds of 1e-12): it has no
  // time worth naming, and with both so the platform stayed at rest.
  const bool moved = fixed(summary.peak_speed, 4) != fixed(0.0, 4);
  const bool turned = fixed(summary.peak_angular_speed, 4) != fixed(0.0, 4);
  if (!moved && !turned) {
    out << "The platform stayed at rest: its speed stayed below 0.0001 mm/s and 0.0001 rad/s.\n";
    return;
  }
  out << "Peak speed: " << fixed(summary.peak_speed, 4) << " mm/s";
  if (moved) out << " at t = " << seconds(summary.peak_speed_time, dt);
  out << "; peak angular speed: " << fixed(summary.peak_angular_speed, 4) << " rad/s";
  if (turned) out << " at t = " << seconds(summary.peak_angular_speed_time, dt);
  out << ".\n";
}

nlohmann::json simulation_json(const ForwardDynamicsSummary& summary) {
  return nlohmann::json{
      {"samples", summary.steps + 1},
      {"final_pose", to_json(summary.final_state.pose())},
      {"left_workspace", summary.stop != DynamicsStop::completed},
      {"exit_time", summary.stop != DynamicsStop::completed ? nlohmann::json(summary.exit_time) : nlohmann::json()}};
}

ExitStatus run_fd(const FdOptions& options, Context& ctx) {
  throw_if_invalid(find_fd_option_error(options));
  if (options.mp4 && ctx.common.no_images) throw InputError("--mp4 needs the frames: it cannot go with --no-images");
  Simulation sim = set_up_simulation(options);
  const bool images = !ctx.common.no_images && (options.frames || options.mp4);
  // One frame per 1 / fps of simulated time, plus the last state.
  if (images && sim.options.duration * options.fps + 2.0 > kMaxFrames) {
    // The menu, which has no frame rate to ask, asks for the simulation time again.
    const std::string frames = " s makes more than " + std::to_string(kMaxFrames) + " frames";
    throw OptionInputError(OptionError{"time",
                                       "a simulation time of " + shortest(sim.options.duration) + frames + " at " +
                                           shortest(options.fps) + " per second of simulated time: a shorter time",
                                       ""},
                           "--fps " + shortest(options.fps) + " over " + shortest(sim.options.duration) + frames +
                               ": a lower --fps, or --no-images");
  }

  if (!initial_pose_inside(sim, options, ctx)) return ExitStatus::no_solution;

  AtomicFile file = ctx.output.open("fd_trajectory.csv");
  BufferedWriter csv(file);
  csv.put("t,x,y,z,rx,ry,rz,vx,vy,vz,wx,wy,wz,z1,z2,z3,z4,z5,z6\n");
  FrameSampler frames(options.fps);
  // An exception (a force not finite) discards `file`: nothing is written.
  const ForwardDynamicsSummary summary = run_simulation(sim, options, ctx, [&](const DynamicsSample& s) {
    put_row(csv, s);
    if (images) frames.offer(s);
  });
  csv.flush();
  file.commit();

  if (!ctx.common.json) report_simulation(sim, options, summary, ctx);
  bool mp4_ok = true;
  int n = 0;
  if (images) {
    const std::vector<DynamicsSample>& shown = frames.frames();
    n = static_cast<int>(shown.size());
    render::Renderer& r = renderer(ctx);
    render::SceneOptions scene;
    mp4_ok = write_frames(ctx, kFdFrames, n,
                          [&](int k) {
                            const DynamicsSample& s = shown[static_cast<std::size_t>(k)];
                            scene.title = "Forward dynamics: t = " + seconds(s.t, sim.options.dt);
                            if (k == n - 1 && summary.stop != DynamicsStop::completed)
                              scene.title +=
                                  " (left the workspace at t = " + seconds(summary.exit_time, sim.options.dt) + ")";
                            return r.draw_robot(ctx.robot, s.pose, inverse_kinematics(ctx.robot, s.pose),
                                                render::View::perspective, scene);
                          },
                          {.png = !options.no_png, .mp4 = options.mp4, .fps = options.fps});
    if (!ctx.common.json) {
      ctx.out << "Frames: " << n << " at " << shortest(options.fps) << " per second of simulated time";
      if (options.no_png)
        ctx.out << " (--no-png: " << kFdFrames.mp4 << " only).\n";
      else
        ctx.out << " in " << (ctx.output.dir() / kFdFrames.folder).string() << ".\n";
      if (options.mp4 && mp4_ok)
        ctx.out << kFdFrames.mp4 << ": " << n << " frames at " << shortest(options.fps) << " frames/s (real time).\n";
    }
  }
  if (ctx.common.json) {
    nlohmann::json j = simulation_json(summary);
    j["files"] = ctx.output.written();
    ctx.out << j.dump(2) << '\n';
  }
  return mp4_ok ? ExitStatus::ok : ExitStatus::write_failed;
}

}  // namespace hexaglide::app
