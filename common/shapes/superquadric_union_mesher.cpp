#include "shapes/superquadric_union_mesher.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace gbc {

namespace {

// Expected vertices per unit area per 1/h^2 for marching tetrahedra on the Kuhn split: a
// plane with random normal n crosses lattice edges of integer direction d with density
// |n.d| / h^2, and E|n.d| = |d| / 2; summing |d| over the 7 edge directions (3 axes, 3 face
// diagonals, 1 body diagonal) gives (3 + 3 sqrt 2 + sqrt 3) / 2 = 4.49. Only the first guess
// of the cell size uses it; the passes then correct against the counted vertices.
constexpr double kVerticesPerArea = 4.49;
constexpr int kMaxPasses = 6;
constexpr double kCountTolerance = 0.03;
constexpr int kRootIterations = 12;
constexpr int kProjectionIterations = 5;

// Always-on check for programmer errors (stays in Release builds).
void require(bool condition, const char* what) {
  if (!condition) throw std::logic_error(std::string("mesh_superquadric_union: ") + what);
}

double part_distance(const Superquadric& sq, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = sq.world_to_canonical(p);
  const double scale = sq.canonical_radial_scale(c);
  if (!(scale > 0.0)) return -sq.size().minCoeff();  // the centre itself
  const double norm = c.norm();
  return norm - norm / scale;
}

// Forward-difference gradient of one part's distance; `value` is d at p.
Eigen::Vector3d part_gradient(const Superquadric& sq, const Eigen::Vector3d& p, double value,
                              double step) {
  Eigen::Vector3d g;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d q = p;
    q(axis) += step;
    g(axis) = (part_distance(sq, q) - value) / step;
  }
  return g;
}

struct Grid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double h = 0.0;
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> value;  // phi at the nodes; only the sign (< 0 inside) is relied upon

  long index(int i, int j, int k) const { return i + static_cast<long>(nx) * (j + static_cast<long>(ny) * k); }
  Eigen::Vector3d position(int i, int j, int k) const {
    return origin + h * Eigen::Vector3d(i, j, k);
  }
  // Index offset of cube corner c (bit 0: +x, bit 1: +y, bit 2: +z).
  long corner_offset(int c) const {
    return (c & 1) + static_cast<long>(nx) * (((c >> 1) & 1) + static_cast<long>(ny) * ((c >> 2) & 1));
  }
};

// World bounding box of each part, from a dense parametric sample (the solid's box is its
// surface's box); the evaluation margin covers the sampling gaps.
Eigen::AlignedBox3d part_box(const Superquadric& sq) {
  Eigen::AlignedBox3d box;
  constexpr int kStacks = 48;
  constexpr int kSlices = 96;
  for (int i = 0; i <= kStacks; ++i) {
    const double eta = -M_PI / 2 + M_PI * i / kStacks;
    for (int j = 0; j < kSlices; ++j) box.extend(sq.surface_point(eta, 2.0 * M_PI * j / kSlices));
  }
  return box;
}

// Surface area of one part from a coarse parametric mesh: an upper bound on its share of the
// union's area, used only for the first cell-size guess.
double part_area(const Superquadric& sq) {
  constexpr int kStacks = 24;
  constexpr int kSlices = 48;
  double area = 0.0;
  auto point = [&](int i, int j) {
    return sq.surface_point(-M_PI / 2 + M_PI * i / kStacks, 2.0 * M_PI * j / kSlices);
  };
  for (int i = 0; i < kStacks; ++i) {
    for (int j = 0; j < kSlices; ++j) {
      const Eigen::Vector3d a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1),
                            d = point(i, j + 1);
      area += 0.5 * ((b - a).cross(c - a).norm() + (c - a).cross(d - a).norm());
    }
  }
  return area;
}

