// nav_sim/SimulatorNodelet: the simulated robot in a nodelet manager.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "simulator_ros.h"

namespace nav_sim {

class SimulatorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    // A bad parameter or file ends the load; say why before the manager reports failure.
    try {
      simulator_ = std::make_unique<SimulatorRos>(getMTNodeHandle(), getMTPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<SimulatorRos> simulator_;
};

}  // namespace nav_sim

PLUGINLIB_EXPORT_CLASS(nav_sim::SimulatorNodelet, nodelet::Nodelet)
