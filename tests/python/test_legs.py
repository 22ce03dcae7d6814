"""The machine as built from Python: a robot of its own legs (docs/interface.md "Robot
parameters": legs), robot.legs, and its inverse kinematics against the program's and against
the spec's formula written here."""
import json
import subprocess

import numpy as np
import pytest

import hexaglide
from conftest import random_reachable_poses, read_csv, write_csv

FIELDS = ("rail_point", "rail_direction", "bar_length", "platform_joint", "encoder_offset", "slider_mass", "bar_mass",
          "viscous_friction", "coulomb_friction", "lowest_reading", "highest_reading")


def perturbed_legs(seed):
    """Six legs at the spec's scales (model.md "The machine as built"): rail points 0.5 mm off
    their feet, rails 3 mrad off vertical, bars +-0.1 mm, joints 0.3 mm off, encoder zeros 2 mm,
    and masses and friction of each leg's own."""
    nominal = hexaglide.Robot()
    rng = np.random.default_rng(seed)
    u = lambda half, n=None: rng.uniform(-half, half, n)
    return [{"rail_point": list(nominal.rail_feet[i] + u(0.5, 3)),
             "rail_direction": [u(3e-3), u(3e-3), 1.0],
             "bar_length": 1000 + u(0.1),
             "platform_joint": list(nominal.joints[i] + u(0.3, 3)),
             "encoder_offset": u(2.0),
             "slider_mass": 1 + u(0.2), "bar_mass": 0.3 + u(0.05),
             "viscous_friction": 20 + u(1), "coulomb_friction": 2 + u(0.5)} for i in range(6)]


def spec_ik(legs, q):
    """The readings of docs/model.md "The machine as built", from the legs' dicts: with
    B = C + R B', d = B - P and a unit, z = P_z + a.d + sqrt((a.d)^2 - |d|^2 + l^2) + o."""
    x, y, z, rx, ry, rz = q
    cx, sx, cy, sy, cz, sz = np.cos(rx), np.sin(rx), np.cos(ry), np.sin(ry), np.cos(rz), np.sin(rz)
    R = (np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]]) @ np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]]) @
         np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]]))
    out = []
    for leg in legs:
        P = np.array(leg["rail_point"])
        a = np.array(leg["rail_direction"]) / np.linalg.norm(leg["rail_direction"])
        d = np.array([x, y, z]) + R @ np.array(leg["platform_joint"]) - P
        ad = a @ d
        out.append(P[2] + ad + np.sqrt(ad * ad - d @ d + leg["bar_length"] ** 2) + leg["encoder_offset"])
    return np.array(out)


def test_a_robot_of_its_own_legs_exposes_each_leg_read_only():
    legs = perturbed_legs(5)
    robot = hexaglide.Robot.from_dict({"legs": legs, "rail_length": 1400})
    assert len(robot.legs) == 6
    for i, (leg, given) in enumerate(zip(robot.legs, legs)):
        np.testing.assert_array_equal(leg.rail_point, given["rail_point"])
        a = np.array(given["rail_direction"])
        np.testing.assert_allclose(leg.rail_direction, a / np.linalg.norm(a), rtol=0, atol=1e-16)
        for key in ("bar_length", "encoder_offset", "slider_mass", "bar_mass", "viscous_friction",
                    "coulomb_friction"):
            assert getattr(leg, key) == given[key], key
        np.testing.assert_array_equal(leg.platform_joint, given["platform_joint"])
        assert leg.lowest_reading == given["rail_point"][2] + given["encoder_offset"]
        assert leg.highest_reading == given["rail_point"][2] + 1400 + given["encoder_offset"]
        # rail_feet and joints are the per-leg values.
        np.testing.assert_array_equal(robot.rail_feet[i], given["rail_point"])
        np.testing.assert_array_equal(robot.joints[i], given["platform_joint"])
        with pytest.raises(AttributeError):
            leg.bar_length = 1
        with pytest.raises(ValueError):
            leg.rail_point[0] = 0.0  # a read-only view
        assert repr(leg).startswith("hexaglide.Leg(rail_point=[")
        for field in FIELDS[:9]:
            assert field + "=" in repr(leg)
    # The symmetric robot's bar stays the robot file's bar_length key.
    assert robot.bar_length == 1000
    # A leg that gives nothing keeps the symmetric values; the group keys are its defaults.
    mixed = hexaglide.Robot.from_dict({"legs": [{}, {}, {"bar_length": 1000.25}, {}, {}, {}], "sliders": {"mass": 1.2}})
    nominal = hexaglide.Robot()
    assert [leg.bar_length for leg in mixed.legs] == [1000, 1000, 1000.25, 1000, 1000, 1000]
    assert [leg.slider_mass for leg in mixed.legs] == [1.2] * 6
    np.testing.assert_array_equal(mixed.rail_feet, nominal.rail_feet)
    np.testing.assert_array_equal(mixed.legs[0].rail_direction, [0, 0, 1])
    assert nominal.parameters.platform.centre_of_mass is None and nominal.parameters.platform.inertia is None
    tensor = hexaglide.Robot.from_dict({"platform": {"inertia": [0.03, 0.04, 0.06, 0.001, -0.002, 0.003]}})
    np.testing.assert_array_equal(tensor.parameters.platform.inertia,
                                  [[0.03, 0.001, -0.002], [0.001, 0.04, 0.003], [-0.002, 0.003, 0.06]])
    for field in FIELDS:
        assert getattr(hexaglide.Leg, field).__doc__, field


