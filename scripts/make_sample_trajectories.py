#!/usr/bin/env python3
"""Writes the sample pose trajectories of assets/trajectories/ (circle, tilt, combined, quick_circle).

Each starts and ends at rest at the reference pose (0, 0, 400, 0, 0, 0): every coordinate is
a function of s = t / T whose rate and acceleration vanish at s = 0 and s = 1, so that `id`
gives the holding forces (-m g / 6) at both ends and `fd --forces-file` (which starts at rest at the reference pose) can
replay the forces `id` computes. Run from the repository: python3 scripts/make_sample_trajectories.py
"""
import math
import os

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets", "trajectories")


def phase(s):
    """0 to 2 pi with zero rate and zero acceleration at both ends."""
    return 2 * math.pi * s - math.sin(2 * math.pi * s)


def window(s):
    """sin^2(pi s): 0 with a zero rate at both ends, 1 in the middle (times a term that is 0 at
    the ends, its acceleration vanishes there too)."""
    return math.sin(math.pi * s) ** 2


def write(name, comment, duration, step, pose):
    n = round(duration / step)
    with open(os.path.join(OUT, name), "w") as f:
        for line in comment:
            f.write("# " + line + "\n")
        f.write("t,x,y,z,rx,ry,rz\n")
        for k in range(n + 1):
            t = k * duration / n
            q = pose(t / duration)
            f.write(("%.10g" % t) + "," + ",".join("%.9f" % (v + 0.0) for v in q) + "\n")


def circle(s):
    # Around a 100 mm circle through the reference position, centred at (0, 100, 400).
    a = phase(s)
    return (100 * math.sin(a), 100 - 100 * math.cos(a), 400, 0, 0, 0)


def tilt(s):
    # Four oscillations about x, amplitude 0.2 rad at the middle.
    return (0, 0, 400, 0.2 * math.sin(2 * math.pi * 4 * s) * window(s), 0, 0)


def combined(s):
    a = phase(s)
    w = window(s)
    # w^2 rises and falls with a zero rate and a zero acceleration at both ends.
    return (80 * math.sin(a), 80 - 80 * math.cos(a), 400 + 60 * w * w,
            0.1 * math.sin(2 * math.pi * 3 * s) * w, 0.08 * math.sin(2 * math.pi * 2 * s) * w, 0.2 * w * w)


write("circle.csv", ["Sample pose trajectory: the platform centre goes once round a 100 mm circle through the",
                     "reference position (centred at x, y = 0, 100 mm) in 8 s, level, at rest at both ends.",
                     "Columns: t (s), x y z (mm), rx ry rz (rad). Made by scripts/make_sample_trajectories.py."],
      8.0, 0.02, circle)
write("tilt.csv", ["Sample pose trajectory: the platform tilts about x four times (0.2 rad at the most) in 6 s",
                   "at the reference position, at rest at both ends.",
                   "Columns: t (s), x y z (mm), rx ry rz (rad). Made by scripts/make_sample_trajectories.py."],
      6.0, 0.01, tilt)
write("combined.csv", ["Sample pose trajectory: an 80 mm circle, a 60 mm rise and fall, tilts about x and y and a",
                       "0.2 rad turn about z at once in 10 s, at rest at both ends at the reference pose.",
                       "Columns: t (s), x y z (mm), rx ry rz (rad). Made by scripts/make_sample_trajectories.py."],
      10.0, 0.01, combined)
write("quick_circle.csv", ["Sample pose trajectory: the 100 mm circle of circle.csv in 1 s instead of 8: too fast for",
                           "the sliders of assets/robots/lab.json (`check` says where; `check --retime` slows it down).",
                           "Columns: t (s), x y z (mm), rx ry rz (rad). Made by scripts/make_sample_trajectories.py."],
      1.0, 0.005, circle)
