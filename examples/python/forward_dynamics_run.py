#!/usr/bin/env python3
"""Inverse then forward dynamics: the forces that lift the platform 100 mm in a second (by
inverse dynamics), played back by forward dynamics with and without 0.2 N more on slider 1.

    python3 examples/python/forward_dynamics_run.py [OUT.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import hexaglide

robot = hexaglide.Robot()
t = np.linspace(0.0, 1.0, 1001)
s = 0.5 - 0.5 * np.cos(np.pi * t)  # from rest to rest
poses = np.tile(hexaglide.reference_pose(), (len(t), 1))
poses[:, 2] += 100 * s
poses[:, 3] += 0.15 * s

inverse = hexaglide.inverse_dynamics(robot, t, poses)
table = np.column_stack([t, inverse.forces])
exact = hexaglide.forward_dynamics(robot, table, t_end=1.0, dt=0.001, initial=poses[0])
pushed = table.copy()
pushed[:, 1] += 0.2  # slider 1 pushed down harder
off = hexaglide.forward_dynamics(robot, pushed, t_end=1.0, dt=0.001, initial=poses[0])

fig, axes = plt.subplots(1, 3, figsize=(15, 4.5), constrained_layout=True)
for i in range(6):
    axes[0].plot(t, inverse.forces[:, i], label=f"f{i + 1}")
axes[0].set(title="Inverse dynamics: actuator forces", xlabel="t (s)", ylabel="N (positive pushes the slider down)")
axes[0].legend(ncol=3, fontsize=8)
axes[1].plot(t, poses[:, 2], "k--", lw=3, alpha=0.4, label="asked")
axes[1].plot(exact.t, exact.poses[:, 2], label="forward dynamics of those forces")
axes[1].plot(off.t, off.poses[:, 2], label="with 0.2 N more on slider 1")
axes[1].set(title="Height of the platform centre", xlabel="t (s)", ylabel="z (mm)")
axes[1].legend(fontsize=8)
axes[2].plot(t, poses[:, 3], "k--", lw=3, alpha=0.4, label="asked")
axes[2].plot(exact.t, exact.poses[:, 3], label="rx, played back")
axes[2].plot(off.t, off.poses[:, 3], label="rx, 0.2 N more on slider 1")
axes[2].plot(off.t, off.poses[:, 4], label="ry, 0.2 N more on slider 1")
axes[2].set(title="Orientation", xlabel="t (s)", ylabel="rad")
axes[2].legend(fontsize=8)
out = sys.argv[1] if len(sys.argv) > 1 else "forward_dynamics.png"
fig.savefig(out, dpi=100)
print(f"peak |force| per actuator (N): {np.round(inverse.sizing['max_abs_force'], 1)}")
print(f"played back: largest position error {np.abs(exact.poses[:, :3] - poses[:, :3]).max():.4f} mm; "
      f"with the push: {off.stop.name}, {np.abs(off.poses[:, :3] - poses[:len(off.t), :3]).max():.1f} mm off")
print(f"wrote {out}")
