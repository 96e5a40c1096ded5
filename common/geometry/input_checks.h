#pragma once

// Internal to common/geometry: argument checks shared by the geometry functions.
// Not part of the public API.

#include <Eigen/Core>

namespace gbc {
namespace geometry_detail {

/// Throws std::invalid_argument naming `caller` and the offending value when `vertices` is not
/// #V x 3 with finite coordinates or `faces` is not #F x 3 with indices in [0, #V). Bad user
/// data, so it is always checked (O(V + F), negligible next to any geometry pass).
void check_mesh_arrays(const char* caller, const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                       const Eigen::Ref<const Eigen::MatrixXi>& faces);

/// Always-on invariant check for programmer errors (not assert: it stays in Release builds).
/// Throws std::logic_error with `what` when `condition` is false.
void require(bool condition, const char* what);

}  // namespace geometry_detail
}  // namespace gbc
