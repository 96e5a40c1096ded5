#pragma once

// Small analytic surfaces for the geometry tests (header-only, test code only).

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace gbc {
namespace test {

/// Height field z = height(x, y) on an n x n grid over [-half, half]^2, each quad split along
/// the same diagonal (interior valence 6: a triangular lattice), wound counter-clockwise seen
/// from +z, so "outside" is above. Vertex (i, j) has index i + n * j, x along i.
inline TriangleMesh make_height_field(int n, double half,
                                      const std::function<double(double, double)>& height) {
  Eigen::MatrixXd v(n * n, 3);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = -half + 2.0 * half * i / (n - 1);
      const double y = -half + 2.0 * half * j / (n - 1);
      v.row(i + n * j) << x, y, height(x, y);
    }
  }
  Eigen::MatrixXi f(2 * (n - 1) * (n - 1), 3);
  int k = 0;
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const int a = i + n * j, b = a + 1, c = a + 1 + n, d = a + n;
      f.row(k++) << a, b, c;
      f.row(k++) << a, c, d;
    }
  }
  return TriangleMesh(std::move(v), std::move(f));
}

inline TriangleMesh make_flat_grid(int n, double half) {
  return make_height_field(n, half, [](double, double) { return 0.0; });
}

/// Closed torus, major radius R, minor r, nu x nv grid with the same diagonal everywhere
/// (valence 6 at every vertex), wound outward. Vertex (i, j) has index i + nu * j, i around
/// the main axis (angle u), j around the tube (angle v; v = pi is the inner equator).
inline TriangleMesh make_torus(double R, double r, int nu, int nv) {
  Eigen::MatrixXd v(nu * nv, 3);
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const double u = 2.0 * M_PI * i / nu, w = 2.0 * M_PI * j / nv;
      v.row(i + nu * j) << (R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u),
          r * std::sin(w);
    }
  }
  Eigen::MatrixXi f(2 * nu * nv, 3);
  int k = 0;
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const int a = i + nu * j, b = (i + 1) % nu + nu * j, c = (i + 1) % nu + nu * ((j + 1) % nv),
                d = i + nu * ((j + 1) % nv);
      // (du, dv) is outward by the right-hand rule for this parametrisation.
      f.row(k++) << a, b, c;
      f.row(k++) << a, c, d;
    }
  }
  return TriangleMesh(std::move(v), std::move(f));
}

/// Closed surface of revolution about z from a profile of (rho, z) rows running from the top
/// pole down to the bottom pole (poles excluded from `rows`), wound outward like make_uv_sphere.
/// Vertex 0 is the top pole, then rows of `slices` vertices, then the bottom pole.
inline TriangleMesh make_revolution(double z_top,
                                    const std::vector<std::pair<double, double>>& rows,
                                    double z_bottom, int slices) {
  const int nr = static_cast<int>(rows.size());
  Eigen::MatrixXd v(2 + nr * slices, 3);
  const int north = 0, south = 1 + nr * slices;
  v.row(north) << 0.0, 0.0, z_top;
  v.row(south) << 0.0, 0.0, z_bottom;
  for (int r = 0; r < nr; ++r) {
    for (int s = 0; s < slices; ++s) {
      const double a = 2.0 * M_PI * s / slices;
      v.row(1 + r * slices + s) << rows[r].first * std::cos(a), rows[r].first * std::sin(a),
          rows[r].second;
    }
  }
  auto at = [&](int r, int s) { return 1 + r * slices + (s % slices); };
  Eigen::MatrixXi f(2 * slices * nr, 3);
  int k = 0;
  for (int s = 0; s < slices; ++s) {
    f.row(k++) << north, at(0, s), at(0, s + 1);
    f.row(k++) << south, at(nr - 1, s + 1), at(nr - 1, s);
  }
  for (int r = 0; r + 1 < nr; ++r) {
    for (int s = 0; s < slices; ++s) {
      f.row(k++) << at(r, s), at(r + 1, s), at(r + 1, s + 1);
      f.row(k++) << at(r, s), at(r + 1, s + 1), at(r, s + 1);
    }
  }
  return TriangleMesh(std::move(v), std::move(f));
}

/// Union of two unit spheres centred at z = +-c (0 < c < 1) as one closed surface of revolution
/// with a real concave crease circle at z = 0: a watertight stand-in for the thesis' sphere
/// unions. `cap_rows` rows per sphere; row index cap_rows - 1 (0-based) is the crease.
struct TwoSphereUnion {
  TriangleMesh mesh;
  int slices = 0;
  int crease_row = 0;  ///< 0-based row of the crease; vertex of (row, s) is 1 + row * slices + s
  int rows = 0;
  int row_of(int vertex) const {  // -1 for the poles
    if (vertex == 0 || vertex == 1 + rows * slices) return -1;
    return (vertex - 1) / slices;
  }
};

inline TwoSphereUnion make_two_sphere_union(double c, int cap_rows, int slices) {
  const double crease = std::acos(-c);  // polar angle where the upper sphere meets z = 0
  std::vector<std::pair<double, double>> rows;
  for (int j = 1; j <= cap_rows; ++j) {
    const double phi = crease * j / cap_rows;
    rows.emplace_back(std::sin(phi), c + std::cos(phi));
  }
  for (int j = cap_rows - 1; j >= 1; --j) {
    const double phi = crease * j / cap_rows;
    rows.emplace_back(std::sin(phi), -c - std::cos(phi));
  }
  TwoSphereUnion u{make_revolution(c + 1.0, rows, -c - 1.0, slices), slices, cap_rows - 1,
                   static_cast<int>(rows.size())};
  return u;
}

}  // namespace test
}  // namespace gbc
