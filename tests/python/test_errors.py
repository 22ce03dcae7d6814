"""Every exception path: the right exception, with the program's own message."""
import json
import math
import subprocess

import numpy as np
import pytest

import hexaglide


def test_an_unreachable_pose_names_its_row_legs_and_reason(robot):
    q = np.array([[0, 0, 400, 0, 0, 0], [0, 0, 450, 0, 0, 0], [0, 0, 2000, 0, 0, 0]], dtype=float)
    with pytest.raises(hexaglide.Unreachable) as e:
        hexaglide.ik(robot, q)
    assert isinstance(e.value, ValueError)
    assert e.value.row == 2 and e.value.legs == [1, 2, 3, 4, 5, 6]
    assert e.value.reason == "legs 1, 2, 3, 4, 5, 6: slider above its rail"
    assert str(e.value) == ("poses[2]: pose [0.0000, 0.0000, 2000.0000, 0.0000, 0.0000, 0.0000] unreachable: "
                            "legs 1, 2, 3, 4, 5, 6: slider above its rail")
    np.testing.assert_array_equal(e.value.pose, q[2])


def test_a_pose_outside_the_base_is_named_by_its_point(robot):
    with pytest.raises(hexaglide.Unreachable) as e:
        hexaglide.ik(robot, [800, 0, 400, 0, 0, 0])
    assert e.value.row is None and str(e.value).startswith("poses: pose [800.0000")
    check = hexaglide.check_pose(robot, [800, 0, 400, 0, 0, 0])
    assert not check and check.reason == e.value.reason and check.fault != hexaglide.PoseFault.none


def test_where_the_jacobian_is_undefined(robot):
    # A bar that cannot reach its rail.
    with pytest.raises(hexaglide.Unreachable, match=r"^pose: pose \[1500.0000, .* no real intersection"):
        hexaglide.jacobian(robot, [1500, 0, 400, 0, 0, 0])


def jacobian_command(program, pose):
    """`hexaglide jacobian --pose POSE`: (its status, its standard error)."""
    done = subprocess.run([program, "jacobian", "--no-images", "--pose", ",".join(repr(float(v)) for v in pose)],
                          capture_output=True, text=True)
    return done.returncode, done.stderr


def test_jacobian_refuses_the_poses_the_jacobian_command_refuses(robot, program):
    # Issue 30: every bar reaches its rail, every slider is above its rail's top: Jac exists as
    # a matrix, and the command still refuses the pose (status 1).
    q = [0, 0, 2000, 0, 0, 0]
    with pytest.raises(hexaglide.Unreachable) as e:
        hexaglide.jacobian(robot, q)
    assert e.value.reason == "legs 1, 2, 3, 4, 5, 6: slider above its rail"
    assert str(e.value) == ("pose: pose [0.0000, 0.0000, 2000.0000, 0.0000, 0.0000, 0.0000] unreachable: "
                            "legs 1, 2, 3, 4, 5, 6: slider above its rail")
    assert e.value.row is None and e.value.legs == [1, 2, 3, 4, 5, 6]
    np.testing.assert_array_equal(e.value.pose, q)
    assert jacobian_command(program, q) == (1, "Pose unreachable: " + e.value.reason + "\n")
    # The other ways out of the workspace, each with the command's reason; and a steep tilt that
    # both accept.
    for q, fault in (([1500, 0, 400, 0, 0, 0], hexaglide.PoseFault.leg), ([800, 0, 400, 0, 0, 0], hexaglide.PoseFault.leg),
                     ([0, 0, 200, 0, 1.0, 0], hexaglide.PoseFault.below_floor),
                     ([0, 0, 1200, 0, 0, 0], hexaglide.PoseFault.leg), ([0, 0, 400, 0.9, 0, 0], None)):
        status, message = jacobian_command(program, q)
        if fault is None:
            assert (status, message) == (0, "")
            assert hexaglide.jacobian(robot, q).jac.shape == (6, 6)
            continue
        assert status == 1, message
        with pytest.raises(hexaglide.Unreachable) as e:
            hexaglide.jacobian(robot, q)
        assert message == "Pose unreachable: " + e.value.reason + "\n"
        check = hexaglide.check_pose(robot, q)
        assert check.fault == fault and check.reason == e.value.reason
    # A reachable pose still gives the thesis' Fig. 5.2.
    j = hexaglide.jacobian(robot, [200, 100, 400, math.pi / 6, 0, 0])
    assert jacobian_command(program, [200, 100, 400, math.pi / 6, 0, 0])[0] == 0
    np.testing.assert_array_equal(np.round(j.jac[0], 4), [-0.1107, 0.9838, -1.0000, 90.5164, 248.3758, 234.3241])


