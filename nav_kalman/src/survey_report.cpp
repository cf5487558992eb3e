// The survey's outputs: world file, JSON, PNG (survey_report.h).
#include "nav_kalman/survey_report.h"

#include <Eigen/Eigenvalues>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace nav_kalman {

namespace {

std::string format(const char* fmt, double a, double b) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a, b);  // extra arguments are ignored by printf
  return buf;
}

/// sigma x, sigma y and the 1-sigma ellipse's semi-axes and angle.
struct Ellipse {
  double sx = 0, sy = 0, major = 0, minor = 0, angle = 0;
};
Ellipse ellipseOf(const Eigen::Matrix2d& c) {
  Ellipse e;
  e.sx = std::sqrt(std::max(0.0, c(0, 0)));
  e.sy = std::sqrt(std::max(0.0, c(1, 1)));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(c);
  e.major = std::sqrt(std::max(0.0, es.eigenvalues()(1)));
  e.minor = std::sqrt(std::max(0.0, es.eigenvalues()(0)));
  e.angle = std::atan2(es.eigenvectors()(1, 1), es.eigenvectors()(0, 1));
  return e;
}

std::string comment(const SurveyedReflector& r) {
  if (r.anchor) return "anchor: fixed, as given";
  if (!r.seen) return "NOT SEEN in the drive: kept from the starting map";
  const Ellipse e = ellipseOf(r.covariance);
  std::ostringstream s;
  s << "sigma " << format("%.2f / %.2f", 1000 * e.sx, 1000 * e.sy) << " mm, " << r.observations
    << " observations";
  if (r.outliers) s << " (" << r.outliers << " rejected)";
  if (r.found)
    s << ", NEW: not in the starting map";
  else
    s << ", moved " << format("%.3f", r.moved_m, 0.0) << " m from the starting map";
  return s.str();
}

}  // namespace

std::string surveyedWorldText(const std::string& world_text, const SurveyResult& result,
                              const std::string& header) {
  std::vector<std::string> lines;
  {
    std::istringstream in(world_text);
    std::string l;
    while (std::getline(in, l)) lines.push_back(l);
  }
  size_t begin = lines.size();
  for (size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind("reflectors:", 0) == 0) begin = i;
  if (begin == lines.size())
    throw std::invalid_argument("the world file has no top-level 'reflectors:' section");
  size_t end = begin + 1;
  const std::string rest = lines[begin].substr(11);
  if (rest.find_first_not_of(" \t") == std::string::npos ||
      rest[rest.find_first_not_of(" \t")] == '#') {
    // A block: its indented lines and list items.
    while (end < lines.size() && (lines[end].empty() || lines[end][0] == ' ' ||
                                  lines[end][0] == '-' || lines[end][0] == '\t'))
      ++end;
    while (end > begin + 1 && lines[end - 1].find_first_not_of(" \t") == std::string::npos) --end;
  }
  std::ostringstream out;
  for (size_t i = 0; i < begin; ++i) out << lines[i] << "\n";
  std::istringstream h(header);
  for (std::string l; std::getline(h, l);) out << "# " << l << "\n";
  out << "reflectors:\n";
  for (const auto& r : result.reflectors) {
    out << "  - {id: " << r.id << format(", x: %.4f, y: %.4f}", r.position.x(), r.position.y())
        << "  # " << comment(r) << "\n";
  }
  for (size_t i = end; i < lines.size(); ++i) out << lines[i] << "\n";
  return out.str();
}

std::string surveyJson(const SurveyResult& res, const std::string& source) {
  std::ostringstream j;
  auto quote = [](const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') o += '\\';
      if (static_cast<unsigned char>(c) < 0x20) continue;
      o += c;
    }
    return o + "\"";
  };
  auto num = [](double v) {
    if (!std::isfinite(v)) return std::string("null");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return std::string(buf);
  };
  j << "{\n  \"source\": " << quote(source) << ",\n";
  j << "  \"observations\": " << res.observations << ", \"used\": " << res.used
    << ", \"outliers\": " << res.outliers << ", \"unassociated\": " << res.unassociated << ",\n";
  j << "  \"reduced_chi2\": " << num(res.reduced_chi2) << ", \"iterations\": " << res.iterations
    << ",\n";
  j << "  \"wheel_scale_left\": " << num(res.wheel_scale_left)
    << ", \"wheel_scale_right\": " << num(res.wheel_scale_right) << ",\n";
  j << "  \"duration_s\": "
    << num(res.trajectory.empty() ? 0.0 : res.trajectory.back().t_s - res.trajectory.front().t_s)
    << ",\n";
  j << "  \"reflectors\": [\n";
  for (size_t i = 0; i < res.reflectors.size(); ++i) {
    const auto& r = res.reflectors[i];
    const Ellipse e = ellipseOf(r.covariance);
    j << "    {\"id\": " << r.id << ", \"x\": " << num(r.position.x())
      << ", \"y\": " << num(r.position.y()) << ", \"sigma_x_m\": " << num(e.sx)
      << ", \"sigma_y_m\": " << num(e.sy) << ", \"sigma_major_m\": " << num(e.major)
      << ", \"observations\": " << r.observations << ", \"outliers\": " << r.outliers
      << ", \"anchor\": " << (r.anchor ? "true" : "false")
      << ", \"new\": " << (r.found ? "true" : "false")
      << ", \"seen\": " << (r.seen ? "true" : "false") << ", \"moved_m\": " << num(r.moved_m)
      << ", \"rms_range_m\": " << num(r.rms_range_m)
      << ", \"rms_bearing_rad\": " << num(r.rms_bearing_rad) << "}"
      << (i + 1 < res.reflectors.size() ? "," : "") << "\n";
  }
  j << "  ],\n  \"notes\": [";
  for (size_t i = 0; i < res.notes.size(); ++i) j << (i ? ", " : "") << quote(res.notes[i]);
  j << "]\n}\n";
  return j.str();
}

void renderSurveyReport(const SurveyResult& res, const nav_world::World& world,
                        const std::map<int, Eigen::Vector2d>& start_map, const std::string& title,
                        const std::string& png_path, double ellipse_scale) {
  const int W = 1400, H = 800, map_px = 700, margin = 50;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  // The map panel: the room and every reflector, 0.3 m of margin.
  double x0 = world.room.x_min_m, x1 = world.room.x_max_m, y0 = world.room.y_min_m,
         y1 = world.room.y_max_m;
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
  cv::rectangle(img, px({world.room.x_min_m, world.room.y_max_m}),
                px({world.room.x_max_m, world.room.y_min_m}), dark, 2);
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

}  // namespace nav_kalman
