#include "nav_sim/render.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nav_sim {
namespace {

constexpr double kPxPerM = 120.0;
constexpr int kMargin = 40;

struct Canvas {
  const nav_world::Room& room;
  cv::Mat image;
  explicit Canvas(const nav_world::Room& r)
      : room(r),
        image(static_cast<int>((r.y_max_m - r.y_min_m) * kPxPerM) + 2 * kMargin,
              static_cast<int>((r.x_max_m - r.x_min_m) * kPxPerM) + 2 * kMargin, CV_8UC3,
              cv::Scalar(255, 255, 255)) {}
  /// map (m) to pixels, y up.
  cv::Point px(double x, double y) const {
    return {static_cast<int>(std::lround(kMargin + (x - room.x_min_m) * kPxPerM)),
            static_cast<int>(std::lround(image.rows - kMargin - (y - room.y_min_m) * kPxPerM))};
  }
  int len(double m) const { return std::max(1, static_cast<int>(std::lround(m * kPxPerM))); }
};

void drawWorld(Canvas& c, const nav_world::World& w) {
  cv::rectangle(c.image, c.px(w.room.x_min_m, w.room.y_min_m), c.px(w.room.x_max_m, w.room.y_max_m),
                cv::Scalar(0, 0, 0), 2);
  // 0.5 m grid (the paper's "dose").
  for (double x = w.room.x_min_m; x <= w.room.x_max_m + 1e-9; x += 0.5) {
    cv::line(c.image, c.px(x, w.room.y_min_m), c.px(x, w.room.y_max_m), cv::Scalar(235, 235, 235),
             1);
  }
  for (double y = w.room.y_min_m; y <= w.room.y_max_m + 1e-9; y += 0.5) {
    cv::line(c.image, c.px(w.room.x_min_m, y), c.px(w.room.x_max_m, y), cv::Scalar(235, 235, 235),
             1);
  }
  for (const auto& o : w.obstacles) {
    const auto center = c.px(o.center_m.x(), o.center_m.y());
    cv::circle(c.image, center, c.len(o.radius_m + w.robot.radius_m), cv::Scalar(120, 190, 255), 1,
               cv::LINE_AA);
    cv::circle(c.image, center, c.len(o.radius_m),
               o.known ? cv::Scalar(60, 60, 60) : cv::Scalar(40, 40, 200), cv::FILLED, cv::LINE_AA);
  }
  for (const auto& r : w.reflectors) {
    const auto p = c.px(r.position_m.x(), r.position_m.y());
    cv::rectangle(c.image, p - cv::Point(5, 5), p + cv::Point(5, 5), cv::Scalar(200, 120, 0),
                  cv::FILLED);
    cv::putText(c.image, std::to_string(r.id), p + cv::Point(7, -7), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(200, 120, 0), 1, cv::LINE_AA);
  }
}

void drawMarkers(Canvas& c, const nav_world::World& w) {
  cv::circle(c.image, c.px(w.start.x_m, w.start.y_m), 6, cv::Scalar(0, 160, 0), 2, cv::LINE_AA);
  const auto heading = c.px(w.start.x_m + 0.25 * std::cos(w.start.yaw_rad),
                            w.start.y_m + 0.25 * std::sin(w.start.yaw_rad));
  cv::arrowedLine(c.image, c.px(w.start.x_m, w.start.y_m), heading, cv::Scalar(0, 160, 0), 2,
                  cv::LINE_AA);
  for (size_t i = 0; i < w.route.size(); ++i) {
    const auto p = c.px(w.route[i].x(), w.route[i].y());
    const bool goal = i + 1 == w.route.size();
    cv::drawMarker(c.image, p, goal ? cv::Scalar(0, 0, 220) : cv::Scalar(160, 0, 160),
                   goal ? cv::MARKER_STAR : cv::MARKER_DIAMOND, 16, 2, cv::LINE_AA);
  }
}

void polyline(Canvas& c, const std::vector<Sample>& s, const cv::Scalar& color, int thickness) {
  std::vector<cv::Point> pts;
  pts.reserve(s.size());
  for (const auto& p : s) pts.push_back(c.px(p.x, p.y));
  if (pts.size() > 1) cv::polylines(c.image, pts, false, color, thickness, cv::LINE_AA);
}

void legend(cv::Mat& image, int row, const std::string& text, const cv::Scalar& color) {
  const cv::Point p(10, 18 + 16 * row);
  cv::line(image, p, p + cv::Point(20, 0), color, 2);
  cv::putText(image, text, p + cv::Point(26, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0),
              1, cv::LINE_AA);
}

}  // namespace

