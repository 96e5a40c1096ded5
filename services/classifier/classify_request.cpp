#include "classifier/classify_request.h"

#include "classify/part_code.h"
#include "dds/part_models_convert.h"

namespace gbc::services {

void classify_request(const gbc::msg::PartModels& models, const HandleClassifier& classifier,
                      gbc::msg::HandleChoice& out) {
  out.request_id(models.request_id());
  out.object_id(models.object_id());
  out.stamp_ns(models.stamp_ns());
  out.deadline_ns(models.deadline_ns());
  out.trace(models.trace());
  out.parts(models.parts());
  out.model_version(classifier.version());
  if (models.status() != gbc::msg::STATUS_OK) {
    out.status(models.status());
    out.failed_stage(models.failed_stage());
    out.reason(models.reason());
    out.message(models.message());
    return;
  }
  try {
    if (models.parts().empty()) throw std::invalid_argument("the PartModels sample holds no part");
    std::vector<Superquadric> parts;
    for (const gbc::msg::PartModel& p : models.parts()) parts.push_back(dds::superquadric_from(p.parameters()));
    const HandleChoice choice = classifier.choose(code_parts(parts));
    dds::fill_handle_choice(choice, models.parts(), out);
    out.failed_stage(gbc::msg::STAGE_NONE);
    out.reason("none");
  } catch (const std::exception& e) {
    out.status(gbc::msg::STATUS_INTERNAL_ERROR);
    out.failed_stage(gbc::msg::STAGE_CLASSIFY);
    out.reason("internal-error");
    out.message(std::string("classifier: ") + e.what());
  }
}

}  // namespace gbc::services