Grid evaluate_grid(const std::vector<Superquadric>& parts, const std::vector<Eigen::AlignedBox3d>& boxes,
                   double h, long max_nodes) {
  Eigen::AlignedBox3d all;
  for (const auto& box : boxes) all.extend(box);
  const double margin = 2.0 * h;
  Grid grid;
  grid.h = h;
  grid.origin = all.min() - Eigen::Vector3d::Constant(margin);
  const Eigen::Vector3d extent = all.sizes() + Eigen::Vector3d::Constant(2.0 * margin);
  const double nodes_x = std::ceil(extent.x() / h) + 1.0;
  const double nodes_y = std::ceil(extent.y() / h) + 1.0;
  const double nodes_z = std::ceil(extent.z() / h) + 1.0;
  if (!(nodes_x * nodes_y * nodes_z <= static_cast<double>(max_nodes))) {
    std::ostringstream msg;
    msg << "mesh_superquadric_union: cell size " << h << " m needs a " << nodes_x << " x " << nodes_y
        << " x " << nodes_z << " grid, above max_grid_nodes = " << max_nodes
        << "; use a larger cell_size, fewer target_vertices, or a smaller min_cells_across (the "
           "thinnest part caps the cell at its thickness / min_cells_across)";
    throw std::invalid_argument(msg.str());
  }
  grid.nx = static_cast<int>(nodes_x);
  grid.ny = static_cast<int>(nodes_y);
  grid.nz = static_cast<int>(nodes_z);
  grid.value.assign(static_cast<size_t>(grid.nx) * grid.ny * grid.nz, std::numeric_limits<float>::max());
  // Each part is evaluated only inside its own box plus margin: beyond it the part's distance
  // is positive, so the min over the parts that are evaluated has the right sign everywhere.
  for (size_t p = 0; p < parts.size(); ++p) {
    const Eigen::Vector3d lo = (boxes[p].min() - Eigen::Vector3d::Constant(margin) - grid.origin) / h;
    const Eigen::Vector3d hi = (boxes[p].max() + Eigen::Vector3d::Constant(margin) - grid.origin) / h;
    const int i0 = std::max(0, static_cast<int>(std::floor(lo.x())));
    const int j0 = std::max(0, static_cast<int>(std::floor(lo.y())));
    const int k0 = std::max(0, static_cast<int>(std::floor(lo.z())));
    const int i1 = std::min(grid.nx - 1, static_cast<int>(std::ceil(hi.x())));
    const int j1 = std::min(grid.ny - 1, static_cast<int>(std::ceil(hi.y())));
    const int k1 = std::min(grid.nz - 1, static_cast<int>(std::ceil(hi.z())));
    for (int k = k0; k <= k1; ++k) {
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          const double d = part_distance(parts[p], grid.position(i, j, k));
          float stored = static_cast<float>(d);
          // Keep the sign exact through the float conversion (tiny negatives round to -0).
          if (d < 0.0 && !(stored < 0.0f)) stored = -std::numeric_limits<float>::min();
          float& slot = grid.value[grid.index(i, j, k)];
          slot = std::min(slot, stored);
        }
      }
    }
  }
  return grid;
}

// Calls visit(node, mask, neighbour) for every lattice edge of the Kuhn complex whose ends
// differ in sign, in increasing (node, mask) order. Edges on the grid's far faces are skipped:
// the margin keeps every boundary node outside, so none of them crosses.
template <typename Visit>
void for_each_crossing(const Grid& grid, Visit&& visit) {
  std::array<long, 8> offset{};
  for (int c = 0; c < 8; ++c) offset[c] = grid.corner_offset(c);
  for (int k = 0; k + 1 < grid.nz; ++k) {
    for (int j = 0; j + 1 < grid.ny; ++j) {
      for (int i = 0; i + 1 < grid.nx; ++i) {
        const long n = grid.index(i, j, k);
        const bool inside = grid.value[n] < 0.0f;
        for (int mask = 1; mask < 8; ++mask) {
          const long m = n + offset[mask];
          if ((grid.value[m] < 0.0f) != inside) visit(n, mask, m);
        }
      }
    }
  }
}

long count_crossings(const Grid& grid) {
  long count = 0;
  for_each_crossing(grid, [&](long, int, long) { ++count; });
  return count;
}

