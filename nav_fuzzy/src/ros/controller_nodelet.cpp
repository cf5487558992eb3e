// nav_fuzzy/ControllerNodelet: the fuzzy controller in a nodelet manager.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "controller_ros.h"

namespace nav_fuzzy {

class ControllerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    // A bad parameter or file ends the load; say why before the manager reports failure.
    try {
      controller_ = std::make_unique<ControllerRos>(getMTNodeHandle(), getMTPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<ControllerRos> controller_;
};

}  // namespace nav_fuzzy

PLUGINLIB_EXPORT_CLASS(nav_fuzzy::ControllerNodelet, nodelet::Nodelet)
