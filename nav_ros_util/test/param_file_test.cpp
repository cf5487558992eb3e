// Parameter files read as roslaunch reads them. Every expected type below is what
// `yaml.safe_load` (PyYAML 6, with rosparam's constructors) gives for the same text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <utility>

#include "nav_ros_util/ros/param_file.h"

namespace nav_ros_util {
namespace {

using Type = XmlRpc::XmlRpcValue::Type;

XmlRpc::XmlRpcValue value(const std::string& yaml) { return parseParamValue(yaml, "k"); }

std::pair<std::string, std::string> error(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return {e.what(), e.key()};
  }
  return {"", ""};
}

TEST(ParamFile, NumbersAreTypedAsRoslaunchTypesThem) {
  EXPECT_EQ(value("3").getType(), Type::TypeInt);
  EXPECT_EQ(static_cast<int>(value("3")), 3);
  EXPECT_EQ(static_cast<int>(value("-0")), 0);
  EXPECT_EQ(static_cast<int>(value("+12")), 12);
  EXPECT_EQ(static_cast<int>(value("010")), 8);  // YAML 1.1 octal
  EXPECT_EQ(static_cast<int>(value("0x1F")), 31);
  EXPECT_EQ(static_cast<int>(value("0b101")), 5);
  EXPECT_EQ(static_cast<int>(value("1_000")), 1000);
  EXPECT_EQ(static_cast<int>(value("1:30")), 90);  // base 60
  EXPECT_EQ(static_cast<int>(value("-2147483648")), -2147483648);
  EXPECT_EQ(value("1.5").getType(), Type::TypeDouble);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("1.5")), 1.5);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("1.0e-6")), 1e-6);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("1.5e+3")), 1500.0);
  EXPECT_DOUBLE_EQ(static_cast<double>(value(".5")), 0.5);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("1.")), 1.0);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("-3.")), -3.0);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("1__0.5_")), 10.5);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("1:30.5")), 90.5);
  EXPECT_EQ(static_cast<double>(value("-.inf")), -INFINITY);
  EXPECT_TRUE(std::isnan(static_cast<double>(value(".NaN"))));
  // No dot, or an exponent without a sign: YAML 1.1 strings, as on the parameter server
  // (where the nodelet then reports "is not a number").
  for (const char* text : {"1e-6", "1.0e6", "+.5", "09", "0o7", "1.2.3", "0x"}) {
    EXPECT_EQ(value(text).getType(), Type::TypeString) << text;
    EXPECT_EQ(static_cast<std::string>(value(text)), text);
  }
  EXPECT_EQ(error([] { value("3000000000"); }).first,
            "PARAM_FILE: parameter k = 3000000000 does not fit a 32-bit integer");
}

TEST(ParamFile, BooleansStringsAndTags) {
  for (const char* text : {"true", "True", "TRUE", "yes", "Yes", "on", "ON"}) {
    EXPECT_EQ(value(text).getType(), Type::TypeBoolean) << text;
    EXPECT_TRUE(static_cast<bool>(value(text))) << text;
  }
  for (const char* text : {"false", "no", "NO", "off", "Off"}) {
    EXPECT_FALSE(static_cast<bool>(value(text))) << text;
  }
  for (const char* text : {"y", "n", "always", "tRUE"}) {
    EXPECT_EQ(value(text).getType(), Type::TypeString) << text;
  }
  EXPECT_EQ(static_cast<std::string>(value("'1.0'")), "1.0");  // quoted: a string
  EXPECT_EQ(static_cast<std::string>(value("\"true\"")), "true");
  EXPECT_EQ(static_cast<std::string>(value("''")), "");
  EXPECT_EQ(static_cast<std::string>(value("!!str 3")), "3");
  EXPECT_DOUBLE_EQ(static_cast<double>(value("!!float 1")), 1.0);
  EXPECT_EQ(static_cast<int>(value("!!int \"7\"")), 7);
  EXPECT_TRUE(static_cast<bool>(value("!!bool yes")));
  EXPECT_EQ(error([] { value("!!binary aGk="); }).first,
            "PARAM_FILE: parameter k has the tag tag:yaml.org,2002:binary, which is not read here");
  EXPECT_EQ(error([] { value("2001-12-14"); }).second, "k");
}

TEST(ParamFile, RosparamAngles) {
  EXPECT_DOUBLE_EQ(static_cast<double>(value("deg(90)")), M_PI / 2);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("rad(pi/2)")), M_PI / 2);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("rad(-2*pi)")), -2 * M_PI);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("rad(0.25)")), 0.25);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("!degrees 45")), M_PI / 4);
  EXPECT_DOUBLE_EQ(static_cast<double>(value("!radians pi")), M_PI);
  EXPECT_EQ(error([] { value("rad(x)"); }).second, "k");  // rosparam: a NameError
  EXPECT_EQ(static_cast<std::string>(value("rad(sin(1))")), "rad(sin(1))");  // no rad(...)
}

