// ParamLoader on a dictionary (no master): the same checks as on the parameter server
// (test/with_master.test), and the messages name the key.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <utility>

#include "nav_ros_util/ros/params.h"

namespace nav_ros_util {
namespace {

// What <rosparam> would put into ~ for: speed_mps: 0.5, whole_number: 2, count: 3,
// name: exact, flag: true, typo_mps: 1.0, limits: {max_mps: 0.8}.
XmlRpc::XmlRpcValue sample() {
  XmlRpc::XmlRpcValue v;
  v["speed_mps"] = 0.5;
  v["whole_number"] = 2;
  v["count"] = 3;
  v["name"] = "exact";
  v["flag"] = true;
  v["typo_mps"] = 1.0;
  v["limits"]["max_mps"] = 0.8;
  return v;
}

// The message of the ParamError that `f` throws ("" when it throws none), and its key.
std::pair<std::string, std::string> error(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return {e.what(), e.key()};
  }
  return {"", ""};
}

TEST(ParamLoaderOnADictionary, ReadsValuesAndDefaults) {
  ParamLoader p(sample(), "/node", "TEST");
  EXPECT_DOUBLE_EQ(p.number("speed_mps", 0.1, 0.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(p.number("whole_number", 0.0, 0.0, 5.0), 2.0);  // int accepted as double
  EXPECT_DOUBLE_EQ(p.number("absent_m", 7.0, 0.0, 10.0), 7.0);
  EXPECT_DOUBLE_EQ(p.number("limits/max_mps", 0.1, 0.0, 1.0), 0.8);  // nested, as hasParam(a/b)
  EXPECT_EQ(p.integer("count", 0, 0, 10), 3);
  EXPECT_EQ(p.integer("absent_count", 4, 0, 10), 4);
  EXPECT_EQ(p.text("name", "paper", {"exact", "paper"}), "exact");
  EXPECT_EQ(p.text("absent_name", "paper"), "paper");
  EXPECT_TRUE(p.boolean("flag", false));
  EXPECT_FALSE(p.boolean("absent_flag", false));
}

TEST(ParamLoaderOnADictionary, RequiredValues) {
  ParamLoader p(sample(), "/node", "TEST");
  const double* required = nullptr;
  EXPECT_DOUBLE_EQ(p.number("speed_mps", required, 0.0, 1.0), 0.5);
  const auto [what, key] = error([&] { p.number("missing_m", required, 0.0, 1.0); });
  EXPECT_EQ(what, "TEST: parameter /node/missing_m is required");
  EXPECT_EQ(key, "missing_m");
}

TEST(ParamLoaderOnADictionary, RangesAtAndPastTheBounds) {
  ParamLoader p(sample(), "/node", "TEST");
  EXPECT_DOUBLE_EQ(p.number("speed_mps", 0.1, 0.5, 0.5), 0.5);  // the bounds are inside
  EXPECT_EQ(error([&] { p.number("speed_mps", 0.1, 0.0, 0.4999); }).first,
            "TEST: parameter /node/speed_mps = 0.5 is outside [0, 0.4999]");
  EXPECT_EQ(error([&] { p.number("speed_mps", 0.1, 0.5001, 1.0); }).second, "speed_mps");
  EXPECT_EQ(p.integer("count", 0, 3, 3), 3);
  EXPECT_EQ(error([&] { p.integer("count", 0, 4, 10); }).first,
            "TEST: parameter /node/count = 3 is outside [4, 10]");
  EXPECT_EQ(error([&] { p.integer("count", 0, 0, 2); }).second, "count");
  // A default is checked too: a wrong one is a programming error, reported the same way.
  EXPECT_EQ(error([&] { p.number("absent_m", 11.0, 0.0, 10.0); }).second, "absent_m");
}

TEST(ParamLoaderOnADictionary, NonFiniteNumbersAreOutOfRange) {
  XmlRpc::XmlRpcValue v;
  v["inf_m"] = std::numeric_limits<double>::infinity();
  v["nan_m"] = std::numeric_limits<double>::quiet_NaN();
  ParamLoader p(v, "", "TEST");
  EXPECT_EQ(error([&] { p.number("inf_m", 0.0, -1e300, 1e300); }).first,
            "TEST: parameter inf_m = inf is outside [-1e+300, 1e+300]");
  EXPECT_EQ(error([&] { p.number("nan_m", 0.0, -1e300, 1e300); }).second, "nan_m");
}

TEST(ParamLoaderOnADictionary, WrongTypesNameTheKey) {
  ParamLoader p(sample(), "/node", "TEST");
  EXPECT_EQ(error([&] { p.number("name", 0.0, 0.0, 1.0); }).first,
            "TEST: parameter /node/name is not a number");
  EXPECT_EQ(error([&] { p.number("flag", 0.0, 0.0, 1.0); }).second, "flag");  // no bool->double
  EXPECT_EQ(error([&] { p.integer("name", 0, 0, 1); }).first,
            "TEST: parameter /node/name is not an integer");
  EXPECT_EQ(error([&] { p.boolean("count", false); }).first,
            "TEST: parameter /node/count is not a boolean");
  EXPECT_EQ(error([&] { p.boolean("name", false); }).second, "name");  // no "true" strings
  EXPECT_EQ(error([&] { p.text("count", ""); }).first,
            "TEST: parameter /node/count is not a string");
  EXPECT_EQ(error([&] {
              p.text("name", "", {"a", "b"});
            }).first,
            "TEST: parameter /node/name = 'exact' is not one of the allowed values");
  EXPECT_EQ(error([&] { p.number("limits", 0.0, 0.0, 1.0); }).second, "limits");  // a dict
}

TEST(ParamLoaderOnADictionary, ADoubleForAnIntegerIsRoundedAsRoscppRoundsIt) {
  XmlRpc::XmlRpcValue v;
  v["a"] = 2.4;
  v["b"] = 2.5;
  v["c"] = 1e12;
  ParamLoader p(v, "", "TEST");
  EXPECT_EQ(p.integer("a", 0, 0, 10), 2);
  EXPECT_EQ(p.integer("b", 0, 0, 10), 3);
  EXPECT_EQ(error([&] { p.integer("c", 0, 0, 10); }).first, "TEST: parameter c is not an integer");
}

TEST(ParamLoaderOnADictionary, RejectsUnknownKeys) {
  ParamLoader p(sample(), "/node", "TEST");
  p.number("speed_mps", 0.1, 0.0, 1.0);
  p.integer("count", 0, 0, 10);
  p.allow("whole_number");
  p.text("name", "");
  p.boolean("flag", false);
  p.number("limits/max_mps", 0.1, 0.0, 1.0);  // does not make "limits" known
  EXPECT_EQ(error([&] { p.rejectUnknown(); }).first,
            "TEST: parameter /node/limits is not a parameter of this node");
  p.allow("limits");
  EXPECT_EQ(error([&] { p.rejectUnknown(); }).first,
            "TEST: parameter /node/typo_mps is not a parameter of this node");
  EXPECT_EQ(error([&] { p.rejectUnknown(); }).second, "typo_mps");
  p.allow("typo_mps");
  EXPECT_NO_THROW(p.rejectUnknown());
}

TEST(ParamLoaderOnADictionary, ADictionaryWithoutValuesIsNoParameter) {
  // The parameter server lists leaves only: `empty: {}` or `a: {b: {}}` is nothing there.
  XmlRpc::XmlRpcValue v;
  v["a"]["b"] = XmlRpc::XmlRpcValue();
  v["a"]["b"].begin();
  v["empty"] = v["a"]["b"];
  ParamLoader p(v, "", "TEST");
  EXPECT_NO_THROW(p.rejectUnknown());
}

TEST(ParamLoaderOnADictionary, EmptyAndInvalidInput) {
  ParamLoader empty(XmlRpc::XmlRpcValue(), "", "TEST");  // nothing set
  EXPECT_DOUBLE_EQ(empty.number("x_m", 1.0, 0.0, 2.0), 1.0);
  EXPECT_NO_THROW(empty.rejectUnknown());
  EXPECT_EQ(error([] { ParamLoader(XmlRpc::XmlRpcValue(3), "/node", "TEST"); }).first,
            "TEST: the parameters of /node are not a dictionary");
}

}  // namespace
}  // namespace nav_ros_util
