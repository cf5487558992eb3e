// GCC 12 with -fsanitize=address reports -Wmaybe-uninitialized inside libstdc++'s
// std::function as <regex> instantiates it (GCC bug 105562, a false positive), which
// -Werror turns into a failed sanitizer build. Only that warning, only in this file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "nav_ros_util/ros/param_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <regex>
#include <sstream>
#include <vector>

namespace nav_ros_util {
namespace {

constexpr char kTag[] = "PARAM_FILE";
constexpr char kYamlTag[] = "tag:yaml.org,2002:";

// PyYAML's implicit resolvers (yaml/resolver.py), in the order it tries them.
const std::regex& boolPattern() {
  static const std::regex kPattern(
      "^(yes|Yes|YES|no|No|NO|true|True|TRUE|false|False|FALSE|on|On|ON|off|Off|OFF)$");
  return kPattern;
}
const std::regex& floatPattern() {
  static const std::regex kPattern(
      R"(^([-+]?[0-9][0-9_]*\.[0-9_]*([eE][-+][0-9]+)?|\.[0-9][0-9_]*([eE][-+][0-9]+)?)"
      R"(|[-+]?[0-9][0-9_]*(:[0-5]?[0-9])+\.[0-9_]*|[-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN))$)");
  return kPattern;
}
const std::regex& intPattern() {
  static const std::regex kPattern(
      R"(^([-+]?0b[0-1_]+|[-+]?0[0-7_]+|[-+]?(0|[1-9][0-9_]*)|[-+]?0x[0-9a-fA-F_]+)"
      R"(|[-+]?[1-9][0-9_]*(:[0-5]?[0-9])+)$)");
  return kPattern;
}
const std::regex& timestampPattern() {
  static const std::regex kPattern(
      R"(^([0-9]{4}-[0-9]{2}-[0-9]{2}|[0-9]{4}-[0-9]{1,2}-[0-9]{1,2}([Tt]|[ \t]+)[0-9]{1,2})"
      R"(:[0-9]{2}:[0-9]{2}(\.[0-9]*)?([ \t]*(Z|[-+][0-9]{1,2}(:[0-9]{2})?))?)$)");
  return kPattern;
}
// rosparam's own implicit resolvers (rosparam/__init__.py).
const std::regex& degreesPattern() {
  static const std::regex kPattern(R"(^deg\([^\)]*\)$)");
  return kPattern;
}
const std::regex& radiansPattern() {
  static const std::regex kPattern(R"(^rad\([^\)]*\)$)");
  return kPattern;
}

struct Context {
  std::string source;  ///< the file, or "" for a command line value
  std::string key;     ///< a/b of the value being read
};

[[noreturn]] void fail(const Context& c, const std::string& what) {
  std::string where = c.source;
  if (!c.key.empty()) where += (where.empty() ? "parameter " : ": parameter ") + c.key;
  throw ParamError(std::string(kTag) + ": " + where + " " + what,
                   c.key.substr(0, c.key.find_first_of("/[")));
}

std::string withoutUnderscores(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), '_'), s.end());
  return s;
}

std::string trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// A whole string as a double (no sign: the caller strips it); nullopt if it is not one.
std::optional<double> parseDouble(const std::string& s) {
  double d = 0.0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, d);
  if (r.ec != std::errc() || r.ptr != end) return std::nullopt;
  return d;
}

// PyYAML's construct_yaml_int; the parameter server's int has 32 bits.
XmlRpc::XmlRpcValue toInt(const std::string& text, const Context& c) {
  std::string v = withoutUnderscores(text);
  const bool negative = !v.empty() && v[0] == '-';
  if (!v.empty() && (v[0] == '-' || v[0] == '+')) v.erase(0, 1);
  int base = 10;
  std::vector<std::string> digits{v};
  if (v.compare(0, 2, "0b") == 0) {
    base = 2;
    digits = {v.substr(2)};
  } else if (v.compare(0, 2, "0x") == 0) {
    base = 16;
    digits = {v.substr(2)};
  } else if (v.size() > 1 && v[0] == '0') {
    base = 8;
  } else if (v.find(':') != std::string::npos) {
    digits.clear();
    std::stringstream parts(v);
    for (std::string part; std::getline(parts, part, ':');) digits.push_back(part);
  }
  int64_t value = 0;
  for (const auto& part : digits) {
    uint64_t n = 0;
    const char* end = part.data() + part.size();
    const auto r = std::from_chars(part.data(), end, n, base);
    if (part.empty() || r.ptr != end) fail(c, "= " + text + " is not an integer");
    value = digits.size() > 1 ? value * 60 : 0;
    if (r.ec != std::errc() || n > (uint64_t{1} << 32) || value > (int64_t{1} << 32))
      fail(c, "= " + text + " does not fit a 32-bit integer");
    value += static_cast<int64_t>(n);
  }
  if (negative) value = -value;
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
    fail(c, "= " + text + " does not fit a 32-bit integer");
  return {static_cast<int>(value)};
}

