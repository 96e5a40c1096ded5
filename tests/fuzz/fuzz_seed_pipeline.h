#pragma once

// One small object through the whole pipeline, in process, with the services' own request
// functions: the valid samples the corpus generator writes as seeds (the fuzz targets read the
// planner's fixed partners back from those committed seeds), and the targets' stage options.

#include <cstdint>
#include <vector>

#include "config/stage_config.h"
#include "dds/topics.h"
#include "gbc/GraspResult.h"
#include "gbc/HandleChoice.h"
#include "gbc/MeshRequest.h"
#include "gbc/PartModels.h"
#include "gbc/SegmentedMesh.h"
#include "gbc/ServiceStatus.h"

namespace gbc::fuzz {

/// The samples of one request of the seed object (a coarse two-part mug of 204 vertices), each
/// made by the stage that makes it in the services, all with status OK.
struct SeedPipeline {
  gbc::msg::MeshRequest request;     ///< the mug's triangles, metres, timeout 30 s
  gbc::msg::SegmentedMesh segmented; ///< segment_request of `request`
  gbc::msg::PartModels models;       ///< fit_request of `segmented`
  gbc::msg::HandleChoice choice;     ///< classify_request of `models` (built-in handle model)
  gbc::msg::GraspResult result;      ///< plan_request of `segmented` and `choice`
  gbc::msg::ServiceStatus status;    ///< a fitter's heartbeat while it works on the request
};

/// The stage options the fuzz targets run with: the services' defaults (StageConfig{}), except a
/// planner time budget of 100 ms instead of 2 s so that a fuzzed search that finds nothing costs
/// a fuzzing run 100 ms, not 2 s (the code paths are the same).
const StageConfig& fuzz_stage_config();

/// The seed object's samples, made once (a few hundred ms) on first use.
/// Aborts with a message if a stage does not answer OK (the fixtures would be meaningless).
const SeedPipeline& seed_pipeline();

/// A sample as the DDS payload its topic's type support writes (encapsulation + CDR).
/// @param sample a gbc::msg::<Type> of `topic`'s type.
std::vector<std::uint8_t> serialize_payload(gbc::dds::Topic topic, const void* sample);

}  // namespace gbc::fuzz
