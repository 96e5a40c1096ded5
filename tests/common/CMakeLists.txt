add_subdirectory(mesh)
add_subdirectory(geometry)
add_subdirectory(superquadric)
add_subdirectory(shapes)
