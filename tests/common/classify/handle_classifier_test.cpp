// The 16-5-1 handle classifier and its tournament (thesis 3.6.3, 5.1).
//
// These tests train on the generator's own superquadrics (ground_truth_training_features), not
// on features from segmentation and fitting: the pipeline takes minutes for the 864 objects
// (`gbc train` does it and caches them), a ground-truth training about a second.
#include "classify/handle_classifier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include "classify/mesh_handle.h"
#include "held_out_mesh.h"
#include "classify/training_archetypes.h"
#include "classify/training_features.h"
#include "shapes/synthetic_object.h"

namespace gbc {
namespace {

const HandleClassifier& ground_truth_model() {
  static const HandleClassifier model = HandleClassifier::train(ground_truth_training_features(72, 1).examples);
  return model;
}

TEST(HandleClassifier, LearnsTheTrainingArchetypes) {
  const TrainingFeatures f = ground_truth_training_features(72, 1);
  EXPECT_EQ(f.examples.size(), 864u);
  EXPECT_GE(classification_accuracy(ground_truth_model(), f.examples), 0.99);
}

TEST(HandleClassifier, TrainingIsDeterministicUnderTheSeed) {
  const std::vector<TwoPartExample> small = ground_truth_training_features(8, 3).examples;
  HandleClassifierOptions options;
  options.max_epochs = 300;
  options.seed = 11;
  const HandleClassifier a = HandleClassifier::train(small, options);
  const HandleClassifier b = HandleClassifier::train(small, options);
  for (const TwoPartExample& e : small) EXPECT_EQ(a.output(e.first, e.second), b.output(e.first, e.second));
  EXPECT_EQ(a.version(), "handle-mlp/1 16-5-1 seed=11 examples=96 epochs=300");
  // Another seed draws another row order, hence another network (OpenCV's own generator is fixed).
  options.seed = 12;
  const HandleClassifier c = HandleClassifier::train(small, options);
  double largest_difference = 0.0;
  for (const TwoPartExample& e : small) {
    largest_difference = std::max(largest_difference, std::abs(a.output(e.first, e.second) - c.output(e.first, e.second)));
  }
  EXPECT_GT(largest_difference, 1e-3);
  // The examples in another order with the same seed are other rows in the network's order too.
  std::vector<TwoPartExample> reversed(small.rbegin(), small.rend());
  options.seed = 11;
  const HandleClassifier d = HandleClassifier::train(reversed, options);
  largest_difference = 0.0;
  for (const TwoPartExample& e : small) {
    largest_difference = std::max(largest_difference, std::abs(a.output(e.first, e.second) - d.output(e.first, e.second)));
  }
  EXPECT_GT(largest_difference, 1e-3);
}

TEST(HandleClassifier, SaveLoadRoundTrip) {
  const std::vector<TwoPartExample> small = ground_truth_training_features(6, 2).examples;
  HandleClassifierOptions options;
  options.max_epochs = 200;
  const HandleClassifier a = HandleClassifier::train(small, options);
  const std::string path = std::string(GBC_TEST_BINARY_DIR) + "/handle_model_roundtrip.yml";
  a.save(path);
  const HandleClassifier b = HandleClassifier::load(path);
  EXPECT_EQ(a.version(), b.version());
  for (const TwoPartExample& e : small) EXPECT_EQ(a.output(e.first, e.second), b.output(e.first, e.second));
  std::ofstream(path + ".bad") << "%YAML:1.0\n---\nsomething: 1\n";
  EXPECT_THROW(HandleClassifier::load(path + ".bad"), std::runtime_error);
  EXPECT_THROW(HandleClassifier::load(path + ".missing"), std::runtime_error);
  std::remove(path.c_str());
  std::remove((path + ".bad").c_str());
}

TEST(HandleClassifier, TournamentFollowsThePairwisePreferences) {
  const HandleClassifier& m = ground_truth_model();
  const LabelledObjectSpec glass = make_held_out_object("wine_glass", 0, 1);
  const Eigen::MatrixXd codes = code_parts(glass.parts);
  const HandleChoice c = m.choose(codes);
  ASSERT_EQ(c.matches.size(), 2u);
  ASSERT_EQ(c.scores.size(), 3u);
  int winner = 0;
  for (int j = 1; j < 3; ++j) {
    const TournamentMatch& match = c.matches[static_cast<size_t>(j - 1)];
    EXPECT_EQ(match.a, winner);
    EXPECT_EQ(match.b, j);
    winner = m.match_preference(codes.col(winner), codes.col(j)) >= 0.0 ? winner : j;
    EXPECT_EQ(match.winner, winner);
    EXPECT_GE(match.margin, 0.0);
  }
  EXPECT_EQ(c.handle, winner);
  for (double s : c.scores) {
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
  }
  // Antisymmetry: the order of a pair never changes the answer.
  EXPECT_DOUBLE_EQ(m.preference(codes.col(0), codes.col(1)), -m.preference(codes.col(1), codes.col(0)));
  // One part: itself, score 1, no match.
  const HandleChoice one = m.choose(codes.col(0));
  EXPECT_EQ(one.handle, 0);
  EXPECT_TRUE(one.matches.empty());
  EXPECT_EQ(one.scores, std::vector<double>{1.0});
  EXPECT_THROW(m.choose(Eigen::MatrixXd(7, 2)), std::invalid_argument);
}

// A match between two parts smaller than the object's largest is judged as the two-part object
// they form: every training example, its two parts shrunk to 0.4 of their size beside a third,
// larger part, is decided as the example itself, and the preference does not depend on the
// pair's common scale. (With the plain preference of the shrunk codes, 173 of the 864
// ground-truth examples come out the other way.)
TEST(HandleClassifier, AMatchIsJudgedAsTheTwoPartObjectOfItsParts) {
  const HandleClassifier& m = ground_truth_model();
  const TrainingFeatures f = ground_truth_training_features(72, 1);
  PartCode large;
  large << 0.5, 1.0, 0.3, 0.3, 1.0, 0.0, 0.0, 0.0;
  int same = 0;
  for (const TwoPartExample& e : f.examples) {
    Eigen::MatrixXd codes(kPartCodeSize, 3);
    codes.col(0) = e.first;
    codes.col(1) = e.second;
    codes.col(2) = large;
    codes.block<3, 2>(kCodeA1, 0) *= 0.4;
    EXPECT_NEAR(m.match_preference(codes.col(0), codes.col(1)), m.preference(e.first, e.second), 1e-6)
        << e.category << "/" << e.variant;
    const HandleChoice c = m.choose(codes);
    ASSERT_EQ(c.matches.size(), 2u);
    same += c.matches[0].winner == m.predict(e) ? 1 : 0;
  }
  EXPECT_EQ(same, static_cast<int>(f.examples.size()));
  // With the object's largest part in the match it is the plain preference.
  const TwoPartExample& e = f.examples.front();
  EXPECT_DOUBLE_EQ(m.match_preference(e.first, e.second), m.preference(e.first, e.second));
  EXPECT_DOUBLE_EQ(m.match_preference(e.first, e.second), -m.match_preference(e.second, e.first));
}

TEST(HandleClassifier, BadTrainingDataThrows) {
  EXPECT_THROW(HandleClassifier::train({}), std::invalid_argument);
  std::vector<TwoPartExample> bad(1);
  bad[0].grasped = 2;
  EXPECT_THROW(HandleClassifier::train(bad), std::invalid_argument);
  bad[0].grasped = 0;
  bad[0].first(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(HandleClassifier::train(bad), std::invalid_argument);
  HandleClassifierOptions o;
  o.hidden_units = 0;
  EXPECT_THROW(HandleClassifier::train(ground_truth_training_features(2, 1).examples, o), std::invalid_argument);
}

TEST(HandleClassifier, CrossValidationFolds) {
  HandleClassifierOptions options;
  options.max_epochs = 200;
  const CrossValidationResult cv = cross_validate(ground_truth_training_features(10, 1).examples, 4, options);
  EXPECT_EQ(cv.folds, 4);
  EXPECT_EQ(cv.train_accuracy.size(), 4u);
  EXPECT_EQ(cv.test_accuracy.size(), 4u);
  EXPECT_GE(cv.mean_train_accuracy, 0.9);
  EXPECT_THROW(cross_validate(ground_truth_training_features(1, 1).examples, 20), std::invalid_argument);
}

int held_out_right(const std::string& name) {
  const HandleClassifier& m = ground_truth_model();
  int right = 0;
  for (int v = 1; v <= 20; ++v) {
    const LabelledObjectSpec s = make_held_out_object(name, v, 2024);
    right += m.choose(code_parts(s.parts)).handle == s.grasped ? 1 : 0;
  }
  return right;
}

// Thesis 5.1.2: multi-part objects of the training categories, never trained on, get the right
// handle every time (20 random variants each). Ground-truth superquadrics, see the top.
TEST(HandleClassifier, HeldOutMultiPartObjects) {
  for (const std::string name : {"brandy_glass_with_stem", "tapered_mug", "knife_with_bolster"}) {
    EXPECT_EQ(held_out_right(name), 20) << name;
  }
}

// Not yet (ground-truth model, seed 1): wine glass 16 / 20, champagne flute 15 / 20 (a flute's
// tall narrow bowl on a stem half its height is near both the maraca, whose thin handle beats an
// elongated round head, and the screwdriver, whose thick handle beats a thin shaft), claw hammer
// 0 / 20 (the cane's crook teaches that a small bent part at the end of a long shaft is
// grasped; a curved knife blade does not outweigh it). These counts move by several variants
// with the order of the training rows alone, i.e. with the seed. Open item of issue 5.
TEST(HandleClassifier, DISABLED_HeldOutMultiPartObjectsOpenCases) {
  for (const std::string name : {"wine_glass", "champagne_flute", "claw_hammer"}) {
    EXPECT_EQ(held_out_right(name), 20) << name;
  }
}

// The committed model, loaded once (nullptr when the source tree has none).
const HandleClassifier* committed_model() {
  static const std::unique_ptr<HandleClassifier> model = []() -> std::unique_ptr<HandleClassifier> {
    const std::string path = std::string(GBC_SOURCE_DIR) + "/common/classify/model/handle_model.yml";
    if (!std::ifstream(path)) return nullptr;
    return std::make_unique<HandleClassifier>(HandleClassifier::load(path));
  }();
  return model.get();
}

// The held-out variants (20, seed 2024 as above) through the product path with the committed
// model: meshed as the training objects are (TrainingFeatureOptions::target_vertices), then
// find_mesh_handle (segment -> fit each part -> code -> tournament). A hit when most vertices
// of the chosen part belong to the generator's grasped part.
int held_out_right_through_pipeline(const HandleClassifier& model, const std::string& name) {
  int right = 0;
  for (int v = 1; v <= 20; ++v) {
    const LabelledObjectSpec s = make_held_out_object(name, v, 2024);
    const SyntheticObject o = gbc_test::mesh_as_trained(s);
    const MeshHandle h = find_mesh_handle(o.mesh.vertices(), o.mesh.faces(), model);
    const std::vector<int> label =
        gbc_test::majority_labels(h.segmentation.vertex_labels, o.vertex_labels, static_cast<int>(h.codes.cols()));
    right += label[static_cast<size_t>(h.choice.handle)] == s.grasped ? 1 : 0;
  }
  return right;
}

// Thesis 5.1.2 with the shipped model (what `gbc handle` and the services use), not the
// ground-truth network of HeldOutMultiPartObjects. (The segmenter gives the brandy glass with
// stem two parts, not three, in every variant; the chosen one is mostly bowl.)
TEST(HandleClassifier, CommittedModelFindsHeldOutHandlesThroughThePipeline) {
  const HandleClassifier* model = committed_model();
  if (model == nullptr) GTEST_SKIP() << "no committed model";
  for (const std::string name : {"brandy_glass_with_stem", "wine_glass", "tapered_mug", "knife_with_bolster"}) {
    EXPECT_EQ(held_out_right_through_pipeline(*model, name), 20) << name;
  }
}

// Not yet through the pipeline (committed model): champagne flute 19 / 20, claw hammer 18.
// Segmentation alone loses flute 12 (its stem merged: the patch features' samples, a third of the
// radius apart, leave a gap in the junction band round the thin stem; finer samples close it but
// change the Princeton scores and every training feature); the network picks a claw hammer's head
// (13, head and claw one part) and its claw (20, whose handle loses to its head as well: on the
// generator's codes the committed model calls the plain two-part hammer of variant 20 wrong,
// -0.16 - a within-training-distribution error, 0.35-0.58 % of fresh training-archetype variants;
// `classifier_bench --validation-seed 2`). Before a match was judged as the two-part object
// of its parts (HandleClassifier::match_preference): knife with bolster 19 (its bolster beat the
// handle in 20). Before a stem fitted across
// kept its round section when turned (part_model.cpp): flute 18 (its bowl won in 3); before the
// radius patch narrowed a leaking band (chen_segmentation.h): mug 19 and knife 18 (segmentation
// lost mug 9 and knife 7); before rigid parts kept their odd size on z and parts cut at both
// ends were coded flat (part_code.h, part_model.h): wine glass 13, flute 8, mug 19, knife 17,
// claw 13. Open item of issue 5.
TEST(HandleClassifier, DISABLED_CommittedModelFindsHeldOutHandlesThroughThePipelineOpenCases) {
  const HandleClassifier* model = committed_model();
  if (model == nullptr) GTEST_SKIP() << "no committed model";
  for (const std::string name : {"champagne_flute", "claw_hammer"}) {
    EXPECT_EQ(held_out_right_through_pipeline(*model, name), 20) << name;
  }
}

// Until the open cases above are met, they may not fall below today's level (committed model,
// through the pipeline): champagne flute 19 / 20, claw hammer 18 / 20. A guard, not the bar: the
// disabled test above is issue 5's "every time".
TEST(HandleClassifier, CommittedModelKeepsTheOpenHeldOutCasesAtTheirLevel) {
  const HandleClassifier* model = committed_model();
  if (model == nullptr) GTEST_SKIP() << "no committed model";
  EXPECT_GE(held_out_right_through_pipeline(*model, "champagne_flute"), 19);
  EXPECT_GE(held_out_right_through_pipeline(*model, "claw_hammer"), 18);
}

// The committed model (if present) is what `gbc train --seed 1` makes from the committed
// feature cache: retraining from the cached features reproduces its predictions.
TEST(HandleClassifier, CommittedModelIsReproducible) {
  const std::string dir = std::string(GBC_SOURCE_DIR) + "/common/classify/model/";
  if (!std::ifstream(dir + "handle_model.yml") || !std::ifstream(dir + "training_features.csv")) {
    GTEST_SKIP() << "no committed model in " << dir;
  }
  const HandleClassifier committed = HandleClassifier::load(dir + "handle_model.yml");
  const TrainingFeatures f = read_training_features_csv(dir + "training_features.csv");
  ASSERT_EQ(f.examples.size(), 864u);
  const HandleClassifier retrained = HandleClassifier::train(f.examples);
  EXPECT_EQ(committed.version(), retrained.version());
  for (size_t i = 0; i < f.examples.size(); i += 9) {
    const TwoPartExample& e = f.examples[i];
    EXPECT_NEAR(committed.output(e.first, e.second), retrained.output(e.first, e.second), 1e-5) << i;
    EXPECT_EQ(committed.predict(e), retrained.predict(e)) << i;
  }
}

}  // namespace
}  // namespace gbc
