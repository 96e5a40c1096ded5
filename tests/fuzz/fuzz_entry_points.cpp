#include "fuzz_entry_points.h"

#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <unistd.h>

#include "classifier/classify_request.h"
#include "dds/grasp_result_convert.h"
#include "dds/participant.h"
#include "dds/segmented_mesh_convert.h"
#include "dds/sharded_work.h"
#include "fitter/fit_request.h"
#include "fuzz_seed_pipeline.h"
#include "grasp/force_closure_certificate.h"
#include "mesh/load_mesh.h"
#include "planner/plan_request.h"
#include "segmenter/segment_request.h"

namespace gbc::fuzz {
namespace {

namespace msg = gbc::msg;
using gbc::dds::Topic;

[[noreturn]] void broken(Target target, const std::string& what) {
  std::fprintf(stderr, "gbc fuzz %s: %s\n", target_name(target), what.c_str());
  std::fflush(stderr);
  std::abort();
}

// ------------------------------------------------------------------------------------ mesh files

// A directory of this process under $TMPDIR, removed at exit.
class ScratchDir {
 public:
  ScratchDir()
      : path_(std::filesystem::temp_directory_path() / ("gbc-fuzz-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string write(const char* extension, const std::uint8_t* data, std::size_t size) const {
    const std::string file = (path_ / (std::string("input.") + extension)).string();
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) throw std::runtime_error("gbc fuzz: cannot write " + file);
    return file;
  }

 private:
  std::filesystem::path path_;
};

const char* extension_of(Target target) {
  switch (target) {
    case Target::kMeshObj: return "obj";
    case Target::kMeshPly: return "ply";
    case Target::kMeshStl: return "stl";
    case Target::kMeshOff: return "off";
    case Target::kMeshGltf: return "gltf";
    case Target::kMeshGlb: return "glb";
    default: return "";
  }
}

// load_mesh as `gbc inspect` / `gbc plan` call it (default limits), then what LoadedMesh promises.
Outcome run_mesh_file(Target target, const std::uint8_t* data, std::size_t size) {
  static const ScratchDir scratch;
  const std::string path = scratch.write(extension_of(target), data, size);
  LoadedMesh loaded;
  try {
    loaded = load_mesh(path);
  } catch (const MeshIntakeError&) {
    return Outcome::kRefused;
  }
  const TriangleMesh& m = loaded.mesh;
  if (m.num_faces() < 4) broken(target, "load_mesh accepted " + std::to_string(m.num_faces()) + " triangles (< 4)");
  if (loaded.normals.rows() != m.num_vertices() || loaded.normals.cols() != 3) {
    broken(target, "load_mesh returned " + std::to_string(loaded.normals.rows()) + " normals for " +
                       std::to_string(m.num_vertices()) + " vertices");
  }
  if (!loaded.normals.allFinite()) broken(target, "load_mesh returned non-finite vertex normals");
  return Outcome::kAccepted;
}

// ------------------------------------------------------------------------------------ DDS samples

// What a DataReader does with a received payload (TakingListener's take_next_sample): Fast DDS'
// ReadTakeCommand calls the TopicDataType's deserialize itself (type_->deserialize), not
// TypeSupport::deserialize, which would catch what the generated code throws.
template <class Sample>
bool deserialize(Topic topic, const std::uint8_t* data, std::size_t size, Sample& sample) {
  static eprosima::fastdds::dds::TypeSupport type = gbc::dds::topic_type_support(topic);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size > 0 ? size : 1));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  return type->deserialize(&payload, &sample);
}

// A committed seed (tests/fuzz/corpus/<file>), the fixed partner of a join: read from the corpus
// rather than recomputed, so that it always matches the committed seeds of the other side.
template <class Sample>
const Sample& committed_seed(Topic topic, const char* file) {
  static const Sample sample = [&] {
    const std::string path = std::string(GBC_FUZZ_SOURCE_DIR) + "/corpus/" + file;
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Sample s;
    if (bytes.empty() || !deserialize(topic, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), s)) {
      std::fprintf(stderr, "gbc fuzz: cannot read the seed %s\n", path.c_str());
      std::abort();
    }
    return s;
  }();
  return sample;
}

const msg::SegmentedMesh& seed_mesh() { return committed_seed<msg::SegmentedMesh>(Topic::kSegmentedMesh, "idl_segmented_mesh/mug.cdr"); }
const msg::HandleChoice& seed_choice() { return committed_seed<msg::HandleChoice>(Topic::kHandleChoice, "idl_handle_choice/mug.cdr"); }

