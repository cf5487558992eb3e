#include "nav_sim/soak.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace nav_sim {
namespace {

std::vector<ProcessSample> series(const std::string& name, double rss_start, double rss_end,
                                  int fds_start, int fds_end) {
  std::vector<ProcessSample> out;
  for (int i = 0; i <= 60; ++i) {  // one an minute for an hour
    ProcessSample s;
    s.wall_s = 60.0 * i;
    s.name = name;
    s.pid = 100;
    s.rss_mb = rss_start + (rss_end - rss_start) * i / 60.0;
    s.threads = 9;
    s.fds = i < 30 ? fds_start : fds_end;
    out.push_back(s);
  }
  return out;
}

TEST(Soak, SteadyProcessesPass) {
  auto samples = series("nav_manager", 50.0, 53.0, 40, 40);  // + 3 MB over the hour
  const auto trends = processTrends(samples, SoakLimits{});
  ASSERT_EQ(trends.size(), 1u);
  EXPECT_NEAR(trends[0].rss_mb_at_warmup, 50.0 + 3.0 * 5 / 60, 1e-9);
  EXPECT_LT(trends[0].rss_growth, 0.10);
  EXPECT_TRUE(soakFailures(trends, {{10.0, 0.001}}, {}, SoakLimits{}).empty());
}

TEST(Soak, GrowthOfMemoryAndFilesFails) {
  auto samples = series("planner", 20.0, 24.0, 12, 12);  // +18 % after the warm-up
  const auto fds = series("localizer", 20.0, 20.0, 12, 13);
  samples.insert(samples.end(), fds.begin(), fds.end());
  const auto failures = soakFailures(processTrends(samples, SoakLimits{}), {}, {}, SoakLimits{});
  ASSERT_EQ(failures.size(), 2u);
  EXPECT_NE(failures[0].find("localizer: open file descriptors grew from 12 to 13"),
            std::string::npos)
      << failures[0];
  EXPECT_NE(failures[1].find("planner: resident memory grew"), std::string::npos) << failures[1];
}

TEST(Soak, LocalizationErrorCountsOnlyOutsideTheSettlingAfterADisturbance) {
  const SoakLimits limits;
  // 5 cm one second after the disturbance at 100 s: allowed; 2.1 cm at 103 s: not.
  EXPECT_TRUE(soakFailures({}, {{101.0, 0.05}, {102.5, 0.01}}, {100.0}, limits).empty());
  const auto f = soakFailures({}, {{101.0, 0.05}, {103.0, 0.021}}, {100.0}, limits);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0].find("the first at 103.0 s, at most 21.0 mm"), std::string::npos) << f[0];
}

TEST(Soak, SamplesAProcessTreeFromProc) {
  const auto samples = sampleProcessTree(static_cast<int>(getppid()), 1.0);
  bool self = false;
  for (const auto& s : samples) {
    if (s.pid != static_cast<int>(getpid())) continue;
    self = true;
    EXPECT_GT(s.rss_mb, 1.0);
    EXPECT_GE(s.threads, 1);
    EXPECT_GE(s.fds, 3);  // stdin, stdout, stderr
    EXPECT_EQ(s.name, "nav_sim_soak_test");
  }
  EXPECT_TRUE(self);
  EXPECT_EQ(sampleProcessTree(static_cast<int>(getpid()), 0.0).size(), 1u);  // no children
  EXPECT_TRUE(sampleProcessTree(-12345, 0.0).empty());
}

TEST(Soak, PlotIsWritten) {
  const std::string path = std::string(NAV_SIM_ARTIFACT_DIR) + "/soak_plot.png";
  ASSERT_TRUE(writeSoakPlot(series("a", 10, 11, 3, 3), {{0.0, 0.001}, {100.0, 0.3}}, {99.0},
                            SoakLimits{}, path));
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  EXPECT_GT(static_cast<long>(f.tellg()), 5000);
}

}  // namespace
}  // namespace nav_sim
