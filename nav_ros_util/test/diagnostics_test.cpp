// Runs under rostest (advertising needs a master): DiagnosticUpdater's /diagnostics queue.
#include <gtest/gtest.h>
#include <ros/publication.h>
#include <ros/ros.h>
#include <ros/topic_manager.h>

#include <memory>
#include <vector>

#include "nav_ros_util/ros/diagnostics.h"

namespace nav_ros_util {
namespace {

size_t diagnosticsQueueSize() {
  const ros::PublicationPtr p = ros::TopicManager::instance()->lookupPublication("/diagnostics");
  return p ? p->getMaxQueue() : 0;
}

// As in a manager: several nodelets' updaters in one process share one publication, whose
// queue is the first advertiser's. diagnostic_updater::Updater's own is 1; a burst of the
// nodelets' statuses at one sim instant then reached a slow subscriber as its last one.
TEST(DiagnosticUpdater, TheNodeletsOfOneProcessShareADeepQueue) {
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  ASSERT_EQ(diagnosticsQueueSize(), 0u) << "nothing advertised /diagnostics before the test";
  {
    // What the stack had: a plain Updater first.
    diagnostic_updater::Updater plain(nh, private_nh);
    EXPECT_EQ(diagnosticsQueueSize(), 1u);
  }
  ASSERT_EQ(diagnosticsQueueSize(), 0u) << "the publication goes with its last advertiser";

  std::vector<std::unique_ptr<DiagnosticUpdater>> updaters;
  for (int i = 0; i < 5; ++i) {
    updaters.push_back(std::make_unique<DiagnosticUpdater>(nh, private_nh));
    EXPECT_EQ(diagnosticsQueueSize(), kDiagnosticsQueueSize) << "after updater " << i;
  }
  // A plain Updater joining later (another stack's nodelet) shares it too.
  diagnostic_updater::Updater plain(nh, private_nh);
  EXPECT_EQ(diagnosticsQueueSize(), kDiagnosticsQueueSize);
  // And the updaters publish as diagnostic_updater's do.
  updaters.front()->setHardwareID("test");
  updaters.front()->add("task", [](diagnostic_updater::DiagnosticStatusWrapper& s) {
    s.summary(diagnostic_msgs::DiagnosticStatus::OK, "fine");
  });
  EXPECT_NO_THROW(updaters.front()->force_update());
}

}  // namespace
}  // namespace nav_ros_util
