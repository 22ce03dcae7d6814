"""The ball: a controller of one's own in the loop, and simulate_ball against `hexaglide ball`."""
import numpy as np

import hexaglide
from conftest import read_csv


def pd_controller(robot):
    """A cascade a student would write from docs/ball_model.md's B10 (p'' = b theta - l theta''):
    a PD on the ball asks for a tilt, a PD on the tilt asks for its acceleration."""
    ball = robot.parameters.ball
    b = robot.parameters.gravity * 1000 / (1 + ball.inertia_ratio)  # mm/s^2 per rad
    w_ball, w_tilt = 2.0, 25.0  # rad/s: the ball's loop well inside the tilt's

    def control(p, v, tilt, rate):
        wanted = -(w_ball ** 2 * p + 2 * 0.9 * w_ball * v) / b
        return w_tilt ** 2 * (np.clip(wanted, -0.1, 0.1) - tilt) - 2 * w_tilt * rate

    return control


def test_a_user_written_controller_balances_the_ball(robot):
    sim = hexaglide.BallSimulation(robot, start=(60, -40))
    control = pd_controller(robot)
    distance = []
    while sim.t < 6.0:
        assert sim.step(control(sim.position, sim.velocity, sim.tilt, sim.tilt_rate)), sim.event
        distance.append(np.hypot(*sim.position))
    assert sim.event == "rolling" and sim.tick == 6000
    assert distance[0] > 70 and max(distance[-1000:]) < 1.0  # held within 1 mm of the centre
    assert np.abs(sim.tilt).max() < 0.1
    assert hexaglide.check_pose(robot, sim.pose) and sim.normal_force > 0


def test_without_a_controller_the_ball_rolls_off(robot):
    sim = hexaglide.BallSimulation(robot, start=(0, 0))
    while sim.step((0.5, 0.0)):
        pass
    assert sim.event == "left the plate" and sim.position[0] > 100
    try:
        sim.step((0.0, 0.0))
        raise AssertionError("a step after the end must raise")
    except ValueError as e:
        assert str(e).startswith("the run has ended: left the plate at t = ")


def test_a_tilt_the_robot_cannot_follow_ends_the_run(robot):
    # Held 20 mm below the top of the workspace: a tilt of 0.13 rad lifts two sliders off their rails.
    sim = hexaglide.BallSimulation(robot, centre=(0, 0, 1020, 0, 0, 0))
    steps = 0
    while sim.step((5.0, 0.0)):
        steps += 1
    assert sim.event == "platform left the workspace (legs 4, 5: slider above its rail)", sim.event
    assert 200 < steps < 250 and 0.12 < sim.tilt[0] < 0.14
    assert not hexaglide.check_pose(robot, sim.pose, reject_singular=True)


def test_the_camera_delivers_late_frames(robot):
    sim = hexaglide.BallSimulation(robot, start=(10, 0), camera_fps=50, latency=1, noise=0.0)
    seen = []
    for _ in range(200):
        if sim.measurement is not None:
            seen.append((sim.tick, sim.measurement[1], sim.measurement[0].copy()))
        sim.step((0.0, 0.0))
    assert [s[1] for s in seen[:3]] == [0, 20, 40]  # a frame every 20 ticks
    assert all(tick - exposed == 20 for tick, exposed, _ in seen)  # one frame (20 ms) late
    np.testing.assert_array_equal(seen[0][2], [10, 0])


def test_simulate_ball_gives_the_columns_of_ball_csv(robot, run_program):
    _, out = run_program("ball", "--no-images", "--time", "3", "--start", "50,20", "--kick", "100,0",
                         "--kick-time", "1.5")
    header, rows = read_csv(out / "ball.csv")
    run = hexaglide.simulate_ball(robot, duration=3, start=(50, 20), kick=(100, 0), kick_time=1.5)
    assert run["stopped"] is None and run["figures"]["peak_tilt"] > 0
    for c, name in enumerate(header):
        np.testing.assert_array_equal(run[name], rows[:, c], err_msg=name)
