// Raw LCM subscriptions through LCM's C API, for code that decodes (and counts) packets
// itself. lcm-cpp's own raw subscribe (LCM::subscribe with a ReceiveBuffer handler) hands
// its callback a null handler when built with GCC 12's -fsanitize=undefined (seen in
// lcm_memq_test under scripts/sanitize.sh: "member call on null pointer", and reproduced
// in a ten-line program); going through lcm_subscribe directly does not.
#pragma once

#include <lcm/lcm.h>
#include <lcm/lcm-cpp.hpp>

#include <string>

namespace nav_drivers {

/// Calls (object->*Method)(rbuf, channel) for every packet on channels matching `channel`
/// (an LCM regular expression). The subscription lives as long as `lcm`.
template <class T, void (T::*Method)(const lcm_recv_buf_t*, const char*)>
lcm_subscription_t* subscribeRaw(lcm::LCM& lcm, const std::string& channel, T* object) {
  return lcm_subscribe(
      lcm.getUnderlyingLCM(), channel.c_str(),
      [](const lcm_recv_buf_t* rbuf, const char* name, void* self) {
        (static_cast<T*>(self)->*Method)(rbuf, name);
      },
      object);
}

}  // namespace nav_drivers
