# Tests of common/superquadric (explicit list).
gbc_add_test(superquadric_test SOURCES superquadric_test.cpp)
