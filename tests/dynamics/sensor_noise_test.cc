#include "serl/dynamics/sensor_noise.h"

#include <catch2/catch.hpp>
#include <cmath>

namespace serl {
namespace {

SimState Truth() {
  SimState s;
  s.pose = {1.0, -2.0, 3.1};
  for (std::size_t i = 0; i < kNumWheels; ++i) s.wheels[i] = {0.1 * i, 2.0 + i};
  return s;
}

TEST_CASE("Without noise options the sensors report the truth", "[dynamics][noise]") {
  SensorNoise noise{PlantOptions{}};
  noise.Reset(1);
  const SimState m = noise.Measure(Truth());
  CHECK(m.pose.x_m == 1.0);
  CHECK(m.pose.theta_rad == 3.1);
  CHECK(m.wheels[3].spin_rate_radps == 5.0);
}

TEST_CASE("Sensor noise has the stated standard deviations, zero mean and wrapped angles",
          "[dynamics][noise]") {
  PlantOptions options;
  options.pose_noise_m = 0.005;
  options.pose_noise_rad = 0.01;
  options.steer_noise_rad = 0.02;
  options.spin_noise_radps = 0.2;
  SensorNoise noise(options);
  noise.Reset(7);
  const SimState truth = Truth();
  constexpr int kDraws = 20000;
  double sum_x = 0, sum2_x = 0, sum2_th = 0, sum2_steer = 0, sum2_spin = 0;
  bool wrapped = true;
  for (int k = 0; k < kDraws; ++k) {
    const SimState m = noise.Measure(truth);
    const double dx = m.pose.x_m - truth.pose.x_m;
    sum_x += dx;
    sum2_x += dx * dx;
    // θ = 3.1 is 0.04 rad from π: the noisy heading wraps into (−π, π].
    const double dth = std::remainder(m.pose.theta_rad - truth.pose.theta_rad, 2 * M_PI);
    sum2_th += dth * dth;
    wrapped = wrapped && std::abs(m.pose.theta_rad) <= M_PI;
    const double ds = m.wheels[1].steer_rad - truth.wheels[1].steer_rad;
    sum2_steer += ds * ds;
    const double dw = m.wheels[2].spin_rate_radps - truth.wheels[2].spin_rate_radps;
    sum2_spin += dw * dw;
  }
  CHECK(wrapped);
  CHECK(std::abs(sum_x / kDraws) < 4 * 0.005 / std::sqrt(kDraws));
  CHECK(std::sqrt(sum2_x / kDraws) == Approx(0.005).epsilon(0.03));
  CHECK(std::sqrt(sum2_th / kDraws) == Approx(0.01).epsilon(0.03));
  CHECK(std::sqrt(sum2_steer / kDraws) == Approx(0.02).epsilon(0.03));
  CHECK(std::sqrt(sum2_spin / kDraws) == Approx(0.2).epsilon(0.03));
}

TEST_CASE("The noise of an episode depends only on its seed", "[dynamics][noise]") {
  PlantOptions options;
  options.pose_noise_m = 0.01;
  SensorNoise a(options), b(options);
  a.Reset(3);
  b.Reset(4);
  (void)b.Measure(Truth());
  b.Reset(3);  // a reset forgets what was drawn before
  for (int k = 0; k < 10; ++k) CHECK(a.Measure(Truth()).pose.y_m == b.Measure(Truth()).pose.y_m);
  b.Reset(5);
  CHECK(a.Measure(Truth()).pose.x_m != b.Measure(Truth()).pose.x_m);
}

}  // namespace
}  // namespace serl
