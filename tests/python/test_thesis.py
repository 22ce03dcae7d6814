"""The thesis' printed numbers through the module: Fig. 5.2 and the forward-kinematics example."""
import math

import numpy as np

import hexaglide

# Fig. 5.2: Jac at (200, 100, 400, pi/6, 0, 0), four decimals as printed.
FIG_5_2_JAC = np.array([[-0.1107, 0.9838, -1.0000, 90.5164, 248.3758, 234.3241],
                        [-0.0911, -0.5784, -1.0000, -38.4510, 241.6493, -136.2622],
                        [-0.1983, -0.5418, -1.0000, -145.9492, -88.9346, 77.1289],
                        [1.6683, 0.2547, -1.0000, -177.3944, -31.1172, -303.8644],
                        [1.6312, 0.1345, -1.0000, 166.6647, -325.7180, 228.0381],
                        [-0.2377, 0.9258, -1.0000, 325.9025, -35.4751, -110.2951]])


def test_fig_5_2(robot):
    j = hexaglide.jacobian(robot, [200, 100, 400, math.pi / 6, 0, 0])
    np.testing.assert_array_equal(np.round(j.jac, 4), FIG_5_2_JAC)
    assert f"{j.det_phi_q:.5e}" == "-3.59609e+07"
    assert round(j.scaled_det_phi_q, 6) == -2.204756
    assert round(j.condition_number, 6) == 4.509585
    assert j.jac.shape == (6, 6) and j.phi_q.shape == (6, 6)
    # Jac = diag(1 / a_i^T n_i) Phi_q with a_i = (0, 0, -1): Phi_Lambda's diagonal is n_i,z.
    np.testing.assert_allclose(j.jac, -j.phi_q / j.phi_lambda[:, None], rtol=1e-12)


def test_thesis_forward_kinematics_example(robot):
    z = hexaglide.thesis_heights()
    np.testing.assert_array_equal(z, [1410, 1540.9, 1510.3, 1019.1, 931, 1297.9])
    r = hexaglide.fk(robot, z)
    assert r.status == hexaglide.FkStatus.converged and r.converged and r.reachable
    assert r.iterations <= 6 and len(r.history) == r.iterations + 1
    # docs/model.md's check figures: 652.05, 320.8, 34.1, 0.945 mm, then below 1e-9.
    np.testing.assert_allclose(r.history[:4], [652.05, 320.8, 34.1, 0.945], rtol=2e-3)
    assert r.history[-1] <= 1e-9 and r.errors == r.history[-1]
    np.testing.assert_allclose(hexaglide.ik(robot, r.poses), z, atol=1e-9)


def test_the_thesis_method_divides_the_error_by_three(robot):
    r = hexaglide.fk(robot, hexaglide.thesis_heights(), method="seed", tolerance=1e-6)
    assert r.converged and r.iterations == 19
    # Each step is the Newton step / 1.5 (eq. 4.9): the error falls to a third, once near.
    np.testing.assert_allclose(r.history[5:] / r.history[4:-1], 1 / 3, rtol=2e-3)


def test_the_reference_pose_and_the_robots_points(robot):
    np.testing.assert_array_equal(hexaglide.reference_pose(), [0, 0, 400, 0, 0, 0])
    assert robot.bar_length == 1000 and robot.rail_bottom == 300 and robot.rail_top == 1800
    assert round(robot.joint_radius, 4) == 253.6043 and round(robot.platform_side, 4) == 477.1515
    np.testing.assert_allclose(robot.rail_feet[0], [523.3392, -656.85, 300], atol=5e-5)
    assert robot.parameters.platform.mass == 3.0 and robot.parameters.drives.screw_lead is None
    # The robot's symmetry: a third of a turn about z maps the rails onto each other.
    c, s = math.cos(2 * math.pi / 3), math.sin(2 * math.pi / 3)
    turned = robot.rail_feet @ np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])
    np.testing.assert_allclose(np.sort(turned, axis=0), np.sort(robot.rail_feet, axis=0), atol=1e-9)
