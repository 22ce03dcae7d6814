"""calibrate and accuracy from Python (docs/python.md "The machine as built"): a perturbed
robot's geometry found back from simulated whole-pose measurements, and the pose error of
tolerances, against properties the test states itself."""
import numpy as np
import pytest

import hexaglide
from conftest import random_reachable_poses
from test_legs import perturbed_legs


def measured(true_robot, count, noise, seed):
    """Readings of the true robot at `count` poses and the poses as an instrument with `noise`
    (mm, rad) measures them."""
    poses = random_reachable_poses(true_robot, count, seed=seed)
    readings = hexaglide.ik(true_robot, poses)
    rng = np.random.default_rng(seed + 100)
    sd = np.array([noise[0]] * 3 + [noise[1]] * 3)
    return readings, poses + rng.normal(0.0, 1.0, poses.shape) * sd


def test_calibrate_finds_the_true_bars_and_offsets_within_three_standard_deviations():
    legs = perturbed_legs(5)
    true_robot = hexaglide.Robot.from_dict({"legs": legs})
    noise = (0.01, 5e-5)
    readings, poses = measured(true_robot, 60, noise, seed=3)
    every = ["rail_point", "rail_direction", "bar_length", "platform_joint", "encoder_offset"]
    c = hexaglide.calibrate(hexaglide.Robot(), readings, poses, noise=noise, parameters=every)
    assert c.model_explains and 0.5 < c.chi_square_per_dof < 2.0
    # The default parameters leave the joints' z' out, which these legs have moved by up to
    # 0.3 mm: a model that cannot express the machine, and says so.
    assert not hexaglide.calibrate(hexaglide.Robot(), readings, poses, noise=noise).model_explains
    assert c.residual_rms_after[0] < 3 * noise[0] < c.residual_rms_before[0]
    found = {p["name"]: p for p in c.parameters}
    for i, leg in enumerate(legs):
        for key, truth in (("bar_length", leg["bar_length"]), ("encoder_offset", leg["encoder_offset"])):
            p = found[f"legs.{i + 1}.{key}"]
            assert p["sd"] is not None and abs(p["identified"] - truth) <= 3 * p["sd"], (p, truth)
    # The identified robot predicts the readings of poses it was not fitted on.
    check, _ = measured(true_robot, 20, (0, 0), seed=9)
    exact_poses = random_reachable_poses(true_robot, 20, seed=9)
    rms = lambda robot: np.sqrt(np.mean((hexaglide.ik(robot, exact_poses) - check) ** 2))
    assert rms(c.robot) < 0.05 and rms(c.robot) < rms(hexaglide.Robot()) / 20, (rms(c.robot), rms(hexaglide.Robot()))
    assert "model_explains=True" in repr(c)


def test_calibrate_names_what_it_cannot_take():
    readings, poses = measured(hexaglide.Robot(), 3, (0.01, 5e-5), seed=1)
    with pytest.raises(ValueError, match="unknowns"):
        hexaglide.calibrate(hexaglide.Robot(), readings, poses)
    with pytest.raises(ValueError, match="not a group"):
        hexaglide.calibrate(hexaglide.Robot(), readings, poses, parameters=["bar_lenght"])
    with pytest.raises(ValueError, match="rows"):
        hexaglide.calibrate(hexaglide.Robot(), readings, poses[:2])


def test_accuracy_is_linear_in_the_tolerances_and_names_a_bad_key():
    robot = hexaglide.Robot()
    one = hexaglide.accuracy(robot, {"encoder_offset": 0.01, "bar_length": 0.05}, step=50)
    two = hexaglide.accuracy(robot, {"encoder_offset": 0.02, "bar_length": 0.1}, step=50)
    assert one.points > 0 and one.position_rms > 0
    assert two.position_rms == pytest.approx(2 * one.position_rms, rel=1e-12)
    assert two.angle_worst == pytest.approx(2 * one.angle_worst, rel=1e-12)
    assert one.position_worst >= one.position_rms / 3
    with pytest.raises(ValueError, match="bar_lenght"):
        hexaglide.accuracy(robot, {"bar_lenght": 0.05})
