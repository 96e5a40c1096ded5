// classifier_bench: the handle classifier's held-out multi-part objects (thesis 5.1.2) through the
// product path (meshed as the training objects are, segment -> fit -> code), scored by networks
// trained from one feature cache under several seeds, which order the training rows
// (HandleClassifierOptions::seed): how far a result rests on the coding and the archetypes, and how
// far on one training order. Prints a markdown table; not a ctest.
//
//   classifier_bench [--features FEATURES.csv] [--seeds K] [--variants V] [--save-models DIR]
//                    [--tools DIR...] [--validation-seed S]
//
// --features defaults to the committed cache (common/classify/model/training_features.csv); seeds
// 1..K (default 6); variants 1..V of each held-out object with seed 2024, as the tests (default
// 20); --save-models writes DIR/handle_model_seedS.yml for `gbc eval-handle --model`. A variant is
// right when most vertices of the chosen part carry the generator's grasped label (as
// HandleClassifier.CommittedModelFindsHeldOutHandlesThroughThePipeline counts). --tools scores the
// same networks on Workshop Tools Dataset folders as `gbc eval-handle` does (a hit when the
// surface point nearest to the person's grasp lies on the chosen part), one column per seed.
// A second held-out table scores the same networks on the generator's own codes (code_parts of
// the generator's superquadrics): where it is wrong too, the network is, not the segmenter or the
// fitter. --validation-seed S also codes fresh variants of the twelve training archetypes (archetype
// seed S, another than the features' own - 1 for the committed cache; through the pipeline as
// training is; ~80 s) and prints each network's accuracy on them:
// the error rate within the training distribution, which bounds how often a held-out object of
// several parts can be right every time.
#include <Eigen/Core>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "classify/handle_classifier.h"
#include "classify/mesh_handle.h"
#include "classify/part_code.h"
#include "classify/training_archetypes.h"
#include "classify/training_features.h"
#include "classify/workshop_tool_grasp.h"
#include "held_out_mesh.h"
#include "mesh/load_mesh.h"
#include "shapes/synthetic_object.h"

