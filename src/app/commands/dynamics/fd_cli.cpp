// `hexaglide fd (--forces F6 | --forces-file FILE) [--time T] [--dt DT] [--initial-pose POSE]
// [--fps F] [--mp4]` (option 6).
#include "commands/dynamics/fd_cli.hpp"

#include "io/report_format.hpp"

namespace hexaglide::app {

void add_fd_flags(CLI::App* sub, FdFlags& f) {
  const FdOptions defaults;
  add_text_flag(sub, "--forces", f.forces, "Six force expressions in t (N)", "F6");
  excludes(
      add_text_option(sub, "--forces-file", f.forces_file, "CSV t,f1,...,f6 (s, N), linearly interpolated", "FILE"),
      f.forces.option);
  add_text_flag(sub, "--time", f.time,
                "Simulation time (s); default " + typed_number(kDefaultSimulationTime) + ", or the whole --forces-file",
                "T");
  add_text_flag(sub, "--dt", f.dt, "Time step (s); default " + typed_number(defaults.dt), "DT");
  add_text_flag(sub, "--initial-pose", f.initial_pose, "Where it starts at rest; default the reference pose", "POSE");
}

FdOptions fd_options(const FdFlags& f) {
  FdOptions o;
  // Kept as typed; find_fd_option_error parses them, naming the flag.
  o.forces = f.forces.text;
  o.forces_file = f.forces_file;
  if (f.time.given()) o.time = number_flag(f.time, kDefaultSimulationTime);
  o.dt = number_flag(f.dt, o.dt);
  o.initial_pose = pose_flag(f.initial_pose, o.initial_pose);
  return o;
}

Command setup_fd(const AddSubcommand& add_subcommand) {
  struct Flags {
    FdFlags fd;
    TextFlag fps;
    bool mp4 = false, no_png = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub =
      add_subcommand("fd",
                     "Option 6: forward dynamics from actuator forces: writes fd_trajectory.csv, and with --fps or "
                     "--mp4 the frames fd_frames/frame_0001.png ... (--fps per second of simulated time)");
  add_fd_flags(sub, f->fd);
  add_text_flag(sub, "--fps", f->fps,
                "Writes the frames fd_frames/, this many per second of simulated time (and of fd.mp4); "
                "with --mp4 alone " +
                    typed_number(FdOptions{}.fps),
                "F");
  add_mp4_switches(sub, f->mp4, f->no_png, "fd.mp4");
  return {sub, [f](Context& ctx) {
            FdOptions o = fd_options(f->fd);
            o.fps = number_flag(f->fps, o.fps);
            o.frames = f->fps.given();
            o.mp4 = f->mp4;
            o.no_png = f->no_png;
            return run_fd(o, ctx);
          }};
}

}  // namespace hexaglide::app
