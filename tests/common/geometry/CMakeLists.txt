# Tests of common/geometry (explicit list).
gbc_add_test(vertex_adjacency_test SOURCES vertex_adjacency_test.cpp)
gbc_add_test(k_ring_test SOURCES k_ring_test.cpp)
gbc_add_test(mean_edge_length_test SOURCES mean_edge_length_test.cpp)
gbc_add_test(gaussian_curvature_test SOURCES gaussian_curvature_test.cpp)
gbc_add_test(concaveness_test SOURCES concaveness_test.cpp)
gbc_add_test(star_sums_test SOURCES star_sums_test.cpp)
gbc_add_test(ring_features_test SOURCES ring_features_test.cpp)
gbc_add_bench(ring_features_bench SOURCES ring_features_bench.cpp)
