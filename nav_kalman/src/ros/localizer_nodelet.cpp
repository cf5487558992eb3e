// nav_kalman/LocalizerNodelet: the EKF localizer in a nodelet manager.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "localizer_ros.h"

namespace nav_kalman {

class LocalizerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    // A bad parameter or file ends the load; say why before the manager reports failure.
    try {
      localizer_ = std::make_unique<LocalizerRos>(getMTNodeHandle(), getMTPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<LocalizerRos> localizer_;
};

}  // namespace nav_kalman

PLUGINLIB_EXPORT_CLASS(nav_kalman::LocalizerNodelet, nodelet::Nodelet)
