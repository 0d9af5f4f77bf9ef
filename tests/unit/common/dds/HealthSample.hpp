#pragma once
// A Health sample with only its key (the device id) and a stamp set: what the delivery and participant
// tests write. The sample points at `device_id`, which must outlive the write.
#include <cstdint>
#include <string>

#include "common/dds/Message.hpp"

namespace thermolio::dds::testing {

inline thermolio_msg_Health health(const std::string& device_id, int64_t stamp_ns) {
  thermolio_msg_Health msg{};
  msg.device_id = borrow(device_id);
  msg.stamp_ns = stamp_ns;
  return msg;
}

}  // namespace thermolio::dds::testing
