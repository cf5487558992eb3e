// rosrun nav_sim render_survey REPORT.json OUT.png [--title TEXT] [--ellipse-scale K]
//
// The reflector survey's PNG report (nav_kalman's survey_reflectors writes the JSON and,
// where this package is installed, calls this): the room, the trajectory, the starting
// map's reflectors (grey crosses) and the surveyed ones (red; anchors green, new ones
// magenta) with their 2-sigma ellipses drawn K (default 200) times larger, and the bearing
// and range residuals over the drive. Off-screen (OpenCV). Exit 0 written, 1 an error,
// 2 a wrong command line.
#include <nav_kalman/survey.h>
#include <nav_kalman/survey_report.h>
#include <nav_world/world.h>
#include <yaml-cpp/yaml.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using nav_kalman::Ellipse;
using nav_kalman::ellipseOf;
using nav_kalman::SurveyResult;

void render(const SurveyResult& res, const nav_world::Room& room,
            const std::map<int, Eigen::Vector2d>& start_map, const std::string& title,
            const std::string& png_path, double ellipse_scale) {
  const int W = 1400, H = 800, map_px = 700, margin = 50;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  // The map panel: the room and every reflector, 0.3 m of margin.
  double x0 = room.x_min_m, x1 = room.x_max_m, y0 = room.y_min_m, y1 = room.y_max_m;
  for (const auto& r : res.reflectors) {
    x0 = std::min(x0, r.position.x());
    x1 = std::max(x1, r.position.x());
    y0 = std::min(y0, r.position.y());
    y1 = std::max(y1, r.position.y());
  }
  x0 -= 0.3, x1 += 0.3, y0 -= 0.3, y1 += 0.3;
  const double scale = map_px / std::max(x1 - x0, y1 - y0);
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround(margin + (p.x() - x0) * scale)),
                     static_cast<int>(std::lround(margin + map_px - (p.y() - y0) * scale)));
  };
  const cv::Scalar grey(170, 170, 170), dark(60, 60, 60), blue(200, 120, 30), red(40, 40, 220),
      green(40, 160, 40), magenta(180, 40, 180);
  cv::rectangle(img, px({room.x_min_m, room.y_max_m}), px({room.x_max_m, room.y_min_m}), dark, 2);
  std::vector<cv::Point> traj;
  for (const auto& p : res.trajectory) traj.push_back(px(p.pose.head<2>()));
  if (traj.size() > 1) cv::polylines(img, traj, false, blue, 1, cv::LINE_AA);
  for (const auto& r : res.reflectors) {
    const auto start = start_map.find(r.id);
    if (start != start_map.end()) {
      const cv::Point s = px(start->second);
      cv::drawMarker(img, s, grey, cv::MARKER_CROSS, 14, 2);
      cv::line(img, s, px(r.position), grey, 1, cv::LINE_AA);
    }
    const cv::Point c = px(r.position);
    const cv::Scalar colour = r.anchor ? green : (!r.seen ? grey : (r.found ? magenta : red));
    if (r.anchor)
      cv::rectangle(img, c - cv::Point(6, 6), c + cv::Point(6, 6), colour, -1);
    else
      cv::circle(img, c, 6, colour, -1, cv::LINE_AA);
    if (r.seen && !r.anchor) {
      const Ellipse e = ellipseOf(r.covariance);
      const double a = 2.0 * e.major * ellipse_scale * scale,
                   b = 2.0 * e.minor * ellipse_scale * scale;
      cv::ellipse(img, c,
                  cv::Size(std::max(1, static_cast<int>(a)), std::max(1, static_cast<int>(b))),
                  -e.angle * 180.0 / M_PI, 0, 360, colour, 1, cv::LINE_AA);
    }
    cv::putText(img, std::to_string(r.id), c + cv::Point(9, -9), cv::FONT_HERSHEY_SIMPLEX, 0.55,
                dark, 1, cv::LINE_AA);
  }
  cv::putText(img, title, {margin, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, dark, 1, cv::LINE_AA);
  char legend[200];
  std::snprintf(
      legend, sizeof legend,
      "red: surveyed (2-sigma ellipse x%.0f)  green: anchor  magenta: new  grey +: start map",
      ellipse_scale);
  cv::putText(img, legend, {margin, H - 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, dark, 1, cv::LINE_AA);

  // Residual panels: bearing (mrad) and range (mm) over time, a colour per reflector.
  const int px0 = margin + map_px + 60, pw = W - px0 - 30, ph = 300;
  const double t0 = res.trajectory.empty() ? 0.0 : res.trajectory.front().t_s;
  const double t1 = res.trajectory.empty() ? 1.0 : std::max(t0 + 1e-3, res.trajectory.back().t_s);
  double bmax = 1e-4, rmax = 1e-3;
  for (const auto& r : res.residuals) {
    if (r.id < 0) continue;
    bmax = std::max(bmax, std::abs(r.bearing_rad));
    rmax = std::max(rmax, std::abs(r.range_m));
  }
  auto panel = [&](int top, double vmax, bool bearing, const char* label, double unit) {
    cv::rectangle(img, {px0, top}, {px0 + pw, top + ph}, dark, 1);
    cv::line(img, {px0, top + ph / 2}, {px0 + pw, top + ph / 2}, grey, 1);
    for (const auto& r : res.residuals) {
      if (r.id < 0) continue;
      const double v = bearing ? r.bearing_rad : r.range_m;
      const int x = px0 + static_cast<int>((r.t_s - t0) / (t1 - t0) * pw);
      const int y = top + ph / 2 - static_cast<int>(v / vmax * (0.5 * ph - 4.0));
      const cv::Scalar c =
          r.outlier ? cv::Scalar(0, 0, 0)
                    : cv::Scalar((r.id * 67) % 200, (r.id * 131) % 200, (r.id * 37) % 200 + 40);
      cv::circle(img, {x, y}, r.outlier ? 3 : 1, c, -1);
    }
    char buf[120];
    std::snprintf(buf, sizeof buf, "%s residual (+-%.2f %s), %.0f s", label, vmax * unit,
                  bearing ? "mrad" : "mm", t1 - t0);
    cv::putText(img, buf, {px0, top - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.5, dark, 1, cv::LINE_AA);
  };
  panel(80, bmax, true, "bearing", 1000.0);
  panel(80 + ph + 60, rmax, false, "range", 1000.0);
  char sum[200];
  std::snprintf(sum, sizeof sum,
                "%d observations: %d used, %d rejected, %d unassociated; chi2/dof %.2f",
                res.observations, res.used, res.outliers, res.unassociated, res.reduced_chi2);
  cv::putText(img, sum, {px0, H - 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, dark, 1, cv::LINE_AA);
  if (!cv::imwrite(png_path, img)) throw std::runtime_error("cannot write " + png_path);
}

/// The report's JSON (nav_kalman::surveyJson) back into a SurveyResult, the room and the
/// starting map. Throws std::runtime_error naming what is missing.
SurveyResult parse(const std::string& path, nav_world::Room* room,
                   std::map<int, Eigen::Vector2d>* start_map) {
  YAML::Node j;
  try {
    j = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  for (const char* key : {"reflectors", "room", "start_map", "trajectory", "residuals"})
    if (!j[key]) throw std::runtime_error(path + ": no '" + key + "' (not a survey report?)");
  SurveyResult r;
  r.observations = j["observations"].as<int>(0);
  r.used = j["used"].as<int>(0);
  r.outliers = j["outliers"].as<int>(0);
  r.unassociated = j["unassociated"].as<int>(0);
  r.reduced_chi2 = j["reduced_chi2"].as<double>(0.0);
  for (const auto& n : j["reflectors"]) {
    nav_kalman::SurveyedReflector s;
    s.id = n["id"].as<int>();
    s.position = {n["x"].as<double>(), n["y"].as<double>()};
    const auto c = n["covariance"];
    s.covariance << c[0].as<double>(), c[1].as<double>(), c[1].as<double>(), c[2].as<double>();
    s.anchor = n["anchor"].as<bool>();
    s.found = n["new"].as<bool>();
    s.seen = n["seen"].as<bool>();
    r.reflectors.push_back(s);
  }
  const auto rm = j["room"];
  *room = nav_world::Room{rm[0].as<double>(), rm[1].as<double>(), rm[2].as<double>(),
                          rm[3].as<double>()};
  for (const auto& n : j["start_map"])
    (*start_map)[n[0].as<int>()] = {n[1].as<double>(), n[2].as<double>()};
  for (const auto& n : j["trajectory"])
    r.trajectory.push_back(
        {n[0].as<double>(), {n[1].as<double>(), n[2].as<double>(), n[3].as<double>()}});
  for (const auto& n : j["residuals"]) {
    nav_kalman::SurveyResidual s;
    s.t_s = n[0].as<double>();
    s.id = n[1].as<int>();
    s.range_m = n[2].as<double>();
    s.bearing_rad = n[3].as<double>();
    s.outlier = n[4].as<int>() != 0;
    r.residuals.push_back(s);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::string in, out, title;
  double scale = 200.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--title" || a == "--ellipse-scale") && i + 1 < argc) {
      if (a == "--title")
        title = argv[++i];
      else
        scale = std::atof(argv[++i]);
    } else if (!a.empty() && a[0] != '-' && in.empty()) {
      in = a;
    } else if (!a.empty() && a[0] != '-' && out.empty()) {
      out = a;
    } else {
      std::cerr << "usage: render_survey REPORT.json OUT.png [--title TEXT] [--ellipse-scale K]\n";
      return 2;
    }
  }
  if (in.empty() || out.empty() || !(scale > 0.0)) {
    std::cerr << "usage: render_survey REPORT.json OUT.png [--title TEXT] [--ellipse-scale K]\n";
    return 2;
  }
  try {
    nav_world::Room room;
    std::map<int, Eigen::Vector2d> start_map;
    const SurveyResult r = parse(in, &room, &start_map);
    render(r, room, start_map, title.empty() ? "survey: " + in : title, out, scale);
  } catch (const std::exception& e) {
    std::cerr << "render_survey: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
