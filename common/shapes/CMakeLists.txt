# Sources of common/shapes (explicit list).
target_sources(gbc_common PRIVATE
  uv_sphere.cpp
  superquadric_union_mesher.cpp
  gaussian_noise.cpp
  synthetic_object.cpp
  named_objects.cpp
)
