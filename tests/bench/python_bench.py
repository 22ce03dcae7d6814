#!/usr/bin/env python3
"""Whole Python calls of the module, timed (median and best of RUNS): ik of 1,000,000 poses,
fk of 100,000 heights following a motion, one BallSimulation.step. Run by
scripts/bench_python.sh, which builds the module. Targets (issue: the core in Python):
ik <= 0.1 s, fk <= 0.25 s, step <= 2 us."""
import statistics
import sys
import time

import numpy as np

import hexaglide

runs = int(sys.argv[1]) if len(sys.argv) > 1 else 5
robot = hexaglide.Robot()

# A motion sampled at 1 kHz for 1000 s: the platform centre on a Lissajous figure about the
# reference pose, tilting as it goes (every pose inside the workspace).
t = np.arange(1_000_000) * 1e-3
poses = np.column_stack([150 * np.sin(0.7 * t), 120 * np.sin(1.1 * t + 0.4), 500 + 80 * np.sin(0.3 * t),
                         0.15 * np.sin(0.9 * t), 0.12 * np.sin(1.3 * t), 0.3 * np.sin(0.5 * t)])
heights = hexaglide.ik(robot, poses[:100_000])
sim = hexaglide.BallSimulation(robot, start=(20, 10))
zero = np.zeros(2)


def timed(call, repeat=1):
    seconds = []
    for _ in range(runs):
        start = time.perf_counter()
        for _ in range(repeat):
            call()
        seconds.append((time.perf_counter() - start) / repeat)
    return statistics.median(seconds), min(seconds)


def report(name, figures, unit, scale, target):
    median, best = figures
    print(f"{name:<46} median {median * scale:8.3f} {unit}  best {best * scale:8.3f} {unit}  (target {target})")


print(f"load average before: {open('/proc/loadavg').read().split()[:3]}; {runs} runs each")
report("ik of 1,000,000 poses", timed(lambda: hexaglide.ik(robot, poses)), "s", 1, "<= 0.1 s")
report("fk of 100,000 heights (each from the last)", timed(lambda: hexaglide.fk(robot, heights)), "s", 1,
       "<= 0.25 s")
report("BallSimulation.step (100,000 steps a run)", timed(lambda: sim.step(zero), 100_000), "us", 1e6, "<= 2 us")
