// Writes the LCM fuzzer's seed corpus: one valid packet of each type, encoded by the
// generated encoders (fingerprints and all), into the directory given.
#include <nav_drivers/lcm_packets.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

bool write(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  return std::fclose(f) == 0 && ok;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace nav_drivers;
  if (argc != 2) {
    std::fprintf(stderr, "usage: lcm_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  MotorCommand m{1765900000.25, 7, true, 0.5, -0.25};
  EncoderSample e{1765900000.5, 8, 1200, -340};
  SonarSweep s{1765900000.75, 9, {0.5, INFINITY, -INFINITY, 2.75, 0.0, 1.0, 3.0, 0.25}};
  McuStatus st{1765900001.0, 7, false, 0, 24.1, 100, 2};
  SimWheels w{1765900001.25, 0.3, -0.1};
  const bool ok =
      write(dir + "/motor_command", encode(toLcm(m))) &&
      write(dir + "/encoders", encode(toLcm(e))) && write(dir + "/sonar", encode(toLcm(s))) &&
      write(dir + "/status", encode(toLcm(st))) && write(dir + "/sim_wheels", encode(toLcm(w)));
  if (!ok) std::perror(dir.c_str());
  return ok ? 0 : 1;
}
