#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "segmentation/segmentation_metrics.h"

namespace gbc {

// Scoring a mesh segmentation against human part labels in the two formats at hand:
//  - workshop tools (one folder per tool): mesh.ply (mm) and point-cloud.ply (ascii, metres,
//    the last vertex property the ground-truth part); the dataset authors' per-tool errors in
//    published-htc-segmentation-results.txt of the parent folder;
//  - Princeton segmentation benchmark (one folder per mesh): ID.off and ID_N.seg, one segment
//    number per face of the OFF file per person.
// Labels reach the ground-truth elements (points; Princeton face centroids) by the nearest point
// of the segmented surface, so the mesh the segmenter saw (cleaned, welded, re-indexed) need
// not share indices with the ground truth.

enum class SegmentationCaseFormat { kWorkshopTools, kPrinceton };

/// One mesh with its ground truth.
struct SegmentationCase {
  std::string name;                       ///< folder name, e.g. "Hammer" or "21"
  SegmentationCaseFormat format = SegmentationCaseFormat::kWorkshopTools;
  std::string mesh_path;                  ///< mesh.ply or ID.off
  std::vector<std::string> ground_truth;  ///< point-cloud.ply, or every ID_N.seg (sorted)
  double published_gce = -1.0;            ///< dataset authors' GCE for this tool; < 0 if none
  double published_useg = -1.0;           ///< dataset authors' USEG; < 0 if none
};

/// The cases under `path`: the folder itself if it is one, else its immediate sub-folders that
/// are (sorted by name). Throws std::invalid_argument naming the path if it holds none.
std::vector<SegmentationCase> find_segmentation_cases(const std::string& path);

/// Scores of one segmentation against one case.
struct CaseScores {
  SegmentationScores scores;   ///< mean over the case's ground truths (Princeton: over people)
  int references = 0;          ///< ground truths averaged
  int parts = 0;               ///< parts of the segmentation
  int parts_over_2_percent = 0;          ///< parts covering >= 2 % of the segmented surface area
  int truth_parts_over_2_percent = 0;    ///< ground-truth parts holding >= 2 % of the labelled elements (Princeton: mean over people, rounded)
};

/// Scores a per-face segmentation of the mesh in `vertices`/`faces` against `c`.
/// @param vertices      #V x 3, metres (the loaded, cleaned mesh).
/// @param faces         #F x 3 zero-based indices.
/// @param face_labels   #F part labels.
/// @param metres_per_file_unit  scale of the case's mesh file (Princeton OFF coordinates are
///                      multiplied by it to meet `vertices`; workshop point clouds are metres).
/// @throws std::runtime_error if a ground-truth file cannot be read or is malformed (message
///         names the file and the line), std::invalid_argument on wrong sizes.
CaseScores score_segmentation_case(const SegmentationCase& c,
                                   const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                   const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                   const Eigen::Ref<const Eigen::VectorXi>& face_labels,
                                   double metres_per_file_unit);

/// Labels of `points` (#P x 3, same unit as `vertices`): the face label of the nearest point of
/// the surface.
Eigen::VectorXi transfer_face_labels(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                     const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                     const Eigen::Ref<const Eigen::VectorXi>& face_labels,
                                     const Eigen::Ref<const Eigen::MatrixXd>& points);

/// Positions and the last integer property of an ascii PLY point cloud.
struct LabelledPoints {
  Eigen::MatrixXd points;  ///< #P x 3, file units
  Eigen::VectorXi labels;  ///< #P, the last property of each vertex
};
/// @throws std::runtime_error on unreadable or malformed files (names the file and the problem).
LabelledPoints read_labelled_point_cloud(const std::string& path);

/// A minimal OFF reader for ground-truth geometry with the file's own face order (triangles
/// only, as in the Princeton benchmark). @throws std::runtime_error on malformed files.
void read_off_triangles(const std::string& path, Eigen::MatrixXd& vertices, Eigen::MatrixXi& faces);

/// One integer per line. @throws std::runtime_error on unreadable files or bad lines.
Eigen::VectorXi read_label_lines(const std::string& path);

}  // namespace gbc
