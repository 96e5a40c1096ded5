#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace gbc {

/// How add_gaussian_noise displaces each vertex.
enum class NoiseDirection {
  kNormal,     ///< along the area-weighted vertex normal, N(0, sigma^2) in metres: a scanner-like depth error
  kIsotropic,  ///< N(0, sigma^2) on each coordinate independently (RMS displacement sigma sqrt 3)
};

/// Vertex positions perturbed by Gaussian noise, reproducibly: the same inputs and seed give
/// bit-identical output on every platform (the normal deviates come from std::mt19937_64
/// through our own Box-Muller transform, not from std::normal_distribution, whose algorithm
/// the standard leaves to each library).
///
/// @param vertices  #V x 3 positions, m.
/// @param faces     #F x 3 zero-based indices, counter-clockwise seen from outside (normals).
/// @param sigma     standard deviation, m (>= 0; 0 returns the input unchanged).
/// @param direction along the normal or isotropic.
/// @param seed      random seed.
/// @return #V x 3 perturbed positions, m. A vertex without a usable normal (no face of
///         positive area) is left in place under kNormal.
/// @throws std::invalid_argument on a negative or non-finite sigma, or (kNormal) a malformed mesh.
Eigen::MatrixXd add_gaussian_noise(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                   const Eigen::Ref<const Eigen::MatrixXi>& faces, double sigma,
                                   NoiseDirection direction, std::uint64_t seed);

}  // namespace gbc
