#include "segmentation/segmentation_benchmark.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "segmentation/surface_closest_point.h"

namespace gbc {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

void read_published(const fs::path& folder, SegmentationCase& c) {
  std::ifstream in(folder.parent_path() / "published-htc-segmentation-results.txt");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string name, colon, useg_key, eq1, gce_key, eq2;
    double useg = 0, gce = 0;
    if (s >> name >> colon >> useg_key >> eq1 >> useg >> gce_key >> eq2 >> gce && name == c.name) {
      c.published_useg = useg;
      c.published_gce = gce;
    }
  }
}

bool as_case(const fs::path& folder, SegmentationCase& c) {
  c = SegmentationCase();
  c.name = folder.filename().string();
  if (fs::exists(folder / "mesh.ply") && fs::exists(folder / "point-cloud.ply")) {
    c.format = SegmentationCaseFormat::kWorkshopTools;
    c.mesh_path = (folder / "mesh.ply").string();
    c.ground_truth = {(folder / "point-cloud.ply").string()};
    read_published(folder, c);
    return true;
  }
  const fs::path off = folder / (c.name + ".off");
  if (!fs::exists(off)) return false;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string file = entry.path().filename().string();
    if (entry.path().extension() == ".seg" && file.rfind(c.name + "_", 0) == 0) {
      c.ground_truth.push_back(entry.path().string());
    }
  }
  if (c.ground_truth.empty()) return false;
  std::sort(c.ground_truth.begin(), c.ground_truth.end());
  c.format = SegmentationCaseFormat::kPrinceton;
  c.mesh_path = off.string();
  return true;
}

int count_over(const std::map<int, double>& sizes, double total, double fraction) {
  int count = 0;
  for (const auto& [label, size] : sizes) count += size >= fraction * total;
  return count;
}

}  // namespace

std::vector<SegmentationCase> find_segmentation_cases(const std::string& path) {
  std::vector<SegmentationCase> cases;
  SegmentationCase c;
  if (!fs::is_directory(path)) {
    throw std::invalid_argument("find_segmentation_cases: '" + path + "' is not a folder");
  }
  if (as_case(path, c)) return {c};
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(path)) {
    if (entry.is_directory()) folders.push_back(entry.path());
  }
  std::sort(folders.begin(), folders.end());
  for (const fs::path& folder : folders) {
    if (as_case(folder, c)) cases.push_back(c);
  }
  if (cases.empty()) {
    throw std::invalid_argument("find_segmentation_cases: '" + path +
                                "' holds neither mesh.ply + point-cloud.ply nor ID.off + ID_N.seg, "
                                "nor sub-folders that do");
  }
  return cases;
}

LabelledPoints read_labelled_point_cloud(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open");
  std::string line;
  long long count = -1;
  int properties = 0;
  bool in_vertex = false, ascii = false;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string word;
    s >> word;
    if (word == "format") {
      std::string kind;
      s >> kind;
      ascii = kind == "ascii";
    } else if (word == "element") {
      std::string name;
      s >> name;
      in_vertex = name == "vertex";
      if (in_vertex) s >> count;
    } else if (word == "property" && in_vertex) {
      ++properties;
    } else if (word == "end_header") {
      break;
    }
  }
  if (!ascii) fail(path, "only ascii PLY point clouds are read");
  if (count < 0 || properties < 4) fail(path, "no vertex element with x, y, z and a label");
  LabelledPoints p;
  p.points.resize(count, 3);
  p.labels.resize(count);
  std::vector<double> row(static_cast<size_t>(properties));
  for (long long i = 0; i < count; ++i) {
    for (int k = 0; k < properties; ++k) {
      if (!(in >> row[static_cast<size_t>(k)])) {
        fail(path, "vertex " + std::to_string(i) + " has fewer than " +
                       std::to_string(properties) + " numbers");
      }
    }
    p.points.row(i) << row[0], row[1], row[2];
    p.labels(i) = static_cast<int>(std::lround(row.back()));
  }
  return p;
}

void read_off_triangles(const std::string& path, Eigen::MatrixXd& vertices, Eigen::MatrixXi& faces) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open");
  std::string magic;
  in >> magic;
  if (magic != "OFF") fail(path, "does not start with OFF");
  long long nv = 0, nf = 0, ne = 0;
  if (!(in >> nv >> nf >> ne) || nv < 0 || nf < 0) fail(path, "bad counts line");
  vertices.resize(nv, 3);
  for (long long i = 0; i < nv; ++i) {
    if (!(in >> vertices(i, 0) >> vertices(i, 1) >> vertices(i, 2))) {
      fail(path, "vertex " + std::to_string(i) + " unreadable");
    }
  }
  faces.resize(nf, 3);
  for (long long i = 0; i < nf; ++i) {
    int k = 0;
    if (!(in >> k) || k != 3 || !(in >> faces(i, 0) >> faces(i, 1) >> faces(i, 2))) {
      fail(path, "face " + std::to_string(i) + " is not a triangle");
    }
    if (faces.row(i).minCoeff() < 0 || faces.row(i).maxCoeff() >= nv) {
      fail(path, "face " + std::to_string(i) + " has an index out of range");
    }
  }
}

