#pragma once
/// Values as users type them (docs/interface.md "What a value may be"): MATLAB-like scalar
/// expressions and vectors, and force profiles in t compiled once and evaluated many times.
#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hexaglide/dynamics/forward_dynamics.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/types.hpp"

namespace hexaglide::app {

/// A value the user typed is malformed. what() says what is wrong and where, e.g.
/// "unknown name 'pj' at column 4" or "expected 6 values, got 5". Columns are 1-based and
/// count from the start of the text the user typed (brackets included).
class ValueError : public std::runtime_error {
 public:
  explicit ValueError(const std::string& message) : std::runtime_error(message) {}
};

/// A finite number from one expression without variables ("pi/6", "2^0.5", "-1e3").
/// Throws ValueError (also for 1/0, nan, 1e400, an empty text, a vector).
double parse_scalar(std::string_view text);

/// The elements of a vector, with or without brackets: "[1410 1540.9 1510.3]", "200,100,400",
/// "[pi/6 -pi/6 0]" (three elements: a +/- after a space and directly before its operand
/// starts a new element; "[1 - 2]" is one). `expected` = number of values required (0: any).
/// Throws ValueError.
std::vector<double> parse_vector(std::string_view text, std::size_t expected);

/// parse_vector with exactly 3 / 6 values, as an Eigen vector.
Vector3 parse_vector3(std::string_view text);
Vector6 parse_vector6(std::string_view text);
/// parse_vector6 read as a pose x, y, z, rx, ry, rz (mm, rad) / as six slider heights (mm).
Pose parse_pose(std::string_view text);
SliderHeights parse_heights(std::string_view text);

/// Six (or `expected`) expressions in the variable t (s), parsed once; evaluate() is cheap
/// (bytecode, no allocation, constants not re-evaluated), so it can be called in every
/// integration stage.
/// Not thread-safe: one instance per thread. As the core's ActuatorForceProfile it is what
/// `fd` and `path` simulate with (forces(): the values without throwing).
class ForceProfile final : public ActuatorForceProfile {
 public:
  /// Throws ValueError (unknown name, syntax, wrong count; a constant non-finite element).
  /// `expected` must be 1 to 6 (std::invalid_argument otherwise: a programming error).
  static ForceProfile parse(std::string_view text, std::size_t expected = 6);
  ForceProfile(ForceProfile&&) noexcept;
  ForceProfile& operator=(ForceProfile&&) noexcept;
  ~ForceProfile() override;

  std::size_t size() const;
  /// The values at time t (entries from size() on are 0). Throws ValueError naming the element
  /// and t when one is not finite: "force 3 is not finite at t = 0.5: '1/(t-0.5)'".
  Vector6 evaluate(double t) const;
  /// The values at time t for forward dynamics, a non-finite one included instead of thrown:
  /// the simulation stops at it (DynamicsStop::non_finite_forces), and the first one is kept
  /// for non_finite_message().
  Vector6 forces(double t) override;
  /// What evaluate() would have thrown at the first non-finite value forces() gave, or nothing.
  const std::optional<std::string>& non_finite_message() const;
  /// The text of the profile as the user typed it.
  const std::string& text() const;

 private:
  struct Impl;
  explicit ForceProfile(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexaglide::app
