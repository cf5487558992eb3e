// nav_tangent/PlannerNodelet: the Tangent planner in a nodelet manager.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "planner_ros.h"

namespace nav_tangent {

class PlannerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    planner_ = std::make_unique<PlannerRos>(getMTNodeHandle(), getMTPrivateNodeHandle());
  }
  std::unique_ptr<PlannerRos> planner_;
};

}  // namespace nav_tangent

PLUGINLIB_EXPORT_CLASS(nav_tangent::PlannerNodelet, nodelet::Nodelet)
