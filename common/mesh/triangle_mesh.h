#pragma once

#include <Eigen/Core>

namespace gbc {

/// A triangle mesh: vertex positions and zero-based triangle indices.
///
/// Invariants: `vertices()` is #V x 3 with finite coordinates (metres inside gbc);
/// `faces()` is #F x 3 with every index in [0, #V). Triangles are wound counter-clockwise
/// seen from outside when the mesh is closed and oriented (the intake makes it so).
class TriangleMesh {
 public:
  /// An empty mesh (no vertices, no faces).
  TriangleMesh();

  /// @param vertices #V x 3 positions, metres.
  /// @param faces    #F x 3 zero-based vertex indices.
  /// @throws std::invalid_argument if a matrix does not have 3 columns, a coordinate is NaN or
  ///         infinite, or an index is outside [0, #V); the message names the first offender.
  explicit TriangleMesh(Eigen::MatrixXd vertices, Eigen::MatrixXi faces);

  const Eigen::MatrixXd& vertices() const { return vertices_; }
  const Eigen::MatrixXi& faces() const { return faces_; }
  int num_vertices() const { return static_cast<int>(vertices_.rows()); }
  int num_faces() const { return static_cast<int>(faces_.rows()); }
  bool empty() const { return faces_.rows() == 0; }

 private:
  Eigen::MatrixXd vertices_;
  Eigen::MatrixXi faces_;
};

}  // namespace gbc