Eigen::Vector3d node_position(const Grid& grid, long n) {
  const long i = n % grid.nx;
  const long j = (n / grid.nx) % grid.ny;
  const long k = n / (static_cast<long>(grid.nx) * grid.ny);
  return grid.position(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
}

// Root of phi on the segment from an inside point a to an outside point b by the Illinois
// variant of regula falsi: bracketed, so it always converges, and superlinear on smooth phi.
Eigen::Vector3d find_root(const std::vector<Superquadric>& parts, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b, double tolerance) {
  double fa = superquadric_union_distance(parts, a);
  double fb = superquadric_union_distance(parts, b);
  require(fa < 0.0 && fb >= 0.0, "edge endpoints do not bracket the surface");
  double ta = 0.0, tb = 1.0;
  int side = 0;
  double t = 0.5;
  for (int iteration = 0; iteration < kRootIterations; ++iteration) {
    t = (ta * fb - tb * fa) / (fb - fa);
    const double fm = superquadric_union_distance(parts, a + t * (b - a));
    if (std::abs(fm) <= tolerance) break;
    if (fm < 0.0) {
      ta = t;
      fa = fm;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      tb = t;
      fb = fm;
      if (side == +1) fa *= 0.5;
      side = +1;
    }
  }
  return a + t * (b - a);
}

// Newton steps onto the union surface along the gradient of the nearest part; near a crease
// the nearest part changes between steps, which walks the point onto the crease.
Eigen::Vector3d project(const std::vector<Superquadric>& parts, Eigen::Vector3d x, double tolerance,
                        double step, int* label, double* residual) {
  int nearest = 0;
  double value = superquadric_union_distance(parts, x, &nearest);
  for (int iteration = 0; iteration < kProjectionIterations && std::abs(value) > tolerance; ++iteration) {
    const Eigen::Vector3d g = part_gradient(parts[nearest], x, value, step);
    const double g2 = g.squaredNorm();
    if (!(g2 > 1e-12)) break;
    x -= (value / g2) * g;
    value = superquadric_union_distance(parts, x, &nearest);
  }
  *label = nearest;
  *residual = std::abs(value);
  return x;
}

void check_options(const SuperquadricUnionMeshOptions& options) {
  std::ostringstream bad;
  if (!(std::isfinite(options.cell_size) && options.cell_size >= 0.0)) {
    bad << " cell_size = " << options.cell_size << " (must be finite and >= 0);";
  }
  if (options.cell_size == 0.0 && options.target_vertices < 100) {
    bad << " target_vertices = " << options.target_vertices << " (must be >= 100 without a cell_size);";
  }
  if (!(options.min_cells_across >= 1.0 && std::isfinite(options.min_cells_across))) {
    bad << " min_cells_across = " << options.min_cells_across << " (must be >= 1);";
  }
  if (options.smoothing_iterations < 0) {
    bad << " smoothing_iterations = " << options.smoothing_iterations << " (must be >= 0);";
  }
  if (!(options.smoothing_step > 0.0 && options.smoothing_step <= 1.0)) {
    bad << " smoothing_step = " << options.smoothing_step << " (must be in (0, 1]);";
  }
  if (options.max_grid_nodes < 8) {
    bad << " max_grid_nodes = " << options.max_grid_nodes << " (must be >= 8);";
  }
  const std::string problems = bad.str();
  if (!problems.empty()) {
    throw std::invalid_argument("mesh_superquadric_union:" + problems.substr(0, problems.size() - 1));
  }
}

}  // namespace

double superquadric_union_distance(const std::vector<Superquadric>& parts, const Eigen::Vector3d& p,
                                   int* nearest) {
  require(!parts.empty(), "superquadric_union_distance needs at least one part");
  double best = std::numeric_limits<double>::infinity();
  int best_part = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    const double d = part_distance(parts[i], p);
    if (d < best) {
      best = d;
      best_part = static_cast<int>(i);
    }
  }
  if (nearest != nullptr) *nearest = best_part;
  return best;
}

