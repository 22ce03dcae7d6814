"""The module as Python users expect it (docs/python.md "Results"): every type says what it
holds when printed, every property names its unit, results cannot be changed through their
read-only properties, the robot takes its keys as keywords, and names and messages are the
program's."""
import re
import warnings

import numpy as np
import pytest

import hexaglide
from conftest import read_csv

# Types whose own tests print them (their repr is written for them: a summary, not every field).
PRINTED_IN_THEIR_TESTS = {"Calibration": "test_calibration.py", "Accuracy": "test_calibration.py",
                          "Identification": "test_identification.py"}


def classes():
    """The module's classes, not its enums (which word themselves) nor its exceptions."""
    for name in dir(hexaglide):
        value = getattr(hexaglide, name)
        if isinstance(value, type) and not issubclass(value, BaseException) and "__members__" not in vars(value):
            yield name, value


def properties(cls):
    return [(name, attribute) for name, attribute in vars(cls).items() if isinstance(attribute, property)]


def samples(robot):
    """One object of each class, made the cheap way."""
    pose = [200, 100, 400, 0.5, 0, 0]
    modes = hexaglide.fk_all(robot, hexaglide.thesis_heights())
    t = np.linspace(0, 0.5, 11)
    poses = np.tile(hexaglide.reference_pose(), (11, 1))
    parameters = robot.parameters
    return {
        "Robot": robot, "RobotParameters": parameters, "PlatformParameters": parameters.platform,
        "BallParameters": parameters.ball, "LegParameters": parameters.legs, "PayloadParameters": parameters.payload,
        "DriveParameters": parameters.drives, "LimitParameters": parameters.limits, "Leg": robot.legs[2],
        "FkResult": hexaglide.fk(robot, hexaglide.thesis_heights()), "Jacobian": hexaglide.jacobian(robot, pose),
        "PoseCheck": hexaglide.check_pose(robot, pose),
        "Workspace": hexaglide.workspace(robot, step=40),
        "SingularityScan": hexaglide.singularity_scan(robot, max_angle=0.1, step=200, axes=4, search_limit=0.2),
        "Certificate": hexaglide.certify(robot, max_angle=0.05), "AssemblyModes": modes,
        "AssemblyMode": modes.solutions[0],
        "ForwardDynamicsRun": hexaglide.forward_dynamics(robot, [-4.905] * 6, t_end=0.01),
        "InverseDynamics": hexaglide.inverse_dynamics(robot, t, poses), "BallSimulation": hexaglide.BallSimulation(robot),
    }


def test_every_type_prints_its_name_and_what_it_holds(robot):
    made = samples(robot)
    for name, cls in classes():
        if name in PRINTED_IN_THEIR_TESTS:
            continue
        assert name in made, f"hexaglide.{name} has no sample here: add one"
        text = repr(made[name])
        assert text.startswith(f"hexaglide.{name}("), text
        assert "object at 0x" not in text, text
    # Numbers as the program writes them (the shortest text that reads back), small arrays whole,
    # large ones by their shape.
    jacobian = repr(made["Jacobian"])
    assert "jac=array(shape=(6, 6))" in jacobian
    assert f"det_phi_q={made['Jacobian'].det_phi_q!r}" in jacobian
    workspace = made["Workspace"]
    assert f"points=array(shape=({workspace.count}, 3))" in repr(workspace)
    assert "pose=[" + ", ".join(repr(float(v)) for v in made["AssemblyMode"].pose) + "]" in repr(made["AssemblyMode"])


UNIT = re.compile(r"\b(mm|rad|s|kg|N|W|rpm|unitless|count|True|None|index|1-based|wording|words|list|dict|"
                  r"PoseFault|FkStatus|DynamicsStop|CertifyAnswer|[A-Z]\w*Parameters|AssemblyMode|robot)\b")


def test_every_property_says_what_it_is_in_which_unit():
    for name, cls in classes():
        for prop, attribute in properties(cls):
            doc = (attribute.__doc__ or "").strip()
            assert doc and "(self:" not in doc, f"hexaglide.{name}.{prop} has no docstring"
            assert UNIT.search(doc), f"hexaglide.{name}.{prop}: no unit nor kind in {doc!r}"