TEST(ParamFile, EmptyValuesAreErrors) {
  for (const char* text : {"", "~", "null", "NULL"}) {
    EXPECT_EQ(error([&] { value(text); }).first,
              "PARAM_FILE: parameter k has no value (the parameter server holds no null; write "
              "'' for an empty string)")
        << text;
  }
}

TEST(ParamFile, ADictionaryWithNestedKeysAndSequences) {
  const XmlRpc::XmlRpcValue v = parseParamYaml(
      "# a comment\n"
      "gate_chi2: 13.8\n"
      "mode: never\n"
      "limits: {max_mps: 0.8, count: 2}\n"
      "empty: {}\n"
      "list: [1, 2.5, x]\n"
      "twice: 1\n"
      "twice: 2\n",
      "test.yaml");
  EXPECT_EQ(v.getType(), Type::TypeStruct);
  EXPECT_DOUBLE_EQ(static_cast<double>(v["gate_chi2"]), 13.8);
  EXPECT_EQ(static_cast<std::string>(v["mode"]), "never");
  EXPECT_DOUBLE_EQ(static_cast<double>(v["limits"]["max_mps"]), 0.8);
  EXPECT_FALSE(v.hasMember("empty"));  // roslaunch unrolls dictionaries: nothing to set
  ASSERT_EQ(v["list"].getType(), Type::TypeArray);
  ASSERT_EQ(v["list"].size(), 3);
  EXPECT_EQ(v["list"][0].getType(), Type::TypeInt);
  EXPECT_EQ(v["list"][2].getType(), Type::TypeString);
  EXPECT_EQ(static_cast<int>(v["twice"]), 2);  // the last one, as PyYAML
}

TEST(ParamFile, ErrorsNameTheFileAndTheKey) {
  EXPECT_EQ(error([] { parseParamYaml("a: 1\nb: ~\n", "f.yaml"); }),
            std::make_pair(std::string("PARAM_FILE: f.yaml: parameter b has no value (the "
                                       "parameter server holds no null; write '' for an empty "
                                       "string)"),
                           std::string("b")));
  EXPECT_EQ(error([] { parseParamYaml("a:\n  b: [1, ~]\n", "f.yaml"); }).second, "a");
  EXPECT_EQ(error([] {
              parseParamYaml("a: 1\nb: [2, 3\n", "f.yaml");
            }).first.find("PARAM_FILE: f.yaml is not valid YAML: line "),
            0u);
  EXPECT_EQ(error([] { parseParamYaml("- 1\n- 2\n", "f.yaml"); }).first,
            "PARAM_FILE: f.yaml is not a dictionary of parameters (NAME: VALUE lines)");
  EXPECT_EQ(error([] { parseParamYaml("a: 1\n---\nb: 2\n", "f.yaml"); }).first,
            "PARAM_FILE: f.yaml holds more than one YAML document");
  EXPECT_EQ(error([] { loadParamFile("/nonexistent/x.yaml"); }).first,
            "PARAM_FILE: /nonexistent/x.yaml cannot be read: No such file or directory");
}

TEST(ParamFile, AnEmptyFileIsNoParameters) {
  for (const char* text : {"", "# only a comment\n", "---\n", "~\n"}) {
    const XmlRpc::XmlRpcValue v = parseParamYaml(text, "f.yaml");
    EXPECT_EQ(v.getType(), Type::TypeStruct) << text;
    EXPECT_EQ(v.size(), 0) << text;
  }
}

TEST(ParamFile, LoadsAFile) {
  const std::string path = ::testing::TempDir() + "param_file_test.yaml";
  std::ofstream(path) << "speed_mps: 0.5\nname: exact\n";
  const XmlRpc::XmlRpcValue v = loadParamFile(path);
  EXPECT_DOUBLE_EQ(static_cast<double>(v["speed_mps"]), 0.5);
  EXPECT_EQ(static_cast<std::string>(v["name"]), "exact");
  std::remove(path.c_str());
}

TEST(ParamFile, LaterFilesAndValuesOverrideKeyByKey) {
  XmlRpc::XmlRpcValue params = parseParamYaml("a: 1\nb: {x: 1, y: 2}\nc: 3\n", "1.yaml");
  mergeParams(&params, parseParamYaml("a: 10\nb: {y: 20}\n", "2.yaml"));
  setParam(&params, "b/z", value("30"));
  setParam(&params, "c", value("{d: 4}"));  // a dictionary replaces a value
  setParam(&params, "a/e", value("5"));     // and a nested key
  setParam(&params, "f", value("{}"));      // an empty one sets nothing
  EXPECT_EQ(static_cast<int>(params["b"]["x"]), 1);
  EXPECT_EQ(static_cast<int>(params["b"]["y"]), 20);
  EXPECT_EQ(static_cast<int>(params["b"]["z"]), 30);
  EXPECT_EQ(static_cast<int>(params["c"]["d"]), 4);
  EXPECT_EQ(static_cast<int>(params["a"]["e"]), 5);
  EXPECT_FALSE(params.hasMember("f"));
  EXPECT_EQ(params.size(), 3);
}

}  // namespace
}  // namespace nav_ros_util
