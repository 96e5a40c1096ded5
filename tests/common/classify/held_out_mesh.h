#pragma once

// Labelled objects meshed as the training features mesh them, and which generator part each
// segmented part mostly is: what the held-out tests and classifier_bench count a hit by.

#include <Eigen/Core>

#include <map>
#include <vector>

#include "classify/training_archetypes.h"
#include "classify/training_features.h"
#include "shapes/synthetic_object.h"

namespace gbc_test {

/// `spec` meshed at TrainingFeatureOptions::target_vertices, with the generator's labels.
inline gbc::SyntheticObject mesh_as_trained(const gbc::LabelledObjectSpec& spec) {
  gbc::SyntheticObjectOptions gen;
  gen.target_vertices = gbc::TrainingFeatureOptions{}.target_vertices;
  return gbc::make_superquadric_assembly(spec.category, spec.parts, spec.part_names, gen);
}

/// Per segmented part in [0, parts): the generator label most of its vertices carry (-1 when
/// it has none; ties to the smaller label). @param part_of_vertex, @param generator_label #V.
inline std::vector<int> majority_labels(const Eigen::VectorXi& part_of_vertex, const Eigen::VectorXi& generator_label,
                                        int parts) {
  std::vector<std::map<int, int>> votes(static_cast<size_t>(parts));
  for (Eigen::Index i = 0; i < part_of_vertex.size(); ++i) {
    const int part = part_of_vertex(i);
    if (part >= 0 && part < parts) ++votes[static_cast<size_t>(part)][generator_label(i)];
  }
  std::vector<int> labels;
  for (const auto& v : votes) {
    int label = -1, most = 0;
    for (const auto& [l, count] : v) {
      if (count > most) {
        most = count;
        label = l;
      }
    }
    labels.push_back(label);
  }
  return labels;
}

}  // namespace gbc_test
