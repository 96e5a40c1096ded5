#include "shapes/superquadric_union_mesher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "mesh/mass_properties.h"
#include "mesh/mesh_topology.h"

namespace gbc {
namespace {

Superquadric sphere(double radius, const Eigen::Vector3d& centre) {
  SuperquadricParameters p;
  p.size = Eigen::Vector3d::Constant(radius);
  p.translation = centre;
  return Superquadric(p);
}

// Volume of the union of equal spheres with centres in the plane z = 0, integrated over (y, z)
// of the exact length of the union of the chords along x (a union of intervals): a
// semi-analytic reference accurate to ~1e-5 relative with n = 1200.
double union_of_spheres_volume(double radius, const std::vector<Eigen::Vector2d>& centres, int n = 1200) {
  double y_lo = INFINITY, y_hi = -INFINITY;
  for (const auto& c : centres) {
    y_lo = std::min(y_lo, c.y() - radius);
    y_hi = std::max(y_hi, c.y() + radius);
  }
  const double hy = (y_hi - y_lo) / n;
  const double hz = radius / n;
  double volume = 0.0;
  std::vector<std::pair<double, double>> chords;
  for (int a = 0; a < n; ++a) {
    const double y = y_lo + (a + 0.5) * hy;
    for (int b = 0; b < n; ++b) {
      const double z = (b + 0.5) * hz;
      chords.clear();
      for (const auto& c : centres) {
        const double q = radius * radius - (y - c.y()) * (y - c.y()) - z * z;
        if (q > 0.0) chords.emplace_back(c.x() - std::sqrt(q), c.x() + std::sqrt(q));
      }
      std::sort(chords.begin(), chords.end());
      double length = 0.0, lo = 0.0, hi = -INFINITY;
      for (const auto& [start, end] : chords) {
        if (start > hi) {
          if (hi > lo) length += hi - lo;
          lo = start;
          hi = end;
        } else {
          hi = std::max(hi, end);
        }
      }
      if (hi > lo) length += hi - lo;
      volume += length * hy * hz;
    }
  }
  return 2.0 * volume;  // z < 0 mirrors z > 0
}

// Lens (intersection) of two spheres of radius r at distance d < 2r: two caps of height r - d/2.
double lens_volume(double r, double d) { return M_PI * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0; }

TEST(SuperquadricUnionMesher, SphereVolumeCentroidAndVerticesOnSurface) {
  const double r = 0.05;
  const Eigen::Vector3d centre(0.01, 0.02, -0.03);
  SuperquadricUnionMeshOptions options;
  options.target_vertices = 5000;
  const SuperquadricUnionMesh out = mesh_superquadric_union({sphere(r, centre)}, options);
  const MeshTopology topology = analyze_topology(out.mesh.faces(), out.mesh.num_vertices());
  EXPECT_TRUE(topology.watertight);
  EXPECT_EQ(topology.components, 1);
  EXPECT_EQ(topology.euler_characteristic, 2);
  EXPECT_EQ(out.flipped_faces, 0);
  EXPECT_NEAR(out.mesh.num_vertices(), 5000, 0.03 * 5000 + 1);
  const MassProperties props = compute_mass_properties(out.mesh.vertices(), out.mesh.faces());
  EXPECT_NEAR(props.volume / (4.0 / 3.0 * M_PI * r * r * r), 1.0, 3e-3);
  EXPECT_NEAR(props.area / (4.0 * M_PI * r * r), 1.0, 3e-3);
  EXPECT_LT((props.centroid - centre).norm(), 1e-3 * r);
  EXPECT_LT(out.max_residual, 1e-6 * out.cell_size);
  for (int v = 0; v < out.mesh.num_vertices(); ++v) {
    ASSERT_NEAR((out.mesh.vertices().row(v).transpose() - centre).norm(), r, 1e-6 * r);
  }
}

TEST(SuperquadricUnionMesher, SuperellipsoidVolumesMatchAnalytic) {
  auto beta = [](double x, double y) { return std::tgamma(x) * std::tgamma(y) / std::tgamma(x + y); };
  struct Case {
    double e1, e2, tolerance;
  };
  // Rounded shapes converge fast; box-like ones lose a little volume along their sharp edges.
  for (const Case& c : {Case{1.0, 1.0, 3e-3}, Case{0.5, 0.5, 5e-3}, Case{0.3, 1.0, 1e-2}}) {
    SuperquadricParameters p;
    p.size = Eigen::Vector3d(0.03, 0.02, 0.05);
    p.e1 = c.e1;
    p.e2 = c.e2;
    p.rotation = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
    p.translation = Eigen::Vector3d(0.1, 0.0, -0.05);
    // Superellipsoid volume 2 a1 a2 a3 e1 e2 B(e1/2 + 1, e1) B(e2/2, e2/2) (Jaklic et al. 2000).
    const double exact = 2.0 * p.size.prod() * c.e1 * c.e2 * beta(c.e1 / 2 + 1, c.e1) * beta(c.e2 / 2, c.e2 / 2);
    SuperquadricUnionMeshOptions options;
    options.target_vertices = 8000;
    const SuperquadricUnionMesh out = mesh_superquadric_union({Superquadric(p)}, options);
    EXPECT_TRUE(analyze_topology(out.mesh.faces(), out.mesh.num_vertices()).watertight);
    const MassProperties props = compute_mass_properties(out.mesh.vertices(), out.mesh.faces());
    EXPECT_NEAR(props.volume / exact, 1.0, c.tolerance) << "e1 " << c.e1 << " e2 " << c.e2;
    EXPECT_LT((props.centroid - p.translation).norm(), 2e-4) << "e1 " << c.e1 << " e2 " << c.e2;
  }
}

TEST(SuperquadricUnionMesher, ReferenceQuadratureMatchesInclusionExclusionInARow) {
  // Three spheres in a row, spacing d >= r: only neighbours overlap, V = 3 V_ball - 2 lens(d).
  const double r = 0.05, d = 0.06;
  const double exact = 3.0 * 4.0 / 3.0 * M_PI * r * r * r - 2.0 * lens_volume(r, d);
  const double quadrature = union_of_spheres_volume(r, {{-d, 0.0}, {0.0, 0.0}, {d, 0.0}});
  EXPECT_NEAR(quadrature / exact, 1.0, 5e-5);
}

TEST(SuperquadricUnionMesher, ThreeSpheresInARowMatchInclusionExclusion) {
  const double r = 0.05, d = 0.06;
  const double exact = 3.0 * 4.0 / 3.0 * M_PI * r * r * r - 2.0 * lens_volume(r, d);
  SuperquadricUnionMeshOptions options;
  options.target_vertices = 8000;
  const SuperquadricUnionMesh out = mesh_superquadric_union(
      {sphere(r, {-d, 0, 0}), sphere(r, {0, 0, 0}), sphere(r, {d, 0, 0})}, options);
  const MeshTopology topology = analyze_topology(out.mesh.faces(), out.mesh.num_vertices());
  EXPECT_TRUE(topology.watertight);
  EXPECT_EQ(topology.components, 1);
  const MassProperties props = compute_mass_properties(out.mesh.vertices(), out.mesh.faces());
  EXPECT_NEAR(props.volume / exact, 1.0, 3e-3);
  EXPECT_LT(props.centroid.norm(), 1e-4);
  // Labels follow the geometry: the middle sphere owns |x| < d/2.
  for (int v = 0; v < out.mesh.num_vertices(); ++v) {
    const double x = out.mesh.vertices()(v, 0);
    if (std::abs(std::abs(x) - d / 2) < 1e-3) continue;  // on the crease
    const int expected = x < -d / 2 ? 0 : (x > d / 2 ? 2 : 1);
    ASSERT_EQ(out.vertex_labels(v), expected) << "vertex " << v << " x " << x;
  }
}

TEST(SuperquadricUnionMesher, ThreeSpheresTriangleMatchesReferenceAndHasConcaveCorners) {
  const double r = 0.05, side = 0.07, c = side / std::sqrt(3.0);
  std::vector<Superquadric> parts;
  std::vector<Eigen::Vector2d> centres;
  for (int i = 0; i < 3; ++i) {
    const double angle = M_PI / 2 + 2 * M_PI * i / 3;
    centres.emplace_back(c * std::cos(angle), c * std::sin(angle));
    parts.push_back(sphere(r, Eigen::Vector3d(centres.back().x(), centres.back().y(), 0.0)));
  }
  const double reference = union_of_spheres_volume(r, centres);
  SuperquadricUnionMeshOptions options;
  options.target_vertices = 5000;
  const SuperquadricUnionMesh out = mesh_superquadric_union(parts, options);
  const MassProperties props = compute_mass_properties(out.mesh.vertices(), out.mesh.faces());
  EXPECT_NEAR(props.volume / reference, 1.0, 3e-3);
  EXPECT_LT(props.centroid.norm(), 2e-4);
  // The three creases meet at (0, 0, +-sqrt(r^2 - c^2)); all three labels occur right there.
  const double corner_z = std::sqrt(r * r - c * c);
  for (double sign : {1.0, -1.0}) {
    std::set<int> labels_near_corner;
    for (int v = 0; v < out.mesh.num_vertices(); ++v) {
      if ((out.mesh.vertices().row(v).transpose() - Eigen::Vector3d(0, 0, sign * corner_z)).norm() <
          1.5 * out.cell_size) {
        labels_near_corner.insert(out.vertex_labels(v));
      }
    }
    EXPECT_EQ(labels_near_corner.size(), 3u) << "corner z " << sign * corner_z;
  }
  // The corner is concave: the mesh passes through it (a vertex within a small fraction of a
  // cell), not over a rounded fillet.
  double nearest = INFINITY;
  for (int v = 0; v < out.mesh.num_vertices(); ++v) {
    nearest = std::min(nearest, (out.mesh.vertices().row(v).transpose() - Eigen::Vector3d(0, 0, corner_z)).norm());
  }
  EXPECT_LT(nearest, 0.5 * out.cell_size);
}

TEST(SuperquadricUnionMesher, SmoothingRemovesSliversWithoutChangingTopology) {
  const std::vector<Superquadric> parts = {sphere(0.05, {0, 0, 0}), sphere(0.04, {0.06, 0, 0})};
  SuperquadricUnionMeshOptions raw;
  raw.target_vertices = 3000;
  raw.smoothing_iterations = 0;
  SuperquadricUnionMeshOptions smooth = raw;
  smooth.smoothing_iterations = 3;
  auto min_angle = [](const TriangleMesh& mesh) {
    double smallest = M_PI;
    for (int f = 0; f < mesh.num_faces(); ++f) {
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d a = mesh.vertices().row(mesh.faces()(f, c));
        const Eigen::Vector3d b = mesh.vertices().row(mesh.faces()(f, (c + 1) % 3));
        const Eigen::Vector3d d = mesh.vertices().row(mesh.faces()(f, (c + 2) % 3));
        smallest = std::min(smallest, std::acos(std::clamp((b - a).normalized().dot((d - a).normalized()), -1.0, 1.0)));
      }
    }
    return smallest * 180.0 / M_PI;
  };
  const SuperquadricUnionMesh before = mesh_superquadric_union(parts, raw);
  const SuperquadricUnionMesh after = mesh_superquadric_union(parts, smooth);
  EXPECT_EQ(before.mesh.faces(), after.mesh.faces());
  EXPECT_LT(min_angle(before.mesh), 5.0);
  EXPECT_GT(min_angle(after.mesh), 8.0);
  EXPECT_EQ(after.flipped_faces, 0);
  EXPECT_LT(after.max_residual, 1e-6 * after.cell_size);
}

TEST(SuperquadricUnionMesher, DeformedPartsAndFixedCellSize) {
  SuperquadricParameters bent;
  bent.size = Eigen::Vector3d(0.01, 0.015, 0.06);
  bent.e1 = 0.3;
  bent.k = 12.0;
  bent.alpha = 0.5;
  SuperquadricParameters tapered;
  tapered.size = Eigen::Vector3d(0.03, 0.03, 0.04);
  tapered.e1 = 0.2;
  tapered.kx = 0.7;
  tapered.ky = -0.5;
  tapered.translation = Eigen::Vector3d(0.0, 0.0, -0.08);
  SuperquadricUnionMeshOptions options;
  options.cell_size = 0.003;
  const SuperquadricUnionMesh out =
      mesh_superquadric_union({Superquadric(bent), Superquadric(tapered)}, options);
  EXPECT_DOUBLE_EQ(out.cell_size, 0.003);
  EXPECT_EQ(out.grid_passes, 1);
  const MeshTopology topology = analyze_topology(out.mesh.faces(), out.mesh.num_vertices());
  EXPECT_TRUE(topology.watertight);
  EXPECT_EQ(topology.components, 1);
  EXPECT_EQ(out.flipped_faces, 0);
  EXPECT_GT(compute_mass_properties(out.mesh.vertices(), out.mesh.faces()).volume, 0.0);
  // Each vertex lies on the surface of the part it is labelled with.
  const std::vector<Superquadric> parts = {Superquadric(bent), Superquadric(tapered)};
  for (int v = 0; v < out.mesh.num_vertices(); ++v) {
    const Superquadric& part = parts[out.vertex_labels(v)];
    ASSERT_NEAR(part.inside_outside(out.mesh.vertices().row(v).transpose()), 1.0, 1e-5) << "vertex " << v;
  }
}

TEST(SuperquadricUnionMesher, DisjointPartsGiveOneComponentEach) {
  const SuperquadricUnionMesh out =
      mesh_superquadric_union({sphere(0.02, {0, 0, 0}), sphere(0.02, {0.1, 0, 0})});
  const MeshTopology topology = analyze_topology(out.mesh.faces(), out.mesh.num_vertices());
  EXPECT_TRUE(topology.watertight);
  EXPECT_EQ(topology.components, 2);
}

std::string error_of(const std::vector<Superquadric>& parts, const SuperquadricUnionMeshOptions& options) {
  try {
    mesh_superquadric_union(parts, options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SuperquadricUnionMesher, RejectsBadInputNamingTheValue) {
  const std::vector<Superquadric> one = {Superquadric()};
  EXPECT_NE(error_of({}, {}).find("no parts"), std::string::npos);
  SuperquadricUnionMeshOptions options;
  options.target_vertices = 10;
  EXPECT_NE(error_of(one, options).find("target_vertices = 10"), std::string::npos);
  options = {};
  options.cell_size = -1.0;
  EXPECT_NE(error_of(one, options).find("cell_size = -1"), std::string::npos);
  options = {};
  options.smoothing_step = 2.0;
  EXPECT_NE(error_of(one, options).find("smoothing_step = 2"), std::string::npos);
  options = {};
  options.cell_size = 1e-4;  // a unit sphere at 0.1 mm: 8e12 nodes
  EXPECT_NE(error_of(one, options).find("max_grid_nodes"), std::string::npos);
}

}  // namespace
}  // namespace gbc
