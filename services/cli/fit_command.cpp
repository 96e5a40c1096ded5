// gbc fit: a superquadric per part of a segmented mesh (or of a point set as one part).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_line.h"
#include "exit_status.h"
#include "mesh/mesh_intake_error.h"
#include "mesh/read_labeled_ply.h"
#include "mesh/write_ply.h"
#include "subcommands.h"
#include "superquadric/fit_superquadric.h"
#include "superquadric/fit_superquadric_solina.h"
#include "superquadric/superquadric_sampling.h"

namespace gbc::cli {
namespace {

struct PartFit {
  int label = 0;
  SuperquadricFitResult fit;
};

nlohmann::json part_json(const PartFit& part) {
  const SuperquadricFitResult& f = part.fit;
  nlohmann::json j;
  j["label"] = part.label;
  j["points"] = f.points;
  j["status"] = to_string(f.status);
  if (f.status != SuperquadricFitStatus::kOk) {
    j["message"] = f.message;
    return j;
  }
  const SuperquadricParameters& p = f.superquadric.parameters();
  j["shape"] = to_string(f.shape);
  j["model"] = to_string(f.model);
  j["a1"] = p.size.x();
  j["a2"] = p.size.y();
  j["a3"] = p.size.z();
  j["e1"] = p.e1;
  j["e2"] = p.e2;
  j["kx"] = p.kx;
  j["ky"] = p.ky;
  j["k"] = p.k;
  j["alpha"] = p.alpha;
  j["bend_angle"] = f.superquadric.bend_angle();
  nlohmann::json rotation = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rotation.push_back({p.rotation(r, 0), p.rotation(r, 1), p.rotation(r, 2)});
  j["rotation"] = rotation;
  j["translation"] = {p.translation.x(), p.translation.y(), p.translation.z()};
  j["residual"] = f.residual;
  j["median_residual"] = f.median_residual;
  j["inlier_fraction"] = f.inlier_fraction;
  j["noise"] = f.noise;
  j["converged"] = f.converged;
  j["iterations"] = f.iterations;
  j["milliseconds"] = f.milliseconds;
  return j;
}

}  // namespace

int run_fit(const std::vector<std::string>& args) {
  CommandLine cmd("gbc fit PARTS.ply [--json] [--sample-out FITTED.ply] [--method gbc|b1]",
                  "Fits a superquadric with tapering and bending (thesis 3.5.2, appendix A) to every "
                  "part of a segmented mesh: a PLY with an integer `label` per vertex, as `gbc "
                  "segment` writes it (Workshop Tools' `segmentation` is read too), or any PLY "
                  "without labels as one part (label 0). Prints per part the shape class, sizes "
                  "a1..a3, exponents e1 e2, tapering kx ky, bending k alpha and angle, pose, and "
                  "the RMS radial residual, all in the input's frame and units. Parts with fewer "
                  "than --min-points vertices, or flat / collinear ones, are reported with a status "
                  "instead of a fit.\n\n"
                  "exit status: 0 done (even if some parts have no fit); 2 usage error; 3 the "
                  "sample file could not be written; 10-19 the input was refused (see gbc inspect -h).");
  cmd.add_positional("PARTS.ply", "the labelled vertices (ascii or binary little-endian PLY)");
  cmd.set_positional_count(1, 1);
  cmd.add_flag("--json", "print {\"file\", \"parts\": [...]} as JSON instead of a table");
  cmd.add_option("--sample-out", "FITTED.ply",
                 "write points sampled (near-uniformly in area) on each fitted surface, with the part's "
                 "label, for comparison with the data");
  cmd.add_option("--samples", "N", "points per part in --sample-out; 0: as many as the part has", "0");
  cmd.add_option("--method", "gbc|b1", "gbc's fitter or baseline B1 (Solina & Bajcsy as in the thesis)", "gbc");
  cmd.add_option("--min-points", "N", "parts with fewer points get status too_few_points", "15");
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  const std::string method = cmd.option("--method");
  if (method != "gbc" && method != "b1") throw UsageError("--method must be gbc or b1; got '" + method + "'");
  const long long min_points = cmd.integer_option("--min-points");
  const long long samples = cmd.integer_option("--samples");
  if (min_points < 1) throw UsageError("--min-points must be >= 1");
  if (samples < 0 || samples > 10'000'000) throw UsageError("--samples must be in [0, 10000000]");

  const std::string& path = cmd.positional()[0];
  LabeledPoints input;
  try {
    input = read_labeled_ply(path);
  } catch (const MeshIntakeError& e) {
    std::cerr << "gbc fit: " << e.what() << "\n";
    return exit_status(e.code());
  }

  std::map<int, std::vector<Eigen::Index>> members;
  for (Eigen::Index i = 0; i < input.points.rows(); ++i) members[input.labels(i)].push_back(i);
  std::vector<PartFit> parts;
  for (const auto& [label, index] : members) {
    Eigen::MatrixXd pts(static_cast<Eigen::Index>(index.size()), 3);
    for (size_t i = 0; i < index.size(); ++i) pts.row(static_cast<Eigen::Index>(i)) = input.points.row(index[i]);
    PartFit part;
    part.label = label;
    if (method == "b1") {
      SolinaFitOptions options;
      options.min_points = static_cast<int>(min_points);
      part.fit = fit_superquadric_solina(pts, options);
    } else {
      SuperquadricFitOptions options;
      options.min_points = static_cast<int>(min_points);
      part.fit = fit_superquadric(pts, options);
    }
    parts.push_back(part);
  }

  if (cmd.has_option("--sample-out")) {
    std::vector<Eigen::MatrixXd> blocks;
    std::vector<int> block_labels;
    Eigen::Index total = 0;
    for (const PartFit& part : parts) {
      if (part.fit.status != SuperquadricFitStatus::kOk) continue;
      const int count = samples > 0 ? static_cast<int>(samples) : part.fit.points;
      blocks.push_back(sample_superquadric_surface(part.fit.superquadric, count, static_cast<std::uint32_t>(part.label) + 1u));
      block_labels.push_back(part.label);
      total += blocks.back().rows();
    }
    Eigen::MatrixXd v(total, 3);
    Eigen::VectorXi labels(total);
    Eigen::Index row = 0;
    for (size_t b = 0; b < blocks.size(); ++b) {
      v.middleRows(row, blocks[b].rows()) = blocks[b];
      labels.segment(row, blocks[b].rows()).setConstant(block_labels[b]);
      row += blocks[b].rows();
    }
    try {
      write_ply(cmd.option("--sample-out"), v, Eigen::MatrixXi(0, 3), labels, Eigen::VectorXi(0),
                Eigen::MatrixXd(0, 3));
    } catch (const std::runtime_error& e) {
      std::cerr << "gbc fit: " << e.what() << "\n";
      return kExitOutputError;
    }
  }

  if (cmd.flag("--json")) {
    nlohmann::json out;
    out["file"] = path;
    out["method"] = method;
    out["labelled"] = input.has_labels;
    out["parts"] = nlohmann::json::array();
    for (const PartFit& part : parts) out["parts"].push_back(part_json(part));
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << path << ": " << input.points.rows() << " points, " << parts.size() << " part(s)"
            << (input.has_labels ? " (labels from '" + input.label_property + "')" : " (no labels: one part)")
            << ", method " << method << "\n";
  std::printf("%5s %7s %-16s %9s %9s %9s %5s %5s %6s %6s %6s %9s %10s %6s\n", "label", "points", "shape", "a1", "a2",
              "a3", "e1", "e2", "kx", "ky", "bend", "residual", "centre_x", "ms");
  for (const PartFit& part : parts) {
    const SuperquadricFitResult& f = part.fit;
    if (f.status != SuperquadricFitStatus::kOk) {
      std::printf("%5d %7d %s: %s\n", part.label, f.points, to_string(f.status).c_str(), f.message.c_str());
      continue;
    }
    const Superquadric& s = f.superquadric;
    std::printf("%5d %7d %-16s %9.4g %9.4g %9.4g %5.2f %5.2f %6.2f %6.2f %6.2f %9.3g %10.4g %6.1f\n", part.label,
                f.points, to_string(f.shape).c_str(), s.size().x(), s.size().y(), s.size().z(), s.e1(), s.e2(), s.kx(),
                s.ky(), s.bend_angle(), f.residual, s.translation().x(), f.milliseconds);
  }
  return kExitOk;
}

}  // namespace gbc::cli
