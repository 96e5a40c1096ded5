#pragma once

#include <Eigen/Core>

namespace gbc {

/// Whether the columns of [I | M] (6 x 9) positively span R^6, i.e. whether they have a linear
/// dependency with every coefficient strictly positive (a spanning set positively spans iff it
/// has one; Davis 1954). Its dependencies are (-M lambda, lambda), so the question is whether
/// some lambda > 0 has M lambda < 0. On the plane sum(lambda) = 1 that is a polygon: the
/// triangle clipped by the six half-planes (M lambda)_i <= 0 (Sutherland-Hodgman); it has an
/// interior point exactly when the centroid of its vertices is strictly inside every constraint.
/// WrenchDeterminants gives M for three fingers' wrenches in pivot coordinates (positive spanning
/// does not change under the invertible A^-1), so this decides in ~150 flops whether the first
/// fingers of a 4-finger grasp are force closure on their own.
///
/// @param m      6 x 3, the non-pivot columns in pivot coordinates (any scale).
/// @param margin at the centroid every lambda_j must exceed margin and every (M lambda)_i must be
///               below -margin (1 + max |m|): borderline cases count as not spanning.
/// @throws std::invalid_argument if margin is negative or not finite, or m holds a non-finite value.
bool has_strictly_positive_dependency(const Eigen::Ref<const Eigen::Matrix<double, 6, 3>>& m, double margin);

}  // namespace gbc
