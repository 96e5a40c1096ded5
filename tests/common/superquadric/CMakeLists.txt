# Tests of common/superquadric (explicit list).
gbc_add_test(superquadric_test SOURCES superquadric_test.cpp)
gbc_add_test(superquadric_measures_test SOURCES superquadric_measures_test.cpp)
gbc_add_test(fit_superquadric_test SOURCES fit_superquadric_test.cpp)
gbc_add_bench(bench_fit SOURCES fit_bench.cpp)
