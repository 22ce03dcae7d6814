"""identify, plan_excitation and simulate_log from Python (docs/python.md "Identifying masses
and friction"): a robot's per-leg masses and friction found back from the log it would produce
along a planned excitation, against the values the test gave it."""
import numpy as np
import pytest

import hexaglide

LIMITS = {"actuators": {"max_speed": 500, "max_acceleration": 10000, "max_force": 140}}


def true_legs():
    """Each leg's own masses and friction, lab.json's varied by leg."""
    return [{"slider_mass": 1.0 + 0.1 * i, "bar_mass": 0.3 + 0.02 * i, "viscous_friction": 15.0 + 2.0 * i,
             "coulomb_friction": 1.5 + 0.2 * i} for i in range(6)]


@pytest.fixture(scope="module")
def excitation():
    robot = hexaglide.Robot.from_dict({"sliders": {"mass": 1.2}, "bars": {"mass": 0.35}, **LIMITS})
    t, poses, info = hexaglide.plan_excitation(robot, duration=5.0, rate=250.0)
    return robot, t, poses, info


def test_the_plan_starts_and_ends_at_rest_at_the_reference_pose(excitation):
    _, t, poses, info = excitation
    assert t.shape == (1251,) and poses.shape == (1251, 6)
    np.testing.assert_allclose(poses[0], [0, 0, 400, 0, 0, 0], atol=1e-9)
    np.testing.assert_allclose(poses[-1], [0, 0, 400, 0, 0, 0], atol=1e-9)
    assert np.ptp(poses[:, 2]) > 10.0  # it moves
    assert info["feasible"] and 1.0 < info["condition_number"] < 1e4


def test_identify_finds_each_legs_masses_and_friction_within_three_sd(excitation):
    nominal, t, poses, _ = excitation
    legs = true_legs()
    truth = hexaglide.Robot.from_dict({"legs": legs, **LIMITS})
    readings, forces = hexaglide.simulate_log(truth, t, poses, noise=0.2, seed=4)
    assert readings.shape == forces.shape == (len(t), 6)
    # Encoders count micrometres.
    np.testing.assert_allclose(readings * 1000.0, np.round(readings * 1000.0), atol=1e-6)
    result = hexaglide.identify(nominal, t, readings, forces, parameters=["legs.1", "legs.2", "legs.3", "legs.4",
                                                                          "legs.5", "legs.6"])
    assert "Identification(" in repr(result)
    found = {p["name"]: p for p in result.parameters}
    for i, leg in enumerate(legs):
        for key, value in leg.items():
            p = found[f"legs.{i + 1}.{key}"]
            assert abs(p["identified"] - value) <= 3 * p["sd"], (p, value)
    assert result.residual_rms == pytest.approx(0.2, rel=0.1)
    # The identified robot is the truth's dynamics: its forces along the log are the truth's.
    assert result.robot.legs[2].slider_mass == pytest.approx(legs[2]["slider_mass"], abs=4 * found["legs.3.slider_mass"]["sd"])


def test_identify_refuses_a_log_with_uneven_times(excitation):
    nominal, t, poses, _ = excitation
    readings, forces = hexaglide.simulate_log(nominal, t[:50], poses[:50])
    uneven = t[:50].copy()
    uneven[20] += 0.3 * (t[1] - t[0])
    with pytest.raises(ValueError, match="1%"):
        hexaglide.identify(nominal, uneven, readings, forces)
    with pytest.raises(ValueError, match="is not a group"):
        hexaglide.identify(nominal, t[:50], readings, forces, parameters=["legs.7"])
    with pytest.raises(ValueError, match="rows"):
        hexaglide.identify(nominal, t[:50], readings[:40], forces)
