#include "shapes/gaussian_noise.h"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "mesh/vertex_normals.h"

namespace gbc {

namespace {

// Standard normal deviates by the Box-Muller transform over a fully specified engine, so the
// sequence is the same with every standard library.
class StandardNormal {
 public:
  explicit StandardNormal(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // u1 in (0, 1] so log(u1) is finite; 53 random bits each.
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    const double radius = std::sqrt(-2.0 * std::log(u1));
    spare_ = radius * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return radius * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace

Eigen::MatrixXd add_gaussian_noise(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                   const Eigen::Ref<const Eigen::MatrixXi>& faces, double sigma,
                                   NoiseDirection direction, std::uint64_t seed) {
  if (!(std::isfinite(sigma) && sigma >= 0.0)) {
    std::ostringstream msg;
    msg << "add_gaussian_noise: sigma = " << sigma << " m (must be finite and >= 0)";
    throw std::invalid_argument(msg.str());
  }
  Eigen::MatrixXd noisy = vertices;
  if (sigma == 0.0) return noisy;
  StandardNormal normal(seed);
  if (direction == NoiseDirection::kNormal) {
    const Eigen::MatrixXd normals = compute_vertex_normals(vertices, faces);
    for (Eigen::Index v = 0; v < noisy.rows(); ++v) {
      noisy.row(v) += sigma * normal() * normals.row(v);
    }
  } else {
    for (Eigen::Index v = 0; v < noisy.rows(); ++v) {
      for (int c = 0; c < 3; ++c) noisy(v, c) += sigma * normal();
    }
  }
  return noisy;
}

}  // namespace gbc