def test_jacobian_accepts_exactly_the_poses_in_the_workspace(robot):
    rng = np.random.default_rng(30)
    q = np.column_stack([rng.uniform(-500, 500, 400), rng.uniform(-500, 500, 400), rng.uniform(0, 1600, 400),
                         rng.uniform(-0.6, 0.6, 400), rng.uniform(-0.6, 0.6, 400), rng.uniform(-0.6, 0.6, 400)])
    refused = 0
    for pose in q:
        check = hexaglide.check_pose(robot, pose)
        if check:
            assert hexaglide.jacobian(robot, pose).jac.shape == (6, 6)
            continue
        refused += 1
        with pytest.raises(hexaglide.Unreachable) as e:
            hexaglide.jacobian(robot, pose)
        assert e.value.reason == check.reason
    assert 0 < refused < len(q)


@pytest.mark.parametrize("bad, message", [
    ({"bar_lenth": 1}, "robot dict: unknown key 'bar_lenth' (known keys: actuators, ball, bar_length,"),
    ({"bar_length": "long"}, "robot dict: bar_length: expected a number, got string"),
    ({"bar_length": True}, "robot dict: bar_length: expected a number, got boolean"),
    ({"bar_length": math.nan}, "robot dict: bar_length: "),
    ({"bar_length": -5}, "robot dict: bar_length: "),
    ({"platform": 3}, "robot dict: platform: expected an object, got number"),
    ({"platform": {"mas": 1}}, "robot dict: unknown key 'platform.mas'"),
    ({"payload": {"position": [1, 2]}}, "robot dict: payload.position: expected an array of three numbers"),
])
def test_a_bad_robot_dict_names_its_key(bad, message):
    with pytest.raises(ValueError) as e:
        hexaglide.Robot.from_dict(bad)
    assert str(e.value).startswith(message)


def test_a_robot_dict_takes_the_robot_files_keys_and_numpy_numbers(tmp_path):
    d = {"bar_length": np.float64(1100), "platform": {"mass": np.int64(4)}, "drives": {"screw_lead": None}}
    r = hexaglide.Robot.from_dict(d)
    assert r.bar_length == 1100 and r.parameters.platform.mass == 4
    path = tmp_path / "robot.json"
    path.write_text(json.dumps({"bar_length": 1100, "platform": {"mass": 4}}))
    f = hexaglide.Robot.from_file(str(path))
    np.testing.assert_array_equal(hexaglide.ik(f, [0, 0, 400, 0, 0, 0]), hexaglide.ik(r, [0, 0, 400, 0, 0, 0]))
    with pytest.raises(TypeError, match="keys must be strings"):
        hexaglide.Robot.from_dict({1: 2})
    with pytest.raises(TypeError, match="bar_length: cannot use a value of type set"):
        hexaglide.Robot.from_dict({"bar_length": {1}})


def test_a_bad_robot_file(tmp_path):
    with pytest.raises(ValueError, match="cannot read robot file '.*nowhere.json': No such file"):
        hexaglide.Robot.from_file(str(tmp_path / "nowhere.json"))
    bad = tmp_path / "bad.json"
    bad.write_text('{"bar_length": }')
    with pytest.raises(ValueError, match=r"bad.json: not valid JSON: parse error at line 1, column 16"):
        hexaglide.Robot.from_file(str(bad))


@pytest.mark.parametrize("value, kind, message", [
    (np.zeros((3, 5)), ValueError, r"poses: expected an array of shape \(N, 6\) or \(6,\), got shape \(3, 5\)"),
    (np.zeros(5), ValueError, r"got shape \(5,\)"),
    (np.zeros((2, 3, 6)), ValueError, r"got shape \(2, 3, 6\)"),
    (np.zeros((0, 6)), ValueError, r"poses: no rows"),
    (np.zeros(6, dtype=complex), TypeError, "poses: expected real numbers, got an array of dtype complex128"),
    (np.zeros(6, dtype=bool), TypeError, "dtype bool"),
    (["a", "b", "c", "d", "e", "f"], TypeError, "dtype <U1"),
    ([0, 0, math.nan, 0, 0, 0], ValueError, r"poses\[2\] is nan: every coordinate must be a finite number"),
    ([[0, 0, 400, 0, 0, 0], [0, 0, 400, math.inf, 0, 0]], ValueError, r"poses\[1, 3\] is inf"),
])
def test_wrong_arrays(robot, value, kind, message):
    with pytest.raises(kind, match=message):
        hexaglide.ik(robot, value)