def test_ik_of_a_perturbed_robot_is_the_programs_and_the_specs(program, tmp_path):
    legs = perturbed_legs(11)
    robot = hexaglide.Robot.from_dict({"legs": legs})
    q = random_reachable_poses(robot, 300, seed=4)
    (tmp_path / "as_built.json").write_text(json.dumps({"legs": legs}))  # repr: every double read back exactly
    write_csv(tmp_path / "poses.csv", ["t", "x", "y", "z", "rx", "ry", "rz"], np.column_stack([np.arange(300.0), q]))
    done = subprocess.run([program, "--robot", str(tmp_path / "as_built.json"), "ik", "--trajectory",
                           str(tmp_path / "poses.csv"), "-o", str(tmp_path / "out")], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    _, rows = read_csv(tmp_path / "out" / "ik_actuators.csv")
    z = hexaglide.ik(robot, q)
    np.testing.assert_array_equal(rows[:, 1:], z)
    # The spec's formula, and the readings differ from the symmetric robot's by the perturbation.
    oracle = np.array([spec_ik(legs, p) for p in q])
    np.testing.assert_allclose(z, oracle, rtol=0, atol=1e-9)
    assert np.abs(z - hexaglide.ik(hexaglide.Robot(), q, check=False)[0]).max() > 0.5


def test_bad_legs_raise_the_programs_message(program, tmp_path):
    for bad, key in (({"legs": [{}] * 5}, "legs"), ({"legs": [{}, {}, {"bar_lenght": 1000}, {}, {}, {}]}, None),
                     ({"legs": [{}, {}, {}, {}, {"rail_direction": [0.5773502691896257, 0, 1]}, {}]}, None)):
        with pytest.raises(ValueError) as e:
            hexaglide.Robot.from_dict(bad)
        message = str(e.value)
        assert message.startswith("robot dict: ")
        (tmp_path / "bad.json").write_text(json.dumps(bad))
        done = subprocess.run([program, "--robot", str(tmp_path / "bad.json"), "draw", "--no-images"],
                              capture_output=True, text=True)
        assert done.returncode == 2
        assert done.stderr == "error: " + str(tmp_path / "bad.json") + ": " + message[len("robot dict: "):] + "\n"
    with pytest.raises(ValueError, match=r"^robot dict: legs: expected an array of six objects, one per leg, "
                                         r"leg 1 first; got an array of 5$"):
        hexaglide.Robot.from_dict({"legs": [{}] * 5})
    with pytest.raises(ValueError, match=r"legs\.3\.bar_length: must be a finite number"):
        hexaglide.Robot.from_dict({"legs": [{}, {}, {"bar_length": float("nan")}, {}, {}, {}]})