bool writeOccupancyImage(const nav_world::World& world, const std::string& path) {
  Canvas c(world.room);
  drawWorld(c, world);
  drawMarkers(c, world);
  return cv::imwrite(path, c.image);
}

bool writePathImage(const nav_world::World& world, const ScenarioRecord& record,
                    const std::string& path) {
  Canvas c(world.room);
  drawWorld(c, world);
  for (size_t i = 0; i < record.plans.size(); ++i) {
    std::vector<Sample> s;
    for (const auto& p : record.plans[i]) s.push_back({0, p.x(), p.y(), 0});
    const bool last = i + 1 == record.plans.size();
    polyline(c, s, last ? cv::Scalar(255, 140, 0) : cv::Scalar(230, 200, 160), last ? 2 : 1);
  }
  polyline(c, record.truth, cv::Scalar(0, 0, 0), 1);
  polyline(c, record.estimate, cv::Scalar(0, 0, 255), 1);
  // The obstacles as detection last published them (dashed look: thin magenta).
  if (!record.detections.empty()) {
    for (const auto& d : record.detections.back().circles) {
      cv::circle(c.image, c.px(d.x(), d.y()), c.len(d.z()), cv::Scalar(200, 0, 200), 1,
                 cv::LINE_AA);
    }
  }
  drawMarkers(c, world);
  // The worst distance from the plan in force: a ring round the point, its value beside.
  Metrics tracking;
  trackingMetrics(world, record, &tracking);
  if (tracking.cross_track_max_m > 0.0) {
    const cv::Point at = c.px(tracking.cross_track_max_at.x(), tracking.cross_track_max_at.y());
    const cv::Scalar red(0, 0, 220);
    cv::circle(c.image, at, 9, red, 2, cv::LINE_AA);
    char text[64];
    std::snprintf(text, sizeof(text), "max cross-track %.0f mm at %.1f s",
                  tracking.cross_track_max_m * 1000.0, tracking.cross_track_max_t_s);
    cv::putText(c.image, text, at + cv::Point(12, -10), cv::FONT_HERSHEY_SIMPLEX, 0.4, red, 1,
                cv::LINE_AA);
  }
  legend(c.image, 0, "plan (earlier plans light)", cv::Scalar(255, 140, 0));
  legend(c.image, 1, "true trajectory", cv::Scalar(0, 0, 0));
  legend(c.image, 2, "estimated (EKF)", cv::Scalar(0, 0, 255));
  if (!record.detections.empty()) legend(c.image, 3, "detected obstacles", cv::Scalar(200, 0, 200));
  return cv::imwrite(path, c.image);
}

bool writeErrorPlot(const nav_world::World& world, const ScenarioRecord& record,
                    const std::string& path) {
  const auto errors = localizationErrors(record);
  const int w = 900, h = 360, left = 60, bottom = 40, top = 20, right = 20;
  cv::Mat image(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const double t_max = errors.empty() ? 1.0 : std::max(1.0, errors.back().first);
  double e_max = 0.02;
  for (const auto& [t, e] : errors) e_max = std::max(e_max, std::min(e, 0.5));
  e_max *= 1.1;
  auto px = [&](double t, double e) {
    return cv::Point(
        left + static_cast<int>((w - left - right) * t / t_max),
        h - bottom - static_cast<int>((h - top - bottom) * std::min(e, e_max) / e_max));
  };
  cv::rectangle(image, px(0, 0), px(t_max, e_max), cv::Scalar(0, 0, 0), 1);
  // The paper's +-2 cm line and the disturbance instants.
  cv::line(image, px(0, 0.02), px(t_max, 0.02), cv::Scalar(0, 160, 0), 1);
  cv::putText(image, "2 cm", px(0, 0.02) + cv::Point(4, -4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(0, 160, 0), 1);
  for (const auto& d : world.disturbances) {
    cv::line(image, px(d.t_s, 0), px(d.t_s, e_max), cv::Scalar(200, 200, 200), 1);
  }
  std::vector<cv::Point> pts;
  pts.reserve(errors.size());
  for (const auto& [t, e] : errors) pts.push_back(px(t, e));
  if (pts.size() > 1) cv::polylines(image, pts, false, cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
  char label[64];
  std::snprintf(label, sizeof(label), "position error (max axis %.3f m) vs time (%.0f s)", e_max,
                t_max);
  cv::putText(image, label, cv::Point(left, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return cv::imwrite(path, image);
}

}  // namespace nav_sim