def test_results_cannot_be_changed_through_their_properties(robot):
    made = samples(robot)
    arrays = [(made["Workspace"], "points"), (made["Workspace"], "condition"), (made["FkResult"], "poses"),
              (made["ForwardDynamicsRun"], "poses"), (made["InverseDynamics"], "forces")]
    for result, prop in arrays:
        before = np.array(getattr(result, prop))
        with pytest.raises(ValueError, match="read-only"):
            getattr(result, prop)[0] = 1e9
        np.testing.assert_array_equal(getattr(result, prop), before)
        copy = np.array(getattr(result, prop))
        copy[0] = 1e9  # a copy is the user's to change
        with pytest.raises(AttributeError):
            setattr(result, prop, copy)
    sizing = made["InverseDynamics"].sizing
    with pytest.raises(TypeError):
        sizing["rms_force"] = None
    with pytest.raises(ValueError, match="read-only"):
        sizing["rms_force"][0] = 1e9


def test_the_robot_takes_the_robot_files_keys_as_keywords(robot):
    longer = hexaglide.Robot(bar_length=1100, platform={"mass": 4})
    assert longer.bar_length == 1100 and longer.parameters.platform.mass == 4
    # The same robot as from_dict's, and another one than the thesis': the heights of a pose differ by the bars.
    same = hexaglide.Robot.from_dict({"bar_length": 1100, "platform": {"mass": 4}})
    pose = [100, 50, 450, 0.1, 0, 0.2]
    np.testing.assert_array_equal(hexaglide.ik(longer, pose), hexaglide.ik(same, pose))
    assert np.all(hexaglide.ik(longer, pose) > hexaglide.ik(robot, pose) + 50)
    assert hexaglide.Robot().bar_length == 1000
    with pytest.raises(ValueError, match=r"Robot\(\): unknown key 'bar_lenght'"):
        hexaglide.Robot(bar_lenght=1100)
    with pytest.raises(ValueError, match=r"Robot\(\): platform.mass: must be positive"):
        hexaglide.Robot(platform={"mass": -1})


def test_a_figure8_is_the_programs_figure8(robot, run_program):
    _, out = run_program("ball", "--no-images", "--time", "1", "--path", "figure8")
    header, rows = read_csv(out / "ball.csv")
    run = hexaglide.simulate_ball(robot, duration=1, path="figure8")
    for c, name in enumerate(header):
        np.testing.assert_array_equal(run[name], rows[:, c], err_msg=name)
    with pytest.warns(DeprecationWarning, match="'eight' is now 'figure8'"):
        old = hexaglide.simulate_ball(robot, duration=1, path="eight")
    np.testing.assert_array_equal(old["xp"], run["xp"])
    with pytest.raises(ValueError, match=r"'square' is not a path \(point, circle, figure8\)"):
        hexaglide.simulate_ball(robot, duration=1, path="square")


def test_fk_all_marks_the_mode_newtons_method_reaches(robot):
    z = hexaglide.thesis_heights()
    modes = hexaglide.fk_all(robot, z)
    assert modes.newton is not None
    # Found by the interval search, recognised as the pose Newton's iteration converges to.
    np.testing.assert_allclose(modes.solutions[modes.newton].pose, hexaglide.fk(robot, z).poses, atol=1e-7)
    others = [m for k, m in enumerate(modes.solutions) if k != modes.newton]
    assert all(np.abs(m.pose[:3] - modes.solutions[modes.newton].pose[:3]).max() > 1 for m in others)
    # Heights no pose has: no mode, and Newton's reaches none.
    none = hexaglide.fk_all(robot, [100, 100, 100, 900, 900, 900])
    assert none.solutions == [] and none.newton is None


def test_messages_write_numbers_as_the_program_does(robot):
    with pytest.raises(ValueError) as error:
        hexaglide.workspace(robot, step=0.001)
    message = str(error.value)
    assert re.fullmatch(r"a grid step of 0\.001 mm gives \d+ columns, more than the 10000000 allowed", message), message
    with pytest.raises(ValueError, match=r"must be in \(0, pi\] rad, not -0\.25$"):
        hexaglide.singularity_scan(robot, max_angle=-0.25)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        hexaglide.simulate_ball(robot, duration=0.1, path="circle")  # the program's names warn of nothing
