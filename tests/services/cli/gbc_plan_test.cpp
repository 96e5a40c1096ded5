// Runs `gbc plan` as a user would: the whole pipeline on the generated mug, its JSON, and the
// statuses of refused input and of no grasp.
//
// The handle model is the committed one (GBC_DEFAULT_HANDLE_MODEL) when it exists; otherwise one
// is trained on the generator's ground truth into the suite's temp dir (`gbc train --ground-truth`,
// a few seconds).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "grasp/contact.h"
#include "grasp/force_closure_certificate.h"

namespace {

namespace fs = std::filesystem;

struct CommandOutput {
  int status = -1;
  std::string out, err;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const fs::path& suite_dir() {
  // One directory per process: ctest runs each test case as its own process, maybe in parallel.
  static const fs::path dir = fs::path(GBC_TEST_BINARY_DIR) / ("gbc_plan_test_tmp_" + std::to_string(::getpid()));
  return dir;
}

CommandOutput run_gbc(const std::string& args) {
  const fs::path out = suite_dir() / "stdout.txt", err = suite_dir() / "stderr.txt";
  const std::string command = std::string("'") + GBC_CLI_PATH + "' " + args + " >'" + out.string() + "' 2>'" +
                              err.string() + "'";
  const int raw = std::system(command.c_str());
  CommandOutput result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

class GbcPlan : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(suite_dir());
    fs::create_directories(suite_dir());
    if (fs::exists(GBC_DEFAULT_HANDLE_MODEL)) {
      model_ = GBC_DEFAULT_HANDLE_MODEL;
    } else {
      model_ = (suite_dir() / "gt_model.yml").string();
      const CommandOutput trained =
          run_gbc("train --ground-truth --folds 2 --out '" + model_ + "'");
      if (trained.status != 0) model_error_ = "gbc train --ground-truth failed: " + trained.err;
    }
    mug_ = (suite_dir() / "mug.ply").string();
    const CommandOutput generated = run_gbc("generate mug --out '" + mug_ + "'");
    if (generated.status != 0) model_error_ += "gbc generate mug failed: " + generated.err;
  }
  static void TearDownTestSuite() { fs::remove_all(suite_dir()); }

  void SetUp() override {
    if (!model_error_.empty()) GTEST_SKIP() << model_error_;
  }

  static std::string model_, mug_, model_error_;
};

std::string GbcPlan::model_, GbcPlan::mug_, GbcPlan::model_error_;

Eigen::Vector3d vec(const nlohmann::json& a) { return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()}; }

// gbc handle's text lists the parts and the tournament that chose among them (one match for the
// mug's two parts, with its margin).
TEST_F(GbcPlan, HandleTextListsThePartsAndTheTournament) {
  const CommandOutput handle = run_gbc("handle '" + mug_ + "' --model '" + model_ + "'");
  ASSERT_EQ(handle.status, 0) << handle.out << handle.err;
  EXPECT_NE(handle.out.find("2 part(s)"), std::string::npos) << handle.out;
  EXPECT_NE(handle.out.find("<- handle"), std::string::npos) << handle.out;
  const size_t at = handle.out.find("tournament: 0 v 1 -> ");
  ASSERT_NE(at, std::string::npos) << handle.out;
  EXPECT_NE(handle.out.find("(by ", at), std::string::npos) << handle.out;
}

// The per-face `label` and `handle` of the binary PLY `gbc handle --out` writes (its header names
// them after the face's vertex list: uchar count, 3 int indices, int label, uchar handle).
struct HandlePly {
  long vertices = -1, faces = -1;
  std::vector<int> label, handle;
};

HandlePly read_handle_ply(const fs::path& path) {
  const std::string bytes = read_text(path);
  HandlePly p;
  const size_t end = bytes.find("end_header\n");
  if (end == std::string::npos) return p;
  std::istringstream header(bytes.substr(0, end));
  for (std::string line; std::getline(header, line);) {
    if (line.rfind("element vertex ", 0) == 0) p.vertices = std::stol(line.substr(15));
    if (line.rfind("element face ", 0) == 0) p.faces = std::stol(line.substr(13));
  }
  const std::string want = "property list uchar int vertex_indices\nproperty int label\nproperty uchar handle\n";
  if (bytes.find(want) == std::string::npos || p.vertices < 0 || p.faces < 0) return p;
  const size_t face_record = 1 + 3 * 4 + 4 + 1;
  size_t at = end + 11 + static_cast<size_t>(p.vertices) * 12;
  if (bytes.size() != at + static_cast<size_t>(p.faces) * face_record) return p;
  for (long i = 0; i < p.faces; ++i, at += face_record) {
    std::int32_t label = 0;
    std::memcpy(&label, bytes.data() + at + 13, 4);
    p.label.push_back(label);
    p.handle.push_back(static_cast<unsigned char>(bytes[at + 17]));
  }
  return p;
}

