// Strict parameter loading for the stack's nodelets (../shared/STYLE.md, item 4): every
// parameter of a node's private namespace must be known, every required one present, every
// value in range; anything else throws ParamError naming the key. Never warn and carry on.
//
// The loader reads one dictionary: the node's private namespace, fetched once from the
// parameter server, or (for offline tools, no master) the same dictionary built from the
// node's parameter files (param_file.h). Both give the same values, defaults and errors.
#pragma once

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <climits>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace nav_ros_util {

/// A missing, unknown, mistyped or out-of-range parameter. `key()` is the offending key
/// relative to the node's namespace ("" when the error is not about one key).
class ParamError : public std::runtime_error {
 public:
  explicit ParamError(const std::string& what, std::string key = {})
      : std::runtime_error(what), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

class ParamLoader {
 public:
  /// Reads `private_nh`'s namespace (the node's ~) from the parameter server, once: a
  /// snapshot, later changes are not seen. `tag` starts every message.
  ParamLoader(const ros::NodeHandle& private_nh, std::string tag)
      : params_(fetch(private_nh)), ns_(private_nh.getNamespace()), tag_(std::move(tag)) {}

  /// Reads `params`, the dictionary (XmlRpc struct; an invalid value counts as empty) of
  /// the namespace `ns`, which only names keys in messages ("" names the key alone).
  /// Throws ParamError when `params` is not a dictionary.
  ParamLoader(const XmlRpc::XmlRpcValue& params, std::string ns, std::string tag)
      : params_(params), ns_(std::move(ns)), tag_(std::move(tag)) {
    if (params_.getType() == XmlRpc::XmlRpcValue::TypeInvalid) params_ = emptyStruct();
    if (params_.getType() != XmlRpc::XmlRpcValue::TypeStruct)
      throw ParamError(tag_ + ": the parameters of " + (ns_.empty() ? "the node" : ns_) +
                       " are not a dictionary");
  }

  /// A double in [min, max] (an integer value is accepted); `fallback` when absent
  /// (nullptr: required).
  double number(const std::string& key, const double* fallback, double min, double max) {
    known_.insert(key);
    double value = 0.0;
    const XmlRpc::XmlRpcValue* v = find(key);
    if (!v) {
      if (!fallback) fail(key, "is required");
      value = *fallback;
    } else if (v->getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      value = static_cast<const double&>(*v);
    } else if (v->getType() == XmlRpc::XmlRpcValue::TypeInt) {
      value = static_cast<const int&>(*v);
    } else {
      fail(key, "is not a number");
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

  /// An int in [min, max]. A double value is rounded as roscpp's getParam(int) rounds it
  /// (fractional part < 0.5 down, else up), as the nodelets always read it.
  int integer(const std::string& key, int fallback, int min, int max) {
    known_.insert(key);
    int value = fallback;
    if (const XmlRpc::XmlRpcValue* v = find(key)) {
      if (v->getType() == XmlRpc::XmlRpcValue::TypeInt) {
        value = static_cast<const int&>(*v);
      } else if (v->getType() == XmlRpc::XmlRpcValue::TypeDouble) {
        const double d = static_cast<const double&>(*v);
        const double r = std::fmod(d, 1.0) < 0.5 ? std::floor(d) : std::ceil(d);
        if (!(r >= INT_MIN && r <= INT_MAX)) fail(key, "is not an integer");
        value = static_cast<int>(r);
      } else {
        fail(key, "is not an integer");
      }
    }
    if (value < min || value > max) {
      fail(key, "= " + std::to_string(value) + " is outside [" + std::to_string(min) + ", " +
                    std::to_string(max) + "]");
    }
    return value;
  }

  bool boolean(const std::string& key, bool fallback) {
    known_.insert(key);
    const XmlRpc::XmlRpcValue* v = find(key);
    if (!v) return fallback;
    if (v->getType() != XmlRpc::XmlRpcValue::TypeBoolean) fail(key, "is not a boolean");
    return static_cast<const bool&>(*v);
  }

  /// A string; when `choices` is not empty the value must be one of them.
  std::string text(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& choices = {}) {
    known_.insert(key);
    std::string value = fallback;
    if (const XmlRpc::XmlRpcValue* v = find(key)) {
      if (v->getType() != XmlRpc::XmlRpcValue::TypeString) fail(key, "is not a string");
      value = static_cast<const std::string&>(*v);
    }
    if (!choices.empty()) {
      bool ok = false;
      for (const auto& c : choices) ok |= c == value;
      if (!ok) fail(key, "= '" + value + "' is not one of the allowed values");
    }
    return value;
  }

  /// Marks keys that other code reads (so they are not reported as unknown).
  void allow(const std::string& key) { known_.insert(key); }

  /// Throws when the namespace holds a parameter nobody asked for. Nested keys (a/b)
  /// count under their first component; a dictionary without values (a: {}) is no
  /// parameter, as on the parameter server.
  void rejectUnknown() const {
    for (const auto& [key, value] : params_) {
      if (hasLeaf(value) && !known_.count(key)) fail(key, "is not a parameter of this node");
    }
  }

 private:
  static XmlRpc::XmlRpcValue emptyStruct() {
    XmlRpc::XmlRpcValue v;
    v.begin();  // an invalid value becomes an empty struct
    return v;
  }

  // The namespace as one dictionary; empty when nothing is set there (or when the name
  // holds a single value: none of its "keys" exist then, as for hasParam).
  static XmlRpc::XmlRpcValue fetch(const ros::NodeHandle& nh) {
    XmlRpc::XmlRpcValue v;
    if (!nh.getParam(nh.getNamespace(), v) || v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
      return emptyStruct();
    return v;
  }

  static bool hasLeaf(const XmlRpc::XmlRpcValue& v) {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct) return true;
    for (const auto& member : v) {
      if (hasLeaf(member.second)) return true;
    }
    return false;
  }

  // The value at `key` ("a" or "a/b"), nullptr when absent.
  const XmlRpc::XmlRpcValue* find(const std::string& key) const {
    const XmlRpc::XmlRpcValue* node = &params_;
    size_t start = 0;
    while (true) {
      const size_t slash = key.find('/', start);
      const std::string part = key.substr(start, slash - start);
      if (node->getType() != XmlRpc::XmlRpcValue::TypeStruct || !node->hasMember(part))
        return nullptr;
      node = &(*node)[part];
      if (slash == std::string::npos) return node;
      start = slash + 1;
    }
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ParamError(tag_ + ": parameter " + (ns_.empty() ? key : ns_ + "/" + key) + " " + what,
                     key);
  }

  XmlRpc::XmlRpcValue params_;  ///< always a struct
  std::string ns_;
  std::string tag_;
  std::set<std::string> known_;
};

}  // namespace nav_ros_util
