# Tests of common/segmentation (explicit list).
gbc_add_test(segmentation_metrics_test SOURCES segmentation_metrics_test.cpp)
gbc_add_test(region_merging_test SOURCES region_merging_test.cpp)
gbc_add_test(surface_closest_point_test SOURCES surface_closest_point_test.cpp)
gbc_add_test(patch_features_test SOURCES patch_features_test.cpp)
gbc_add_test(taubin_smoothing_test SOURCES taubin_smoothing_test.cpp)
gbc_add_test(chen_segmentation_test SOURCES chen_segmentation_test.cpp)
gbc_add_test(zhang_segmentation_test SOURCES zhang_segmentation_test.cpp)
gbc_add_test(segmentation_benchmark_test SOURCES segmentation_benchmark_test.cpp)
gbc_add_bench(segmentation_bench SOURCES segmentation_bench.cpp)

# Peer benchmark: CGAL's Shape Diameter Function segmentation on the same meshes. Only when
# CGAL is installed, never built by default (EXCLUDE_FROM_ALL) and never on the product's path.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(cgal_sdf_peer_bench EXCLUDE_FROM_ALL cgal_sdf_peer_bench.cpp)
  target_link_libraries(cgal_sdf_peer_bench PRIVATE gbc_common CGAL::CGAL)
endif()