// gbc handle --out: the input mesh in its own units and frame (the workshop File is in mm) with a
// `label` per face and `handle` 1 exactly on the chosen part's faces.
TEST_F(GbcPlan, HandleOutWritesTheMeshInItsUnitsWithPartAndHandleFaceProperties) {
  std::vector<std::pair<fs::path, std::string>> inputs = {{mug_, ""}};
  const fs::path file = fs::path(GBC_SHARED_DIR) / "data" / "workshop-tools" / "File" / "mesh.ply";
  if (fs::exists(file)) inputs.emplace_back(file, " --units mm");
  for (const auto& [mesh, units] : inputs) {
    const fs::path out = suite_dir() / (mesh.stem().string() + mesh.parent_path().filename().string() + "_parts.ply");
    const CommandOutput json = run_gbc("handle '" + mesh.string() + "' --model '" + model_ + "'" + units + " --json");
    ASSERT_EQ(json.status, 0) << json.err;
    const nlohmann::json j = nlohmann::json::parse(json.out);
    const int handle = j.at("handle").get<int>();
    const int parts = static_cast<int>(j.at("parts").size());
    const CommandOutput written =
        run_gbc("handle '" + mesh.string() + "' --model '" + model_ + "'" + units + " --out '" + out.string() + "'");
    ASSERT_EQ(written.status, 0) << written.err;
    EXPECT_NE(written.out.find("wrote " + out.string()), std::string::npos) << written.out;

    // Same vertices, faces and bounding box as the input, read the same way (units and frame kept).
    const nlohmann::json in = nlohmann::json::parse(run_gbc("inspect '" + mesh.string() + "'" + units + " --json").out);
    const nlohmann::json back = nlohmann::json::parse(run_gbc("inspect '" + out.string() + "'" + units + " --json").out);
    EXPECT_EQ(back.at("vertices"), in.at("vertices")) << mesh;
    EXPECT_EQ(back.at("faces"), in.at("faces")) << mesh;
    for (const char* corner : {"bbox_min", "bbox_max"}) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(back.at(corner).at(k).get<double>(), in.at(corner).at(k).get<double>(), 1e-6) << mesh << corner;
      }
    }
    const HandlePly ply = read_handle_ply(out);
    ASSERT_EQ(static_cast<long>(ply.label.size()), ply.faces) << "malformed " << out;
    ASSERT_GT(ply.faces, 0);
    int on_handle = 0;
    for (size_t i = 0; i < ply.label.size(); ++i) {
      EXPECT_GE(ply.label[i], 0);
      EXPECT_LT(ply.label[i], parts);
      EXPECT_EQ(ply.handle[i], ply.label[i] == handle ? 1 : 0) << "face " << i;
      on_handle += ply.handle[i];
    }
    EXPECT_GT(on_handle, 0) << mesh;
  }
}

