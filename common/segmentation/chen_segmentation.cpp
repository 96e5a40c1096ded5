#include "segmentation/chen_segmentation.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/face_geometry.h"
#include "geometry/ring_features.h"
#include "geometry/vertex_adjacency.h"
#include "segmentation/patch_features.h"
#include "segmentation/region_merging.h"
#include "segmentation/segmentation_steps.h"

namespace gbc {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void check_options(const ChenSegmentationOptions& o) {
  auto bad = [](const char* field, double value) {
    throw std::invalid_argument(std::string("segment_chen: ") + field + " out of range: " +
                                std::to_string(value));
  };
  if (o.rings < 0 || o.rings > 64) bad("rings (0..64)", o.rings);
  if (!(o.patch_radius_fraction > 0.0 && o.patch_radius_fraction <= 1.0)) {
    bad("patch_radius_fraction (0, 1]", o.patch_radius_fraction);
  }
  if (!(o.min_coherence >= 0.0 && o.min_coherence <= 1.0)) bad("min_coherence [0, 1]", o.min_coherence);
  if (!(o.fallback_max_boundary_ratio > 0.0 && o.fallback_max_boundary_ratio <= 1.0)) {
    bad("fallback_max_boundary_ratio (0, 1]", o.fallback_max_boundary_ratio);
  }
  if (!(o.saddle_balance >= 0.0 && o.saddle_balance <= 1.0)) bad("saddle_balance [0, 1]", o.saddle_balance);
  if (!(o.max_boundary_fraction > 0.0 && o.max_boundary_fraction <= 1.0)) {
    bad("max_boundary_fraction (0, 1]", o.max_boundary_fraction);
  }
  if (o.max_rings < 1 || o.max_rings > 64) bad("max_rings (1..64)", o.max_rings);
  if (!(o.noise_spread_limit >= 0.0)) bad("noise_spread_limit (>= 0)", o.noise_spread_limit);
  if (!(o.concaveness_threshold >= 0.0) || !std::isfinite(o.concaveness_threshold)) {
    bad("concaveness_threshold (>= 0)", o.concaveness_threshold);
  }
  if (!(o.curvature_threshold >= 0.0) || !std::isfinite(o.curvature_threshold)) {
    bad("curvature_threshold (>= 0)", o.curvature_threshold);
  }
  if (!(o.min_part_area_fraction >= 0.0 && o.min_part_area_fraction < 1.0)) {
    bad("min_part_area_fraction [0, 1)", o.min_part_area_fraction);
  }
  if (o.threads < 0) bad("threads (>= 0)", o.threads);
}

}  // namespace

int ring_count_for_density(int num_vertices) {
  const double k = std::round(std::sqrt(std::max(num_vertices, 0) / 5000.0));
  return static_cast<int>(std::clamp(k, 1.0, 6.0));
}

