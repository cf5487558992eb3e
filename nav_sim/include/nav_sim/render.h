// Off-screen images of a scenario (OpenCV), written as PNG test artifacts:
//  - occupancy: room, obstacles, their collision circles (r_B + r_R), reflectors;
//  - path: the same, plus every plan, the true and estimated trajectories, start,
//    waypoints and goal;
//  - localization error over time, like the paper's Fig. 7.
#pragma once

#include <nav_world/world.h>

#include <string>

#include "nav_sim/metrics.h"

namespace nav_sim {

/// Each writes one PNG; returns false when the file cannot be written.
bool writeOccupancyImage(const nav_world::World& world, const std::string& path);
bool writePathImage(const nav_world::World& world, const ScenarioRecord& record,
                    const std::string& path);
bool writeErrorPlot(const nav_world::World& world, const ScenarioRecord& record,
                    const std::string& path);

}  // namespace nav_sim
