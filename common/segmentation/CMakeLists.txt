# Sources of common/segmentation (explicit list).
target_sources(gbc_common PRIVATE
  segmentation_metrics.cpp
  mesh_segmentation.cpp
  region_merging.cpp
  segmentation_steps.cpp
  patch_features.cpp
  taubin_smoothing.cpp
  chen_segmentation.cpp
  zhang_segmentation.cpp
  surface_closest_point.cpp
  segmentation_benchmark.cpp
)
