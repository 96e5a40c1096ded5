# Sources of common/mesh (explicit list).
target_sources(gbc_common PRIVATE
  triangle_mesh.cpp
  mass_properties.cpp
  box_tree.cpp
  triangle_box_tree.cpp
  hidden_faces.cpp
  face_samples.cpp
  mesh_topology.cpp
  vertex_normals.cpp
  clean_mesh.cpp
  orient_faces.cpp
  length_unit.cpp
  mesh_intake_error.cpp
  mesh_file_scan.cpp
  mesh_report.cpp
  read_mesh_file.cpp
  intake_mesh.cpp
  load_mesh.cpp
  write_ply.cpp
  read_labeled_ply.cpp
)
# mesh_file_scan.cpp reads glTF's JSON to refuse what assimp cannot read safely.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(gbc_common PRIVATE nlohmann_json::nlohmann_json)
