#pragma once
/// Rigorous determinants of 6 x 6 interval matrices (internal to the certifier).
#include <array>
#include <optional>

#include "certify/interval.hpp"

namespace hexaglide::detail {

template <class S>
using Matrix6Of = std::array<std::array<S, 6>, 6>;

/// An enclosure of det(A) for every matrix of the thin interval matrix A, by Gaussian
/// elimination with partial pivoting (the pivot of largest smallest magnitude); nothing when
/// a pivot cannot be told from 0. Meant for thin matrices (a point's entries): on wide ones
/// elimination overestimates badly.
std::optional<Interval> determinant_by_elimination(Matrix6Of<Interval> a);

/// det(A) by Laplace's expansion along the first three columns (translations) against the
/// last three (moments): the sum over the 20 choices S of three rows of
/// sign(S) det(A[S, 0:3]) det(A[not S, 3:6]). On duals it also gives the gradient's
/// enclosure, for the mean-value form.
template <class S>
S determinant_by_laplace(const Matrix6Of<S>& a);

extern template Interval determinant_by_laplace<Interval>(const Matrix6Of<Interval>&);
extern template Dual determinant_by_laplace<Dual>(const Matrix6Of<Dual>&);

}  // namespace hexaglide::detail
