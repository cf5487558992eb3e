// The survey's outputs: world file, JSON (survey_report.h).
#include "nav_kalman/survey_report.h"

#include <Eigen/Eigenvalues>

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

}  // namespace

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

namespace {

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
    while (std::getline(in, l)) {
      if (!l.empty() && l.back() == '\r') l.pop_back();  // a file with CRLF line ends
      lines.push_back(l);
    }
  }
  size_t begin = lines.size();
  for (size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind("reflectors:", 0) == 0) begin = i;
  if (begin == lines.size())
    throw std::invalid_argument("the world file has no top-level 'reflectors:' section");
  size_t end = begin + 1;
  const std::string rest = lines[begin].substr(11);
  const size_t first = rest.find_first_not_of(" \t");
  auto in_block = [&](const std::string& l) {
    return l.empty() || l[0] == ' ' || l[0] == '-' || l[0] == '\t';
  };
  if (first == std::string::npos || rest[first] == '#') {
    // A block: its indented lines and list items, and comment lines between them (a
    // comment at the left margin belongs to it when more of the block follows).
    for (size_t i = end; i < lines.size(); ++i) {
      if (in_block(lines[i])) {
        end = i + 1;
      } else if (lines[i][0] != '#') {
        break;
      }
    }
    while (end > begin + 1 && lines[end - 1].find_first_not_of(" \t") == std::string::npos) --end;
  } else if (rest[first] == '[') {
    // A flow sequence, possibly over several lines: up to its closing bracket.
    int depth = 0;
    for (size_t i = begin; i < lines.size(); ++i) {
      const std::string& l = i == begin ? rest : lines[i];
      for (char ch : l.substr(0, l.find('#'))) depth += ch == '[' ? 1 : ch == ']' ? -1 : 0;
      end = i + 1;
      if (depth <= 0) break;
    }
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

std::string surveyJson(const SurveyResult& res, const std::string& source,
                       const nav_world::Room& room,
                       const std::map<int, Eigen::Vector2d>& start_map) {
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
    std::snprintf(buf, sizeof buf, "%.8g", v);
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
      << ", \"y\": " << num(r.position.y()) << ", \"covariance\": [" << num(r.covariance(0, 0))
      << ", " << num(r.covariance(0, 1)) << ", " << num(r.covariance(1, 1)) << "]"
      << ", \"sigma_x_m\": " << num(e.sx) << ", \"sigma_y_m\": " << num(e.sy)
      << ", \"sigma_major_m\": " << num(e.major) << ", \"observations\": " << r.observations
      << ", \"outliers\": " << r.outliers << ", \"anchor\": " << (r.anchor ? "true" : "false")
      << ", \"new\": " << (r.found ? "true" : "false")
      << ", \"seen\": " << (r.seen ? "true" : "false") << ", \"moved_m\": " << num(r.moved_m)
      << ", \"rms_range_m\": " << num(r.rms_range_m)
      << ", \"rms_bearing_rad\": " << num(r.rms_bearing_rad) << "}"
      << (i + 1 < res.reflectors.size() ? "," : "") << "\n";
  }
  j << "  ],\n  \"notes\": [";
  for (size_t i = 0; i < res.notes.size(); ++i) j << (i ? ", " : "") << quote(res.notes[i]);
  j << "],\n";
  // What the PNG is drawn from.
  j << "  \"room\": [" << num(room.x_min_m) << ", " << num(room.y_min_m) << ", "
    << num(room.x_max_m) << ", " << num(room.y_max_m) << "],\n";
  j << "  \"start_map\": [";
  bool first = true;
  for (const auto& [id, p] : start_map) {
    j << (first ? "" : ", ") << "[" << id << ", " << num(p.x()) << ", " << num(p.y()) << "]";
    first = false;
  }
  j << "],\n  \"trajectory\": [";  // t, x, y, yaw
  for (size_t i = 0; i < res.trajectory.size(); ++i) {
    const auto& p = res.trajectory[i];
    j << (i ? ", " : "") << "[" << num(p.t_s) << ", " << num(p.pose.x()) << ", " << num(p.pose.y())
      << ", " << num(p.pose.z()) << "]";
  }
  j << "],\n  \"residuals\": [";  // t, id, range m, bearing rad, outlier
  for (size_t i = 0; i < res.residuals.size(); ++i) {
    const auto& r = res.residuals[i];
    j << (i ? ", " : "") << "[" << num(r.t_s) << ", " << r.id << ", " << num(r.range_m) << ", "
      << num(r.bearing_rad) << ", " << (r.outlier ? 1 : 0) << "]";
  }
  j << "]\n}\n";
  return j.str();
}

}  // namespace nav_kalman
