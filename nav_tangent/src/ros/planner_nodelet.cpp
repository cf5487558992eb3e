// nav_tangent/PlannerNodelet: the Tangent planner in a nodelet manager.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "planner_ros.h"

namespace nav_tangent {

class PlannerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    // A bad parameter or file ends the load; say why before the manager reports failure.
    try {
      planner_ = std::make_unique<PlannerRos>(getMTNodeHandle(), getMTPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<PlannerRos> planner_;
};

}  // namespace nav_tangent

PLUGINLIB_EXPORT_CLASS(nav_tangent::PlannerNodelet, nodelet::Nodelet)
