#pragma once

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <new>

namespace gbc::dds {

/// A generated gbc::msg::<Type>PubSubType whose deserialize() never throws: it returns false on
/// any payload the CDR decoder refuses. fastddsgen 2.3's deserialize catches only
/// NotEnoughMemoryException, but Fast CDR also throws BadParamException (an encapsulation byte
/// other than CDR_BE/CDR_LE, a boolean byte other than 0 or 1) and the exception escapes
/// DataReader::take_next_sample inside Fast DDS' listener thread: one 12-byte sample from any
/// participant of the domain aborted the process (tests/fuzz/regressions/). Fast DDS drops a
/// sample whose deserialize returns false.
/// @tparam PubSubType a generated gbc::msg::<Type>PubSubType.
template <class PubSubType>
class CheckedPubSubType : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    } catch (const std::bad_alloc&) {
      return false;
    }
  }
};

}  // namespace gbc::dds
