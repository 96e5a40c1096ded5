// plan_object: the whole pipeline of one object (segment -> fit -> classify -> plan -> verify).
//
// The classifier is trained on the generator's own superquadrics (about a second), so these
// tests do not depend on a committed model.
#include "pipeline/plan_object.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "classify/training_features.h"
#include "mesh/vertex_normals.h"
#include "shapes/named_objects.h"

namespace gbc {
namespace {

const HandleClassifier& ground_truth_model() {
  static const HandleClassifier model = HandleClassifier::train(ground_truth_training_features(72, 1).examples);
  return model;
}

const SyntheticObject& mug() {
  static const SyntheticObject object = make_named_object("mug");
  return object;
}

int generator_label(const SyntheticObject& object, const std::string& name) {
  const auto it = std::find(object.part_names.begin(), object.part_names.end(), name);
  return it == object.part_names.end() ? -1 : static_cast<int>(it - object.part_names.begin());
}

// The generator's part most of the segment's vertices lie on.
int majority_generator_label(const SyntheticObject& object, const MeshPart& part) {
  std::map<int, int> count;
  for (int v : part.vertices) ++count[object.vertex_labels(v)];
  return std::max_element(count.begin(), count.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
}

void expect_certified_on_handle(const SyntheticObject& object, const PlanObjectResult& r, int fingers) {
  ASSERT_TRUE(r.certified()) << to_string(r.grasp.status) << " " << to_string(r.grasp.reason) << ": " << r.grasp.why
                             << " / " << r.check.reason;
  const int handle = r.handle.choice.handle;
  ASSERT_GE(handle, 0);
  EXPECT_EQ(majority_generator_label(object, r.handle.segmentation.parts[static_cast<size_t>(handle)]),
            generator_label(object, "handle"));
  ASSERT_EQ(static_cast<int>(r.grasp.contacts.size()), fingers);
  ASSERT_EQ(r.contact_vertices.size(), r.grasp.contacts.size());
  for (size_t i = 0; i < r.grasp.contacts.size(); ++i) {
    const Contact& c = r.grasp.contacts[i];
    EXPECT_EQ(c.part(), handle);
    // A handle vertex, or a point sampled on a face whose corners are all handle vertices.
    const int v = r.contact_vertices[i];
    const int face = i < r.contact_faces.size() ? r.contact_faces[i] : -1;
    ASSERT_NE(v < 0, face < 0) << "contact " << i;
    if (v >= 0) {
      EXPECT_EQ(r.handle.segmentation.vertex_labels(v), handle);
      EXPECT_LT((c.position() - object.mesh.vertices().row(v).transpose()).norm(), 1e-12);
    } else {
      for (int k = 0; k < 3; ++k) EXPECT_EQ(r.handle.segmentation.vertex_labels(object.mesh.faces()(face, k)), handle);
    }
    EXPECT_NEAR(c.normal().norm(), 1.0, 1e-9);
  }
  // The certificate stands on its own.
  const CertificateCheck check =
      verify_certificate(r.grasp.contacts, r.center_of_mass, WrenchOptions{}, r.grasp.certificate);
  EXPECT_TRUE(check.valid) << check.reason;
  EXPECT_GT(r.grasp.ferrari_canny, 0.0);
  EXPECT_GE(r.timings_ms.total, r.timings_ms.planning);
}

TEST(PlanObject, MugGivesACertifiedGraspOnItsHandle) {
  const SyntheticObject& m = mug();
  const Eigen::MatrixXd normals = compute_vertex_normals(m.mesh.vertices(), m.mesh.faces());
  std::vector<std::string> stages;
  PlanObjectOptions options;
  options.progress = [&](const std::string& stage, const std::string&) { stages.push_back(stage); };
  const PlanObjectResult r = plan_object(m.mesh.vertices(), m.mesh.faces(), normals, ground_truth_model(), options);
  expect_certified_on_handle(m, r, 4);
  EXPECT_GE(r.handle.segmentation.num_parts(), 2);
  EXPECT_EQ(stages, (std::vector<std::string>{"segmentation", "fitting", "classification", "planning", "verification"}));
  EXPECT_GT(r.timings_ms.segmentation, 0.0);
}

TEST(PlanObject, GivenSegmentationIsDeterministicUnderTheSeed) {
  const SyntheticObject& m = mug();
  const Eigen::MatrixXd normals = compute_vertex_normals(m.mesh.vertices(), m.mesh.faces());
  const MeshSegmentation truth = build_mesh_segmentation(m.mesh.vertices(), m.mesh.faces(), m.vertex_labels);
  PlanObjectOptions options;
  options.planner.seed = 7;
  const PlanObjectResult a = plan_object(m.mesh.vertices(), m.mesh.faces(), normals, truth, ground_truth_model(), options);
  const PlanObjectResult b = plan_object(m.mesh.vertices(), m.mesh.faces(), normals, truth, ground_truth_model(), options);
  expect_certified_on_handle(m, a, 4);
  EXPECT_EQ(a.contact_vertices, b.contact_vertices);
}

TEST(PlanObject, HandModelPlansAlongTheHandleAxis) {
  const SyntheticObject& m = mug();
  const Eigen::MatrixXd normals = compute_vertex_normals(m.mesh.vertices(), m.mesh.faces());
  const MeshSegmentation truth = build_mesh_segmentation(m.mesh.vertices(), m.mesh.faces(), m.vertex_labels);
  PlanObjectOptions options;
  options.hand = load_hand_model(std::string(GBC_SOURCE_DIR) + "/deploy/hands/dlr4.yaml");
  const PlanObjectResult r = plan_object(m.mesh.vertices(), m.mesh.faces(), normals, truth, ground_truth_model(), options);
  EXPECT_TRUE(r.used_hand);
  EXPECT_GT(r.placements_tried, 0);
  if (r.grasp.status == GraspStatus::kForceClosure) {
    expect_certified_on_handle(m, r, static_cast<int>(options.hand->fingers.size()));
  } else {
    // A status, not a crash: the hand may not reach this small handle.
    EXPECT_FALSE(r.grasp.why.empty());
    EXPECT_FALSE(r.certified());
  }
}

TEST(PlanObject, TooManyFingersForTheHandleIsAStatus) {
  const SyntheticObject& m = mug();
  const Eigen::MatrixXd normals = compute_vertex_normals(m.mesh.vertices(), m.mesh.faces());
  const MeshSegmentation truth = build_mesh_segmentation(m.mesh.vertices(), m.mesh.faces(), m.vertex_labels);
  PlanObjectOptions options;
  options.planner.fingers = 100000;
  const PlanObjectResult r = plan_object(m.mesh.vertices(), m.mesh.faces(), normals, truth, ground_truth_model(), options);
  EXPECT_EQ(r.grasp.status, GraspStatus::kNoGrasp);
  EXPECT_EQ(r.grasp.reason, NoGraspReason::kTooFewCandidates);
  EXPECT_FALSE(r.certified());
  EXPECT_TRUE(r.grasp.contacts.empty());
}

TEST(PlanObject, MalformedArraysThrow) {
  const SyntheticObject& m = mug();
  const Eigen::MatrixXd wrong_normals = Eigen::MatrixXd::Zero(3, 3);
  EXPECT_THROW(plan_object(m.mesh.vertices(), m.mesh.faces(), wrong_normals, ground_truth_model()), std::invalid_argument);
  const Eigen::MatrixXd normals = compute_vertex_normals(m.mesh.vertices(), m.mesh.faces());
  PlanObjectOptions options;
  options.planner.wrenches.mu = -1.0;
  EXPECT_THROW(plan_object(m.mesh.vertices(), m.mesh.faces(), normals,
                           build_mesh_segmentation(m.mesh.vertices(), m.mesh.faces(), m.vertex_labels),
                           ground_truth_model(), options),
               std::invalid_argument);
}

}  // namespace
}  // namespace gbc