// PyYAML's construct_yaml_float.
XmlRpc::XmlRpcValue toDouble(const std::string& text, const Context& c) {
  std::string v = withoutUnderscores(text);
  for (auto& ch : v) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const double sign = !v.empty() && v[0] == '-' ? -1.0 : 1.0;
  if (!v.empty() && (v[0] == '-' || v[0] == '+')) v.erase(0, 1);
  if (v == ".inf") return {sign * std::numeric_limits<double>::infinity()};
  if (v == ".nan") return {std::numeric_limits<double>::quiet_NaN()};
  double value = 0.0;
  std::stringstream parts(v);
  for (std::string part; std::getline(parts, part, ':');) {
    const auto d = parseDouble(part);
    if (!d) fail(c, "= " + text + " is not a number");
    value = value * 60.0 + *d;
  }
  return {sign * value};
}

XmlRpc::XmlRpcValue toBool(const std::string& text, const Context& c) {
  std::string v = text;
  for (auto& ch : v) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (v == "yes" || v == "true" || v == "on") return {true};
  if (v == "no" || v == "false" || v == "off") return {false};
  fail(c, "= " + text + " is not a boolean");
}

// A number, or a product/quotient of numbers and pi ("pi/2", "-2*pi"): what rosparam's
// rad(...) evaluates in practice. Anything else is refused rather than guessed.
double angleExpression(const std::string& expr, bool pi_allowed, const Context& c) {
  std::string e = trimmed(expr);
  double sign = 1.0;
  if (!e.empty() && (e[0] == '-' || e[0] == '+')) {
    sign = e[0] == '-' ? -1.0 : 1.0;
    e = trimmed(e.substr(1));
  }
  double value = 1.0;
  char op = '*';
  size_t start = 0;
  while (true) {
    const size_t next = e.find_first_of("*/", start);
    const std::string factor = trimmed(e.substr(start, next - start));
    std::optional<double> f = factor == "pi" && pi_allowed ? M_PI : parseDouble(factor);
    if (!f)
      fail(c, "= " + expr + ": only a number" + (pi_allowed ? " or pi/N, N*pi" : "") +
                  " is read here");
    value = op == '*' ? value * *f : value / *f;
    if (next == std::string::npos) break;
    op = e[next];
    start = next + 1;
  }
  return sign * value;
}

XmlRpc::XmlRpcValue toAngle(const std::string& text, bool degrees, const Context& c) {
  std::string e = trimmed(text);
  const std::string call = degrees ? "deg(" : "rad(";
  if (e.compare(0, 4, call) == 0 && !e.empty() && e.back() == ')') e = e.substr(4, e.size() - 5);
  return {degrees ? angleExpression(e, false, c) * M_PI / 180.0 : angleExpression(e, true, c)};
}

XmlRpc::XmlRpcValue scalar(const YAML::Node& node, const Context& c) {
  const std::string& text = node.Scalar();
  const std::string& tag = node.Tag();
  if (tag == "!") return {text};  // quoted: a string
  if (tag == "?") {               // plain: resolved as PyYAML does
    if (std::regex_match(text, boolPattern())) return toBool(text, c);
    if (std::regex_match(text, floatPattern())) return toDouble(text, c);
    if (std::regex_match(text, intPattern())) return toInt(text, c);
    if (std::regex_match(text, timestampPattern()))
      fail(c, "= " + text + " is a timestamp, which is not read here (quote it for a string)");
    if (text == "=" || text == "<<") fail(c, "= " + text + " is not read here (quote it)");
    if (std::regex_match(text, degreesPattern())) return toAngle(text, true, c);
    if (std::regex_match(text, radiansPattern())) return toAngle(text, false, c);
    return {text};
  }
  if (tag == std::string(kYamlTag) + "str") return {text};
  if (tag == std::string(kYamlTag) + "int") return toInt(text, c);
  if (tag == std::string(kYamlTag) + "float") return toDouble(text, c);
  if (tag == std::string(kYamlTag) + "bool") return toBool(text, c);
  if (tag == "!degrees") return toAngle(text, true, c);
  if (tag == "!radians") return toAngle(text, false, c);
  fail(c, "has the tag " + tag + ", which is not read here");
}