def test_fk_arguments(robot):
    z = hexaglide.thesis_heights()
    with pytest.raises(ValueError, match=r"heights\[4\] is nan"):
        hexaglide.fk(robot, [1, 2, 3, 4, math.nan, 6])
    with pytest.raises(ValueError, match="method: 'gauss' is not a method"):
        hexaglide.fk(robot, z, method="gauss")
    with pytest.raises(ValueError, match="tolerance: -1 mm is not a finite number >= 0"):
        hexaglide.fk(robot, z, tolerance=-1)
    with pytest.raises(ValueError, match="max_iterations: 1000000000 is not from 0 to 100000"):
        hexaglide.fk(robot, z, max_iterations=10**9)
    with pytest.raises(hexaglide.Unreachable, match=r"^initial: pose \[2000.0000, .* no real intersection"):
        hexaglide.fk(robot, z, initial=[2000, 0, 400, 0, 0, 0])


def test_dynamics_arguments(robot):
    t = np.linspace(0, 1, 11)
    q = np.tile(hexaglide.reference_pose(), (11, 1))
    with pytest.raises(ValueError, match=r"t\[3\] = 0.2 s is not after t\[2\] = 0.2 s"):
        hexaglide.inverse_dynamics(robot, np.r_[t[:3], t[2:10]], q)
    with pytest.raises(ValueError, match="poses: 10 rows for 11 times"):
        hexaglide.inverse_dynamics(robot, t, q[:10])
    bad = q.copy()
    bad[4, 2] = 3000
    with pytest.raises(hexaglide.Unreachable) as e:
        hexaglide.inverse_dynamics(robot, t, bad)
    assert e.value.row == 4
    with pytest.raises(ValueError, match="the table covers t = 0 to 0.5 s, not the simulation's 0 to 1 s"):
        hexaglide.forward_dynamics(robot, np.column_stack([t[:6], np.zeros((6, 6))]), t_end=1.0)

    with pytest.raises(ValueError, match="t_end 2000 s at dt 0.001 s is 2000000 steps, more than the 1000000"):
        hexaglide.forward_dynamics(robot, np.zeros(6), t_end=2000)
    with pytest.raises(ValueError, match="more than the 20000000 returned as arrays"):
        hexaglide.workspace(robot, (0, 0, 0), step=2)
    assert hexaglide.workspace(robot, (0, 0, 0), step=2, keep_points=False).points.shape == (0, 3)

    def broken(t):
        raise RuntimeError("my forces broke")

    with pytest.raises(RuntimeError, match="my forces broke"):
        hexaglide.forward_dynamics(robot, broken, t_end=0.1)
    with pytest.raises(ValueError, match=r"forces\(t\): expected an array of shape"):
        hexaglide.forward_dynamics(robot, lambda t: [1, 2, 3], t_end=0.1)


def test_ball_arguments(robot):
    with pytest.raises(ValueError, match=r"start: \[900.0000, 0.0000\] mm is not on the plate's face"):
        hexaglide.BallSimulation(robot, start=(900, 0))
    with pytest.raises(ValueError, match="camera_fps: 0 is not a positive number"):
        hexaglide.BallSimulation(robot, camera_fps=0)
    with pytest.raises(ValueError, match="path: 'square' is not a path"):
        hexaglide.simulate_ball(robot, duration=1, path="square")
    # Rails 1000 mm long: the sliders are at 1157.6 mm of 1300 when level, a tilt of 1 rad is too much.
    short = hexaglide.Robot.from_dict({"rail_length": 1000})
    with pytest.raises(ValueError, match="The controller cannot tilt the platform by up to 1 rad .* unreachable"):
        hexaglide.simulate_ball(short, duration=1, max_tilt=1.0)
