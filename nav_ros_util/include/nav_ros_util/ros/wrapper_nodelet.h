// The stack's nodelets are all the same two lines (../shared/STYLE.md, item 2): onInit()
// builds one ROS wrapper object from the multi-threaded node handles. A wrapper that
// throws (a bad parameter or file) ends the load, with the reason logged first.
#pragma once

#include <nodelet/nodelet.h>

#include <exception>
#include <memory>

namespace nav_ros_util {

/// Wrapper: constructible from (ros::NodeHandle nh, ros::NodeHandle private_nh).
template <typename Wrapper>
class WrapperNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      wrapper_ = std::make_unique<Wrapper>(getMTNodeHandle(), getMTPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<Wrapper> wrapper_;
};

}  // namespace nav_ros_util
