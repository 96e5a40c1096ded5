# Sources of common/geometry (explicit list).
target_sources(gbc_common PRIVATE
  input_checks.cpp
  vertex_adjacency.cpp
  k_ring.cpp
  face_geometry.cpp
  mean_edge_length.cpp
  gaussian_curvature.cpp
  concaveness.cpp
  star_sums.cpp
  ring_features.cpp
)
# ring_features.cpp splits its pass over std::thread.
target_link_libraries(gbc_common PRIVATE Threads::Threads)