namespace {

using namespace gbc;

// One held-out variant as the pipeline codes it.
struct CodedObject {
  std::string name;
  int variant = 0;
  Eigen::MatrixXd codes;       // 8 x S
  std::vector<int> label;      // per segmented part: the generator label most of its vertices carry
  int grasped = 0;             // the generator's grasped label
  Eigen::MatrixXd generator_codes;  // 8 x (generator parts): code_parts of the generator's superquadrics
};

CodedObject code_held_out(const std::string& name, int variant, const HandleClassifier& any_model) {
  const LabelledObjectSpec s = make_held_out_object(name, variant, 2024);
  const SyntheticObject o = gbc_test::mesh_as_trained(s);
  const MeshHandle h = find_mesh_handle(o.mesh.vertices(), o.mesh.faces(), any_model);  // codes do not depend on it
  CodedObject c;
  c.name = name;
  c.variant = variant;
  c.codes = h.codes;
  c.grasped = s.grasped;
  c.generator_codes = code_parts(s.parts);
  c.label = gbc_test::majority_labels(h.segmentation.vertex_labels, o.vertex_labels, static_cast<int>(h.codes.cols()));
  return c;
}

// A markdown table header: `first`, one column per seed, then the `extra` columns.
void print_seed_header(const char* first, int seeds, const std::vector<const char*>& extra) {
  std::printf("| %s |", first);
  for (int s = 1; s <= seeds; ++s) std::printf(" seed %d |", s);
  for (const char* e : extra) std::printf(" %s |", e);
  std::printf("\n|---|");
  for (size_t c = 0; c < static_cast<size_t>(seeds) + extra.size(); ++c) std::printf("---|");
  std::printf("\n");
}

// One workshop tool as the pipeline codes it, and the part the person grasps.
struct CodedTool {
  std::string name;
  Eigen::MatrixXd codes;  // 8 x S
  int grasp_part = -1;    // the segmented part under the person's grasp
};

CodedTool code_tool(std::string dir, const HandleClassifier& any_model) {
  while (!dir.empty() && dir.back() == '/') dir.pop_back();
  CodedTool t;
  t.name = dir.substr(dir.find_last_of('/') + 1);
  MeshLoadOptions load;
  load.unit = LengthUnit::kMillimetre;  // the dataset's meshes; the grasp frame is in metres
  const LoadedMesh mesh = load_mesh(dir + "/mesh.ply", load);
  const MeshHandle h = find_mesh_handle(mesh.mesh.vertices(), mesh.mesh.faces(), any_model);
  t.codes = h.codes;
  t.grasp_part = surface_part_nearest(mesh.mesh.vertices(), mesh.mesh.faces(), h.segmentation.face_labels,
                                      read_workshop_grasp_origin(dir + "/Inertia.yaml"))
                     .part;
  return t;
}

// The held-out variants coded from the generator's superquadrics (no mesh, no segmentation, no
// fit), right when the chosen part is the generator's grasped one (its columns are the
// generator's parts in order).
void print_ground_truth_table(const std::vector<HandleClassifier>& models, const std::vector<CodedObject>& objects) {
  std::printf("\nSame networks on the generator's codes (code_parts of its superquadrics)\n\n");
  const int seeds = static_cast<int>(models.size());
  print_seed_header("object", seeds, {});
  std::vector<int> totals(static_cast<size_t>(seeds), 0);
  for (const std::string& name : list_held_out_objects()) {
    std::printf("| %s |", name.c_str());
    for (int s = 0; s < seeds; ++s) {
      int right = 0;
      for (const CodedObject& o : objects) {
        if (o.name == name) right += models[static_cast<size_t>(s)].choose(o.generator_codes).handle == o.grasped ? 1 : 0;
      }
      totals[static_cast<size_t>(s)] += right;
      std::printf(" %d |", right);
    }
    std::printf("\n");
  }
  std::printf("| total |");
  for (int t : totals) std::printf(" %d |", t);
  std::printf("\n");
}

// Fresh variants of the training archetypes (archetype seed `seed`), through the pipeline as the
// training features are: each network's accuracy, and the variants seed 1's network gets wrong.
void print_validation(const std::vector<HandleClassifier>& models, std::uint64_t seed) {
  TrainingFeatureOptions options;
  options.seed = seed;
  const TrainingFeatures f = compute_training_features(options);
  std::printf("\nFresh training-archetype variants (archetype seed %llu: %zu two-part objects, %d segmented, %d fell "
              "back), right of %zu\n\n",
              static_cast<unsigned long long>(seed), f.examples.size(), f.segmented, f.fallbacks, f.examples.size());
  print_seed_header("objects", static_cast<int>(models.size()), {});
  std::printf("| all |");
  for (const HandleClassifier& m : models) {
    int right = 0;
    for (const TwoPartExample& e : f.examples) right += m.predict(e) == e.grasped ? 1 : 0;
    std::printf(" %d (%.2f %%) |", right, 100.0 * right / static_cast<double>(f.examples.size()));
  }
  std::printf("\n\nseed 1 misses:");
  for (const TwoPartExample& e : f.examples) {
    if (models.front().predict(e) != e.grasped) std::printf(" %s/%d", e.category.c_str(), e.variant);
  }
  std::printf("\n");
}

int run(int argc, char** argv) {
  std::string features_path = std::string(GBC_SOURCE_DIR) + "/common/classify/model/training_features.csv";
  std::string save_dir;
  std::vector<std::string> tool_dirs;
  int seeds = 6, variants = 20;
  long long validation_seed = -1;  // none
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--features" && has_value) {
      features_path = argv[++i];
    } else if (a == "--seeds" && has_value) {
      seeds = std::atoi(argv[++i]);
    } else if (a == "--variants" && has_value) {
      variants = std::atoi(argv[++i]);
    } else if (a == "--save-models" && has_value) {
      save_dir = argv[++i];
    } else if (a == "--validation-seed" && has_value) {
      validation_seed = std::atoll(argv[++i]);
      if (validation_seed < 0) {
        std::fprintf(stderr, "classifier_bench: --validation-seed must be >= 0, got %s\n", argv[i]);
        return 2;
      }
    } else if (a == "--tools" && has_value) {
      while (i + 1 < argc && std::strncmp(argv[i + 1], "--", 2) != 0) tool_dirs.emplace_back(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: classifier_bench [--features FEATURES.csv] [--seeds K] [--variants V] "
                   "[--save-models DIR] [--tools DIR...] [--validation-seed S]\n");
      return 2;
    }
  }
  if (seeds < 1 || variants < 1) {
    std::fprintf(stderr, "classifier_bench: --seeds and --variants must be >= 1, got %d and %d\n", seeds, variants);
    return 2;
  }
  const TrainingFeatures features = read_training_features_csv(features_path);
  std::vector<HandleClassifier> models;
  for (int s = 1; s <= seeds; ++s) {
    HandleClassifierOptions options;
    options.seed = static_cast<std::uint64_t>(s);
    models.push_back(HandleClassifier::train(features.examples, options));
    if (!save_dir.empty()) models.back().save(save_dir + "/handle_model_seed" + std::to_string(s) + ".yml");
    std::fprintf(stderr, "trained seed %d: %.2f %% of the training examples right\n", s,
                 100.0 * classification_accuracy(models.back(), features.examples));
  }
  std::vector<CodedObject> objects;
  for (const std::string& name : list_held_out_objects()) {
    for (int v = 1; v <= variants; ++v) objects.push_back(code_held_out(name, v, models.front()));
    std::fprintf(stderr, "coded %s\n", name.c_str());
  }
  std::printf("Held-out objects right of %d variants, features %s (%zu examples)\n\n", variants,
              features_path.c_str(), features.examples.size());
  print_seed_header("object", seeds, {"segmentation lost it"});
  std::vector<int> totals(static_cast<size_t>(seeds), 0);
  for (const std::string& name : list_held_out_objects()) {
    std::printf("| %s |", name.c_str());
    for (int s = 0; s < seeds; ++s) {
      int right = 0;
      for (const CodedObject& o : objects) {
        if (o.name != name) continue;
        const HandleChoice c = models[static_cast<size_t>(s)].choose(o.codes);
        right += o.label[static_cast<size_t>(c.handle)] == o.grasped ? 1 : 0;
      }
      totals[static_cast<size_t>(s)] += right;
      std::printf(" %d |", right);
    }
    int lost = 0;  // no segmented part is mostly the grasped one: no classifier can choose it
    for (const CodedObject& o : objects) {
      if (o.name == name) lost += std::count(o.label.begin(), o.label.end(), o.grasped) == 0 ? 1 : 0;
    }
    std::printf(" %d |\n", lost);
  }
  std::printf("| total |");
  for (int t : totals) std::printf(" %d |", t);
  std::vector<int> sorted = totals;
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  const double median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  std::printf("  |\n\nmedian total %g of %zu (min %d, max %d)\n", median, objects.size(), sorted.front(),
              sorted.back());
  // Which variants seed 1 gets wrong (object/variant, and the generator part it chose).
  std::printf("seed 1 misses:");
  for (const CodedObject& o : objects) {
    const int chosen = o.label[static_cast<size_t>(models.front().choose(o.codes).handle)];
    if (chosen != o.grasped) std::printf(" %s/%d (chose generator part %d)", o.name.c_str(), o.variant, chosen);
  }
  std::printf("\n");
  print_ground_truth_table(models, objects);
  if (validation_seed >= 0) print_validation(models, static_cast<std::uint64_t>(validation_seed));
  if (tool_dirs.empty()) return 0;
  std::vector<CodedTool> tools;
  for (const std::string& dir : tool_dirs) tools.push_back(code_tool(dir, models.front()));
  std::printf("\nWorkshop tools: chosen part / the part under the person's grasp (gbc eval-handle's hit)\n\n");
  print_seed_header("tool", seeds, {});
  std::vector<int> hits(static_cast<size_t>(seeds), 0);
  for (const CodedTool& t : tools) {
    std::printf("| %s |", t.name.c_str());
    for (int s = 0; s < seeds; ++s) {
      const int chosen = models[static_cast<size_t>(s)].choose(t.codes).handle;
      hits[static_cast<size_t>(s)] += chosen == t.grasp_part ? 1 : 0;
      std::printf(" %d/%d %s |", chosen, t.grasp_part, chosen == t.grasp_part ? "hit" : "miss");
    }
    std::printf("\n");
  }
  std::printf("| hits |");
  for (int h : hits) std::printf(" %d of %zu |", h, tools.size());
  std::printf("\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "classifier_bench: %s\n", e.what());
    return 1;
  }
}