TEST_F(GbcPlan, MugGivesACertifiedGraspOnTheHandle) {
  const std::string json_path = (suite_dir() / "mug_plan.json").string();
  const CommandOutput plan = run_gbc("plan '" + mug_ + "' --model '" + model_ + "' --json '" + json_path + "'");
  ASSERT_EQ(plan.status, 0) << plan.out << plan.err;
  EXPECT_NE(plan.out.find("status: OK"), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("<- handle"), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("tournament: 0 v 1 -> "), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("verified"), std::string::npos) << plan.out;
  EXPECT_NE(plan.err.find("segmentation"), std::string::npos) << "progress on stderr: " << plan.err;

  const nlohmann::json j = nlohmann::json::parse(read_text(json_path));
  for (const char* key : {"status", "units", "mu", "edges", "center_of_mass", "handle", "contacts", "quality",
                          "certificate", "timings_ms"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["status"], "OK");
  EXPECT_EQ(j["units"], "m");
  EXPECT_EQ(j["mu"].get<double>(), 0.5);
  EXPECT_EQ(j["edges"].get<int>(), 3);
  EXPECT_GT(j["quality"].get<double>(), 0.0);
  EXPECT_TRUE(j["certificate"]["verified"].get<bool>());
  const int handle = j["handle"]["part"].get<int>();
  // The generator writes the handle last (body first, by area); the segmenter orders parts by
  // decreasing area, so the mug's handle is the smaller part.
  EXPECT_GE(handle, 1);
  ASSERT_EQ(j["contacts"].size(), 4u);
  std::vector<gbc::Contact> contacts;
  for (const nlohmann::json& c : j["contacts"]) {
    EXPECT_EQ(c["part"].get<int>(), handle);
    const Eigen::Vector3d n = vec(c["normal"]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-9);
    ASSERT_EQ(c["cone_edges"].size(), 3u);
    for (const nlohmann::json& e : c["cone_edges"]) EXPECT_LT(vec(e).dot(n), 0.0) << "cone edges push into the object";
    contacts.emplace_back(vec(c["position"]), n, c["part"].get<int>());
  }
  // A receiver re-checks the certificate from the JSON alone.
  gbc::ForceClosureCertificate cert;
  for (int k = 0; k < 6; ++k) {
    const nlohmann::json& b = j["certificate"]["basis"][k];
    cert.basis[static_cast<size_t>(k)].finger = b["finger"].get<int>();
    cert.basis[static_cast<size_t>(k)].edge = b["edge"].is_string() ? gbc::WrenchId::kNormalWrench : b["edge"].get<int>();
    cert.coefficients(k) = j["certificate"]["coefficients"][k].get<double>();
  }
  const nlohmann::json& g = j["certificate"]["gamma"];
  cert.gamma.finger = g["finger"].get<int>();
  cert.gamma.edge = g["edge"].is_string() ? gbc::WrenchId::kNormalWrench : g["edge"].get<int>();
  gbc::WrenchOptions w;
  w.mu = j["mu"].get<double>();
  w.edges = j["edges"].get<int>();
  w.torque_length = j["torque_length"].get<double>();  // the mug is in metres
  const gbc::CertificateCheck check = gbc::verify_certificate(contacts, vec(j["center_of_mass"]), w, cert);
  EXPECT_TRUE(check.valid) << check.reason;
  // Tampering with the claim breaks it.
  cert.coefficients(0) = -cert.coefficients(0);
  EXPECT_FALSE(gbc::verify_certificate(contacts, vec(j["center_of_mass"]), w, cert).valid);
  for (const char* stage : {"load", "segmentation", "fitting", "classification", "planning", "verification", "total"}) {
    EXPECT_TRUE(j["timings_ms"].contains(stage)) << stage;
  }
}

// Issue 5's bar on the six workshop tools (when ../shared has them) with the committed model: the
// surface point nearest to the person's grasp lies on the chosen part on at least five; every
// miss says which match knocked the grasped part out and by how much.
TEST_F(GbcPlan, EvalHandleFindsTheGraspedPartOnFiveWorkshopToolsAndExplainsTheMisses) {
  const fs::path tools = fs::path(GBC_SHARED_DIR) / "data" / "workshop-tools";
  if (!fs::is_directory(tools)) GTEST_SKIP() << "no " << tools;
  if (model_ != GBC_DEFAULT_HANDLE_MODEL) GTEST_SKIP() << "no committed model";
  std::string dirs;
  int seen = 0;
  for (const char* tool : {"Adjustable_Wrench", "File", "Hammer", "Pliers", "Rubber_Mallet", "Screwdriver"}) {
    if (!fs::exists(tools / tool / "mesh.ply")) continue;
    dirs += " '" + (tools / tool).string() + "'";
    ++seen;
  }
  if (seen < 6) GTEST_SKIP() << "only " << seen << " of the six tools in " << tools;
  const CommandOutput eval = run_gbc("eval-handle" + dirs + " --model '" + model_ + "'");
  ASSERT_EQ(eval.status, 0) << eval.out << eval.err;
  int hits = -1, total = -1;
  const size_t at = eval.out.find("hits: ");
  ASSERT_NE(at, std::string::npos) << eval.out;
  ASSERT_EQ(std::sscanf(eval.out.c_str() + at, "hits: %d / %d", &hits, &total), 2) << eval.out;
  EXPECT_EQ(total, 6);
  EXPECT_GE(hits, 5) << eval.out;
  int misses = 0, explained = 0;
  for (size_t p = eval.out.find(" miss\n"); p != std::string::npos; p = eval.out.find(" miss\n", p + 1)) ++misses;
  for (size_t p = eval.out.find(", under the grasp, lost to part "); p != std::string::npos;
       p = eval.out.find(", under the grasp, lost to part ", p + 1)) {
    ++explained;
  }
  EXPECT_EQ(misses, total - hits) << eval.out;
  EXPECT_EQ(explained, misses) << eval.out;

  // The JSON lines say the same, one object per tool.
  const CommandOutput json = run_gbc("eval-handle" + dirs + " --model '" + model_ + "' --json");
  ASSERT_EQ(json.status, 0) << json.err;
  std::istringstream lines(json.out);
  int objects = 0, json_hits = 0;
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    ++objects;
    json_hits += j.at("hit").get<bool>() ? 1 : 0;
    EXPECT_EQ(j.at("grasp_part_lost").is_null(), j.at("hit").get<bool>()) << line;
  }
  EXPECT_EQ(objects, 6);
  EXPECT_EQ(json_hits, hits);
}

