#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "classify/handle_classifier.h"
#include "classify/part_model.h"
#include "classify/training_archetypes.h"
#include "segmentation/chen_segmentation.h"
#include "superquadric/fit_superquadric.h"

namespace gbc {

/// Superquadrics fitted to the parts of a labelled mesh: part i's vertices, fit_superquadric.
/// @param vertices #V x 3, m.   @param vertex_labels #V labels in [0, parts).
/// @param parts    number of parts (>= 1).
/// @return one fit per part (a part with too few points has that status).
/// @throws std::invalid_argument on a size mismatch or a label out of range.
std::vector<SuperquadricFitResult> fit_mesh_parts(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                                  const Eigen::Ref<const Eigen::VectorXi>& vertex_labels, int parts,
                                                  const SuperquadricFitOptions& options = {});

/// How the training features are computed (thesis 3.6.2, fig. 3.18: object -> segmentation ->
/// superquadric per part -> code).
struct TrainingFeatureOptions {
  int variants = 72;                 ///< variants per archetype (thesis: 72)
  std::uint64_t seed = 1;            ///< archetype variation seed
  int target_vertices = 3000;        ///< mesh resolution of each generated object (thin parts may need more)
  int threads = 0;                   ///< objects processed in parallel; 0: hardware concurrency (results do not depend on it)
  double min_part_purity = 0.8;      ///< a segmented part counts as a generator part if at least this share of its vertices carry that label
  ChenSegmentationOptions segmentation;  ///< segmenter options (threads forced to 1 per object)
  SuperquadricFitOptions fit;        ///< fitter options
  PartModelOptions part;             ///< surface samples per part and size bound: the coding find_mesh_handle uses
};

/// Where one training example's part models came from.
enum class FeatureSource {
  kSegmented,      ///< segment_chen gave the two parts; fits on its parts
  kGeneratorLabels,  ///< segmentation did not give the two parts: fits on the generator's labels
  kGroundTruth,    ///< the generator's superquadrics themselves (no mesh, no fit)
};

/// "segmented", "generator_labels", "ground_truth".
std::string to_string(FeatureSource source);

/// The training set's features and how they were obtained.
struct TrainingFeatures {
  std::vector<TwoPartExample> examples;  ///< archetype-major, variant order
  std::vector<FeatureSource> sources;    ///< per example
  int segmented = 0;                     ///< examples whose parts came from segmentation
  int fallbacks = 0;                     ///< examples that fell back to the generator's labels
  int failed_fits = 0;                   ///< part fits with a status other than ok (coded anyway from the returned model)
  double seconds = 0.0;                  ///< wall time
};

/// The example of a labelled two-part object from its generator superquadrics (no mesh): what
/// a perfect pipeline would give. @throws std::invalid_argument if spec has not two parts.
TwoPartExample ground_truth_example(const LabelledObjectSpec& spec);

/// The training set coded from the generator's superquadrics (make_training_set): milliseconds.
TrainingFeatures ground_truth_training_features(int variants = 72, std::uint64_t seed = 1);

/// The training set through the real pipeline: generate the mesh (make_superquadric_assembly),
/// segment_chen, model each part (model_mesh_parts, as find_mesh_handle does); where the segmentation does not give two parts that match the
/// generator's (purity, distinct labels), fit the generator's labelled parts instead and count
/// it. Deterministic whatever the thread count. Minutes for 864 objects on two cores.
/// @param progress if set, called after each object with (done, total) from a worker thread (serialised).
TrainingFeatures compute_training_features(const TrainingFeatureOptions& options = {},
                                           const std::function<void(int, int)>& progress = {});

/// Writes the features as CSV: header, then one row per example:
/// category,variant,source,grasped, then the 16 code numbers (first part, second part; %.17g).
/// @throws std::runtime_error if the file cannot be written.
void write_training_features_csv(const std::string& path, const TrainingFeatures& features);

/// Reads a file written by write_training_features_csv (counts recomputed from the sources).
/// @throws std::runtime_error if the file cannot be read or a row is malformed (names the line).
TrainingFeatures read_training_features_csv(const std::string& path);

}  // namespace gbc
