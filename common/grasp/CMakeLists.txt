# Sources of common/grasp (explicit list): contacts, wrenches, force-closure tests, certificate,
# synthesis. qhull (reentrant) is on the product path, linked privately.
find_package(Qhull REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED)  # hand models (deploy/hands/*.yaml)
target_sources(gbc_common PRIVATE
  contact.cpp
  contact_wrenches.cpp
  wrench_determinants.cpp
  three_finger_volumes.cpp
  force_cone.cpp
  positive_dependency.cpp
  wrench_basis.cpp
  new_force_closure.cpp
  hull_force_closure.cpp
  force_closure_certificate.cpp
  grasp_random.cpp
  grasp_candidates.cpp
  grasp_planner.cpp
  hand_model.cpp
  hand_grasp.cpp
)
target_link_libraries(gbc_common PRIVATE Qhull::qhull_r yaml-cpp)
