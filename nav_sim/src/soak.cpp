#include "nav_sim/soak.h"

#include <dirent.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace nav_sim {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/// "__name:=planner" of a ROS node's command line, else the program's base name.
std::string processName(const std::string& cmdline) {
  std::vector<std::string> args;
  std::string arg;
  for (const char c : cmdline) {
    if (c == '\0') {
      args.push_back(arg);
      arg.clear();
    } else {
      arg += c;
    }
  }
  if (!arg.empty()) args.push_back(arg);
  for (const auto& a : args)
    if (a.rfind("__name:=", 0) == 0) return a.substr(8);
  // Python programs (roslaunch, rosmaster): the script, not the interpreter.
  for (const auto& a : args) {
    if (a.find("python") != std::string::npos || a.empty() || a[0] == '-') continue;
    return a.substr(a.find_last_of('/') + 1);
  }
  return args.empty() ? "?" : args.front().substr(args.front().find_last_of('/') + 1);
}

int countEntries(const std::string& dir) {
  DIR* d = opendir(dir.c_str());
  if (d == nullptr) return -1;
  int n = 0;
  while (const dirent* e = readdir(d))
    if (e->d_name[0] != '.') ++n;
  closedir(d);
  return n;
}

}  // namespace

std::vector<ProcessSample> sampleProcessTree(int root_pid, double wall_s) {
  // (1) Every process and its parent.
  std::map<int, int> parent;
  DIR* proc = opendir("/proc");
  if (proc == nullptr) return {};
  while (const dirent* e = readdir(proc)) {
    const std::string pid = e->d_name;
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    // stat: "pid (comm) state ppid ..." (comm may hold spaces: split after ')').
    const std::string stat = readFile("/proc/" + pid + "/stat");
    const size_t paren = stat.rfind(')');
    if (paren == std::string::npos) continue;
    std::istringstream fields(stat.substr(paren + 1));
    std::string state;
    int ppid = 0;
    if (fields >> state >> ppid && state != "Z") parent[std::stoi(pid)] = ppid;
  }
  closedir(proc);
  // (2) Those under root_pid, sampled.
  std::vector<ProcessSample> out;
  for (const auto& [pid, ppid] : parent) {
    int p = pid;
    for (int depth = 0; p != root_pid && p > 1 && depth < 64; ++depth) {
      const auto up = parent.find(p);
      p = up == parent.end() ? 0 : up->second;
    }
    if (p != root_pid) continue;
    const std::string base = "/proc/" + std::to_string(pid);
    ProcessSample s;
    s.wall_s = wall_s;
    s.pid = pid;
    s.name = processName(readFile(base + "/cmdline"));
    std::istringstream status(readFile(base + "/status"));
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("VmRSS:", 0) == 0) s.rss_mb = std::stod(line.substr(6)) / 1024.0;  // kB
      if (line.rfind("Threads:", 0) == 0) s.threads = std::stoi(line.substr(8));
    }
    s.fds = countEntries(base + "/fd");
    if (s.fds < 0 || s.threads == 0) continue;  // ended while being read
    out.push_back(s);
  }
  std::sort(out.begin(), out.end(),
            [](const ProcessSample& a, const ProcessSample& b) { return a.name < b.name; });
  return out;
}

std::vector<ProcessTrend> processTrends(const std::vector<ProcessSample>& samples,
                                        const SoakLimits& limits) {
  std::map<std::string, std::vector<const ProcessSample*>> by_name;
  for (const auto& s : samples) by_name[s.name].push_back(&s);
  std::vector<ProcessTrend> out;
  for (auto& [name, series] : by_name) {
    std::sort(series.begin(), series.end(),
              [](const ProcessSample* a, const ProcessSample* b) { return a->wall_s < b->wall_s; });
    std::vector<const ProcessSample*> after;
    for (const auto* s : series)
      if (s->wall_s >= limits.warmup_wall_s) after.push_back(s);
    if (after.empty()) after.push_back(series.back());
    ProcessTrend t;
    t.name = name;
    t.rss_mb_at_warmup = after.front()->rss_mb;
    t.rss_mb_end = after.back()->rss_mb;
    t.rss_growth = t.rss_mb_at_warmup > 0.0 ? t.rss_mb_end / t.rss_mb_at_warmup - 1.0 : 0.0;
    const size_t quarter = std::max<size_t>(1, after.size() / 4);
    for (size_t i = 0; i < quarter; ++i) {
      t.threads_first = std::max(t.threads_first, after[i]->threads);
      t.fds_first = std::max(t.fds_first, after[i]->fds);
      t.threads_last = std::max(t.threads_last, after[after.size() - 1 - i]->threads);
      t.fds_last = std::max(t.fds_last, after[after.size() - 1 - i]->fds);
    }
    out.push_back(t);
  }
  return out;
}

