#include "nav_world/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace nav_world {
namespace {

constexpr char kMinimal[] = R"(
room: {x_min: 0.0, y_min: 0.0, x_max: 5.0, y_max: 5.5}
robot: {radius: 0.30, wheel_base: 0.40, wheel_radius: 0.075,
        encoder_ticks_per_rev: 2048, max_wheel_speed: 0.5, max_wheel_accel: 1.0}
start: {x: 2.55, y: 0.95, yaw: 1.64}
goal: {x: 2.30, y: 4.40}
obstacles:
  - {x: 2.10, y: 3.45, radius: 0.20, known: false}
  - {x: 2.80, y: 2.25, radius: 0.20}
reflectors:
  - {id: 1, x: 0.0, y: 1.0}
  - {id: 2, x: 5.0, y: 1.0}
sensors:
  nav200: {x: 0.1, y: 0.0, yaw: 0.0, rate_hz: 8, max_range: 28.0,
           range_noise_pct: 3.0, bearing_noise_deg: 0.1}
  sonar: {count: 12, max_range: 3.0}
disturbances:
  - {t: 200.0, kind: pose_jump, dx: 0.3, dy: 0.0, dyaw_deg: 10.0}
  - {t: 100.0, kind: measurement_offset, duration: 0.5, offset: 0.3}
)";

constexpr unsigned kAll =
    kRoom | kRobot | kStart | kGoal | kObstacles | kReflectors | kSensors | kDisturbances;

// Expects parseWorld to throw a WorldError whose message contains `needle`.
void expectError(const std::string& yaml, unsigned sections, const std::string& needle) {
  try {
    parseWorld(yaml, sections, 0, "w.yaml");
    FAIL() << "no error, expected one mentioning '" << needle << "'";
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message '" << e.what() << "' does not mention '" << needle << "'";
  }
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

TEST(World, ReadsEverySection) {
  const World w = parseWorld(kMinimal, kAll);
  EXPECT_DOUBLE_EQ(w.room.x_max_m, 5.0);
  EXPECT_DOUBLE_EQ(w.robot.radius_m, 0.30);
  EXPECT_EQ(w.robot.encoder_ticks_per_rev, 2048);
  EXPECT_DOUBLE_EQ(w.start.yaw_rad, 1.64);
  ASSERT_EQ(w.route.size(), 1u);
  EXPECT_DOUBLE_EQ(w.goal().y(), 4.40);
  ASSERT_EQ(w.obstacles.size(), 2u);
  EXPECT_FALSE(w.obstacles[1].known);  // default
  ASSERT_EQ(w.reflectors.size(), 2u);
  EXPECT_EQ(w.reflectors[1].id, 2);
  ASSERT_TRUE(w.nav200.has_value());
  EXPECT_DOUBLE_EQ(w.nav200->x_m, 0.1);
  EXPECT_EQ(w.sonar.count, 12);
  EXPECT_DOUBLE_EQ(w.sonar.max_range_m, 3.0);
  EXPECT_DOUBLE_EQ(w.sonar.mount_radius_m, 0.2);  // the format's default
  EXPECT_DOUBLE_EQ(w.laser.x_m, 0.1);             // no lms291 section: the defaults
  ASSERT_EQ(w.disturbances.size(), 2u);
  // Sorted by time, degrees converted.
  EXPECT_EQ(w.disturbances[0].kind, Disturbance::Kind::kMeasurementOffset);
  EXPECT_NEAR(w.disturbances[1].dyaw_rad, 10.0 * M_PI / 180.0, 1e-12);
}

TEST(World, TheMapsTroublesAreDisturbancesToo) {
  const auto d = parseDisturbances(
      "[{t: 30.0, kind: reflector_remove, id: 6}, {t: 20.0, kind: reflector_move, id: 3, dx: 0.03, "
      "dy: -0.04}]",
      "test");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].kind, Disturbance::Kind::kReflectorMove);
  EXPECT_EQ(d[0].reflector_id, 3);
  EXPECT_DOUBLE_EQ(d[0].dy_m, -0.04);
  EXPECT_EQ(d[1].kind, Disturbance::Kind::kReflectorRemove);
  EXPECT_EQ(d[1].reflector_id, 6);
  EXPECT_THROW(parseDisturbances("[{t: 1.0, kind: reflector_move, id: 3, dx: 0.03}]", "test"),
               WorldError);  // dy missing
  EXPECT_THROW(parseDisturbances("[{t: 1.0, kind: reflector_remove, id: 3, dx: 0.0}]", "test"),
               WorldError);  // a key it does not take
}

