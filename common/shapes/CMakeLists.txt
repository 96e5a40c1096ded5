# Sources of common/shapes (explicit list).
target_sources(gbc_common PRIVATE
  uv_sphere.cpp
)
