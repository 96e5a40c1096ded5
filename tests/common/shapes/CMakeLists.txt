# Tests of common/shapes (explicit list).
gbc_add_test(uv_sphere_test SOURCES uv_sphere_test.cpp)
