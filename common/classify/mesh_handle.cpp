#include "classify/mesh_handle.h"

#include <chrono>

#include "classify/part_code.h"
#include "classify/training_features.h"

namespace gbc {

namespace {
double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

MeshHandle find_mesh_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices, MeshSegmentation segmentation,
                            const HandleClassifier& classifier, const SuperquadricFitOptions& fit) {
  MeshHandle out;
  out.segmentation = std::move(segmentation);
  auto t = std::chrono::steady_clock::now();
  out.fits = fit_mesh_parts(vertices, out.segmentation.vertex_labels, out.segmentation.num_parts(), fit);
  out.seconds_fitting = since(t);
  t = std::chrono::steady_clock::now();
  std::vector<Superquadric> models;
  for (const SuperquadricFitResult& f : out.fits) models.push_back(f.superquadric);
  out.codes = code_parts(models);
  out.choice = classifier.choose(out.codes);
  out.seconds_classification = since(t);
  return out;
}

MeshHandle find_mesh_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                            const Eigen::Ref<const Eigen::MatrixXi>& faces, const HandleClassifier& classifier,
                            const MeshHandleOptions& options) {
  const auto t = std::chrono::steady_clock::now();
  MeshSegmentation s = segment_chen(vertices, faces, options.segmentation);
  const double seconds = since(t);
  MeshHandle out = find_mesh_handle(vertices, std::move(s), classifier, options.fit);
  out.seconds_segmentation = seconds;
  return out;
}

}  // namespace gbc