TEST(World, RouteIsReadInOrder) {
  const std::string yaml = replace(kMinimal, "goal: {x: 2.30, y: 4.40}",
                                   "route: [{x: 2.35, y: 1.15}, {x: 2.70, y: 4.25}]");
  const World w = parseWorld(yaml, kStart | kGoal);
  ASSERT_EQ(w.route.size(), 2u);
  EXPECT_DOUBLE_EQ(w.route[0].x(), 2.35);
  EXPECT_DOUBLE_EQ(w.goal().y(), 4.25);
}

TEST(World, NamesUnknownAndMissingKeys) {
  expectError(replace(kMinimal, "radius: 0.30,", "radiuss: 0.30,"), kRobot,
              "unknown key 'radiuss'");
  expectError(replace(kMinimal, "yaw: 1.64", "yawn: 1.64"), kStart, "start: unknown key 'yawn'");
  expectError(replace(kMinimal, ", max_wheel_accel: 1.0", ""), kRobot,
              "robot: missing key 'max_wheel_accel'");
  expectError(replace(kMinimal, "{id: 2, x: 5.0, y: 1.0}", "{id: 2, x: 5.0}"), kReflectors,
              "reflectors[1]: missing key 'y'");
  expectError(replace(kMinimal, "sonar:", "radar:"), kSensors, "unknown key 'radar'");
}

TEST(World, MissingSectionIsNamedUnlessOptional) {
  const std::string no_room =
      replace(kMinimal, "room: {x_min: 0.0, y_min: 0.0, x_max: 5.0, y_max: 5.5}", "");
  expectError(no_room, kRoom | kRobot, "missing section 'room'");
  const World w = parseWorld(no_room, kRoom | kRobot, kRoom);
  EXPECT_DOUBLE_EQ(w.robot.radius_m, 0.30);
}

TEST(World, SectionsNotAskedForAreNotChecked) {
  // A broken section that this tool does not read is another tool's business.
  const std::string yaml = replace(kMinimal, "sonar: {count: 12, max_range: 3.0}", "sonar: [1, 2]");
  EXPECT_NO_THROW(parseWorld(yaml, kRobot | kObstacles));
  expectError(yaml, kSensors, "sensors.sonar: is not a mapping");
}

TEST(World, RejectsBadValues) {
  expectError(replace(kMinimal, "x: 2.55", "x: .nan"), kStart, "key 'x' is not finite");
  expectError(replace(kMinimal, "x: 2.55", "x: fast"), kStart, "key 'x' is not a number");
  expectError(replace(kMinimal, "radius: 0.20, known: false", "radius: -0.2, known: false"),
              kObstacles, "obstacles[0]: key 'radius' must be > 0");
  expectError(replace(kMinimal, "x_max: 5.0", "x_max: -1.0"), kRoom, "must be greater");
  expectError(replace(kMinimal, "{id: 2, x: 5.0", "{id: 1, x: 5.0"), kReflectors,
              "duplicate reflector id 1");
  expectError(replace(kMinimal, "encoder_ticks_per_rev: 2048", "encoder_ticks_per_rev: 20.5"),
              kRobot, "must be an integer");
  expectError(replace(kMinimal, "kind: pose_jump", "kind: earthquake"), kDisturbances,
              "unknown kind 'earthquake'");
  expectError(replace(kMinimal, "goal: {x: 2.30, y: 4.40}", "goal: {x: 2.30, y: 4.40}\nroute: []"),
              kGoal, "exactly one of 'goal' and 'route'");
  expectError("room: [", kRoom, "not valid YAML");
}

TEST(World, CheckKeysNamesTheKey) {
  const std::map<std::string, double> values{{"count", 12}, {"fov_deg", 30}};
  EXPECT_NO_THROW(checkKeys(values, {"count", "fov_deg", "max_range"}, {"count"}, "sonar", "w"));
  EXPECT_THROW(checkKeys(values, {"count"}, {}, "sonar", "w"), WorldError);
  EXPECT_THROW(checkKeys(values, {"count", "fov_deg", "rate"}, {"rate"}, "sonar", "w"), WorldError);
}

