#pragma once
/// @file
/// Test support for the observers' pole placement: whether a matrix has given eigenvalues,
/// through determinants alone (independent of the characteristic-polynomial helpers).

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <cstddef>

namespace omnisteer::test {

/// How far the eigenvalue of `m` next to `poles[i]` lies from it, to first order, for distinct
/// `poles`: det(poles[i]·I − m) / ∏_{j≠i} (poles[i] − poles[j]). With the characteristic
/// polynomial p(s) = ∏ (s − μ_k) and μ_i = poles[i] + ε this is −ε. Zero for every i means that
/// the N distinct `poles` are the N eigenvalues of `m`.
template <int N>
double EigenvalueOffset(const Eigen::Matrix<double, N, N>& m,
                        const std::array<double, static_cast<std::size_t>(N)>& poles,
                        std::size_t i) {
  const Eigen::Matrix<double, N, N> shifted =
      poles[i] * Eigen::Matrix<double, N, N>::Identity() - m;
  double slope = 1.0;
  for (std::size_t j = 0; j < poles.size(); ++j) {
    if (j != i) slope *= poles[i] - poles[j];
  }
  return shifted.determinant() / slope;
}

}  // namespace omnisteer::test