std::vector<std::string> soakFailures(const std::vector<ProcessTrend>& trends,
                                      const std::vector<std::pair<double, double>>& errors,
                                      const std::vector<double>& disturbances_s,
                                      const SoakLimits& limits) {
  std::vector<std::string> out;
  char line[256];
  for (const auto& t : trends) {
    if (t.rss_growth > limits.rss_growth_max) {
      std::snprintf(line, sizeof line,
                    "%s: resident memory grew %.1f %% after the warm-up (%.1f MB -> %.1f MB)",
                    t.name.c_str(), 100.0 * t.rss_growth, t.rss_mb_at_warmup, t.rss_mb_end);
      out.emplace_back(line);
    }
    if (t.threads_last > t.threads_first) {
      std::snprintf(line, sizeof line, "%s: threads grew from %d to %d", t.name.c_str(),
                    t.threads_first, t.threads_last);
      out.emplace_back(line);
    }
    if (t.fds_last > t.fds_first) {
      std::snprintf(line, sizeof line, "%s: open file descriptors grew from %d to %d",
                    t.name.c_str(), t.fds_first, t.fds_last);
      out.emplace_back(line);
    }
  }
  long over = 0;
  double first = 0.0, worst = 0.0;
  for (const auto& [t, e] : errors) {
    bool settling = false;
    for (const double d : disturbances_s)
      settling = settling || (t >= d && t < d + limits.settle_s);
    if (settling || !(e > limits.loc_error_max_m)) continue;
    if (over++ == 0) first = t;
    worst = std::max(worst, e);
  }
  if (over > 0) {
    std::snprintf(line, sizeof line,
                  "localization error over %.0f mm outside the %.0f s after a disturbance: %ld "
                  "sim seconds, the first at %.1f s, at most %.1f mm",
                  1000.0 * limits.loc_error_max_m, limits.settle_s, over, first, 1000.0 * worst);
    out.emplace_back(line);
  }
  return out;
}

bool writeSoakPlot(const std::vector<ProcessSample>& samples,
                   const std::vector<std::pair<double, double>>& errors,
                   const std::vector<double>& disturbances_s, const SoakLimits& limits,
                   const std::string& path) {
  const int w = 1000, panel = 330, left = 70, right = 170, top = 30, gap = 60, bottom = 20;
  cv::Mat image(2 * panel + gap + top + bottom, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto text = [&](const std::string& s, cv::Point p, const cv::Scalar& c) {
    cv::putText(image, s, p, cv::FONT_HERSHEY_SIMPLEX, 0.42, c, 1, cv::LINE_AA);
  };
  // (1) Resident memory per process against wall time.
  double t_max = 1.0, rss_max = 1.0;
  for (const auto& s : samples) {
    t_max = std::max(t_max, s.wall_s);
    rss_max = std::max(rss_max, s.rss_mb);
  }
  rss_max *= 1.1;
  const int y0 = top + panel;
  const auto px1 = [&](double t, double v) {
    return cv::Point(left + static_cast<int>((w - left - right) * t / t_max),
                     y0 - static_cast<int>((panel - 20) * v / rss_max));
  };
  cv::rectangle(image, px1(0, 0), px1(t_max, rss_max), cv::Scalar(0, 0, 0), 1);
  cv::line(image, px1(limits.warmup_wall_s, 0), px1(limits.warmup_wall_s, rss_max),
           cv::Scalar(200, 200, 200), 1);
  char label[128];
  std::snprintf(label, sizeof label,
                "resident memory per process, MB (top %.0f) vs wall time (%.0f s)", rss_max, t_max);
  text(label, cv::Point(left, top - 8), cv::Scalar(0, 0, 0));
  std::map<std::string, std::vector<cv::Point>> lines;
  for (const auto& s : samples) lines[s.name].push_back(px1(s.wall_s, s.rss_mb));
  int k = 0;
  for (const auto& [name, pts] : lines) {
    const cv::Scalar colour((53 * k) % 200, (97 * k + 60) % 200, (151 * k + 120) % 220);
    if (pts.size() > 1) cv::polylines(image, pts, false, colour, 1, cv::LINE_AA);
    text(name, cv::Point(w - right + 8, top + 14 + 14 * k), colour);
    ++k;
  }
  // (2) The localization error against sim time.
  double s_max = 1.0, e_max = 1.5 * limits.loc_error_max_m;
  for (const auto& [t, e] : errors) {
    s_max = std::max(s_max, t);
    e_max = std::max(e_max, std::min(e, 0.5));
  }
  e_max *= 1.1;
  const int y1 = top + 2 * panel + gap;
  const auto px2 = [&](double t, double e) {
    return cv::Point(left + static_cast<int>((w - left - right) * t / s_max),
                     y1 - static_cast<int>((panel - 20) * std::min(e, e_max) / e_max));
  };
  cv::rectangle(image, px2(0, 0), px2(s_max, e_max), cv::Scalar(0, 0, 0), 1);
  for (const double d : disturbances_s)
    if (d <= s_max) cv::line(image, px2(d, 0), px2(d, e_max), cv::Scalar(220, 220, 220), 1);
  cv::line(image, px2(0, limits.loc_error_max_m), px2(s_max, limits.loc_error_max_m),
           cv::Scalar(0, 160, 0), 1);
  std::vector<cv::Point> pts;
  pts.reserve(errors.size());
  for (const auto& [t, e] : errors) pts.push_back(px2(t, e));
  if (pts.size() > 1) cv::polylines(image, pts, false, cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
  std::snprintf(label, sizeof label,
                "localization error, m (top %.3f; green %.0f mm) vs sim time (%.0f s); grey: "
                "disturbances",
                e_max, 1000.0 * limits.loc_error_max_m, s_max);
  text(label, cv::Point(left, y1 - panel + 12), cv::Scalar(0, 0, 0));
  return cv::imwrite(path, image);
}

}  // namespace nav_sim
