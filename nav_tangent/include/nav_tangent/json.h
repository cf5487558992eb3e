// JSON form of a plan, as `rosrun nav_tangent plan` prints it (../shared/SPEC.md).
#pragma once

#include <string>

#include "nav_tangent/path.h"

namespace nav_tangent {

/// {"length": m, "path": [[x, y], ...] (points <= spacing_m apart), "segments": [...]}
/// with segments {"type": "line", "start": [x, y], "end": [x, y], "length": m} or
/// {"type": "arc", "center": [x, y], "radius": m, "start_angle": rad, "sweep": rad
/// (+ counter-clockwise), "start": [x, y], "end": [x, y], "length": m}.
std::string toJson(const Path& path, double spacing_m);

}  // namespace nav_tangent
