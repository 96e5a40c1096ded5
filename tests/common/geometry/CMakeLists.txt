# Tests of common/geometry (explicit list).