MeshSegmentation segment_chen(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                              const Eigen::Ref<const Eigen::MatrixXi>& faces,
                              const ChenSegmentationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_options(options);
  if (faces.rows() == 0 || vertices.rows() == 0) {
    throw std::invalid_argument("segment_chen: the mesh is empty (" +
                                std::to_string(vertices.rows()) + " vertices, " +
                                std::to_string(faces.rows()) + " faces)");
  }
  const FaceGeometry geometry = compute_face_geometry(vertices, faces);  // validates the arrays
  const VertexAdjacency adjacency = build_vertex_adjacency(faces, static_cast<int>(vertices.rows()));
  const int n = adjacency.num_vertices();

  SegmentationDiagnostics d;
  d.method = "chen";
  std::vector<int> component;
  d.components = segmentation_detail::label_components(adjacency, component);
  const Eigen::VectorXd cell_area = segmentation_detail::vertex_cell_areas(adjacency, geometry);
  std::vector<unsigned char> is_boundary(static_cast<size_t>(n), 0);
  Eigen::VectorXd measure(n);  // dimensionless concaveness d_s / scale
  Eigen::VectorXd curvature(n);  // 1/m^2
  Eigen::VectorXd scale(n);    // m: the neighbourhood's radius at every vertex
  std::vector<unsigned char> valid(static_cast<size_t>(n), 1);
  Eigen::VectorXd weaker_curvature;  // 1/m, quadric-fit patch only: min |principal curvature|
  const double saddle_scale = options.saddle_balance * std::sqrt(options.curvature_threshold);
  const double total_area = cell_area.sum();
  // Boundary (plateau) vertices: concave or hyperbolic at the neighbourhood's own scale.
  // Returns the fraction of the surface area they cover.
  auto classify = [&]() {
    d.concave_vertices = 0;
    d.hyperbolic_vertices = 0;
    double boundary_area = 0.0;
    for (int v = 0; v < n; ++v) {
      is_boundary[static_cast<size_t>(v)] = 0;
      if (scale(v) <= 0.0) continue;
      const bool concave = valid[static_cast<size_t>(v)] && measure(v) > options.concaveness_threshold;
      const bool hyperbolic = options.use_curvature &&
                              -curvature(v) * scale(v) * scale(v) > options.curvature_threshold &&
                              (weaker_curvature.size() == 0 || weaker_curvature(v) * scale(v) > saddle_scale);
      d.concave_vertices += concave;
      d.hyperbolic_vertices += hyperbolic;
      if (concave || hyperbolic) {
        is_boundary[static_cast<size_t>(v)] = 1;
        boundary_area += cell_area(v);
      }
    }
    return total_area > 0.0 ? boundary_area / total_area : 0.0;
  };
  // Geodesic radius patch: a fixed fraction of the object's own size, sqrt(area) of the
  // vertex's component, whatever its tessellation (see patch_radius_fraction).
  auto patch_features = [&](bool curvature_from_fit) {
    d.rings = 0;
    d.patch_curvature_from_fit = curvature_from_fit;
    std::vector<double> component_area(static_cast<size_t>(d.components), 0.0);
    for (int v = 0; v < n; ++v) component_area[static_cast<size_t>(component[static_cast<size_t>(v)])] += cell_area(v);
    Eigen::VectorXd radius_of(n);
    for (int v = 0; v < n; ++v) {
      radius_of(v) = options.patch_radius_fraction *
                     std::sqrt(component_area[static_cast<size_t>(component[static_cast<size_t>(v)])]);
      d.patch_radius = std::max(d.patch_radius, radius_of(v));
    }
    PatchFeaturesOptions patch_options;
    patch_options.threads = options.threads;
    const PatchFeatures pf = compute_patch_features(vertices, faces, adjacency, geometry, radius_of, patch_options);
    d.patch_samples = pf.num_samples;
    d.mean_patch_vertices = pf.mean_patch_vertices;
    if (curvature_from_fit) {
      // A saddle only when the weaker principal curvature is significant too (see
      // saddle_balance): a strongly bent thin handle would otherwise turn its noise along the
      // axis into a saddle of large |K|.
      curvature = pf.fit_curvature;
      weaker_curvature.resize(n);
      for (int v = 0; v < n; ++v) {
        weaker_curvature(v) = std::min(std::abs(pf.fit_principal_min(v)), std::abs(pf.fit_principal_max(v)));
      }
    } else {
      curvature = pf.curvature;
      weaker_curvature.resize(0);
    }
    scale = pf.scale;
    d.incoherent_vertices = 0;
    for (int v = 0; v < n; ++v) {
      measure(v) = scale(v) > 0.0 ? pf.concaveness(v) / scale(v) : 0.0;
      valid[static_cast<size_t>(v)] = pf.coherence(v) >= options.min_coherence;
      d.incoherent_vertices += !valid[static_cast<size_t>(v)];
    }
    d.concaveness_spread = segmentation_detail::median_absolute_deviation(measure);
    return classify();
  };
  if (options.rings == 0 && options.neighbourhood == ChenNeighbourhood::kRadiusPatch) {
    d.boundary_area_fraction = patch_features(options.curvature_from_fit);
  } else {
    d.rings_from_density = options.rings == 0;
    const Eigen::VectorXd radius = segmentation_detail::one_ring_radius(vertices, adjacency, geometry);
    d.rings = options.rings > 0 ? options.rings
                                : std::min(ring_count_for_density(n), options.max_rings);
    RingFeaturesOptions ring_options;
    ring_options.boundary = BoundaryCurvature::kZero;  // an open rim is not a part boundary
    ring_options.threads = options.threads;
    auto features_at = [&](int rings) {
      ring_options.rings = rings;
      const RingFeatures features = compute_ring_features(vertices, faces, adjacency, geometry, ring_options);
      for (int v = 0; v < n; ++v) {
        scale(v) = rings * radius(v);
        measure(v) = scale(v) > 0.0 ? features.concaveness(v) / scale(v) : 0.0;
      }
      curvature = features.curvature;
      d.concaveness_spread = segmentation_detail::median_absolute_deviation(measure);
    };
    features_at(d.rings);
    // Noise makes d_s flicker around the threshold everywhere; a wider ring averages it out
    // (thesis 5.1.1: 3 rings for a coarse, noisy reconstructed object).
    while (d.rings_from_density && d.rings < options.max_rings && options.noise_spread_limit > 0.0 &&
           d.concaveness_spread > options.noise_spread_limit * options.concaveness_threshold) {
      features_at(++d.rings);
    }
    d.boundary_area_fraction = classify();
    // Plateaus are the thin bands between parts (Chen & Georganas' watershed); when they cover
    // most of the surface the rings reach past the features of the parts themselves (a CAD
    // mesh whose vertices crowd in fans and fillets has more of them than its size calls for,
    // e.g. the workshop hammer: 3 rings from its 58k vertices, 88 % boundary): narrow them.
    while (d.rings_from_density && d.rings > 1 && d.boundary_area_fraction > options.max_boundary_fraction) {
      features_at(--d.rings);
      d.boundary_area_fraction = classify();
      ++d.rings_narrowed;
    }
    // Still mostly boundary at one ring: the vertices are noisier than the one-ring can tell
    // from folds (thesis 5.1.1's noisy reconstructions). Sum the features over a disc of the
    // object's own scale instead, curvature by a quadric fit (a fit averages the noise out
    // where angle deficits only telescope to a noisy rim), and keep it if its plateaus are
    // much thinner: noise scattered over the surface vanishes from them (noisy synthetic
    // objects: to 0.15-0.67 of the one-ring's), real creases do not (the CAD screwdriver,
    // 60 % boundary at one ring: 0.93 of it).
    if (d.rings_from_density && options.noise_fallback &&
        d.boundary_area_fraction > options.max_boundary_fraction) {
      const double ring_fraction = d.boundary_area_fraction;
      const int rings = d.rings;
      const double patch_fraction = patch_features(true);
      if (patch_fraction < options.fallback_max_boundary_ratio * ring_fraction) {
        d.boundary_area_fraction = patch_fraction;
        d.noise_fallback = true;
      } else {  // back to the rings
        std::fill(valid.begin(), valid.end(), 1);
        weaker_curvature.resize(0);
        d.rings = rings;
        d.patch_radius = 0.0;
        d.patch_samples = 0;
        d.mean_patch_vertices = 0.0;
        d.incoherent_vertices = 0;
        features_at(rings);
        d.boundary_area_fraction = classify();
      }
    }
  }
  d.seconds_features = seconds_since(start);
  const auto regions_start = std::chrono::steady_clock::now();
  d.boundary_vertices = static_cast<int>(std::count(is_boundary.begin(), is_boundary.end(), 1));
  d.concaveness_threshold = options.concaveness_threshold;
  d.curvature_threshold = options.curvature_threshold;

  std::vector<int> labels;
  const int basins = segmentation_detail::label_basins(adjacency, is_boundary, labels);
  const int extra = segmentation_detail::erode_plateaus(vertices, adjacency, labels, basins);
  d.regions_before_merging = basins + extra;
  d.seconds_regions = seconds_since(regions_start);

  const auto merge_start = std::chrono::steady_clock::now();
  Eigen::VectorXi region = Eigen::Map<const Eigen::VectorXi>(labels.data(), n);
  RegionMergingOptions merging;
  merging.min_area_fraction = options.min_part_area_fraction;
  const RegionMergingResult merged = merge_small_regions(
      vertices, faces, cell_area, region, merging);
  d.merges = merged.merges;
  MeshSegmentation result = build_mesh_segmentation(vertices, faces, region);
  d.regions_after_merging = result.num_parts();
  d.seconds_merging = seconds_since(merge_start);
  d.seconds_total = seconds_since(start);
  result.diagnostics = d;
  return result;
}

}  // namespace gbc
