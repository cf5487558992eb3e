// Strict parameter loading for the stack's nodelets (../shared/STYLE.md, item 4): every
// parameter of a node's private namespace must be known, every required one present, every
// value in range; anything else throws ParamError naming the key. Never warn and carry on.
#pragma once

#include <ros/node_handle.h>

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace nav_ros_util {

class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ParamLoader {
 public:
  /// Reads from `private_nh` (the node's ~ namespace). `tag` starts every message.
  ParamLoader(const ros::NodeHandle& private_nh, std::string tag)
      : nh_(private_nh), tag_(std::move(tag)) {}

  /// A double in [min, max]; `fallback` when absent (nullptr: required).
  double number(const std::string& key, const double* fallback, double min, double max) {
    known_.insert(key);
    double value = 0.0;
    if (!nh_.hasParam(key)) {
      if (!fallback) fail(key, "is required");
      value = *fallback;
    } else if (!nh_.getParam(key, value)) {
      int as_int = 0;
      if (!nh_.getParam(key, as_int)) fail(key, "is not a number");
      value = as_int;
    }
    if (!std::isfinite(value) || value < min || value > max) {
      std::ostringstream range;
      range << "= " << value << " is outside [" << min << ", " << max << "]";
      fail(key, range.str());
    }
    return value;
  }
  double number(const std::string& key, double fallback, double min, double max) {
    return number(key, &fallback, min, max);
  }

  int integer(const std::string& key, int fallback, int min, int max) {
    known_.insert(key);
    int value = fallback;
    if (nh_.hasParam(key) && !nh_.getParam(key, value)) fail(key, "is not an integer");
    if (value < min || value > max) {
      fail(key, "= " + std::to_string(value) + " is outside [" + std::to_string(min) + ", " +
                    std::to_string(max) + "]");
    }
    return value;
  }

  bool boolean(const std::string& key, bool fallback) {
    known_.insert(key);
    bool value = fallback;
    if (nh_.hasParam(key) && !nh_.getParam(key, value)) fail(key, "is not a boolean");
    return value;
  }

  /// A string; when `choices` is not empty the value must be one of them.
  std::string text(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& choices = {}) {
    known_.insert(key);
    std::string value = fallback;
    if (nh_.hasParam(key) && !nh_.getParam(key, value)) fail(key, "is not a string");
    if (!choices.empty()) {
      bool ok = false;
      for (const auto& c : choices) ok |= c == value;
      if (!ok) fail(key, "= '" + value + "' is not one of the allowed values");
    }
    return value;
  }

  /// Marks keys that other code reads (so they are not reported as unknown).
  void allow(const std::string& key) { known_.insert(key); }

  /// Throws when the private namespace holds a parameter nobody asked for.
  void rejectUnknown() const {
    std::vector<std::string> names;
    ros::NodeHandle(nh_).getParamNames(names);
    const std::string prefix = nh_.getNamespace() + "/";
    for (const auto& name : names) {
      if (name.compare(0, prefix.size(), prefix) != 0) continue;
      std::string key = name.substr(prefix.size());
      // Nested keys (a/b) count under their first component.
      key = key.substr(0, key.find('/'));
      if (!known_.count(key)) fail(key, "is not a parameter of this node");
    }
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ParamError(tag_ + ": parameter " + nh_.getNamespace() + "/" + key + " " + what);
  }

  ros::NodeHandle nh_;
  std::string tag_;
  std::set<std::string> known_;
};

}  // namespace nav_ros_util
