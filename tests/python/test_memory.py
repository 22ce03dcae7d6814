"""Repeated calls leak neither references nor memory (100,000 calls)."""
import gc
import sys

import numpy as np
import pytest

import hexaglide


def resident_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4


def grows(call, times):
    """RSS growth (KiB) and object-count growth over `times` calls, after a warm-up."""
    for _ in range(1000):
        call()
    gc.collect()
    rss, objects = resident_kib(), len(gc.get_objects())
    for _ in range(times):
        call()
    gc.collect()
    return resident_kib() - rss, len(gc.get_objects()) - objects


def test_repeated_calls_keep_reference_counts_and_memory_flat(robot):
    pose = np.array([100.0, 50.0, 450.0, 0.1, 0.0, 0.2])
    heights = hexaglide.ik(robot, pose)
    sim = hexaglide.BallSimulation(robot, start=(0, 0))
    gc.collect()  # earlier tests' tracebacks may still hold the robot
    robot_refs, pose_refs = sys.getrefcount(robot), sys.getrefcount(pose)

    def calls():
        hexaglide.ik(robot, pose)
        hexaglide.ik(robot, pose, check=False)
        hexaglide.jacobian(robot, pose).jac
        hexaglide.check_pose(robot, pose).reason
        hexaglide.fk(robot, heights, initial=pose).poses
        sim.step((0.0, 0.0))

    rss, objects = grows(calls, 100_000)
    assert sys.getrefcount(robot) == robot_refs and sys.getrefcount(pose) == pose_refs
    assert objects <= 10 and rss < 2048, (objects, rss)


def test_exceptions_do_not_leak(robot):
    far = [0.0, 0.0, 2000.0, 0.0, 0.0, 0.0]

    def fail():
        with pytest.raises(hexaglide.Unreachable):
            hexaglide.ik(robot, far)
        with pytest.raises(ValueError):
            hexaglide.ik(robot, [0, 0, np.nan, 0, 0, 0])

    rss, objects = grows(fail, 20_000)
    assert objects <= 10 and rss < 2048, (objects, rss)
