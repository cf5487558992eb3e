#include "nav_tangent/json.h"

#include <nlohmann/json.hpp>

namespace nav_tangent {

std::string toJson(const Path& path, double spacing_m) {
  using nlohmann::json;
  auto xy = [](const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); };
  json out;
  out["length"] = path.length();
  json points = json::array();
  for (const auto& p : path.sample(spacing_m)) points.push_back(xy(p));
  out["path"] = points;
  json segments = json::array();
  for (const auto& s : path.segments) {
    json j;
    if (s.type == Segment::Type::kLine) {
      j["type"] = "line";
    } else {
      j["type"] = "arc";
      j["center"] = xy(s.center);
      j["radius"] = s.radius;
      j["start_angle"] = s.start_rad;
      j["sweep"] = s.sweep_rad;
    }
    j["start"] = xy(s.start);
    j["end"] = xy(s.end);
    j["length"] = s.length();
    segments.push_back(j);
  }
  out["segments"] = segments;
  return out.dump();
}

}  // namespace nav_tangent
