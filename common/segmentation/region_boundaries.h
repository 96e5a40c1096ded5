#pragma once

// Internal to common/segmentation: the cut lines between vertex-labelled regions.
// Not part of the public API.

#include <Eigen/Core>

namespace gbc {
namespace segmentation_detail {

/// Calls visit(label_a, label_b, length) for every cut segment inside every face whose corners
/// carry different labels: with two labels the cut joins the midpoints of the two cut edges;
/// with three it joins the centroid to the midpoint of each edge, each segment separating that
/// edge's two labels. A region's boundary length is the sum of its segments (metres).
template <typename Visit>
void for_each_cut_segment(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                          const Eigen::Ref<const Eigen::MatrixXi>& faces, const int* labels,
                          Visit&& visit) {
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const int v[3] = {faces(f, 0), faces(f, 1), faces(f, 2)};
    const int l[3] = {labels[v[0]], labels[v[1]], labels[v[2]]};
    if (l[0] == l[1] && l[1] == l[2]) continue;
    auto midpoint = [&](int c) -> Eigen::Vector3d {  // midpoint of edge (c, c+1)
      return 0.5 * (vertices.row(v[c]) + vertices.row(v[(c + 1) % 3])).transpose();
    };
    if (l[0] != l[1] && l[1] != l[2] && l[0] != l[2]) {
      const Eigen::Vector3d centroid =
          (vertices.row(v[0]) + vertices.row(v[1]) + vertices.row(v[2])).transpose() / 3.0;
      for (int c = 0; c < 3; ++c) visit(l[c], l[(c + 1) % 3], (midpoint(c) - centroid).norm());
      continue;
    }
    // Two labels: the odd corner o; the cut joins the midpoints of its two edges.
    const int o = l[0] == l[1] ? 2 : (l[1] == l[2] ? 0 : 1);
    const Eigen::Vector3d m1 = midpoint(o), m2 = midpoint((o + 2) % 3);
    visit(l[o], l[(o + 1) % 3], (m1 - m2).norm());
  }
}

}  // namespace segmentation_detail
}  // namespace gbc
