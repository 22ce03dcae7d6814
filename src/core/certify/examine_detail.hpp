#pragma once
/// What can be proven about det(Phi_q) over one box (internal to the certifier): the
/// workspace pruning, the regularity test of the preconditioned interval matrix and the
/// mean-value bound on the determinant.
#include <array>
#include <cstdint>

#include "certify/box_model_detail.hpp"
#include "certify/determinant.hpp"

namespace hexaglide::detail {

/// What examine_box found.
enum class Finding : std::uint8_t {
  outside,     ///< no pose of the box is in the workspace within the angle limit
  sign_known,  ///< det(Phi_q) has the sign `sign` at every pose of the box (none is singular)
  undecided,   ///< neither: split the box
};

/// Which test told the sign (for the statistics).
enum class Decider : std::uint8_t { none, regularity, mean_value };

struct Examination {
  Finding finding = Finding::undecided;
  int sign = 0;
  Decider decider = Decider::none;
  /// The box's middle (x, y, g1, g2, g3) and the sign of det(Phi_q) there, evaluated
  /// rigorously (0: it could not be told from 0).
  std::array<double, kBoxDims> middle{};
  int middle_sign = 0;
  /// How much each coordinate's width adds to the uncertainty (the bisection splits the
  /// largest): its term in the preconditioned mean-value form when the derivatives are
  /// bounded, else its width in mm of joint motion.
  std::array<double, kBoxDims> weight{};
};

/// The box's coordinate k as a Range.
inline const Range& coordinate(const PoseBox& b, int k) { return k == 0 ? b.x : k == 1 ? b.y : b.g[k - 2]; }
inline Range& coordinate(PoseBox& b, int k) { return k == 0 ? b.x : k == 1 ? b.y : b.g[k - 2]; }

/// Prunes, then tries to tell the sign of det(Phi_q) over `box`: first the regularity test
/// (C = inverse of Phi_q at the middle; if the spectral radius of |I - C Phi_q(box)|, bounded
/// entrywise by the preconditioned mean-value form, is below 1, every matrix of the box is
/// regular and det has the sign of det C), then, when `mean_value` is set, the mean-value form
/// of the determinant itself. Requires a RoundingUpward in scope.
Examination examine_box(const BoxModel& m, const PoseBox& box, bool mean_value);

/// An enclosure of det(Phi_q) * l_1 ... l_6 at the point (x, y, g), by elimination on the thin rows;
/// nothing when a pivot cannot be told from 0. Requires a RoundingUpward in scope.
std::optional<Interval> determinant_at(const BoxModel& m, const std::array<double, kBoxDims>& p);

/// The rigorous sign of det(Phi_q) at the point (x, y, g) (0: cannot be told from 0): the sign
/// of determinant_at. Requires a RoundingUpward in scope.
int sign_at(const BoxModel& m, const std::array<double, kBoxDims>& p);

/// det(Phi_q) * l_1 ... l_6 and the six radicands l_i^2 - dx^2 - dy^2 at the point p, with their
/// gradients in (x, y, g1, g2, g3): duals over the thin box at p. For the searches that move
/// a point (approximations: the proofs come after). Requires a RoundingUpward.
struct PointDerivatives {
  Dual det;
  std::array<Dual, kLegs> rad;
};
PointDerivatives derivatives_at(const BoxModel& m, const std::array<double, kBoxDims>& p);

/// An enclosure of det(Phi_q) * l_1 ... l_6 (the determinant of the rows [d, r x d]) over the box:
/// the natural enclosure intersected with the mean-value form. Requires a RoundingUpward.
Interval scaled_determinant_enclosure(const BoxModel& m, const PoseBox& box);

}  // namespace hexaglide::detail
