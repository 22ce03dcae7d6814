#pragma once
/// Text formatting of the reports (numbers, vectors, the `Jac` matrix) and JSON helpers: every
/// way the app writes a number is here, one function a way; and why a pose is refused, in the
/// words (and by the rule, for the Jacobian) that the program and the Python module share.
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/model/types.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide::io {

/// `value` with `decimals` digits after the point ("%.*f"); a value that rounds to zero is
/// "0.0000", never "-0.0000".
std::string fixed(double value, int decimals);

/// Which side of the quantity a proven bound lies on (fixed_bound).
enum class BoundSide { lower, upper };

/// A proven bound with `decimals` digits after the point, rounded so that the text
/// stays on its side of the value: a lower bound towards -infinity, an upper bound towards
/// +infinity, from the value's exact decimal expansion ("%.*f" rounds to nearest, which puts
/// half of them on the wrong side). 0.32389 -> "0.3238" as a lower bound, 0.33291 -> "0.3330"
/// as an upper bound, -0.32389 -> "-0.3239" as a lower bound; a value with no more decimals
/// than that prints as fixed() does; never "-0.0000". Not finite: as fixed().
std::string fixed_bound(double value, int decimals, BoundSide side);

/// `value` with at most `decimals` decimals, trailing zeros (and a trailing point) dropped, -0
/// as 0: for picture titles, "(200, 100, 400, 0.5236, 0, 0)".
std::string rounded(double value, int decimals);

/// `value` to `digits` significant digits as C's "%g" writes it: "-3.59609e+07", "0.523599";
/// for figures read by eye (option 4's det(Phi_q), a rejected value in a message).
std::string significant(double value, int digits = 6);

/// Room write_shortest needs: the longest shortest double, "-2.2250738585072014e-308", has 24.
inline constexpr std::size_t kShortestChars = 32;

/// Writes at `out` (room for kShortestChars) the shortest text that reads back as exactly
/// `value` (std::to_chars) and returns its end. No allocation: for the streaming CSV writers.
char* write_shortest(char* out, double value);

/// The same as a string ("30", "0.001", "-4.905"): prompt defaults, ffmpeg's frame rate.
std::string shortest(double value);
/// The rate of a tick of `period` s, e.g. "1 kHz" (0.001), "500 Hz" (0.002), "2.5 kHz"
/// (0.0004); a rate within 1e-9 of a whole number of Hz is that number.
std::string rate_text(double period);

/// Values as a user would type them, for a prompt's default: "[1410, 1540.9, 931]" (each the
/// shortest text that reads back exactly).
std::string typed(std::span<const double> values);

/// A number as a help text writes a default or a bound, the way it would be typed: the
/// shortest text that reads back exactly, its exponent unpadded ("1e-9", "0.001", "600").
std::string typed_number(double value);

/// An angle (rad) as it would be typed: "pi", "pi/2", "pi/6" for pi over 1, 2, 3, 4, 6 or 12
/// exactly, else typed_number ("0.01").
std::string typed_angle(double value);

/// An error or residual in mm that stays readable from 652.05 down to 3e-10: four decimals
/// at 0.001 and above ("652.0500"), three significant digits below ("3.02e-10"), "0" for 0.
std::string format_error(double value);

/// "[a, b, c]" with `decimals` decimals.
std::string format_vector(std::span<const double> values, int decimals);
std::string format_vector(const Vector3& v, int decimals);
std::string format_vector(const Vector6& v, int decimals);

/// A matrix as MATLAB prints it: 4 decimals, right-aligned columns of a common width of at
/// least 10 characters, one row a line (docs/model.md "Check values").
std::string format_matrix(const Matrix6& m);

/// The faulty legs of an IK result and why, e.g. "leg 4: slider above its rail; leg 5: ...".
std::string describe_faults(const IkResult& ik);

/// Why a pose is not in the workspace, for every message that says so (draw, jacobian, video,
/// ik, fk, the dynamics): the legs and their faults, or the condition and the platform point,
/// e.g. "a platform point is below the floor (the joint of leg 3 at z = -12.5000 mm)".
/// Precondition: !check.inside().
std::string unreachable_reason(const PoseCheck& check);

/// The Jacobian at a pose under the one rule of `hexaglide jacobian` (option 4) and Python's
/// `jacobian`: the pose must pass check_pose (docs/model.md's workspace) and Jac must be defined
/// there (no bar horizontal: an inverse singularity). Exactly one of `analysis` and
/// `unreachable` is set.
struct PoseJacobian {
  PoseCheck check;                           ///< the pose check (its IK is the analysis')
  std::optional<JacobianAnalysis> analysis;  ///< the matrices, where the pose is accepted
  /// Else why not, in the program's words (after "Pose unreachable: "): unreachable_reason, or
  /// "a bar is horizontal (an inverse singularity), where Jac is undefined".
  std::string unreachable;
};
PoseJacobian jacobian_at_pose(const Robot& robot, const Pose& q);

/// "[x, y, z, rx, ry, rz] = [...] (mm, rad)" with 4 decimals, for reports.
std::string describe_pose(const Pose& q);

/// A number for JSON, or null when it is not finite (JSON has no infinity; a singular
/// matrix's condition number is reported as null).
nlohmann::json finite_or_null(double value);

/// JSON arrays of a vector and of a matrix (row by row).
nlohmann::json to_json(const Vector6& v);
nlohmann::json to_json(const Matrix6& m);

}  // namespace hexaglide::io
