#include "classify/training_features.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "shapes/synthetic_object.h"

namespace gbc {

std::string to_string(FeatureSource source) {
  switch (source) {
    case FeatureSource::kSegmented: return "segmented";
    case FeatureSource::kGeneratorLabels: return "generator_labels";
    case FeatureSource::kGroundTruth: return "ground_truth";
  }
  return "unknown";
}

std::vector<SuperquadricFitResult> fit_mesh_parts(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                                  const Eigen::Ref<const Eigen::VectorXi>& vertex_labels, int parts,
                                                  const SuperquadricFitOptions& options) {
  if (vertices.cols() != 3 || vertex_labels.size() != vertices.rows() || parts < 1) {
    throw std::invalid_argument("fit_mesh_parts: need #V x 3 vertices, #V labels and parts >= 1, got " +
                                std::to_string(vertices.rows()) + " x " + std::to_string(vertices.cols()) + ", " +
                                std::to_string(vertex_labels.size()) + " labels, " + std::to_string(parts) + " parts");
  }
  std::vector<std::vector<Eigen::Index>> members(static_cast<size_t>(parts));
  for (Eigen::Index i = 0; i < vertex_labels.size(); ++i) {
    const int l = vertex_labels(i);
    if (l < 0 || l >= parts) {
      throw std::invalid_argument("fit_mesh_parts: vertex " + std::to_string(i) + " has label " + std::to_string(l) +
                                  " outside [0, " + std::to_string(parts) + ")");
    }
    members[static_cast<size_t>(l)].push_back(i);
  }
  std::vector<SuperquadricFitResult> fits;
  for (const std::vector<Eigen::Index>& m : members) {
    Eigen::MatrixXd pts(static_cast<Eigen::Index>(m.size()), 3);
    for (size_t k = 0; k < m.size(); ++k) pts.row(static_cast<Eigen::Index>(k)) = vertices.row(m[k]);
    fits.push_back(fit_superquadric(pts, options));
  }
  return fits;
}

TwoPartExample ground_truth_example(const LabelledObjectSpec& spec) {
  if (spec.parts.size() != 2) {
    throw std::invalid_argument("ground_truth_example: " + spec.category + " has " + std::to_string(spec.parts.size()) +
                                " parts, not 2");
  }
  const Eigen::MatrixXd codes = code_parts(spec.parts);
  TwoPartExample e;
  e.category = spec.category;
  e.variant = spec.variant;
  e.first = codes.col(0);
  e.second = codes.col(1);
  e.grasped = spec.grasped;
  return e;
}

TrainingFeatures ground_truth_training_features(int variants, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  TrainingFeatures f;
  for (const LabelledObjectSpec& spec : make_training_set(variants, seed)) {
    f.examples.push_back(ground_truth_example(spec));
    f.sources.push_back(FeatureSource::kGroundTruth);
  }
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return f;
}

namespace {

struct ObjectFeatures {
  TwoPartExample example;
  FeatureSource source = FeatureSource::kSegmented;
  int failed_fits = 0;
};

// Maps the segmentation's parts to the generator's: each segmented part must be at least
// `purity` of one generator label, and the two parts must map to different labels. Returns
// the generator label of each segmented part, or an empty vector when they do not match.
std::vector<int> match_parts(const MeshSegmentation& s, const Eigen::VectorXi& truth, int parts, double purity) {
  if (s.num_parts() != parts) return {};
  std::vector<int> map(static_cast<size_t>(parts), -1);
  std::vector<bool> used(static_cast<size_t>(parts), false);
  for (int p = 0; p < parts; ++p) {
    std::vector<int> count(static_cast<size_t>(parts), 0);
    const std::vector<int>& vs = s.parts[static_cast<size_t>(p)].vertices;
    for (int v : vs) ++count[static_cast<size_t>(truth(v))];
    int best = 0;
    for (int l = 1; l < parts; ++l) {
      if (count[static_cast<size_t>(l)] > count[static_cast<size_t>(best)]) best = l;
    }
    if (vs.empty() || count[static_cast<size_t>(best)] < purity * static_cast<double>(vs.size()) ||
        used[static_cast<size_t>(best)]) {
      return {};
    }
    used[static_cast<size_t>(best)] = true;
    map[static_cast<size_t>(p)] = best;
  }
  return map;
}

ObjectFeatures object_features(const LabelledObjectSpec& spec, const TrainingFeatureOptions& options) {
  SyntheticObjectOptions gen;
  gen.target_vertices = options.target_vertices;
  const SyntheticObject object = make_superquadric_assembly(spec.category, spec.parts, spec.part_names, gen);
  const Eigen::MatrixXd& v = object.mesh.vertices();
  ChenSegmentationOptions seg = options.segmentation;
  seg.threads = 1;
  const MeshSegmentation s = segment_chen(v, object.mesh.faces(), seg);
  const int parts = static_cast<int>(spec.parts.size());
  const std::vector<int> map = match_parts(s, object.vertex_labels, parts, options.min_part_purity);
  ObjectFeatures out;
  Eigen::VectorXi labels = object.vertex_labels;
  Eigen::VectorXi face_labels = object.face_labels;
  if (!map.empty()) {
    for (Eigen::Index i = 0; i < labels.size(); ++i) labels(i) = map[static_cast<size_t>(s.vertex_labels(i))];
    for (Eigen::Index i = 0; i < face_labels.size(); ++i) {
      face_labels(i) = map[static_cast<size_t>(s.face_labels(i))];
    }
    out.source = FeatureSource::kSegmented;
  } else {
    out.source = FeatureSource::kGeneratorLabels;
  }
  const std::vector<PartModel> fits =
      model_mesh_parts(v, object.mesh.faces(), labels, face_labels, parts, options.part, options.fit);
  std::vector<Superquadric> models;
  for (const PartModel& f : fits) {
    if (f.fit.status != SuperquadricFitStatus::kOk) ++out.failed_fits;
    models.push_back(f.coded);
  }
  const Eigen::MatrixXd codes = code_parts(models);
  out.example.category = spec.category;
  out.example.variant = spec.variant;
  out.example.first = codes.col(0);
  out.example.second = codes.col(1);
  out.example.grasped = spec.grasped;
  return out;
}

}  // namespace

TrainingFeatures compute_training_features(const TrainingFeatureOptions& options,
                                           const std::function<void(int, int)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<LabelledObjectSpec> specs = make_training_set(options.variants, options.seed);
  const int total = static_cast<int>(specs.size());
  std::vector<ObjectFeatures> results(specs.size());
  std::atomic<int> next{0}, done{0};
  std::mutex progress_mutex;
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&]() {
    for (int i = next++; i < total; i = next++) {
      try {
        results[static_cast<size_t>(i)] = object_features(specs[static_cast<size_t>(i)], options);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
      const int d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(d, total);
      }
    }
  };
  int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, total));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  TrainingFeatures f;
  for (const ObjectFeatures& r : results) {
    f.examples.push_back(r.example);
    f.sources.push_back(r.source);
    (r.source == FeatureSource::kSegmented ? f.segmented : f.fallbacks) += 1;
    f.failed_fits += r.failed_fits;
  }
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return f;
}

