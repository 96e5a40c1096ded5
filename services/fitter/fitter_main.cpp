// gbc-fitter: SegmentedMesh -> one superquadric per part -> PartModels.
#include "dds/service_main.h"
#include "dds/stage_output.h"
#include "dds/stage_runtime.h"
#include "fitter/fit_request.h"
#include "gbc/PartModels.h"
#include "gbc/SegmentedMesh.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace dds = gbc::dds;
namespace msg = gbc::msg;
namespace services = gbc::services;
using gbc::PartModelOptions;

void serve(const dds::ServiceSetup& setup) {
  dds::StageRuntime<msg::SegmentedMesh> rt(setup.runtime, [](const msg::SegmentedMesh&) { return true; });
  fdds::DataWriter* writer = rt.participant().create_writer(dds::Topic::kPartModels);
  dds::TakingListener<msg::SegmentedMesh> listener([&rt](msg::SegmentedMesh&& s, const fdds::SampleInfo&) {
    const std::string id = s.request_id().to_string();
    const std::int64_t deadline = s.deadline_ns();
    rt.offer(id, deadline, [&s](msg::SegmentedMesh& slot) { slot = std::move(s); });
  });
  fdds::DataReader* reader = rt.participant().create_reader(dds::Topic::kSegmentedMesh, &listener);
  dds::log_line(rt.instance(), "serving " + std::string(dds::topic_name(dds::Topic::kSegmentedMesh)) + " on domain " +
                                   std::to_string(rt.participant().domain()));
  const PartModelOptions part;
  rt.run([&](dds::StageRuntime<msg::SegmentedMesh>::Item& item) {
    msg::SegmentedMesh& mesh = item.payload;
    const dds::StageStart start;
    if (item.expired && mesh.status() == msg::STATUS_OK) {
      mesh.status(msg::STATUS_TIMEOUT);  // fit_request forwards it without fitting
      mesh.failed_stage(msg::STAGE_FIT);
      mesh.reason("timeout");
      mesh.message("the request's deadline passed before a fitter took it");
    }
    msg::PartModels out;
    services::fit_request(mesh, setup.config.fitter, part, out);
    dds::publish_stage_output(rt, writer, out, [](msg::PipelineTrace& t) -> msg::StageRecord& { return t.fit(); },
                              start, mesh.deadline_ns());
  });
  rt.participant().delete_reader(reader);
  dds::log_line(rt.instance(), "stopped");
}

}  // namespace

int main(int argc, char** argv) {
  return gbc::dds::service_main("gbc-fitter", [&] {
    const auto setup = gbc::dds::parse_service_command_line(
        "gbc-fitter",
        "Fits one superquadric with tapering and bending to every part of each SegmentedMesh (Levenberg-Marquardt, "
        "thesis 3.5, on points spread over the part's triangles, sizes bounded by them) and publishes PartModels.",
        gbc::msg::STAGE_FIT, argc, argv);
    if (setup) serve(*setup);
  });
}
