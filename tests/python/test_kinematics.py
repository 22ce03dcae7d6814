"""ik and fk against the program's batch commands, and round trips."""
import numpy as np
import pytest

import hexaglide
from conftest import random_reachable_poses, read_csv, write_csv


def test_ik_of_10000_poses_is_the_batch_commands_bit_for_bit(robot, run_program, tmp_path):
    q = random_reachable_poses(robot, 10000)
    t = np.arange(len(q)) * 0.001
    trajectory = tmp_path / "poses.csv"
    write_csv(trajectory, ["t", "x", "y", "z", "rx", "ry", "rz"], np.column_stack([t, q]))
    report, out = run_program("ik", "--trajectory", str(trajectory))
    assert report["samples"] == 10000
    header, rows = read_csv(out / "ik_actuators.csv")
    assert header == ["t", "z1", "z2", "z3", "z4", "z5", "z6"]
    z = hexaglide.ik(robot, q)
    assert z.shape == (10000, 6) and z.dtype == np.float64
    np.testing.assert_array_equal(rows[:, 1:], z)
    np.testing.assert_array_equal(rows[:, 0], t)


def test_ik_of_one_pose_and_of_rows_agree(robot):
    q = random_reachable_poses(robot, 50, seed=7)
    z = hexaglide.ik(robot, q)
    for k in range(len(q)):
        np.testing.assert_array_equal(hexaglide.ik(robot, q[k]), z[k])
    # Lists, tuples and integers are arrays too.
    np.testing.assert_array_equal(hexaglide.ik(robot, [0, 0, 400, 0, 0, 0]), hexaglide.ik(robot, (0.0, 0, 400.0, 0, 0, 0)))


def test_the_mask_tells_the_workspace(robot):
    q = np.array([[0, 0, 400, 0, 0, 0], [0, 0, 2000, 0, 0, 0], [900, 0, 400, 0, 0, 0]], dtype=float)
    z, inside = hexaglide.ik(robot, q, check=False)
    np.testing.assert_array_equal(inside, [True, False, False])
    for k in range(3):
        assert bool(hexaglide.check_pose(robot, q[k])) == inside[k]
    z1, ok = hexaglide.ik(robot, q[0], check=False)
    assert ok is True and z1.shape == (6,)


def test_ik_then_fk_gives_the_poses_back(robot):
    q = random_reachable_poses(robot, 2000, seed=3)
    z = hexaglide.ik(robot, q)
    # Each pose solved on its own from a start 1 mm and 0.01 rad off it.
    off = np.array([1, 1, 1, 0.01, 0.01, 0.01])
    starts = [k for k in range(len(q)) if hexaglide.check_pose(robot, q[k] + off)][:200]
    assert len(starts) == 200
    for k in starts:
        r = hexaglide.fk(robot, z[k], initial=q[k] + off)
        assert r.converged
        np.testing.assert_allclose(r.poses, q[k], atol=1e-6)
    # The whole batch, each row from the last: random rows are far apart, so some solves fail,
    # but each that converges has its row's heights, to the tolerance.
    batch = hexaglide.fk(robot, z)
    assert batch.converged.mean() > 0.5
    reached = hexaglide.ik(robot, batch.poses[batch.converged], check=False)[0]
    assert np.linalg.norm(reached - z[batch.converged], axis=1).max() <= 1e-9


def test_fk_follows_a_sampled_motion_as_the_batch_command(robot, run_program, tmp_path):
    _, out = run_program("ik", "--trajectory", hexaglide_asset("circle.csv"))
    header, rows = read_csv(out / "ik_actuators.csv")
    r = hexaglide.fk(robot, rows[:, 1:])
    assert r.converged.all() and r.reachable.all() and r.status.dtype == np.int8
    actuators = out.parent / "actuators.csv"
    write_csv(actuators, header, rows)
    _, out2 = run_program("fk", "--actuators-file", str(actuators))
    header2, poses = read_csv(out2 / "fk_poses.csv")
    assert header2[:7] == ["t", "x", "y", "z", "rx", "ry", "rz"]
    np.testing.assert_array_equal(poses[:, 1:7], r.poses)
    np.testing.assert_array_equal(poses[:, 7], r.iterations)
    np.testing.assert_array_equal(poses[:, 8], r.errors)


def test_fk_statuses_are_an_enum(robot):
    far = np.array([[100, 100, 100, 900, 900, 900]], dtype=float)  # no pose has these heights
    r = hexaglide.fk(robot, far)
    assert not r.converged[0]
    status = hexaglide.FkStatus(int(r.status[0]))
    assert status != hexaglide.FkStatus.converged and status.description


def test_jacobian_is_the_derivative_of_ik(robot):
    q = np.array([120.0, -40.0, 500.0, 0.1, -0.2, 0.3])
    j = hexaglide.jacobian(robot, q)
    # dz/dq = -Jac blockdiag(I, E(q)) (docs/model.md), by central differences.
    rx, ry = q[3], q[4]
    E = np.column_stack([[1, 0, 0], [0, np.cos(rx), np.sin(rx)],
                         [np.sin(ry), -np.sin(rx) * np.cos(ry), np.cos(rx) * np.cos(ry)]])
    analytic = -j.jac @ np.block([[np.eye(3), np.zeros((3, 3))], [np.zeros((3, 3)), E]])
    h = 1e-5
    numeric = np.column_stack([(hexaglide.ik(robot, q + h * e) - hexaglide.ik(robot, q - h * e)) / (2 * h)
                               for e in np.eye(6)])
    np.testing.assert_allclose(numeric, analytic, rtol=1e-6, atol=1e-6)


def test_fk_all_finds_newtons_pose_among_the_thesis_modes(robot):
    modes = hexaglide.fk_all(robot, hexaglide.thesis_heights())
    assert modes.complete and len(modes.solutions) == 3
    newton = hexaglide.fk(robot, hexaglide.thesis_heights()).poses
    assert min(np.abs(m.pose - newton).max() for m in modes.solutions) < 1e-6
    for m in modes.solutions:
        np.testing.assert_allclose(hexaglide.ik(robot, m.pose, check=False)[0], hexaglide.thesis_heights(), atol=1e-8)


def hexaglide_asset(name):
    import os
    return os.path.join(os.environ["HEXAGLIDE_ASSETS"], "trajectories", name)
