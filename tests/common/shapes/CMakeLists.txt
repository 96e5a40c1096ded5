# Tests of common/shapes (explicit list).
gbc_add_test(uv_sphere_test SOURCES uv_sphere_test.cpp)
gbc_add_test(superquadric_union_mesher_test SOURCES superquadric_union_mesher_test.cpp)
gbc_add_test(named_objects_test SOURCES named_objects_test.cpp)
gbc_add_test(gaussian_noise_test SOURCES gaussian_noise_test.cpp)
