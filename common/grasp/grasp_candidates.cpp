#include "grasp/grasp_candidates.h"

namespace gbc {

GraspCandidates::GraspCandidates(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                 const Eigen::Ref<const Eigen::MatrixXd>& normals,
                                 const Eigen::Vector3d& center_of_mass, const WrenchOptions& wrenches,
                                 int part)
    : positions_(positions), normals_(normals), center_of_mass_(center_of_mass), wrenches_(wrenches),
      part_(part) {
  // Validates shapes, finiteness, normals and options.
  candidate_wrenches(positions_, normals_, center_of_mass_, wrenches_, edge_wrenches_, normal_wrenches_);
  normals_.rowwise().normalize();
}

}  // namespace gbc