// A certified result must verify on the receiver's side (what `gbc watch` re-checks).
void check_certified(Target target, const msg::GraspResult& result) {
  if (result.status() != msg::STATUS_OK) return;
  CertificateCheck check;
  try {
    check = verify_certificate(gbc::dds::contacts_from(result), Eigen::Vector3d(result.certificate().center_of_mass().data()),
                               gbc::dds::wrench_options_from(result.certificate()),
                               gbc::dds::certificate_from(result.certificate()));
  } catch (const std::invalid_argument& e) {
    broken(target, std::string("a STATUS_OK GraspResult cannot be checked: ") + e.what());
  }
  if (!check.valid) broken(target, "a STATUS_OK GraspResult does not verify: " + check.reason);
}

// The planner's work; OK and NO_GRASP are answers, anything else the refusal of its inputs.
Outcome plan(Target target, const msg::SegmentedMesh& mesh, const msg::HandleChoice& choice) {
  msg::GraspResult result;
  services::plan_request(mesh, choice, fuzz_stage_config().planner, result);
  check_certified(target, result);
  return result.status() == msg::STATUS_OK || result.status() == msg::STATUS_NO_GRASP ? Outcome::kAccepted
                                                                                      : Outcome::kRefused;
}

// The segmenter: a refused mesh is STATUS_INVALID_INPUT; an INTERNAL_ERROR is a bug of the intake
// or the segmentation on input the intake let through; what it answers OK the fitter must read.
Outcome run_mesh_request(const std::uint8_t* data, std::size_t size) {
  const Target target = Target::kMeshRequest;
  msg::MeshRequest request;
  if (!deserialize(Topic::kMeshRequest, data, size, request)) return Outcome::kRefused;
  msg::SegmentedMesh out;
  services::segment_request(request, fuzz_stage_config().segmenter, MeshLoadOptions{}, out);
  if (out.status() == msg::STATUS_INVALID_INPUT) return Outcome::kRefused;
  if (out.status() != msg::STATUS_OK) broken(target, "segment_request answered " + std::string(gbc::dds::to_string(out.status())) + ": " + out.message());
  try {
    gbc::dds::stage_mesh_from(out);
  } catch (const std::invalid_argument& e) {
    broken(target, std::string("the fitter refuses the segmenter's own SegmentedMesh: ") + e.what());
  }
  return Outcome::kAccepted;
}

// The fitter (a malformed sample is STATUS_INTERNAL_ERROR, documented) and the planner (joined
// with the seed object's handle choice).
Outcome run_segmented_mesh(const std::uint8_t* data, std::size_t size) {
  msg::SegmentedMesh mesh;
  if (!deserialize(Topic::kSegmentedMesh, data, size, mesh)) return Outcome::kRefused;
  msg::PartModels models;
  services::fit_request(mesh, fuzz_stage_config().fitter, PartModelOptions{}, models);
  plan(Target::kSegmentedMesh, mesh, seed_choice());
  return models.status() == msg::STATUS_OK ? Outcome::kAccepted : Outcome::kRefused;
}

// The classifier, and the planner on what it chose (joined with the seed object's mesh).
Outcome run_part_models(const std::uint8_t* data, std::size_t size) {
  static const HandleClassifier classifier = HandleClassifier::load(GBC_DEFAULT_HANDLE_MODEL);
  msg::PartModels models;
  if (!deserialize(Topic::kPartModels, data, size, models)) return Outcome::kRefused;
  msg::HandleChoice choice;
  services::classify_request(models, classifier, choice);
  if (choice.status() != msg::STATUS_OK) return Outcome::kRefused;
  plan(Target::kPartModels, seed_mesh(), choice);
  return Outcome::kAccepted;
}

Outcome run_handle_choice(const std::uint8_t* data, std::size_t size) {
  msg::HandleChoice choice;
  if (!deserialize(Topic::kHandleChoice, data, size, choice)) return Outcome::kRefused;
  return plan(Target::kHandleChoice, seed_mesh(), choice);
}

