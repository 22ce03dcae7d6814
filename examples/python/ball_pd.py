#!/usr/bin/env python3
"""A ball controller of one's own in the loop: a PD cascade written from the linear model B10
of docs/ball_model.md, fed by the camera (60 frames/s, two frames late, 0.5 mm of noise),
against the reference controller of `hexaglide ball` on the same start.

    python3 examples/python/ball_pd.py [OUT.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import hexaglide

robot = hexaglide.Robot()
ball = robot.parameters.ball
b = robot.parameters.gravity * 1000 / (1 + ball.inertia_ratio)  # B10: p'' = b theta - l theta''
w_ball, w_tilt = 1.5, 20.0  # rad/s: the ball's loop well inside the tilt's

sim = hexaglide.BallSimulation(robot, start=(80, -50))
seen, seen_at, velocity = None, None, np.zeros(2)
log = []
while sim.t < 8.0:
    if sim.measurement is not None:  # the camera's frame: estimate the velocity from the last two
        p, tick = sim.measurement
        if seen is not None:
            velocity = 0.7 * velocity + 0.3 * (p - seen) / ((tick - seen_at) * 0.001)
        seen, seen_at = p.copy(), tick
    if seen is None:
        a = np.zeros(2)
    else:
        # The frame is (latency) old: predict where the ball is now.
        p_now = seen + velocity * (sim.tick - seen_at) * 0.001
        wanted = np.clip(-(w_ball ** 2 * p_now + 2 * 0.9 * w_ball * velocity) / b, -0.12, 0.12)
        a = w_tilt ** 2 * (wanted - sim.tilt) - 2 * w_tilt * sim.tilt_rate
    log.append((sim.t, *sim.position, *sim.tilt))
    if not sim.step(a):
        break
log = np.array(log)
reference = hexaglide.simulate_ball(robot, duration=8.0, start=(80, -50))

fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), constrained_layout=True)
axes[0].plot(log[:, 1], log[:, 2], label="PD cascade (this script)")
axes[0].plot(reference["xp"], reference["yp"], label="reference controller (LQI)")
axes[0].plot(80, -50, "ko", label="start")
axes[0].set(title="The ball on the plate", xlabel="x (mm)", ylabel="y (mm)", aspect="equal")
axes[0].legend(fontsize=8)
axes[1].plot(log[:, 0], np.hypot(log[:, 1], log[:, 2]), label="PD cascade")
axes[1].plot(reference["t"], np.hypot(reference["xp"], reference["yp"]), label="reference controller")
axes[1].set(title="Distance from the centre", xlabel="t (s)", ylabel="mm", yscale="log", ylim=(0.05, 200))
axes[1].legend(fontsize=8)
axes[2].plot(log[:, 0], log[:, 3], label="theta_x (= ry)")
axes[2].plot(log[:, 0], log[:, 4], label="theta_y (= -rx)")
axes[2].set(title="The plate's tilt (PD cascade)", xlabel="t (s)", ylabel="rad")
axes[2].legend(fontsize=8)
out = sys.argv[1] if len(sys.argv) > 1 else "ball_pd.png"
fig.savefig(out, dpi=100)
print(f"{sim.event} at t = {sim.t:.3f} s; last second within "
      f"{np.hypot(log[-1000:, 1], log[-1000:, 2]).max():.2f} mm of the centre (reference controller: "
      f"{np.hypot(reference['xp'][-1000:], reference['yp'][-1000:]).max():.2f} mm)")
print(f"wrote {out}")
