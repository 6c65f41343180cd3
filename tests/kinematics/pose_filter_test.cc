// The pose estimate (K8) on the kinematic simulator: exact without noise, a fraction of the
// sensor's noise with it, the raw measurement at g = 1, and what the env's controllers see.
#include "serl/kinematics/pose_filter.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "serl/dynamics/kinematic_simulator.h"
#include "serl/dynamics/pose_regulation_env.h"
#include "serl/dynamics/simulator_factory.h"
#include "serl/kinematics/angle.h"

namespace serl {
namespace {

// 20 s at 20 Hz of arcs and crabs: wheels that agree on a changing twist.
WheelCommands Drive(const SwerveKinematics& kinematics, const WheelStates& wheels, int step) {
  const double t = 0.05 * step;
  const Twist2 V{0.4 * std::cos(0.3 * t), 0.3 * std::sin(0.2 * t), 0.5 * std::sin(0.25 * t)};
  return kinematics.ToWheelCommandsFrom(V, wheels);
}

struct Errors {
  double estimate_m{0.0}, estimate_rad{0.0}, measured_m{0.0}, measured_rad{0.0};
};

// RMS errors against the true pose of the filter's estimate and of the raw measurement.
Errors RunFilter(double gain, const PlantOptions& plant) {
  const RobotParams robot;
  const SwerveKinematics kinematics(robot);
  KinematicSimulator sim(robot, plant);
  sim.Reset(Pose2{}, 11);
  PoseFilter filter(kinematics, gain);
  filter.Reset(sim.State().pose, sim.State().wheels);
  Errors e;
  const int steps = 400;
  for (int k = 0; k < steps; ++k) {
    sim.Command(Drive(kinematics, sim.State().wheels, k));
    sim.Advance(0.05);
    const Pose2& estimate = filter.Update(sim.State().pose, sim.State().wheels, 0.05);
    const Pose2 truth = sim.TruePose();
    e.estimate_m += std::pow(std::hypot(estimate.x_m - truth.x_m, estimate.y_m - truth.y_m), 2);
    e.estimate_rad += std::pow(WrapAngle(estimate.theta_rad - truth.theta_rad), 2);
    const Pose2& z = sim.State().pose;
    e.measured_m += std::pow(std::hypot(z.x_m - truth.x_m, z.y_m - truth.y_m), 2);
    e.measured_rad += std::pow(WrapAngle(z.theta_rad - truth.theta_rad), 2);
  }
  for (double* x : {&e.estimate_m, &e.estimate_rad, &e.measured_m, &e.measured_rad})
    *x = std::sqrt(*x / steps);
  return e;
}

TEST_CASE("Without sensor noise the pose estimate follows the robot", "[dynamics][pose_filter]") {
  const double gain = GENERATE(0.05, 0.2, 1.0);
  const Errors e = RunFilter(gain, PlantOptions{});
  INFO("gain " << gain << ": " << e.estimate_m << " m, " << e.estimate_rad << " rad");
  // What is left is odometry's own error while the wheels steer (they disagree on one twist
  // then), pulled back by the correction: at most a few millimetres.
  CHECK(e.estimate_m < 3e-3);
  CHECK(e.estimate_rad < 3e-3);
  if (gain == 1.0) CHECK(e.estimate_m == 0.0);
}

TEST_CASE("The pose estimate holds a fraction of the pose sensor's noise",
          "[dynamics][pose_filter]") {
  PlantOptions noisy;
  noisy.pose_noise_m = 0.005;
  noisy.pose_noise_rad = 0.01;
  noisy.spin_noise_radps = 0.05;  // the encoders are noisy too
  const double gain = 0.2;
  const Errors e = RunFilter(gain, noisy);
  INFO("estimate " << e.estimate_m << " m, " << e.estimate_rad << " rad; measured " << e.measured_m
                   << " m, " << e.measured_rad << " rad");
  // White noise through the first-order filter: √(g / (2 − g)) = 0.33 of the sensor's; the
  // encoders' noise adds a little. Stated factor: below half.
  CHECK(e.estimate_m < 0.5 * e.measured_m);
  CHECK(e.estimate_rad < 0.5 * e.measured_rad);
  // g = 1 is the measurement itself.
  const Errors raw = RunFilter(1.0, noisy);
  CHECK(raw.estimate_m == Approx(raw.measured_m).epsilon(1e-12));
}

TEST_CASE("The env's controllers see the filtered pose when asked to", "[dynamics][pose_filter]") {
  const RobotParams robot;
  PlantOptions noisy;
  noisy.pose_noise_m = 0.005;
  EnvConfig config;
  config.pose_estimate = GENERATE(PoseEstimate::kMeasured, PoseEstimate::kFiltered);
  PoseRegulationEnv env(MakeSimulator(SimKind::kKinematic, robot, noisy), robot, config);
  env.Reset(Pose2{1.0, 0.5, 0.3}, 4);
  Action a{};
  for (int k = 0; k < 10; ++k) env.Step(a);
  const bool same = env.sensed_state().pose.x_m == env.simulator().State().pose.x_m;
  CHECK(same == (config.pose_estimate == PoseEstimate::kMeasured));
  CHECK(env.Snapshot().state.pose.x_m == env.sensed_state().pose.x_m);
  std::string error;
  config.pose_filter_gain = 0.0;
  CHECK_FALSE(config.Validate(&error));
  CHECK(error.find("pose_filter_gain") == 0);
}

}  // namespace
}  // namespace serl
