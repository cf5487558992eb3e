// The survey's outputs (ROS-free, no OpenCV: the robot side builds them): the world file
// with the surveyed reflectors and the JSON report. The PNG report is drawn from the JSON
// on the workstation side (rosrun nav_sim render_survey).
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

/// sigma x, sigma y and the 1-sigma ellipse's semi-axes and angle (rad, of the major one).
struct Ellipse {
  double sx = 0, sy = 0, major = 0, minor = 0, angle = 0;
};
Ellipse ellipseOf(const Eigen::Matrix2d& covariance);

/// The JSON report: per reflector position, covariance and sigmas (x, y, the ellipse's
/// major axis), the observations used and rejected, the move from the starting map; the
/// totals; and what the PNG is drawn from: the room, the starting map, the trajectory and
/// every observation's residuals.
std::string surveyJson(const SurveyResult& result, const std::string& source,
                       const nav_world::Room& room,
                       const std::map<int, Eigen::Vector2d>& start_map);

}  // namespace nav_kalman