void write_training_features_csv(const std::string& path, const TrainingFeatures& features) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("write_training_features_csv: cannot write '" + path + "'");
  out << "category,variant,source,grasped";
  const char* fields[] = {"e1", "e2", "a1", "a2", "a3", "kx", "ky", "gamma"};
  for (int p = 0; p < 2; ++p) {
    for (const char* name : fields) out << "," << name << "_" << p;
  }
  out << "\n";
  char buf[32];
  for (size_t i = 0; i < features.examples.size(); ++i) {
    const TwoPartExample& e = features.examples[i];
    const FeatureSource src = i < features.sources.size() ? features.sources[i] : FeatureSource::kGroundTruth;
    out << e.category << "," << e.variant << "," << to_string(src) << "," << e.grasped;
    for (const PartCode* c : {&e.first, &e.second}) {
      for (int k = 0; k < kPartCodeSize; ++k) {
        std::snprintf(buf, sizeof buf, "%.17g", (*c)(k));
        out << "," << buf;
      }
    }
    out << "\n";
  }
  if (!out) throw std::runtime_error("write_training_features_csv: error writing '" + path + "'");
}

TrainingFeatures read_training_features_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("read_training_features_csv: cannot read '" + path + "'");
  const std::map<std::string, FeatureSource> sources = {{"segmented", FeatureSource::kSegmented},
                                                        {"generator_labels", FeatureSource::kGeneratorLabels},
                                                        {"ground_truth", FeatureSource::kGroundTruth}};
  TrainingFeatures f;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line_number == 1 || line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    auto bad = [&](const std::string& why) {
      return std::runtime_error("read_training_features_csv: " + path + ":" + std::to_string(line_number) + ": " + why);
    };
    if (cells.size() != 4 + kPairCodeSize) {
      throw bad("expected " + std::to_string(4 + kPairCodeSize) + " fields, got " + std::to_string(cells.size()));
    }
    TwoPartExample e;
    e.category = cells[0];
    const auto src = sources.find(cells[2]);
    if (src == sources.end()) throw bad("unknown source '" + cells[2] + "'");
    try {
      e.variant = std::stoi(cells[1]);
      e.grasped = std::stoi(cells[3]);
      for (int k = 0; k < kPartCodeSize; ++k) {
        e.first(k) = std::stod(cells[static_cast<size_t>(4 + k)]);
        e.second(k) = std::stod(cells[static_cast<size_t>(4 + kPartCodeSize + k)]);
      }
    } catch (const std::exception&) {
      throw bad("a field is not a number");
    }
    if (e.grasped != 0 && e.grasped != 1) throw bad("grasped must be 0 or 1, got " + cells[3]);
    f.examples.push_back(e);
    f.sources.push_back(src->second);
    if (src->second == FeatureSource::kSegmented) ++f.segmented;
    if (src->second == FeatureSource::kGeneratorLabels) ++f.fallbacks;
  }
  return f;
}

}  // namespace gbc
