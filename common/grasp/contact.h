#pragma once

#include <Eigen/Core>

namespace gbc {

/// A hard-finger point contact on the object's surface (thesis 4.3.2: objects are points with
/// normals, fingers are hard, contacts are frictional points).
///
/// Invariants: `position()` is finite (metres, object frame); `normal()` is the OUTWARD unit
/// surface normal at that point (finite, norm 1 to rounding). The finger pushes INTO the object,
/// i.e. its force has a negative component along `normal()` (see contact_wrenches.h).
class Contact {
 public:
  /// @param position contact point, metres, object frame.
  /// @param normal   outward surface normal, any positive length (normalised here).
  /// @param part     part label of the point (e.g. the handle's segment id); -1 when unknown.
  /// @throws std::invalid_argument if a coordinate is NaN or infinite or the normal's length is
  ///         below 1e-12; the message gives the offending vector.
  explicit Contact(const Eigen::Vector3d& position, const Eigen::Vector3d& normal, int part = -1);

  const Eigen::Vector3d& position() const { return position_; }
  const Eigen::Vector3d& normal() const { return normal_; }
  int part() const { return part_; }

 private:
  Eigen::Vector3d position_;
  Eigen::Vector3d normal_;
  int part_;
};

}  // namespace gbc
