// Runs under rostest: the nodelet manager registered with the master, answers its list
// service, and rejects a nodelet type that does not exist with a clear failure.
#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>

#include <string>

namespace {

std::string managerName() {
  ros::NodeHandle private_nh("~");
  std::string manager;
  private_nh.param<std::string>("manager", manager, "nav_manager");
  return "/" + manager;
}

TEST(NodeletManager, AnswersListService) {
  const std::string service = managerName() + "/list";
  ASSERT_TRUE(ros::service::waitForService(service, ros::Duration(30.0)))
      << "nodelet manager service " << service << " never appeared";
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::call(service, list));
  // Nothing is loaded into the bare manager.
  EXPECT_TRUE(list.response.nodelets.empty());
}

TEST(NodeletManager, RejectsUnknownNodeletType) {
  const std::string service = managerName() + "/load_nodelet";
  ASSERT_TRUE(ros::service::waitForService(service, ros::Duration(30.0)));
  nodelet::NodeletLoad load;
  load.request.name = "/no_such_nodelet";
  load.request.type = "nav_sim/DoesNotExist";
  // The manager answers a failed load with a failed service call (or success=false).
  const bool called = ros::service::call(service, load);
  EXPECT_FALSE(called && load.response.success);

  // ... and keeps running: its list service still answers, with nothing loaded.
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::call(managerName() + "/list", list));
  EXPECT_TRUE(list.response.nodelets.empty());
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "manager_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
