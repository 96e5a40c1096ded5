# Tests of common/mesh (explicit list).
gbc_add_test(mesh_topology_test SOURCES mesh_topology_test.cpp)
gbc_add_test(triangle_box_tree_test SOURCES triangle_box_tree_test.cpp)
gbc_add_test(hidden_faces_test SOURCES hidden_faces_test.cpp)
gbc_add_test(vertex_normals_test SOURCES vertex_normals_test.cpp)
gbc_add_test(clean_mesh_test SOURCES clean_mesh_test.cpp)
gbc_add_test(orient_faces_test SOURCES orient_faces_test.cpp)
gbc_add_test(load_mesh_test SOURCES load_mesh_test.cpp LIBS assimp::assimp)
gbc_add_test(read_labeled_ply_test SOURCES read_labeled_ply_test.cpp)
