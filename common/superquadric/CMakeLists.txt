# Sources of common/superquadric (explicit list).
target_sources(gbc_common PRIVATE
  superquadric.cpp
  superquadric_deformation.cpp
  superquadric_mesh.cpp
)
