# The core library: every algorithm as plain C++ over Eigen types; no DDS, no generated types.
# Each subfolder appends its explicit source list to this one target.
add_library(gbc_common STATIC)
target_include_directories(gbc_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gbc_common
  PUBLIC Eigen3::Eigen
  PRIVATE gbc_warnings assimp::assimp)
set_target_properties(gbc_common PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(mesh)
add_subdirectory(geometry)
add_subdirectory(superquadric)
add_subdirectory(shapes)
add_subdirectory(segmentation)
add_subdirectory(grasp)
add_subdirectory(classify)
add_subdirectory(pipeline)
add_subdirectory(config)
add_subdirectory(viz)
