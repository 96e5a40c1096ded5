# Sources of common/mesh (explicit list).
target_sources(gbc_common PRIVATE
  triangle_mesh.cpp
  mass_properties.cpp
)
