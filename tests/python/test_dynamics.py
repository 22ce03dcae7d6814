"""Inverse then forward dynamics, and the sizing figures against `hexaglide id`."""
import os

import numpy as np

import hexaglide
from conftest import read_csv


def smooth_motion(n=1001, duration=1.0):
    """A motion from rest to rest about the reference pose: (t, poses)."""
    t = np.linspace(0.0, duration, n)
    s = 0.5 - 0.5 * np.cos(np.pi * t / duration)  # 0 to 1, at rest at both ends
    q = np.tile(hexaglide.reference_pose(), (n, 1))
    q[:, 0] += 60 * s
    q[:, 2] += 80 * s ** 2
    q[:, 4] += 0.1 * s
    return t, q


def test_inverse_then_forward_dynamics_gives_the_motion_back(robot):
    t, q = smooth_motion()
    inverse = hexaglide.inverse_dynamics(robot, t, q)
    assert inverse.forces.shape == (len(t), 6)
    run = hexaglide.forward_dynamics(robot, np.column_stack([t, inverse.forces]), t_end=t[-1], dt=t[1] - t[0],
                                     initial=q[0])
    assert run.stop == hexaglide.DynamicsStop.completed and run.reason == ""
    np.testing.assert_allclose(run.t, t, rtol=0, atol=1e-15)  # step k ends at k / 1000 s exactly
    # The forces come from second-order differences of the samples: the motion comes back to a
    # small fraction of its 100 mm.
    assert np.abs(run.poses[:, :3] - q[:, :3]).max() < 0.05
    assert np.abs(run.poses[:, 3:] - q[:, 3:]).max() < 1e-4
    np.testing.assert_allclose(run.heights, hexaglide.ik(robot, run.poses), atol=1e-9)


def test_constant_forces_and_a_callable_give_the_same_run(robot):
    # The forces that hold the platform at the reference pose, from inverse dynamics at rest.
    t = np.array([0.0, 0.5, 1.0])
    hold = hexaglide.inverse_dynamics(robot, t, np.tile(hexaglide.reference_pose(), (3, 1))).forces[0]
    tau = hold + np.array([5.0, -5.0, 0, 0, 0, 0])
    a = hexaglide.forward_dynamics(robot, tau, t_end=0.2)
    b = hexaglide.forward_dynamics(robot, lambda t: tau, t_end=0.2)
    np.testing.assert_array_equal(a.poses, b.poses)
    held = hexaglide.forward_dynamics(robot, hold, t_end=0.2)
    np.testing.assert_allclose(held.poses, np.tile(hexaglide.reference_pose(), (len(held.t), 1)), atol=1e-6)


def test_a_platform_that_falls_leaves_the_workspace(robot):
    run = hexaglide.forward_dynamics(robot, np.zeros(6), t_end=2.0)
    assert run.stop == hexaglide.DynamicsStop.left_workspace and run.reason
    assert 0 < run.exit_time < 2.0 and run.t[-1] < run.exit_time
    # Free fall at first: z = 400 - g t^2 / 2 (mm) while the bars barely turn.
    k = np.searchsorted(run.t, 0.05)
    assert abs(run.poses[k, 2] - (400 - 0.5 * 9810 * run.t[k] ** 2)) < 5


def test_sizing_is_the_id_commands(robot, run_program):
    path = os.path.join(os.environ["HEXAGLIDE_ASSETS"], "trajectories", "circle.csv")
    report, out = run_program("id", "--trajectory", path, "--no-images")
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    rows = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    inverse = hexaglide.inverse_dynamics(robot, rows[:, 0], rows[:, 1:7])
    for key in ("max_abs_force", "rms_force", "max_abs_slider_speed", "max_abs_power"):
        np.testing.assert_array_equal(inverse.sizing[key], report[key], err_msg=key)
    _, forces = read_csv(out / "id_forces.csv")
    np.testing.assert_array_equal(forces[:, 1:], inverse.forces)