TEST(World, RoomContainsWithMargin) {
  const Room room{0.0, 0.0, 5.0, 5.5};
  EXPECT_TRUE(room.contains({0.3, 0.3}, 0.3));
  EXPECT_FALSE(room.contains({0.29, 0.3}, 0.3));
}

TEST(World, ShippedWorldsLoad) {
  for (const char* name :
       {"fig7.yaml", "fig7_steady.yaml", "fig8.yaml", "fig9.yaml", "fig9_kidnap.yaml",
        "large_room.yaml", "symmetric_room.yaml", "survey_drive.yaml", "survey_drive_rough.yaml"}) {
    const std::string path = std::string(NAV_WORLD_DIR) + "/" + name;
    SCOPED_TRACE(path);
    const World w = loadWorld(path, kAll, kDisturbances);
    EXPECT_GE(w.reflectors.size(), 6u);
    EXPECT_TRUE(w.room.contains(w.start.position(), w.robot.radius_m));
    EXPECT_TRUE(w.room.contains(w.goal(), w.robot.radius_m));
  }
  EXPECT_THROW(loadWorld("/nonexistent/world.yaml", kRoom), WorldError);
}

TEST(World, SymmetricRoomIsTheSameAfterAHalfTurn) {
  // What nav_sim's global localization test relies on: every reflector has a twin at the
  // half-turned place (about the room's centre).
  const World w =
      loadWorld(std::string(NAV_WORLD_DIR) + "/symmetric_room.yaml", kAll, kDisturbances);
  const Eigen::Vector2d centre(0.5 * (w.room.x_min_m + w.room.x_max_m),
                               0.5 * (w.room.y_min_m + w.room.y_max_m));
  for (const auto& r : w.reflectors) {
    const Eigen::Vector2d twin = 2.0 * centre - r.position_m;
    const bool found = std::any_of(w.reflectors.begin(), w.reflectors.end(), [&](const auto& o) {
      return (o.position_m - twin).norm() < 1e-9;
    });
    EXPECT_TRUE(found) << "reflector " << r.id << " has no half-turned twin";
  }
}

TEST(World, SonarAndLaserSectionsAreTypedAndChecked) {
  const std::string yaml = replace(kMinimal, "sonar: {count: 12, max_range: 3.0}",
                                   "sonar: {count: 4, fov_deg: 30, mount_radius: 0.25, z: 0.2}\n"
                                   "  lms291: {x: 0.15, z: 0.5, resolution_deg: 0.5}");
  const World w = parseWorld(yaml, kSensors);
  EXPECT_EQ(w.sonar.count, 4);
  EXPECT_NEAR(w.sonar.fov_rad, 30.0 * kPi / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(w.sonar.z_m, 0.2);
  EXPECT_DOUBLE_EQ(w.laser.x_m, 0.15);
  EXPECT_NEAR(w.laser.resolution_rad, 0.5 * kPi / 180.0, 1e-12);
  // Four transducers over the front 180 deg: at -67.5, -22.5, 22.5, 67.5 deg, 0.25 m out.
  const Pose2 m0 = sonarMount(w.sonar, 0), m3 = sonarMount(w.sonar, 3);
  EXPECT_NEAR(m0.yaw_rad, -67.5 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(m3.yaw_rad, 67.5 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(m3.x_m, 0.25 * std::cos(67.5 * kPi / 180.0), 1e-12);
  EXPECT_NEAR(m3.y_m, 0.25 * std::sin(67.5 * kPi / 180.0), 1e-12);
  expectError(replace(kMinimal, "count: 12", "count: 40"), kSensors,
              "sensors.sonar: key 'count' must be a whole number 0 .. 32");
  expectError(replace(kMinimal, "count: 12", "count: -1"), kSensors,
              "sensors.sonar: key 'count' must be a whole number 0 .. 32");
  // 0: a robot without the ultrasonic board (the LCM bridge then publishes no /sonar).
  EXPECT_EQ(parseWorld(replace(kMinimal, "count: 12", "count: 0"), kSensors).sonar.count, 0);
  expectError(replace(kMinimal, "count: 12", "count: 12, range: 3"), kSensors,
              "sensors.sonar: unknown key 'range'");
  expectError(
      replace(kMinimal, "sonar: {count: 12, max_range: 3.0}", "lms291: {resolution_deg: 2}"),
      kSensors, "sensors.lms291: key 'resolution_deg' must be 0.5 or 1");
}

}  // namespace
}  // namespace nav_world
