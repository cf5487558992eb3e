// nav_fuzzy/ControllerNodelet: the fuzzy controller in a nodelet manager.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "controller_ros.h"

namespace nav_fuzzy {

class ControllerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    controller_ = std::make_unique<ControllerRos>(getMTNodeHandle(), getMTPrivateNodeHandle());
  }
  std::unique_ptr<ControllerRos> controller_;
};

}  // namespace nav_fuzzy

PLUGINLIB_EXPORT_CLASS(nav_fuzzy::ControllerNodelet, nodelet::Nodelet)
