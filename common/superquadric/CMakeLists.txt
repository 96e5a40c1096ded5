# Sources of common/superquadric (explicit list).
target_sources(gbc_common PRIVATE
  superquadric.cpp
  superquadric_deformation.cpp
  superquadric_mesh.cpp
  superquadric_shape.cpp
  superquadric_sampling.cpp
  superquadric_least_squares.cpp
  superquadric_fit_result.cpp
  superquadric_parameter_error.cpp
  fit_superquadric.cpp
  fit_superquadric_solina.cpp
)
