# Tests of common/mesh (explicit list).
