// Calibration logs: every accepted value is finite.
#include <cmath>

#include "fuzz_support.h"
#include "serl/io/motion_log_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace serl;
  return fuzz::Expect([&] {
    const MotionLog log = LoadMotionLog(fuzz::AsFile(fuzz::Bytes(data, size), "log.csv"));
    for (const MotionSample& s : log.samples) {
      if (!std::isfinite(s.t_s + s.pose.x_m + s.pose.y_m + s.pose.theta_rad)) std::abort();
    }
  });
}
