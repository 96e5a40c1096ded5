// gbc-classifier: PartModels -> which part is the handle (the 16-5-1 perceptron's tournament) -> HandleChoice.
#include "classifier/classify_request.h"
#include "dds/installed_file.h"
#include "dds/service_main.h"
#include "dds/stage_output.h"
#include "dds/stage_runtime.h"
#include "gbc/HandleChoice.h"
#include "gbc/PartModels.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace dds = gbc::dds;
namespace msg = gbc::msg;
namespace services = gbc::services;
using gbc::HandleClassifier;

void serve(const dds::ServiceSetup& setup) {
  const std::string model_path = setup.config.classifier.model.empty() ? dds::default_handle_model()
                                                                       : setup.config.classifier.model;
  const HandleClassifier classifier = HandleClassifier::load(model_path);
  dds::StageRuntime<msg::PartModels> rt(setup.runtime, [](const msg::PartModels&) { return true; });
  fdds::DataWriter* writer = rt.participant().create_writer(dds::Topic::kHandleChoice);
  dds::TakingListener<msg::PartModels> listener([&rt](msg::PartModels&& m, const fdds::SampleInfo&) {
    const std::string id = m.request_id().to_string();
    const std::int64_t deadline = m.deadline_ns();
    rt.offer(id, deadline, [&m](msg::PartModels& slot) { slot = std::move(m); });
  });
  fdds::DataReader* reader = rt.participant().create_reader(dds::Topic::kPartModels, &listener);
  dds::log_line(rt.instance(), "serving " + std::string(dds::topic_name(dds::Topic::kPartModels)) + " with model " +
                                   model_path + " (" + classifier.version() + ") on domain " +
                                   std::to_string(rt.participant().domain()));
  rt.run([&](dds::StageRuntime<msg::PartModels>::Item& item) {
    msg::PartModels& models = item.payload;
    const dds::StageStart start;
    if (item.expired && models.status() == msg::STATUS_OK) {
      models.status(msg::STATUS_TIMEOUT);  // classify_request forwards it without classifying
      models.failed_stage(msg::STAGE_CLASSIFY);
      models.reason("timeout");
      models.message("the request's deadline passed before a classifier took it");
    }
    msg::HandleChoice out;
    services::classify_request(models, classifier, out);
    dds::publish_stage_output(rt, writer, out, [](msg::PipelineTrace& t) -> msg::StageRecord& { return t.classify(); },
                              start, models.deadline_ns());
  });
  rt.participant().delete_reader(reader);
  dds::log_line(rt.instance(), "stopped");
}

}  // namespace

int main(int argc, char** argv) {
  return gbc::dds::service_main("gbc-classifier", [&] {
    const auto setup = gbc::dds::parse_service_command_line(
        "gbc-classifier",
        "Chooses the handle of each object from its PartModels: every part coded by 8 numbers (thesis 3.6), "
        "the 16-5-1 perceptron's pairwise tournament, a score per part. Publishes HandleChoice with the model's "
        "version. The model is classifier.model of --config, else the committed one.",
        gbc::msg::STAGE_CLASSIFY, argc, argv);
    if (setup) serve(*setup);
  });
}
