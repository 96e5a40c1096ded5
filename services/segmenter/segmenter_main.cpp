// gbc-segmenter: MeshRequest -> gbc's intake + part segmentation -> SegmentedMesh.
#include "dds/recording.h"
#include "dds/service_main.h"
#include "dds/stage_output.h"
#include "dds/stage_runtime.h"
#include "gbc/MeshRequest.h"
#include "gbc/SegmentedMesh.h"
#include "segmenter/segment_request.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace dds = gbc::dds;
namespace msg = gbc::msg;
namespace services = gbc::services;
using gbc::MeshLoadOptions;

// The entry stage journals the requests it accepts (--state-dir) as their wire bytes.
dds::JournalCodec<msg::MeshRequest> journal_codec() {
  const fdds::TypeSupport type = dds::topic_type_support(dds::Topic::kMeshRequest);
  return {[type](msg::MeshRequest& r) { return dds::serialize_sample(type, &r); },
          [type](const std::vector<std::uint8_t>& bytes, msg::MeshRequest& r) {
            return dds::deserialize_sample(type, bytes, &r);
          }};
}

void serve(const dds::ServiceSetup& setup) {
  dds::StageRuntime<msg::MeshRequest> rt(setup.runtime, [](const msg::MeshRequest&) { return true; }, journal_codec());
  fdds::DataWriter* writer = rt.participant().create_writer(dds::Topic::kSegmentedMesh);
  dds::TakingListener<msg::MeshRequest> listener([&rt](msg::MeshRequest&& r, const fdds::SampleInfo&) {
    const std::string id = r.request_id().to_string();
    const std::int64_t deadline = rt.deadline_ns(r.stamp_ns(), r.timeout_ms());
    rt.accept(id, deadline, std::move(r));
  });
  fdds::DataReader* reader = rt.participant().create_reader(dds::Topic::kMeshRequest, &listener);
  dds::log_line(rt.instance(), "serving " + std::string(dds::topic_name(dds::Topic::kMeshRequest)) + " on domain " +
                                   std::to_string(rt.participant().domain()));
  const MeshLoadOptions intake;
  rt.run([&](dds::StageRuntime<msg::MeshRequest>::Item& item) {
    const msg::MeshRequest& request = item.payload;
    const std::int64_t deadline = rt.deadline_ns(request.stamp_ns(), request.timeout_ms());
    const dds::StageStart start;
    msg::SegmentedMesh out;
    if (item.expired) {
      out.request_id(request.request_id());
      out.object_id(request.object_id());
      out.stamp_ns(request.stamp_ns());
      out.status(msg::STATUS_TIMEOUT);
      out.failed_stage(msg::STAGE_SEGMENT);
      out.reason("timeout");
      out.message("the request's deadline passed before a segmenter took it");
    } else {
      services::segment_request(request, setup.config.segmenter, intake, out);
    }
    out.deadline_ns(deadline);
    dds::publish_stage_output(rt, writer, out, [](msg::PipelineTrace& t) -> msg::StageRecord& { return t.segment(); },
                              start, deadline);
  });
  rt.participant().delete_reader(reader);
  dds::log_line(rt.instance(), "stopped");
}

}  // namespace

int main(int argc, char** argv) {
  return gbc::dds::service_main("gbc-segmenter", [&] {
    const auto setup = gbc::dds::parse_service_command_line(
        "gbc-segmenter",
        "Segments the meshes of MeshRequest samples into parts: gbc's intake (welding, degenerate and duplicate "
        "triangles dropped, outward orientation, unit, normals), then the configured segmentation (Chen & "
        "Georganas by default; the request may choose). Publishes one SegmentedMesh per request, with "
        "STATUS_INVALID_INPUT and the intake's sentence for a refused mesh.",
        gbc::msg::STAGE_SEGMENT, argc, argv);
    if (setup) serve(*setup);
  });
}
