# Sources of common/geometry (explicit list).
