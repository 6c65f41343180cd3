// serl::Controller as a robot's loop uses it: the lifecycle, every safe stop and its reason,
// and an Update that never allocates.
#include "serl/control/controller.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "serl/control/observation.h"
#include "serl/io/config_error.h"
#include "serl/io/controller_file.h"
#include "support/allocation_counter.h"

namespace serl {
namespace {

const std::string kData = SERL_TEST_DATA_DIR;
const std::string kRobot = kData + "/robots/default.yaml";

Measurement AtRest(double time_s) { return {time_s, Pose2{}, WheelStates{}}; }

bool Stopped(const WheelCommands& commands) {
  for (const WheelCommand& c : commands)
    if (c.spin_rate_radps != 0.0) return false;
  return true;
}

}  // namespace

TEST_CASE("Update allocates nothing, for every shipped policy and the analytic law") {
  for (const std::string name : {"ours", "ours_deploy", "residual_deploy"}) {
    INFO(name);
    Controller controller = LoadPolicyController(kData + "/policies/" + name + ".policy", kRobot);
    controller.Activate();
    controller.Reset({1.0, -0.5, 0.7});
    WheelCommands commands;
    REQUIRE(controller.Update(AtRest(0.0), &commands));  // the first may size workspaces
    const testing::AllocationCounter counter;
    for (int k = 1; k < 50; ++k) {
      Measurement m = AtRest(0.05 * k);
      m.wheels[0] = {0.1 * k, 2.0};
      controller.Update(m, &commands);
    }
    controller.Update(AtRest(0.0), &commands);  // a stop, too
    CHECK(counter.count() == 0);
  }
}

TEST_CASE("the controller stops the wheels, steering held, and says why") {
  Controller controller = LoadPolicyController(kData + "/policies/ours_deploy.policy", kRobot);
  WheelCommands commands;
  controller.Reset({1.0, 0.0, 0.0});
  CHECK_FALSE(controller.Update(AtRest(0.0), &commands));
  CHECK(controller.stop_reason() == StopReason::kInactive);
  controller.Activate();
  REQUIRE(controller.Update(AtRest(0.0), &commands));
  REQUIRE(controller.Update(AtRest(0.05), &commands));
  const std::array<double, kNumWheels> held = controller.held_steer_rad();
  const auto stopped_for = [&](StopReason reason) {
    CHECK(controller.stop_reason() == reason);
    CHECK(Stopped(commands));
    for (std::size_t i = 0; i < kNumWheels; ++i) CHECK(commands[i].steer_rad == held[i]);
  };

  SECTION("a measurement not newer than the last") {
    CHECK_FALSE(controller.Update(AtRest(0.05), &commands));
    stopped_for(StopReason::kNotNewer);
    CHECK_FALSE(controller.Update(AtRest(0.01), &commands));
  }
  SECTION("a non-finite reading") {
    Measurement m = AtRest(0.1);
    m.wheels[2].spin_rate_radps = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(controller.Update(m, &commands));
    stopped_for(StopReason::kNonFinite);
    m.pose.x_m = std::numeric_limits<double>::infinity();
    CHECK_FALSE(controller.Update(m, &commands));
  }
  SECTION("a measurement after more than the timeout, then it drives on") {
    CHECK_FALSE(controller.Update(AtRest(5.0), &commands));
    CHECK(controller.stop_reason() == StopReason::kStale);
    CHECK(Stopped(commands));
    CHECK(controller.Update(AtRest(5.05), &commands));
  }
  SECTION("after deactivate") {
    controller.Deactivate();
    CHECK_FALSE(controller.Update(AtRest(0.1), &commands));
    stopped_for(StopReason::kInactive);
  }
  SECTION("at the goal") {
    controller.Reset({0.0, 0.0, 0.0});
    CHECK_FALSE(controller.Update(AtRest(0.1), &commands));
    CHECK(controller.stop_reason() == StopReason::kGoalReached);
    CHECK(Stopped(commands));
  }
}

TEST_CASE(
    "with stop_checks_measurement a filtered estimate inside the stop set stops the robot only "
    "once the measured pose is inside the tolerance too") {
  // Wheels that spin while the pose sensor sees the robot stand still (it slips): odometry
  // carries the estimate to the goal, the sensor corrects 1% of the difference per step.
  ControllerConfig config;
  config.pose_estimate = PoseEstimate::kFiltered;
  config.pose_filter_gain = 0.01;
  config.stop_tolerance_scale = 0.6;
  config.stop_checks_measurement = GENERATE(false, true);
  ControlPolicy law;
  law.analytic = AnalyticGains{2.0, 2.0};
  Controller controller(RobotParams{}, config, law);
  std::string why;
  REQUIRE(controller.Configure(&why));
  controller.Activate();
  const Pose2 goal{0.1, 0.0, 0.0};
  controller.Reset(goal);
  WheelCommands commands;
  REQUIRE(controller.Update(AtRest(0.0), &commands));
  Measurement slipping = AtRest(0.0);
  for (WheelState& w : slipping.wheels) w.spin_rate_radps = 5.0;  // 0.5 m/s forward
  bool driving = true;
  for (int step = 1; step < 40 && LinearDistance(controller.estimate(), goal) >= 0.03; ++step) {
    REQUIRE(driving);
    slipping.time_s = 0.05 * step;
    driving = controller.Update(slipping, &commands);
  }
  INFO("stop_checks_measurement " << config.stop_checks_measurement);
  // The estimate reached the stop set, the measured pose 0.1 m short of the goal.
  REQUIRE(LinearDistance(controller.estimate(), goal) < 0.03);
  CHECK(driving == config.stop_checks_measurement);
  CHECK(controller.stop_reason() ==
        (config.stop_checks_measurement ? StopReason::kNone : StopReason::kGoalReached));
  // The sensor then sees the robot at the goal: a stop either way.
  Measurement arrived = AtRest(slipping.time_s + 0.05);
  arrived.pose = goal;
  CHECK_FALSE(controller.Update(arrived, &commands));
  CHECK(controller.stop_reason() == StopReason::kGoalReached);
}

TEST_CASE("an actor whose output is not finite is a policy fault, not a command") {
  Mlp<float> actor({14, 8, kActionSize}, OutputActivation::kLinear);
  actor.parameters().setConstant(std::numeric_limits<float>::infinity());  // a corrupt actor
  ControlPolicy policy;
  policy.actor = actor;
  Controller controller(RobotParams{}, ControllerConfig{}, policy);
  std::string why;
  REQUIRE(controller.Configure(&why));
  controller.Activate();
  controller.Reset({1.0, 0.0, 0.0});
  WheelCommands commands;
  Measurement m = AtRest(0.0);
  CHECK_FALSE(controller.Update(m, &commands));
  CHECK(controller.stop_reason() == StopReason::kPolicyFault);
  CHECK(Stopped(commands));
  for (const WheelCommand& c : commands) CHECK(std::isfinite(c.steer_rad));
}

TEST_CASE("Configure refuses a controller whose actor does not fit its config, or no policy") {
  ControlPolicy wrong;
  wrong.actor = Mlp<float>({9, 8, kActionSize}, OutputActivation::kTanh);
  Controller mismatched(RobotParams{}, ControllerConfig{}, wrong);
  std::string why;
  CHECK_FALSE(mismatched.Configure(&why));
  CHECK(why.find("takes 9 observations") != std::string::npos);
  Controller empty(RobotParams{}, ControllerConfig{}, ControlPolicy{});
  CHECK_FALSE(empty.Configure(&why));
  CHECK(why.find("no policy") != std::string::npos);
  ControlPolicy wild;
  wild.analytic = AnalyticGains{1e6, 1.0};
  Controller untuned(RobotParams{}, ControllerConfig{}, wild);
  CHECK_FALSE(untuned.Configure(&why));
  CHECK(why.find("analytic.position_gain_per_s") == 0);
  ControllerConfig bad;
  bad.control_dt_s = 5.0;
  Controller slow(RobotParams{}, bad, ControlPolicy{});
  CHECK_FALSE(slow.Configure(&why));
  CHECK(why.find("env.control_dt_s") == 0);
  CHECK_THROWS_AS(LoadPolicyController(kData + "/robots/default.yaml", kRobot), std::exception);
}

TEST_CASE("every stage's keys are env: keys, each named once") {
  KeyNames all;
  ControllerConfig config;
  VisitControllerConfig(all, &config);
  for (const StageDeclaration* stage : StageList()) {
    if (stage->visit_keys == nullptr) continue;
    KeyNames own;
    stage->visit_keys(own, &config);
    for (const std::string& key : own.keys)
      CHECK(std::count(all.keys.begin(), all.keys.end(), key) == 1);
  }
  CHECK(std::find(all.keys.begin(), all.keys.end(), "steer_deadband_rad") != all.keys.end());
}

}  // namespace serl
