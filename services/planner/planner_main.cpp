// gbc-planner: SegmentedMesh + HandleChoice (joined by request id) -> force-closure grasp on the handle -> GraspResult.
#include <optional>

#include "dds/service_main.h"
#include "dds/stage_output.h"
#include "dds/stage_runtime.h"
#include "gbc/GraspResult.h"
#include "gbc/HandleChoice.h"
#include "gbc/SegmentedMesh.h"
#include "planner/plan_request.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace dds = gbc::dds;
namespace msg = gbc::msg;
namespace services = gbc::services;

/// The planner's join: the mesh (from the segmenter) and the handle (from the classifier).
struct PlanInputs {
  std::optional<msg::SegmentedMesh> mesh;
  std::optional<msg::HandleChoice> choice;
};

// A request can be planned once its handle is known and, unless it already failed upstream,
// its mesh is there.
bool ready(const PlanInputs& in) {
  return in.choice && (in.mesh || in.choice->status() != msg::STATUS_OK);
}

void serve(const dds::ServiceSetup& setup) {
  dds::StageRuntime<PlanInputs> rt(setup.runtime, ready);
  fdds::DataWriter* writer = rt.participant().create_writer(dds::Topic::kGraspResult);
  dds::TakingListener<msg::SegmentedMesh> mesh_listener([&rt](msg::SegmentedMesh&& s, const fdds::SampleInfo&) {
    const std::string id = s.request_id().to_string();
    const std::int64_t deadline = s.deadline_ns();
    rt.offer(id, deadline, [&s](PlanInputs& in) { in.mesh = std::move(s); });
  });
  dds::TakingListener<msg::HandleChoice> choice_listener([&rt](msg::HandleChoice&& c, const fdds::SampleInfo&) {
    const std::string id = c.request_id().to_string();
    const std::int64_t deadline = c.deadline_ns();
    rt.offer(id, deadline, [&c](PlanInputs& in) { in.choice = std::move(c); });
  });
  fdds::DataReader* mesh_reader = rt.participant().create_reader(dds::Topic::kSegmentedMesh, &mesh_listener);
  fdds::DataReader* choice_reader = rt.participant().create_reader(dds::Topic::kHandleChoice, &choice_listener);
  dds::log_line(rt.instance(), "serving " + std::string(dds::topic_name(dds::Topic::kSegmentedMesh)) + " + " +
                                   dds::topic_name(dds::Topic::kHandleChoice) + " on domain " +
                                   std::to_string(rt.participant().domain()));
  rt.run([&](dds::StageRuntime<PlanInputs>::Item& item) {
    PlanInputs& in = item.payload;
    const dds::StageStart start;
    msg::GraspResult out;
    std::int64_t deadline = 0;
    // A join that failed upstream is answered even past its deadline (with its own status).
    if (ready(in) && !(item.expired && in.choice->status() == msg::STATUS_OK)) {
      deadline = in.choice->deadline_ns();
      services::plan_request(in.mesh ? *in.mesh : msg::SegmentedMesh(), *in.choice, setup.config.planner, out);
    } else {
      // Expired, or an input never came: say which stage did not deliver.
      const bool have_choice = in.choice.has_value();
      const auto& id_source = have_choice ? in.choice->request_id() : in.mesh->request_id();
      const std::string object = have_choice ? in.choice->object_id() : in.mesh->object_id();
      const long long stamp = have_choice ? in.choice->stamp_ns() : in.mesh->stamp_ns();
      deadline = have_choice ? in.choice->deadline_ns() : in.mesh->deadline_ns();
      // The stage whose output this planner lacks: the classifier's HandleChoice, else (an OK
      // choice came, so the segmenter did answer the fitter) the SegmentedMesh on its way here.
      const bool lacks_mesh = have_choice && !in.mesh && in.choice->status() == msg::STATUS_OK;
      const msg::PipelineStage stage = !have_choice ? msg::STAGE_CLASSIFY
                                     : lacks_mesh   ? msg::STAGE_SEGMENT
                                                    : msg::STAGE_PLAN;
      services::fail_request(id_source.to_string(), object, stamp, msg::STATUS_TIMEOUT, stage, "timeout",
                             !have_choice ? "the request's deadline passed before its HandleChoice arrived"
                             : lacks_mesh ? "the request's deadline passed before its SegmentedMesh reached the planner "
                                            "(its HandleChoice came)"
                                          : "the request's deadline passed before a planner took it",
                             out);
      if (have_choice) out.trace(in.choice->trace());
    }
    msg::PipelineTrace trace = out.trace();
    trace.total_ms(out.stamp_ns() > 0 ? (dds::wall_clock_ns() - out.stamp_ns()) / 1e6 : 0.0);
    out.trace(trace);
    // A peer's result for the same request may have arrived meanwhile (a takeover race): a
    // controller must never see two.
    if (rt.is_done(item.id)) {
      dds::log_line(rt.instance(), item.id + ": a peer answered first; result dropped");
      return;
    }
    // Ownership moved while this instance planned (a peer joined or came back): only the owner
    // answers, so two planners that both started the request never both publish. The request is
    // held again here and, should the owner lack it, adopted later (ShardedWork).
    if (!item.adopted && !rt.work().owns(item.id)) {
      dds::log_line(rt.instance(), item.id + ": now owned by " + rt.work().owner(item.id) + "; handed back unpublished");
      item.release = true;  // its inputs (item.payload) are still whole
      return;
    }
    // Journaled before the write, announced once delivered: every matched reader acknowledged
    // it, or 100 ms passed (a slow or dead reader: the reliable protocol goes on repairing while
    // this process lives). See StageRuntimeBase::journal_own_answer for why this order.
    rt.journal_own_answer(item.id);
    if (dds::publish_stage_output(rt, writer, out,
                                  [](msg::PipelineTrace& t) -> msg::StageRecord& { return t.plan(); }, start, deadline,
                                  false)) {
      writer->wait_for_acknowledgments(&out, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown,
                                       eprosima::fastrtps::Duration_t(0, 100'000'000));
      rt.answered_here(item.id);
    }
  });
  rt.participant().delete_reader(mesh_reader);
  rt.participant().delete_reader(choice_reader);
  dds::log_line(rt.instance(), "stopped");
}

}  // namespace

int main(int argc, char** argv) {
  return gbc::dds::service_main("gbc-planner", [&] {
    const auto setup = gbc::dds::parse_service_command_line(
        "gbc-planner",
        "Plans an n-finger force-closure grasp on the handle of each object (thesis 4.4, prop. 21): joins the "
        "SegmentedMesh and the HandleChoice of a request by its id, draws fingertips among the handle's vertices "
        "with their outward normals, and publishes exactly one GraspResult per request with a certificate any "
        "receiver can re-check, or the status (NO_GRASP, INVALID_INPUT, TIMEOUT, INTERNAL_ERROR) and why.",
        gbc::msg::STAGE_PLAN, argc, argv);
    if (setup) serve(*setup);
  });
}
