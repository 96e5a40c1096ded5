#pragma once

#include <Eigen/Core>
#include <vector>

#include "mesh/triangle_box_tree.h"

namespace gbc {

/// The nearest point of a triangle mesh's surface (not its nearest vertex: CAD meshes have long
/// thin triangles whose vertices can lie centimetres from a point on them), by an axis-aligned
/// bounding-box tree built once. Queries are exact and const (safe from several threads).
class SurfaceClosestPoint {
 public:
  /// @param vertices #V x 3 positions (any unit; results are in the same unit).
  /// @param faces    #F x 3 zero-based indices (#F >= 1).
  /// @throws std::invalid_argument on wrong shapes, indices out of range or no face.
  SurfaceClosestPoint(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                      const Eigen::Ref<const Eigen::MatrixXi>& faces);

  struct Hit {
    int face = -1;                           ///< nearest face
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< nearest surface point
    double squared_distance = 0.0;           ///< to the query, squared
  };

  /// Nearest point of the surface to `query` (ties: the lower face index seen first).
  Hit closest(const Eigen::Vector3d& query) const;

 private:
  Eigen::MatrixXd vertices_;
  Eigen::MatrixXi faces_;
  TriangleBoxTree tree_;
};

/// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace gbc
