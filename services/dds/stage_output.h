#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "dds/service_main.h"
#include "dds/stage_runtime.h"
#include "gbc/Common.h"

namespace gbc::dds {

/// When and where a stage started on one request.
struct StageStart {
  std::int64_t wall_ns = wall_clock_ns();                          ///< for StageRecord.started_ns
  std::chrono::steady_clock::time_point steady = std::chrono::steady_clock::now();  ///< for elapsed_ms
};

/// The end of every stage's work on one request: fills the stage's record of the trace
/// (instance, start, elapsed), writes the sample, arranges for its instance to be unregistered
/// once the request is finished (StageRuntimeBase::track_written), counts the outcome and logs
/// a failure.
/// @tparam Sample a gbc::msg pipeline type (request_id, status, message, trace).
/// @param record   which record of the trace is this stage's (e.g. `[](auto& t) -> auto& { return t.fit(); }`).
/// @param deadline_ns the request's wall-clock deadline (for unregistering when no result ever comes).
/// @param unregister_on_result false for GraspResult (see track_written).
/// @return whether the sample was written.
template <class Sample>
bool publish_stage_output(StageRuntimeBase& rt, eprosima::fastdds::dds::DataWriter* writer, Sample& out,
                          const std::function<gbc::msg::StageRecord&(gbc::msg::PipelineTrace&)>& record,
                          const StageStart& start, std::int64_t deadline_ns, bool unregister_on_result = true) {
  gbc::msg::PipelineTrace trace = out.trace();
  gbc::msg::StageRecord& r = record(trace);
  r.instance(rt.instance());
  r.started_ns(start.wall_ns);
  r.elapsed_ms(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start.steady).count());
  out.trace(trace);
  const std::string id = out.request_id().to_string();
  // DataWriter::write(void*) returns bool in Fast DDS 2.9. A refusal (resource limits) would lose
  // the request downstream: say so loudly and count it as failed.
  if (!writer->write(&out)) {
    const std::string error = id + ": the " + writer->get_topic()->get_name() +
                              " writer refused the sample (resource limits full?); the request is lost";
    rt.count_outcome(false, error);
    log_line(rt.instance(), error);
    return false;
  }
  rt.track_written(
      id, rt.steady_deadline(deadline_ns),
      [writer, id] {
        Sample key;
        key.request_id(id);
        writer->unregister_instance(&key, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
      },
      unregister_on_result);
  const bool ok = out.status() == gbc::msg::STATUS_OK;
  rt.count_outcome(ok, out.message());
  if (!ok) log_line(rt.instance(), id + ": " + out.message());
  return true;
}

}  // namespace gbc::dds
