// The survey's outputs (ROS-free): the world file with the surveyed reflectors, the JSON
// report and the PNG report (OpenCV, off-screen).
#pragma once

#include <map>
#include <string>

#include <nav_world/world.h>

#include "nav_kalman/survey.h"

namespace nav_kalman {

/// `world_text` (a world file's YAML) with its `reflectors:` section replaced by the
/// surveyed positions, each with its standard deviation and observation count in a
/// comment, and `header` (one or more comment lines, without '#') above it; the rest of
/// the file as it was. Throws std::invalid_argument if the text has no reflectors section.
std::string surveyedWorldText(const std::string& world_text, const SurveyResult& result,
                              const std::string& header);

/// The JSON report: per reflector position, sigma (x, y, the ellipse's major axis), the
/// observations used and rejected, the move from the starting map; the totals.
std::string surveyJson(const SurveyResult& result, const std::string& source);

/// The PNG report: the room, the trajectory, the starting and surveyed reflectors with
/// their 2-sigma ellipses drawn `ellipse_scale` times larger, and the bearing and range
/// residuals over time. Throws std::runtime_error if the file cannot be written.
void renderSurveyReport(const SurveyResult& result, const nav_world::World& world,
                        const std::map<int, Eigen::Vector2d>& start_map, const std::string& title,
                        const std::string& png_path, double ellipse_scale = 200.0);

}  // namespace nav_kalman
