// The reflector survey (survey.h) on SmallSim drives with realistic odometry: a map 0.3 m
// off comes back within 2 mm, with sigmas that cover the errors; a reflector the
// starting map lacks is found; injected outliers are rejected; bad inputs are refused;
// the surveyed world file keeps the rest of the file.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nav_kalman/survey.h"
#include "nav_kalman/survey_report.h"
#include "small_sim.h"

namespace nav_kalman {
namespace {

using testing::SmallSim;

struct Drive {
  SurveyInput input;
  std::map<int, Eigen::Vector2d> truth;
  SurveyOptions options;
};

/// A drive of `seconds`: slalom (the turn rate reversing every 6 s) through a 5 x 5.5 m room.
Drive drive(double seconds, unsigned seed) {
  SmallSim sim;
  sim.rng.seed(seed);
  sim.slip_rng.seed(seed + 77);
  sim.pose = {2.5, 1.2, 0.0};
  sim.v = 0.35;
  sim.omega = 0.0;
  sim.labelled = false;
  Drive d;
  d.truth = sim.reflectors;
  d.input.start_pose = sim.pose;
  d.input.start_t_s = 0.0;
  d.input.wheels.push_back(sim.wheels());
  std::vector<SmallSim::Tick> ticks;
  while (sim.t < seconds) {
    // Round the room: a circle of radius 1.3 m about its centre, with a wobble.
    const double phase = std::fmod(sim.t, 12.0) < 6.0 ? 1.0 : 0.6;
    sim.omega = phase * sim.v / 1.3;
    d.input.scans.push_back(sim.scan(&ticks));
  }
  for (const auto& t : ticks) d.input.wheels.push_back(t.wheels);
  d.options.wheel_radius_m = sim.wheel_radius;
  d.options.wheel_base_m = sim.wheel_base;
  d.options.mount = sim.mount;
  d.input.anchors = {1, 5};
  return d;
}

/// The starting map: every reflector but the anchors `offset` m off in a random direction.
std::map<int, Eigen::Vector2d> rough(const Drive& d, double offset, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::map<int, Eigen::Vector2d> out;
  for (const auto& [id, p] : d.truth) {
    const double a = angle(rng);
    out[id] = d.input.anchors.count(id)
                  ? p
                  : Eigen::Vector2d(p + offset * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return out;
}

TEST(Survey, AMapThirtyCentimetresOffComesBackWithinTwoMillimetres) {
  for (unsigned seed : {1u, 2u}) {
    Drive d = drive(60.0, seed);
    d.input.start_map = rough(d, 0.3, seed);
    const SurveyResult r = survey(d.input, d.options);
    EXPECT_EQ(r.reflectors.size(), d.truth.size());
    EXPECT_EQ(r.unassociated, 0);
    EXPECT_NEAR(r.reduced_chi2, 1.0, 0.15) << "the residuals as large as the noise model says";
    // The left wheel is 0.5 % larger than the nominal radius: the survey learns it.
    EXPECT_NEAR(r.wheel_scale_left - r.wheel_scale_right, 0.005, 0.001);
    for (const auto& s : r.reflectors) {
      const double e = (s.position - d.truth.at(s.id)).norm();
      if (s.anchor) {
        EXPECT_EQ(e, 0.0);
        continue;
      }
      EXPECT_LT(e, 0.002) << "issue 22's 2 mm (on half its 120 s drive): seed " << seed
                          << " reflector " << s.id;
      const double sigma = std::sqrt(s.covariance.trace());
      EXPECT_GT(sigma, 0.0);
      EXPECT_LT(e, 4.0 * sigma) << "the sigma covers the error: reflector " << s.id;
      EXPECT_NEAR(s.moved_m, 0.3, 0.002);
      EXPECT_GT(s.observations, 300);
    }
  }
}

TEST(Survey, AReflectorMissingFromTheStartingMapIsFound) {
  Drive d = drive(40.0, 3);
  d.input.start_map = rough(d, 0.2, 3);
  d.input.start_map.erase(3);  // (0, 5): the map lacks it
  const SurveyResult r = survey(d.input, d.options);
  int found = 0;
  for (const auto& s : r.reflectors) {
    if (!s.found) continue;
    ++found;
    EXPECT_EQ(s.id, 9) << "the next id after the map's";
    EXPECT_LT((s.position - d.truth.at(3)).norm(), 0.002);
  }
  EXPECT_EQ(found, 1);
  bool noted = false;
  for (const auto& n : r.notes) noted |= n.find("reflector 9 is new") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(Survey, OutliersAreRejectedAndAnUnseenReflectorIsKeptAndNamed) {
  Drive d = drive(40.0, 4);
  d.input.start_map = rough(d, 0.3, 4);
  d.input.start_map[20] = {7.0, 7.0};  // outside the room: never seen
  // 2 % of the observations wrong: a bearing off by 1 degree (a reflection), or a range
  // 40 % short (a glint off something nearer).
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int injected = 0;
  for (auto& s : d.input.scans) {
    for (size_t i = 0; i < s.range_m.size(); ++i) {
      if (u(rng) > 0.02) continue;
      ++injected;
      if (u(rng) < 0.5)
        s.bearing_rad[i] = std::fmod(s.bearing_rad[i] + M_PI / 180.0, 2 * M_PI);
      else
        s.range_m[i] *= 0.6;
    }
  }
  ASSERT_GT(injected, 50);
  const SurveyResult r = survey(d.input, d.options);
  EXPECT_GE(r.outliers + r.unassociated, injected * 9 / 10);
  for (const auto& s : r.reflectors) {
    if (s.id == 20) {
      EXPECT_FALSE(s.seen);
      EXPECT_EQ(s.position, Eigen::Vector2d(7.0, 7.0));
      continue;
    }
    EXPECT_LT((s.position - d.truth.at(s.id)).norm(), 0.002) << "reflector " << s.id;
  }
  bool noted = false;
  for (const auto& n : r.notes) noted |= n.find("reflector 20 was not seen") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(Survey, RefusesWhatItCannotSurvey) {
  Drive d = drive(12.0, 5);
  d.input.start_map = d.truth;
  d.input.anchors = {1};
  EXPECT_THROW(survey(d.input, d.options), std::invalid_argument);
  d.input.anchors = {1, 42};  // not in the map
  EXPECT_THROW(survey(d.input, d.options), std::invalid_argument);
  d.input.anchors = {1, 5};
  SurveyInput no_scans = d.input;
  no_scans.scans.clear();
  EXPECT_THROW(survey(no_scans, d.options), std::invalid_argument);
  SurveyOptions bad = d.options;
  bad.wheel_base_m = 0.0;
  EXPECT_THROW(survey(d.input, bad), ConfigError);
  // Both anchors out of sight (moved far off, as a mistyped id would be): named.
  SurveyInput unseen = d.input;
  unseen.start_map[1] = {30.0, 30.0};
  unseen.start_map[5] = {-30.0, 30.0};
  try {
    survey(unseen, d.options);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SURVEY_ANCHORS: 0 of the anchors (1, 5) seen"),
              std::string::npos)
        << e.what();
  }
}

TEST(SurveyReport, TheWorldFileKeepsEverythingButTheReflectors) {
  const std::string world =
      "# a world\nroom: {x_min: 0, y_min: 0, x_max: 5, y_max: 5}\n# the map\nreflectors:\n"
      "  - {id: 1, x: 0.0, y: 1.0}\n  # a comment in the list\n  - {id: 2, x: 0.3, y: 3.1}\n\n"
      "sensors:\n  nav200: {x: 0.0}\n";
  SurveyResult r;
  SurveyedReflector a;
  a.id = 1;
  a.position = {0.0, 1.0};
  a.anchor = true;
  SurveyedReflector b;
  b.id = 2;
  b.position = {0.00012, 3.0};
  b.covariance = Eigen::Vector2d(0.0003 * 0.0003, 0.0002 * 0.0002).asDiagonal();
  b.observations = 700;
  b.moved_m = 0.316;
  r.reflectors = {a, b};
  const std::string out = surveyedWorldText(world, r, "surveyed today");
  EXPECT_EQ(out,
            "# a world\nroom: {x_min: 0, y_min: 0, x_max: 5, y_max: 5}\n# the map\n"
            "# surveyed today\nreflectors:\n"
            "  - {id: 1, x: 0.0000, y: 1.0000}  # anchor: fixed, as given\n"
            "  - {id: 2, x: 0.0001, y: 3.0000}  # sigma 0.30 / 0.20 mm, 700 observations, moved "
            "0.316 m from the starting map\n"
            "\nsensors:\n  nav200: {x: 0.0}\n");
  EXPECT_THROW(surveyedWorldText("room: {}\n", r, "x"), std::invalid_argument);
  // A comment at the left margin inside the list, CRLF line ends, a flow list over lines.
  const std::string expected_list =
      "reflectors:\n  - {id: 1, x: 0.0000, y: 1.0000}  # anchor: fixed, as given\n"
      "  - {id: 2, x: 0.0001, y: 3.0000}  # sigma 0.30 / 0.20 mm, 700 observations, moved "
      "0.316 m from the starting map\n";
  EXPECT_EQ(surveyedWorldText("reflectors:\r\n  - {id: 1, x: 0, y: 1}\r\n# two\r\n  - {id: 2, "
                              "x: 0, y: 3}\r\nsensors: {}\r\n",
                              r, "s"),
            "# s\n" + expected_list + "sensors: {}\n");
  EXPECT_EQ(surveyedWorldText(
                "reflectors: [{id: 1, x: 0, y: 1},\n  {id: 2, x: 0, y: 3}]\nsensors: {}\n", r, "s"),
            "# s\n" + expected_list + "sensors: {}\n");
  const std::string json = surveyJson(r, "run.bag", nav_world::Room{0.0, 0.0, 5.0, 5.5},
                                      {{1, {0.0, 1.0}}, {2, {0.3, 3.1}}});
  EXPECT_NE(json.find("\"id\": 2, \"x\": 0.00012, \"y\": 3, \"covariance\": [9e-08, 0, 4e-08], "
                      "\"sigma_x_m\": 0.0003"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"room\": [0, 0, 5, 5.5]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"start_map\": [[1, 0, 1], [2, 0.3, 3.1]]"), std::string::npos) << json;
}

}  // namespace
}  // namespace nav_kalman
