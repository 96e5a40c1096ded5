#include "classify/mesh_handle.h"

#include <chrono>

#include "classify/part_code.h"

namespace gbc {

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

MeshHandle model_and_choose(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                            const Eigen::Ref<const Eigen::MatrixXi>& faces, const Eigen::VectorXi* face_labels,
                            MeshSegmentation segmentation, const HandleClassifier& classifier,
                            const PartModelOptions& part, const SuperquadricFitOptions& fit) {
  MeshHandle out;
  out.segmentation = std::move(segmentation);
  auto t = std::chrono::steady_clock::now();
  const std::vector<PartModel> models =
      model_mesh_parts(vertices, faces, out.segmentation.vertex_labels,
                       face_labels ? *face_labels : out.segmentation.face_labels, out.segmentation.num_parts(), part,
                       fit);
  for (const PartModel& m : models) {
    out.fits.push_back(m.fit);
    out.coded.push_back(m.coded);
  }
  out.seconds_fitting = since(t);
  t = std::chrono::steady_clock::now();
  out.codes = code_parts(out.coded);
  out.choice = classifier.choose(out.codes);
  out.seconds_classification = since(t);
  return out;
}

}  // namespace

MeshHandle find_mesh_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                            const Eigen::Ref<const Eigen::MatrixXi>& faces, MeshSegmentation segmentation,
                            const HandleClassifier& classifier, const MeshHandleOptions& options) {
  return model_and_choose(vertices, faces, nullptr, std::move(segmentation), classifier, options.part, options.fit);
}

MeshHandle find_mesh_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices, MeshSegmentation segmentation,
                            const HandleClassifier& classifier, const SuperquadricFitOptions& fit) {
  // No triangles: an empty face list makes model_mesh_parts fit every part's vertices.
  PartModelOptions part;
  part.surface_samples = 0;
  const Eigen::MatrixXi no_faces(0, 3);
  const Eigen::VectorXi no_face_labels(0);
  return model_and_choose(vertices, no_faces, &no_face_labels, std::move(segmentation), classifier, part, fit);
}

MeshHandle find_mesh_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                            const Eigen::Ref<const Eigen::MatrixXi>& faces, const HandleClassifier& classifier,
                            const MeshHandleOptions& options) {
  const auto t = std::chrono::steady_clock::now();
  MeshSegmentation s = segment_chen(vertices, faces, options.segmentation);
  const double seconds = since(t);
  MeshHandle out = find_mesh_handle(vertices, faces, std::move(s), classifier, options);
  out.seconds_segmentation = seconds;
  return out;
}

}  // namespace gbc