std::string keyPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "/" + key;
}

XmlRpc::XmlRpcValue convert(const YAML::Node& node, const Context& c) {
  const std::string& tag = node.Tag();
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return scalar(node, c);
    case YAML::NodeType::Sequence: {
      if (tag != "?" && tag != "!" && tag != std::string(kYamlTag) + "seq")
        fail(c, "has the tag " + tag + ", which is not read here");
      XmlRpc::XmlRpcValue array;
      array.setSize(static_cast<int>(node.size()));
      int i = 0;
      for (const auto& item : node) {
        array[i] = convert(item, {c.source, c.key + "[" + std::to_string(i) + "]"});
        ++i;
      }
      return array;
    }
    case YAML::NodeType::Map: {
      if (tag != "?" && tag != "!" && tag != std::string(kYamlTag) + "map")
        fail(c, "has the tag " + tag + ", which is not read here");
      XmlRpc::XmlRpcValue dict = emptyParams();
      for (const auto& item : node) {
        if (!item.first.IsScalar()) fail(c, "has a key that is not a plain name");
        const std::string& name = item.first.Scalar();
        if (name.empty() || name.find('/') != std::string::npos)
          fail(c, "has the key '" + name + "', which is not a parameter name");
        if (name == "<<") fail(c, "uses a merge key (<<), which is not read here");
        setParam(&dict, name, convert(item.second, {c.source, keyPath(c.key, name)}));
      }
      return dict;
    }
    default:
      fail(c, "has no value (the parameter server holds no null; write '' for an empty string)");
  }
}

// The one document of `text`; nullopt when there is none (empty, or only comments).
std::optional<YAML::Node> document(const std::string& text, const Context& c) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    fail(c, "is not valid YAML: line " + std::to_string(e.mark.line + 1) + ", column " +
                std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (documents.size() > 1) fail(c, "holds more than one YAML document");
  if (documents.empty()) return std::nullopt;
  return documents.front();
}

}  // namespace

XmlRpc::XmlRpcValue emptyParams() {
  XmlRpc::XmlRpcValue v;
  v.begin();  // an invalid value becomes an empty struct
  return v;
}

XmlRpc::XmlRpcValue parseParamYaml(const std::string& text, const std::string& source) {
  const Context c{source, ""};
  const std::optional<YAML::Node> root = document(text, c);
  // No document, or an empty one, is no parameters (roslaunch: "we want an empty dictionary").
  if (!root || root->IsNull()) return emptyParams();
  if (!root->IsMap()) fail(c, "is not a dictionary of parameters (NAME: VALUE lines)");
  return convert(*root, c);
}

XmlRpc::XmlRpcValue loadParamFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail({path, ""}, std::string("cannot be read: ") + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) fail({path, ""}, std::string("cannot be read: ") + std::strerror(errno));
  return parseParamYaml(text.str(), path);
}

XmlRpc::XmlRpcValue parseParamValue(const std::string& text, const std::string& key) {
  const Context c{"", key};
  const std::optional<YAML::Node> value = document(text, c);
  return value ? convert(*value, c) : convert(YAML::Node(), c);
}

void setParam(XmlRpc::XmlRpcValue* params, const std::string& key,
              const XmlRpc::XmlRpcValue& value) {
  if (value.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    // A dictionary is unrolled into its leaves: an empty one creates nothing.
    for (const auto& [name, member] : value) setParam(params, key + "/" + name, member);
    return;
  }
  const size_t slash = key.find('/');
  if (slash == std::string::npos) {
    (*params)[key] = value;
    return;
  }
  XmlRpc::XmlRpcValue& child = (*params)[key.substr(0, slash)];
  if (child.getType() != XmlRpc::XmlRpcValue::TypeStruct) child = emptyParams();
  setParam(&child, key.substr(slash + 1), value);
}

void mergeParams(XmlRpc::XmlRpcValue* params, const XmlRpc::XmlRpcValue& more) {
  if (!more.valid()) return;
  for (const auto& [name, member] : more) setParam(params, name, member);
}

}  // namespace nav_ros_util