// The six workshop tools (when ../shared has them): a certified grasp with free fingertips on
// every one, and with each shipped hand on at least five (the hand is placed along the fitted
// handle's long axis; the File's chosen part is the small ring of issue 5, where neither hand fits).
TEST_F(GbcPlan, WorkshopToolsGetCertifiedGraspsWithAndWithoutAHand) {
  const fs::path tools = fs::path(GBC_SHARED_DIR) / "data" / "workshop-tools";
  if (!fs::is_directory(tools)) GTEST_SKIP() << "no " << tools;
  const fs::path hands = fs::path(GBC_SOURCE_DIR) / "deploy" / "hands";
  int free_ok = 0, dlr4_ok = 0, human5_ok = 0, seen = 0;
  for (const char* tool : {"Adjustable_Wrench", "File", "Hammer", "Pliers", "Rubber_Mallet", "Screwdriver"}) {
    const fs::path mesh = tools / tool / "mesh.ply";
    if (!fs::exists(mesh)) continue;
    ++seen;
    for (const std::string hand : {"", "dlr4", "human5"}) {
      const std::string json_path = (suite_dir() / (std::string(tool) + hand + ".json")).string();
      const CommandOutput plan =
          run_gbc("plan '" + mesh.string() + "' --model '" + model_ + "' --budget-ms 300 --json '" + json_path + "'" +
                  (hand.empty() ? std::string() : " --hand '" + (hands / (hand + ".yaml")).string() + "'"));
      const nlohmann::json j = nlohmann::json::parse(read_text(json_path));
      if (j["status"] != "OK") continue;
      EXPECT_EQ(plan.status, 0) << tool << " " << hand;
      const int handle = j["handle"]["part"].get<int>();
      for (const auto& c : j["contacts"]) EXPECT_EQ(c["part"].get<int>(), handle) << tool << " " << hand;
      ++(hand.empty() ? free_ok : hand == "dlr4" ? dlr4_ok : human5_ok);
    }
  }
  if (seen < 6) GTEST_SKIP() << "only " << seen << " of the six tools in " << tools;
  EXPECT_EQ(free_ok, 6);
  EXPECT_GE(dlr4_ok, 5);
  EXPECT_GE(human5_ok, 5);
}

TEST_F(GbcPlan, NoGraspHasItsOwnStatus) {
  const std::string json_path = (suite_dir() / "nograsp.json").string();
  const CommandOutput plan =
      run_gbc("plan '" + mug_ + "' --model '" + model_ + "' --fingers 64 --spacing 1 --budget-ms 300 --json '" + json_path + "'");
  EXPECT_EQ(plan.status, 4) << plan.out << plan.err;
  EXPECT_NE(plan.out.find("NO_GRASP"), std::string::npos) << plan.out;
  const nlohmann::json j = nlohmann::json::parse(read_text(json_path));
  EXPECT_EQ(j["status"], "NO_GRASP");
  EXPECT_TRUE(j["contacts"].empty());
  EXPECT_TRUE(j["certificate"].is_null());
  const CommandOutput help = run_gbc("plan -h");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("4 NO_GRASP"), std::string::npos) << help.out;
}

TEST_F(GbcPlan, RefusedInputExitsWithTheIntakeStatus) {
  const fs::path bad = suite_dir() / "bad.ply";
  std::ofstream(bad) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n";
  const CommandOutput plan = run_gbc("plan '" + bad.string() + "' --model '" + model_ + "'");
  EXPECT_GE(plan.status, 10) << plan.err;
  EXPECT_LE(plan.status, 19) << plan.err;
  const CommandOutput inspect = run_gbc("inspect '" + bad.string() + "'");
  EXPECT_EQ(plan.status, inspect.status) << "the same refusal as gbc inspect";
  EXPECT_EQ(run_gbc("plan '" + (suite_dir() / "missing.ply").string() + "' --model '" + model_ + "'").status,
            run_gbc("inspect '" + (suite_dir() / "missing.ply").string() + "'").status);
  EXPECT_EQ(run_gbc("plan '" + mug_ + "' --model '" + model_ + "' --edges 2").status, 2);
}

}  // namespace