SuperquadricUnionMesh mesh_superquadric_union(const std::vector<Superquadric>& parts,
                                              const SuperquadricUnionMeshOptions& options) {
  if (parts.empty()) throw std::invalid_argument("mesh_superquadric_union: no parts given");
  check_options(options);

  // ---- Cell size: aim at the target count, never coarser than the thin-part cap.
  std::vector<Eigen::AlignedBox3d> boxes;
  double area = 0.0;
  double thinnest = std::numeric_limits<double>::infinity();
  for (const Superquadric& sq : parts) {
    boxes.push_back(part_box(sq));
    area += part_area(sq);
    thinnest = std::min(thinnest, 2.0 * sq.size().minCoeff());
  }
  const double h_cap = thinnest / options.min_cells_across;
  const bool fixed_cell = options.cell_size > 0.0;
  double h = fixed_cell ? options.cell_size
                        : std::min(h_cap, std::sqrt(kVerticesPerArea * area / options.target_vertices));
  Grid grid;
  int passes = 0;
  for (;;) {
    grid = evaluate_grid(parts, boxes, h, options.max_grid_nodes);
    ++passes;
    if (fixed_cell || passes == kMaxPasses) break;
    const long count = count_crossings(grid);
    const double ratio = static_cast<double>(count) / options.target_vertices;
    if (std::abs(ratio - 1.0) <= kCountTolerance) break;
    if (ratio > 1.0 && h >= h_cap) break;  // capped by the thinnest part: cannot coarsen
    const double next = count == 0 ? 0.25 * h : std::min(h_cap, h * std::sqrt(ratio));
    if (next == h) break;
    h = next;
  }

  // ---- Vertices: one per sign-changing lattice edge, keyed (node * 8 + mask) in sorted order.
  const double root_tolerance = 1e-7 * h;
  std::vector<std::int64_t> keys;
  std::vector<Eigen::Vector3d> positions;
  for_each_crossing(grid, [&](long n, int mask, long m) {
    keys.push_back(static_cast<std::int64_t>(n) * 8 + mask);
    const bool n_inside = grid.value[n] < 0.0f;
    const Eigen::Vector3d pn = node_position(grid, n);
    const Eigen::Vector3d pm = node_position(grid, m);
    positions.push_back(n_inside ? find_root(parts, pn, pm, root_tolerance)
                                 : find_root(parts, pm, pn, root_tolerance));
  });
  auto vertex_of = [&](long node, int mask) {
    const std::int64_t key = static_cast<std::int64_t>(node) * 8 + mask;
    const auto it = std::lower_bound(keys.begin(), keys.end(), key);
    require(it != keys.end() && *it == key, "a crossing tetrahedron edge has no vertex");
    return static_cast<int>(it - keys.begin());
  };

  // ---- Triangles: the six Kuhn tetrahedra of every cube that the surface crosses.
  static constexpr int kPermutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                              {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::vector<Eigen::Vector3i> triangles;
  triangles.reserve(2 * positions.size() + 16);
  std::array<long, 8> corner_offset{};
  for (int c = 0; c < 8; ++c) corner_offset[c] = grid.corner_offset(c);
  for (int k = 0; k + 1 < grid.nz; ++k) {
    for (int j = 0; j + 1 < grid.ny; ++j) {
      for (int i = 0; i + 1 < grid.nx; ++i) {
        const long n = grid.index(i, j, k);
        int inside_corners = 0;
        for (int c = 0; c < 8; ++c) inside_corners += grid.value[n + corner_offset[c]] < 0.0f;
        if (inside_corners == 0 || inside_corners == 8) continue;
        const Eigen::Vector3d base = grid.position(i, j, k);
        for (const auto& perm : kPermutations) {
          // Tetrahedron corners along the monotone path 0 -> e_p0 -> e_p0 + e_p1 -> (1,1,1):
          // every edge joins corner t[a] to t[b] (a < b) with t[a] a subset of t[b].
          const int t[4] = {0, 1 << perm[0], (1 << perm[0]) | (1 << perm[1]), 7};
          bool in[4];
          Eigen::Vector3d corner[4];
          int count = 0;
          for (int q = 0; q < 4; ++q) {
            in[q] = grid.value[n + corner_offset[t[q]]] < 0.0f;
            count += in[q];
            corner[q] = base + grid.h * Eigen::Vector3d(t[q] & 1, (t[q] >> 1) & 1, (t[q] >> 2) & 1);
          }
          if (count == 0 || count == 4) continue;
          auto edge_vertex = [&](int a, int b) {
            if (a > b) std::swap(a, b);
            return vertex_of(n + corner_offset[t[a]], t[b] & ~t[a]);
          };
          auto midpoint = [&](int a, int b) { return 0.5 * (corner[a] + corner[b]); };
          if (count == 1 || count == 3) {
            // One corner separated from the other three: a triangle on its three edges.
            const bool lone_inside = count == 1;
            int lone = 0;
            while (in[lone] != lone_inside) ++lone;
            int other[3], m = 0;
            for (int q = 0; q < 4; ++q) {
              if (q != lone) other[m++] = q;
            }
            const Eigen::Vector3d others = (corner[other[0]] + corner[other[1]] + corner[other[2]]) / 3.0;
            const Eigen::Vector3d outward = lone_inside ? others - corner[lone] : corner[lone] - others;
            const Eigen::Vector3d m0 = midpoint(lone, other[0]);
            const Eigen::Vector3d normal = (midpoint(lone, other[1]) - m0).cross(midpoint(lone, other[2]) - m0);
            Eigen::Vector3i tri(edge_vertex(lone, other[0]), edge_vertex(lone, other[1]),
                                edge_vertex(lone, other[2]));
            if (normal.dot(outward) < 0.0) std::swap(tri(1), tri(2));
            triangles.push_back(tri);
          } else {
            // Two inside (i0, i1), two outside (o0, o1): a quad on the four mixed edges.
            int ins[2], outs[2], ni = 0, no = 0;
            for (int q = 0; q < 4; ++q) {
              if (in[q]) {
                ins[ni++] = q;
              } else {
                outs[no++] = q;
              }
            }
            // Cycle A B C D = (i0,o0) (i0,o1) (i1,o1) (i1,o0); its midpoints form a parallelogram.
            const std::pair<int, int> cycle[4] = {
                {ins[0], outs[0]}, {ins[0], outs[1]}, {ins[1], outs[1]}, {ins[1], outs[0]}};
            Eigen::Vector3d mid[4];
            int vid[4];
            for (int q = 0; q < 4; ++q) {
              mid[q] = midpoint(cycle[q].first, cycle[q].second);
              vid[q] = edge_vertex(cycle[q].first, cycle[q].second);
            }
            const Eigen::Vector3d outward = corner[outs[0]] + corner[outs[1]] - corner[ins[0]] - corner[ins[1]];
            if ((mid[2] - mid[0]).cross(mid[3] - mid[1]).dot(outward) < 0.0) std::swap(vid[1], vid[3]);
            // Split along the shorter diagonal of the actual quad (better triangles).
            const double ac = (positions[vid[0]] - positions[vid[2]]).squaredNorm();
            const double bd = (positions[vid[1]] - positions[vid[3]]).squaredNorm();
            if (ac <= bd) {
              triangles.emplace_back(vid[0], vid[1], vid[2]);
              triangles.emplace_back(vid[0], vid[2], vid[3]);
            } else {
              triangles.emplace_back(vid[1], vid[2], vid[3]);
              triangles.emplace_back(vid[1], vid[3], vid[0]);
            }
          }
        }
      }
    }
  }

  const int num_vertices = static_cast<int>(positions.size());
  const double gradient_step = 1e-4 * h;
  const double projection_tolerance = 1e-7 * h;
  std::vector<int> label(num_vertices, 0);
  std::vector<double> residual(num_vertices, 0.0);
  for (int v = 0; v < num_vertices; ++v) {
    residual[v] = std::abs(superquadric_union_distance(parts, positions[v], &label[v]));
  }

  // ---- Tangential smoothing + reprojection (Jacobi rounds over a compact neighbour list).
  if (options.smoothing_iterations > 0 && num_vertices > 0) {
    std::vector<std::int64_t> edges;
    edges.reserve(6 * triangles.size());
    for (const Eigen::Vector3i& tri : triangles) {
      for (int c = 0; c < 3; ++c) {
        const std::int64_t a = tri(c), b = tri((c + 1) % 3);
        edges.push_back(a * num_vertices + b);
        edges.push_back(b * num_vertices + a);
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<int> start(num_vertices + 1, 0);
    std::vector<int> neighbour(edges.size());
    for (size_t e = 0; e < edges.size(); ++e) {
      ++start[edges[e] / num_vertices + 1];
      neighbour[e] = static_cast<int>(edges[e] % num_vertices);
    }
    for (int v = 0; v < num_vertices; ++v) start[v + 1] += start[v];

    std::vector<Eigen::Vector3d> next(num_vertices);
    for (int round = 0; round < options.smoothing_iterations; ++round) {
      for (int v = 0; v < num_vertices; ++v) {
        const Eigen::Vector3d& x = positions[v];
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (int e = start[v]; e < start[v + 1]; ++e) mean += positions[neighbour[e]];
        mean /= std::max(1, start[v + 1] - start[v]);
        const Superquadric& sq = parts[label[v]];
        const double value = part_distance(sq, x);
        Eigen::Vector3d normal = part_gradient(sq, x, value, gradient_step);
        const double length = normal.norm();
        Eigen::Vector3d move = mean - x;
        if (length > 1e-12) {
          normal /= length;
          move -= move.dot(normal) * normal;  // tangential only: the surface does not shrink
        }
        next[v] = project(parts, x + options.smoothing_step * move, projection_tolerance,
                          gradient_step, &label[v], &residual[v]);
      }
      positions.swap(next);
    }
  }

  // ---- Assemble, label faces, check orientation against the implicit gradient.
  SuperquadricUnionMesh result;
  Eigen::MatrixXd vertices(num_vertices, 3);
  for (int v = 0; v < num_vertices; ++v) vertices.row(v) = positions[v].transpose();
  Eigen::MatrixXi faces(static_cast<Eigen::Index>(triangles.size()), 3);
  result.face_labels.resize(faces.rows());
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector3i& tri = triangles[f];
    faces.row(f) = tri.transpose();
    const int la = label[tri(0)], lb = label[tri(1)], lc = label[tri(2)];
    const Eigen::Vector3d centroid = (positions[tri(0)] + positions[tri(1)] + positions[tri(2)]) / 3.0;
    if (la == lb || la == lc) {
      result.face_labels(f) = la;
    } else if (lb == lc) {
      result.face_labels(f) = lb;
    } else {
      superquadric_union_distance(parts, centroid, &result.face_labels(f));
    }
    const Superquadric& sq = parts[result.face_labels(f)];
    const Eigen::Vector3d face_normal =
        (positions[tri(1)] - positions[tri(0)]).cross(positions[tri(2)] - positions[tri(0)]);
    const double value = part_distance(sq, centroid);
    if (face_normal.dot(part_gradient(sq, centroid, value, gradient_step)) < 0.0) {
      ++result.flipped_faces;
    }
  }
  result.vertex_labels = Eigen::Map<const Eigen::VectorXi>(label.data(), num_vertices);
  result.mesh = TriangleMesh(std::move(vertices), std::move(faces));
  result.cell_size = h;
  result.grid_nodes = Eigen::Vector3i(grid.nx, grid.ny, grid.nz);
  result.grid_passes = passes;
  result.max_residual = residual.empty() ? 0.0 : *std::max_element(residual.begin(), residual.end());
  return result;
}

}  // namespace gbc
