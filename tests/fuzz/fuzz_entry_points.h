#pragma once

// The entry points of gbc's fuzz targets: what a hostile mesh file or a hostile DDS sample
// reaches, called exactly as the product calls it. Shared by the libFuzzer executables (clang,
// tests/fuzz/clang/) and the regression replay (g++, fuzz_regression_test), so every kept input
// runs through the same code in every build.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gbc::fuzz {

/// One fuzz target: a mesh file format (the input is a whole file; its content decides the
/// variant, so mesh_ply covers ascii and binary PLY and mesh_stl both STLs) or a DDS topic type
/// (the input is a serialized payload: 4-byte encapsulation header, then CDR).
enum class Target {
  kMeshObj,        ///< "mesh_obj": load_mesh of an .obj file
  kMeshPly,        ///< "mesh_ply"
  kMeshStl,        ///< "mesh_stl"
  kMeshOff,        ///< "mesh_off"
  kMeshGltf,       ///< "mesh_gltf"
  kMeshGlb,        ///< "mesh_glb"
  kMeshRequest,    ///< "idl_mesh_request": the segmenter's work on it (segment_request)
  kSegmentedMesh,  ///< "idl_segmented_mesh": the fitter's (fit_request) and the planner's (plan_request)
  kPartModels,     ///< "idl_part_models": the classifier's (classify_request), then the planner's
  kHandleChoice,   ///< "idl_handle_choice": the planner's, joined with a fixed valid SegmentedMesh
  kGraspResult,    ///< "idl_grasp_result": a controller's certificate check (as `gbc watch`)
  kServiceStatus,  ///< "idl_service_status": a stage's heartbeat bookkeeping (ShardedWork)
};

/// What an input came to.
enum class Outcome {
  kAccepted,  ///< read or deserialized, and the service-side work answered OK (or NO_GRASP)
  kRefused,   ///< refused the documented way: a MeshIntakeError, deserialize() == false, a failed status
};

/// Every target, in the order of Target.
const std::vector<Target>& all_targets();

/// The target's name: its executable is fuzz_<name>, its seeds are tests/fuzz/corpus/<name>/.
const char* target_name(Target target);

/// "accepted" or "refused".
const char* to_string(Outcome outcome);

/// @throws std::invalid_argument for a name that is not a target's, listing the names.
Target target_from_name(const std::string& name);

/// Runs one input through the target's entry points. A refusal is an outcome, not an error:
/// anything else is a bug, and is made loud. An exception other than the documented refusals
/// propagates (libFuzzer reports it as a crash, the replay test as a failure); a result that
/// breaks its documented invariants (an INTERNAL_ERROR answer to bad input, a mesh the next stage
/// refuses, a certified grasp whose certificate does not verify) aborts with a message on stderr.
/// Mesh files are written to a scratch directory under $TMPDIR (removed at exit) first, as
/// load_mesh reads a path.
/// @param data the input bytes; @param size their count (0 is a valid input).
Outcome run_input(Target target, const std::uint8_t* data, std::size_t size);

}  // namespace gbc::fuzz
