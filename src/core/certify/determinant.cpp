#include "certify/determinant.hpp"

#include <utility>

namespace hexaglide::detail {

namespace {

template <class S>
S det3(const Matrix6Of<S>& a, const std::array<int, 3>& rows, int c) {
  const auto& r0 = a[rows[0]];
  const auto& r1 = a[rows[1]];
  const auto& r2 = a[rows[2]];
  return r0[c] * (r1[c + 1] * r2[c + 2] - r1[c + 2] * r2[c + 1]) - r0[c + 1] * (r1[c] * r2[c + 2] - r1[c + 2] * r2[c]) +
         r0[c + 2] * (r1[c] * r2[c + 1] - r1[c + 1] * r2[c]);
}

}  // namespace

std::optional<Interval> determinant_by_elimination(Matrix6Of<Interval> a) {
  Interval det(1.0);
  for (int k = 0; k < 6; ++k) {
    int pivot = k;
    for (int i = k + 1; i < 6; ++i)
      if (mig(a[i][k]) > mig(a[pivot][k])) pivot = i;
    if (mig(a[pivot][k]) == 0.0) return std::nullopt;
    if (pivot != k) {
      std::swap(a[pivot], a[k]);
      det = -det;
    }
    det *= a[k][k];
    for (int i = k + 1; i < 6; ++i) {
      const Interval f = a[i][k] / a[k][k];
      for (int j = k + 1; j < 6; ++j) a[i][j] -= f * a[k][j];
    }
  }
  return det;
}

template <class S>
S determinant_by_laplace(const Matrix6Of<S>& a) {
  S sum(Interval(0.0));
  for (int r0 = 0; r0 < 6; ++r0)
    for (int r1 = r0 + 1; r1 < 6; ++r1)
      for (int r2 = r1 + 1; r2 < 6; ++r2) {
        std::array<int, 3> rest{};
        int n = 0;
        for (int r = 0; r < 6; ++r)
          if (r != r0 && r != r1 && r != r2) rest[n++] = r;
        // Sign of the permutation (rows S then the rest) against columns 0..5: (-1)^(sum of
        // the 0-based rows of S + 0 + 1 + 2).
        const S term = det3(a, {r0, r1, r2}, 0) * det3(a, rest, 3);
        sum = ((r0 + r1 + r2 + 3) % 2 == 0) ? sum + term : sum - term;
      }
  return sum;
}

template Interval determinant_by_laplace<Interval>(const Matrix6Of<Interval>&);
template Dual determinant_by_laplace<Dual>(const Matrix6Of<Dual>&);

}  // namespace hexaglide::detail