// A controller's check of a received result (gbc watch's library check).
Outcome run_grasp_result(const std::uint8_t* data, std::size_t size) {
  msg::GraspResult result;
  if (!deserialize(Topic::kGraspResult, data, size, result)) return Outcome::kRefused;
  if (!result.certificate().force_closure()) return Outcome::kAccepted;
  try {
    verify_certificate(gbc::dds::contacts_from(result), Eigen::Vector3d(result.certificate().center_of_mass().data()),
                       gbc::dds::wrench_options_from(result.certificate()),
                       gbc::dds::certificate_from(result.certificate()));
  } catch (const std::invalid_argument&) {
    return Outcome::kRefused;  // a contact with a zero normal, bad wrench options: reported, not thrown
  }
  return Outcome::kAccepted;
}

// A stage's heartbeat bookkeeping (StageRuntime::peer_heartbeat), then a take over the live set.
Outcome run_service_status(const std::uint8_t* data, std::size_t size) {
  msg::ServiceStatus status;
  if (!deserialize(Topic::kServiceStatus, data, size, status)) return Outcome::kRefused;
  gbc::dds::ShardedWorkOptions options;
  options.self = "fitter-1@fuzz";
  gbc::dds::ShardedWork<int> work(options, [](const int&) { return true; });
  const auto now = gbc::dds::ShardedWork<int>::Clock::now();
  work.set_accepting(true);
  work.offer("6f1c2a9e-3b7d-4c52-9a0e-1d2f3b4c5d6e", now + std::chrono::seconds(10), [](int& v) { v = 1; });
  std::vector<std::string> working, finished;
  for (const auto& id : status.working_on()) working.push_back(id.to_string());
  for (const auto& id : status.finished()) finished.push_back(id.to_string());
  if (status.stage() == msg::STAGE_FIT) {
    work.peer_heartbeat(status.instance().to_string(), status.accepting(), std::move(working), finished, now,
                        status.processed());
  }
  work.take(now);
  return Outcome::kAccepted;
}

}  // namespace

const std::vector<Target>& all_targets() {
  static const std::vector<Target> targets = {
      Target::kMeshObj,     Target::kMeshPly,       Target::kMeshStl,     Target::kMeshOff,
      Target::kMeshGltf,    Target::kMeshGlb,       Target::kMeshRequest, Target::kSegmentedMesh,
      Target::kPartModels,  Target::kHandleChoice,  Target::kGraspResult, Target::kServiceStatus};
  return targets;
}

const char* target_name(Target target) {
  switch (target) {
    case Target::kMeshObj: return "mesh_obj";
    case Target::kMeshPly: return "mesh_ply";
    case Target::kMeshStl: return "mesh_stl";
    case Target::kMeshOff: return "mesh_off";
    case Target::kMeshGltf: return "mesh_gltf";
    case Target::kMeshGlb: return "mesh_glb";
    case Target::kMeshRequest: return "idl_mesh_request";
    case Target::kSegmentedMesh: return "idl_segmented_mesh";
    case Target::kPartModels: return "idl_part_models";
    case Target::kHandleChoice: return "idl_handle_choice";
    case Target::kGraspResult: return "idl_grasp_result";
    case Target::kServiceStatus: return "idl_service_status";
  }
  return "?";
}

const char* to_string(Outcome outcome) { return outcome == Outcome::kAccepted ? "accepted" : "refused"; }

Target target_from_name(const std::string& name) {
  std::string names;
  for (Target t : all_targets()) {
    if (name == target_name(t)) return t;
    names += std::string(names.empty() ? "" : ", ") + target_name(t);
  }
  throw std::invalid_argument("unknown fuzz target '" + name + "' (targets: " + names + ")");
}

Outcome run_input(Target target, const std::uint8_t* data, std::size_t size) {
  switch (target) {
    case Target::kMeshObj:
    case Target::kMeshPly:
    case Target::kMeshStl:
    case Target::kMeshOff:
    case Target::kMeshGltf:
    case Target::kMeshGlb: return run_mesh_file(target, data, size);
    case Target::kMeshRequest: return run_mesh_request(data, size);
    case Target::kSegmentedMesh: return run_segmented_mesh(data, size);
    case Target::kPartModels: return run_part_models(data, size);
    case Target::kHandleChoice: return run_handle_choice(data, size);
    case Target::kGraspResult: return run_grasp_result(data, size);
    case Target::kServiceStatus: return run_service_status(data, size);
  }
  throw std::invalid_argument("run_input: unknown target");
}

}  // namespace gbc::fuzz
