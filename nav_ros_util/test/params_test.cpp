// Runs under rostest (a real parameter server): the loader's snapshot of the namespace.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "nav_ros_util/ros/params.h"

namespace nav_ros_util {
namespace {

bool messageHas(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
  } catch (const ParamError& e) {
    return std::string(e.what()).find(needle) != std::string::npos;
  }
  return false;
}

TEST(ParamLoader, ReadsValuesAndDefaults) {
  ParamLoader p(ros::NodeHandle("~"), "TEST");
  EXPECT_DOUBLE_EQ(p.number("speed_mps", 0.1, 0.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(p.number("whole_number", 0.0, 0.0, 5.0), 2.0);  // int accepted as double
  EXPECT_DOUBLE_EQ(p.number("absent_m", 7.0, 0.0, 10.0), 7.0);
  EXPECT_EQ(p.integer("count", 0, 0, 10), 3);
  EXPECT_EQ(p.text("name", "paper", {"exact", "paper"}), "exact");
  EXPECT_TRUE(p.boolean("flag", false));
  EXPECT_DOUBLE_EQ(p.number("limits/max_mps", 0.1, 0.0, 1.0), 0.8);  // nested
}

TEST(ParamLoader, ANamespaceWithoutParameters) {
  ParamLoader p(ros::NodeHandle("~nothing_here"), "TEST");
  EXPECT_DOUBLE_EQ(p.number("speed_mps", 0.1, 0.0, 1.0), 0.1);
  EXPECT_TRUE(messageHas([&] { p.number("speed_mps", nullptr, 0.0, 1.0); },
                         "/params_test/nothing_here/speed_mps is required"));
  EXPECT_NO_THROW(p.rejectUnknown());
}

TEST(ParamLoader, NamesTheOffendingKey) {
  ParamLoader p(ros::NodeHandle("~"), "TEST");
  EXPECT_TRUE(
      messageHas([&] { p.number("speed_mps", 0.1, 0.0, 0.4); }, "speed_mps = 0.5 is outside"));
  EXPECT_TRUE(
      messageHas([&] { p.number("missing_m", nullptr, 0.0, 1.0); }, "missing_m is required"));
  EXPECT_TRUE(messageHas([&] { p.number("name", 0.0, 0.0, 1.0); }, "name is not a number"));
  EXPECT_TRUE(messageHas([&] { p.text("name", "", {"a", "b"}); }, "not one of the allowed"));
  EXPECT_TRUE(messageHas([&] { p.integer("count", 0, 5, 10); }, "count = 3 is outside"));
}

TEST(ParamLoader, RejectsUnknownKeys) {
  ParamLoader p(ros::NodeHandle("~"), "TEST");
  p.number("speed_mps", 0.1, 0.0, 1.0);
  p.integer("count", 0, 0, 10);
  p.allow("whole_number");
  p.text("name", "");
  p.boolean("flag", false);
  EXPECT_TRUE(messageHas([&] { p.rejectUnknown(); }, "/params_test/limits is not a parameter"));
  p.allow("limits");
  EXPECT_TRUE(messageHas([&] { p.rejectUnknown(); }, "typo_mps is not a parameter"));
  p.allow("typo_mps");
  EXPECT_NO_THROW(p.rejectUnknown());
}

}  // namespace
}  // namespace nav_ros_util

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "params_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
