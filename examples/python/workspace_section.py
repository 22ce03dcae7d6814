#!/usr/bin/env python3
"""The workspace of the thesis' robot at two orientations, cut at y = 0 and seen from above,
coloured by the condition number of Phi_q (how close each position is to a direct singularity).

    python3 examples/python/workspace_section.py [OUT.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import hexaglide

robot = hexaglide.Robot()
orientations = {"level": (0.0, 0.0, 0.0), "tilted 0.3 rad about x": (0.3, 0.0, 0.0)}
fig, axes = plt.subplots(2, 2, figsize=(10, 10.5), constrained_layout=True)
for column, (name, rpy) in enumerate(orientations.items()):
    w = hexaglide.workspace(robot, rpy, step=10)
    p, c = w.points, w.condition
    side = p[np.abs(p[:, 1]) < 1e-9]  # the section y = 0
    ax = axes[0, column]
    dots = ax.scatter(side[:, 0], side[:, 2], c=c[np.abs(p[:, 1]) < 1e-9], s=4, cmap="viridis", vmin=2, vmax=10)
    ax.set(title=f"{name}: section y = 0", xlabel="x (mm)", ylabel="z of the platform centre (mm)", aspect="equal")
    top = p[np.abs(p[:, 2] - 600) < 1e-9]  # the layer z = 600 mm
    ax = axes[1, column]
    ax.scatter(top[:, 0], top[:, 1], c=c[np.abs(p[:, 2] - 600) < 1e-9], s=4, cmap="viridis", vmin=2, vmax=10)
    ax.plot(*np.vstack([robot.base_vertices[:, :2], robot.base_vertices[:1, :2]]).T, "k-", lw=1, label="base hexagon")
    ax.scatter(robot.rail_feet[:, 0], robot.rail_feet[:, 1], marker="s", c="tab:red", s=25, label="rails")
    ax.set(title=f"{name}: layer z = 600 mm\n(whole workspace {w.volume / 1e9:.3f} m$^3$)", xlabel="x (mm)",
           ylabel="y (mm)", aspect="equal")
    ax.legend(loc="lower right", fontsize=8)
fig.colorbar(dots, ax=axes, label=r"condition number of the scaled $\Phi_q$ (infinite at a direct singularity)",
             orientation="horizontal", shrink=0.6, extend="max")
out = sys.argv[1] if len(sys.argv) > 1 else "workspace_section.png"
fig.savefig(out, dpi=100)
print(f"wrote {out}")
