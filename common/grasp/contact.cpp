#include "grasp/contact.h"

#include <sstream>
#include <stdexcept>

namespace gbc {

namespace {
std::string format(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}
}  // namespace

Contact::Contact(const Eigen::Vector3d& position, const Eigen::Vector3d& normal, int part)
    : position_(position), normal_(normal), part_(part) {
  if (!position.allFinite()) {
    throw std::invalid_argument("Contact: position is not finite: " + format(position));
  }
  if (!normal.allFinite()) {
    throw std::invalid_argument("Contact: normal is not finite: " + format(normal));
  }
  const double length = normal.norm();
  if (length < 1e-12) {
    throw std::invalid_argument("Contact: normal has (near) zero length: " + format(normal));
  }
  normal_ /= length;
}

}  // namespace gbc
