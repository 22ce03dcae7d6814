#pragma once
/// The files of `hexaglide ball` (docs/interface.md "Files"): ball.csv, ball.png and the frames.
#include <string>

#include "context.hpp"
#include "hexaglide/ball/simulation.hpp"
#include "output/frame_sequence.hpp"

namespace hexaglide::app {

/// ball.csv, one row per tick: t, contact point (xp, yp), ball centre in the world (xw, yw, zw),
/// estimate (xe, ye), platform pose, z1..z6, normal_force (N), friction_use.
void write_ball_csv(Context& ctx, const BallRun& run);

/// ball.png: the ball's path over the face seen from above with the target, and the error (or
/// the position, uncontrolled), the tilt and the slider speeds against time.
void write_ball_figure(Context& ctx, const BallRun& run, const BallScenario& scenario, const std::string& title);

/// ball_frames/frame_0001.png ... (and ball.mp4): the robot with the ball at `outputs.fps`
/// frames per second of simulated time, the first at t = 0, the last at the run's end.
/// Returns write_frames()'s: false when the mp4 was asked and could not be made.
bool write_ball_frames(Context& ctx, const BallRun& run, const BallScenario& scenario, const FrameOutputs& outputs);

/// How many frames write_ball_frames makes of a run of `seconds` at `fps`.
int ball_frame_count(double seconds, double fps);

}  // namespace hexaglide::app