Eigen::VectorXi read_label_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open");
  std::vector<int> labels;
  long long value = 0;
  while (in >> value) labels.push_back(static_cast<int>(value));
  if (!in.eof()) fail(path, "non-integer after line " + std::to_string(labels.size()));
  return Eigen::Map<Eigen::VectorXi>(labels.data(), static_cast<Eigen::Index>(labels.size()));
}

Eigen::VectorXi transfer_face_labels(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                     const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                     const Eigen::Ref<const Eigen::VectorXi>& face_labels,
                                     const Eigen::Ref<const Eigen::MatrixXd>& points) {
  if (face_labels.size() != faces.rows() || points.cols() != 3) {
    throw std::invalid_argument("transfer_face_labels: " + std::to_string(face_labels.size()) +
                                " labels for " + std::to_string(faces.rows()) + " faces, points " +
                                std::to_string(points.cols()) + " columns");
  }
  const SurfaceClosestPoint surface(vertices, faces);
  Eigen::VectorXi labels(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    labels(i) = face_labels(surface.closest(points.row(i).transpose()).face);
  }
  return labels;
}

CaseScores score_segmentation_case(const SegmentationCase& c,
                                   const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                   const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                   const Eigen::Ref<const Eigen::VectorXi>& face_labels,
                                   double metres_per_file_unit) {
  if (face_labels.size() != faces.rows()) {
    throw std::invalid_argument("score_segmentation_case: " + std::to_string(face_labels.size()) +
                                " labels for " + std::to_string(faces.rows()) + " faces");
  }
  CaseScores out;
  std::map<int, double> part_area;
  double total_area = 0.0;
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector3d a = vertices.row(faces(f, 0)), b = vertices.row(faces(f, 1)),
                          cc = vertices.row(faces(f, 2));
    const double area = 0.5 * (b - a).cross(cc - a).norm();
    part_area[face_labels(f)] += area;
    total_area += area;
  }
  out.parts = static_cast<int>(part_area.size());
  out.parts_over_2_percent = count_over(part_area, total_area, 0.02);

  Eigen::MatrixXd elements;
  std::vector<Eigen::VectorXi> truths;
  if (c.format == SegmentationCaseFormat::kWorkshopTools) {
    LabelledPoints cloud = read_labelled_point_cloud(c.ground_truth.at(0));
    elements = cloud.points;
    truths.push_back(cloud.labels);
  } else {
    Eigen::MatrixXd ov;
    Eigen::MatrixXi of;
    read_off_triangles(c.mesh_path, ov, of);
    ov *= metres_per_file_unit;
    elements.resize(of.rows(), 3);
    for (Eigen::Index f = 0; f < of.rows(); ++f) {
      elements.row(f) = (ov.row(of(f, 0)) + ov.row(of(f, 1)) + ov.row(of(f, 2))) / 3.0;
    }
    for (const std::string& seg : c.ground_truth) {
      truths.push_back(read_label_lines(seg));
      if (truths.back().size() != of.rows()) {
        fail(seg, "has " + std::to_string(truths.back().size()) + " labels for " +
                      std::to_string(of.rows()) + " faces of " + c.mesh_path);
      }
    }
  }
  const Eigen::VectorXi mine = transfer_face_labels(vertices, faces, face_labels, elements);
  double truth_parts = 0.0;
  out.scores.rand_index = 0.0;  // accumulated below
  for (const Eigen::VectorXi& truth : truths) {
    const SegmentationScores s = score_segmentation(mine, truth);
    out.scores.rand_index += s.rand_index;
    out.scores.global_consistency_error += s.global_consistency_error;
    out.scores.local_consistency_error += s.local_consistency_error;
    out.scores.undersegmentation_error += s.undersegmentation_error;
    out.scores.ground_truth_parts += s.ground_truth_parts;
    std::map<int, double> sizes;
    for (Eigen::Index i = 0; i < truth.size(); ++i) sizes[truth(i)] += 1.0;
    truth_parts += count_over(sizes, static_cast<double>(truth.size()), 0.02);
  }
  const double m = static_cast<double>(truths.size());
  out.references = static_cast<int>(truths.size());
  out.scores.rand_index /= m;
  out.scores.global_consistency_error /= m;
  out.scores.local_consistency_error /= m;
  out.scores.undersegmentation_error /= m;
  out.scores.ground_truth_parts = static_cast<int>(std::lround(out.scores.ground_truth_parts / m));
  out.scores.segments = out.parts;
  out.truth_parts_over_2_percent = static_cast<int>(std::lround(truth_parts / m));
  return out;
}

}  // namespace gbc
