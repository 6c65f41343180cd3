#include "serl/dynamics/pose_regulation_env.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "serl/base/uniform_random.h"
#include "serl/control/action_codec.h"
#include "serl/dynamics/env_checker.h"
#include "serl/dynamics/kinematic_simulator.h"
#include "serl/dynamics/ode_simulator.h"
#include "serl/dynamics/simulator_factory.h"
#include "serl/kinematics/ideal_reference.h"
#include "serl/kinematics/minimum_time_bound.h"
#include "support/allocation_counter.h"

namespace serl {
namespace {

// The env's decoding and encoding of actions, with its robot, speed gain and measured wheels.
WheelCommands Decode(const PoseRegulationEnv& env, const Action& a) {
  return DecodeAction(a, env.kinematics().robot(), env.config().action_speed_gain,
                      env.sensed_state().wheels);
}
Action Encode(const PoseRegulationEnv& env, const WheelCommands& c) {
  return EncodeAction(c, env.kinematics().robot(), env.config().action_speed_gain);
}

PoseRegulationEnv KinematicEnv(const EnvConfig& config = {}, const RobotParams& robot = {}) {
  return PoseRegulationEnv(std::make_unique<KinematicSimulator>(robot), robot, config);
}

// EnvConfig::Validate's error for `config`; empty when it is valid.
std::string ValidationError(const EnvConfig& config) {
  std::string error;
  return config.Validate(&error) ? std::string() : error;
}

// Per wheel (speed, steer): an action with each wheel's own direction.
Action PerWheel(const std::array<std::array<double, 2>, kNumWheels>& wheels) {
  Action a;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    a[3 * i] = wheels[i][0];
    a[3 * i + 1] = std::sin(wheels[i][1]);
    a[3 * i + 2] = std::cos(wheels[i][1]);
  }
  return a;
}

// Every wheel at steer β with normalized speed s.
Action Uniform(double speed, double beta) {
  return PerWheel({{{speed, beta}, {speed, beta}, {speed, beta}, {speed, beta}}});
}

TEST_CASE("Observation has 14 values, or 22 with the steering angles", "[dynamics][env]") {
  EnvConfig config;
  CHECK(KinematicEnv(config).Reset(Pose2{1, 1, 1}, 0).size() == 14);
  config.observation = ObservationLayout::kPaperSteer;
  PoseRegulationEnv env = KinematicEnv(config);
  const Eigen::VectorXd& o = env.Reset(Pose2{1, 1, 1}, 0);
  REQUIRE(o.size() == 22);
  for (std::size_t i = 0; i < kNumWheels; ++i) {  // wheels straight: sin 0, cos 1
    CHECK(o[14 + 2 * i] == 0.0);
    CHECK(o[15 + 2 * i] == 1.0);
  }
  CHECK(PoseRegulationEnv::ActionSize() == 12);
}

TEST_CASE("previous_action appends the last step's clipped action, zeros after a reset",
          "[dynamics][env]") {
  EnvConfig config;
  config.previous_action = true;
  PoseRegulationEnv env = KinematicEnv(config);
  const Eigen::VectorXd o0 = env.Reset(Pose2{1, 1, 1}, 0);
  REQUIRE(o0.size() == 14 + 12);
  CHECK(o0.tail(12).isZero());
  Action a{};
  for (int j = 0; j < kActionSize; ++j) a[j] = 0.1 * j - 0.5;
  a[11] = 3.0;  // clipped to 1
  const Eigen::VectorXd o1 = env.Step(a).truncated ? Eigen::VectorXd() : env.Observation();
  REQUIRE(o1.size() == 26);
  for (int j = 0; j < 11; ++j) CHECK(o1[14 + j] == Approx(0.1 * j - 0.5).margin(1e-12));
  CHECK(o1[25] == 1.0);
  // The other 14 values are those of the environment without it.
  EnvConfig plain;
  PoseRegulationEnv reference = KinematicEnv(plain);
  reference.Reset(Pose2{1, 1, 1}, 0);
  reference.Step(a);
  CHECK(o1.head(14) == reference.Observation());
  CHECK(env.Reset(Pose2{1, 1, 1}, 0).tail(12).isZero());
  CHECK(ObservationNames(ObservationLayout::kPaper, /*previous_action=*/true).size() == 26);
  CHECK(ObservationNames(ObservationLayout::kPaper, true)[14] == "prev_fl_speed");
}

TEST_CASE("The observation's and the action's names follow their layouts", "[dynamics][env]") {
  const std::vector<std::string> paper =
      ObservationNames(ObservationLayout::kPaper, /*previous_action=*/false);
  const std::vector<std::string> steer =
      ObservationNames(ObservationLayout::kPaperSteer, /*previous_action=*/false);
  CHECK(paper.size() == 14);
  REQUIRE(steer.size() == 22);
  CHECK(std::equal(paper.begin(), paper.end(), steer.begin()));
  CHECK(paper[0] == "e_lin");
  CHECK(paper[4] == "fl_dvx");
  CHECK(paper[13] == "omega");
  CHECK(steer[14] == "fl_sin_steer");  // index 14 + 2i is wheel i's sin β
  CHECK(steer[21] == "rr_cos_steer");
  const std::vector<std::string> action = ActionNames();
  REQUIRE(action.size() == static_cast<std::size_t>(kActionSize));
  CHECK(action[0] == "fl_speed");
  CHECK(action[4] == "fr_sin");  // index 3i + 1
  CHECK(action[11] == "rr_cos");
}

TEST_CASE("Actions decode to steer atan2(sin, cos) and speed times the limit", "[dynamics][env]") {
  RobotParams robot;
  robot.wheels[1].steer_offset_rad = 0.1;  // the file's calibration is applied
  robot.wheels[2].radius_m = 0.12;
  PoseRegulationEnv env = KinematicEnv({}, robot);
  env.Reset(Pose2{1, 0, 0}, 0);
  Action a = Uniform(0.5, 0.3);
  a[9] = 2.0;  // beyond the bound: clipped to 1
  a[10] = 0.0;
  a[11] = 0.0;  // no direction: keep the current steer
  const WheelCommands c = Decode(env, a);
  CHECK(c[0].steer_rad == Approx(0.3));
  CHECK(c[0].spin_rate_radps == Approx(5.0));
  CHECK(c[1].steer_rad == Approx(0.2));
  CHECK(c[2].spin_rate_radps == Approx(0.5 / 0.12));
  CHECK(c[3].steer_rad == env.simulator().State().wheels[3].steer_rad);
  CHECK(c[3].spin_rate_radps == Approx(10.0));

  // With an action speed gain g the limit comes at 1/g of the range, and not beyond it.
  EnvConfig gained;
  gained.action_speed_gain = 1.6;
  PoseRegulationEnv fast = KinematicEnv(gained, robot);
  fast.Reset(Pose2{1, 0, 0}, 0);
  const WheelCommands g = Decode(fast, a);
  CHECK(g[0].spin_rate_radps == Approx(1.6 * 5.0));
  CHECK(g[0].steer_rad == Approx(c[0].steer_rad));
  CHECK(g[3].spin_rate_radps == Approx(10.0));  // 1.6 · 2 clipped to the limit
  a[0] = 1.0 / 1.6;
  CHECK(Decode(fast, a)[0].spin_rate_radps == Approx(10.0));
  a[0] = -1.0;
  CHECK(Decode(fast, a)[0].spin_rate_radps == Approx(-10.0));
}

// Eq. (1) by hand: −d_lin − d_ang − Σ_i ‖u_i − V_ref_i‖² − |ω − ω^i|, weights w.
TEST_CASE("Reward equals eq. (1) computed by hand", "[dynamics][env]") {
  const Pose2 goal{2.0, 1.0, 0.5};
  const auto reference = GENERATE(WheelReference::kCom, WheelReference::kIk);
  EnvConfig config;
  config.wheel_reference = reference;
  config.reward = {0.5, 2.0, 3.0, 0.25};
  PoseRegulationEnv env = KinematicEnv(config);
  env.Reset(goal, 0);
  const Twist2 ideal = env.ideal_twist();
  const StepResult step = env.Step(Uniform(0.5, 0.0));

  // One 50 ms step straight at 0.5 m/s from the origin: every wheel moves at (0.5, 0), no yaw.
  const double d_lin = std::hypot(2.0 - 0.025, 1.0);
  const double d_ang = 0.5;
  const RobotParams robot;
  double wheel_error = 0.0;
  for (const WheelGeometry& w : robot.wheels) {
    Eigen::Vector2d ref(ideal.vx_mps, ideal.vy_mps);
    if (reference == WheelReference::kIk)
      ref += ideal.omega_radps * Eigen::Vector2d(-w.position_m.y(), w.position_m.x());
    wheel_error += (Eigen::Vector2d(0.5, 0.0) - ref).squaredNorm();
  }
  const double expected =
      -0.5 * d_lin - 2.0 * d_ang - 3.0 * wheel_error - 0.25 * std::abs(0.0 - ideal.omega_radps);
  CHECK(step.reward == Approx(expected).epsilon(1e-12));
  CHECK(step.distance_m == Approx(d_lin).epsilon(1e-12));
  CHECK_FALSE(step.terminated);
  CHECK_FALSE(step.truncated);
}

TEST_CASE("The steering term costs the commanded steering's change, the short way round",
          "[dynamics][env]") {
  EnvConfig config;
  config.reward = {0.0, 0.0, 0.0, 0.0, 0.7, 0.0};  // the steering term alone
  PoseRegulationEnv env = KinematicEnv(config);
  env.Reset(Pose2{2.0, 1.0, 0.5}, 0);  // wheels at 0
  CHECK(env.Step(Uniform(0.5, 0.3)).reward == Approx(-0.7 * 4 * 0.3).epsilon(1e-12));
  CHECK(env.Step(Uniform(0.5, -0.2)).reward == Approx(-0.7 * 4 * 0.5).epsilon(1e-12));
  CHECK(env.Step(Uniform(0.5, -0.2)).reward == Approx(0.0).margin(1e-12));  // held: free
  env.Step(Uniform(0.5, 3.0));
  // From 3.0 to -3.0 rad is 2π − 6 the short way.
  CHECK(env.Step(Uniform(0.5, -3.0)).reward == Approx(-0.7 * 4 * (2 * M_PI - 6.0)).epsilon(1e-12));
  // A reset starts from where the wheels point: holding them there costs nothing.
  env.Reset(Pose2{2.0, 1.0, 0.5}, 0);
  CHECK(env.Step(Uniform(0.0, 0.0)).reward == Approx(0.0).margin(1e-12));
  config.reward.steer_change = -1.0;
  CHECK_THAT(ValidationError(config), Catch::StartsWith("reward.steer_change"));
}

TEST_CASE("The step cost is paid on every step, the last included", "[dynamics][env]") {
  EnvConfig config;
  config.reward = {0.0, 0.0, 0.0, 0.0, 0.0, 0.4};  // the step cost alone
  PoseRegulationEnv env = KinematicEnv(config);
  env.Reset(Pose2{0.205, 0.0, 0.0}, 0);
  int steps = 0;
  StepResult last;
  do {
    last = env.Step(Uniform(0.2, 0.0));
    ++steps;
    CHECK(last.reward == Approx(-0.4).epsilon(1e-12));
  } while (!last.terminated && !last.truncated);
  CHECK(last.terminated);
  CHECK(steps == 16);
  config.reward.step_cost = -0.1;
  CHECK_THAT(ValidationError(config), Catch::StartsWith("reward.step_cost"));
}

TEST_CASE("The time lost is the step's fraction the farthest wheel did not gain on eq. K10",
          "[dynamics][env]") {
  EnvConfig config;
  config.reward = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5};  // the time lost alone
  const RobotParams robot;
  PoseRegulationEnv env = KinematicEnv(config);
  env.Reset(Pose2{2.0, 0.0, 0.0}, 0);  // straight ahead, the wheels already pointing there
  CHECK(env.Step(Uniform(1.0, 0.0)).reward == Approx(0.0).margin(1e-9));  // at the bound
  CHECK(env.Step(Uniform(0.4, 0.0)).reward == Approx(-0.5 * 0.6).epsilon(1e-9));
  CHECK(env.Step(Uniform(0.0, 0.0)).reward == Approx(-0.5).epsilon(1e-9));  // standing
  // Away from the goal the bound grows: more than the whole step is lost.
  CHECK(env.Step(Uniform(-1.0, 0.0)).reward == Approx(-0.5 * 2.0).epsilon(1e-9));
  // Over steps the terms sum to (T − B(s_0) + B(s_T))/Δt: the time, less what the bound fell.
  const Pose2 goal{0.3, 0.4, 0.5};
  auto bound_s = [&](const Pose2& X_WR) {
    return MinimumTimeBoundS(robot, X_WR, goal, {0.05, 0.05});
  };
  env.Reset(goal, 0);
  double sum = 0.0;
  int steps = 0;
  StepResult last;
  do {
    last = env.Step(Uniform(0.3, 0.9));
    sum += last.reward;
    ++steps;
  } while (!last.terminated && !last.truncated && steps < 30);
  const double bound_fell_s = bound_s(Pose2{}) - bound_s(env.sensed_state().pose);
  CHECK(bound_fell_s > 0.0);
  CHECK(sum == Approx(-0.5 * (steps - bound_fell_s / config.control_dt_s)).epsilon(1e-9));
  config.reward.time_lost = -0.1;
  CHECK_THAT(ValidationError(config), Catch::StartsWith("reward.time_lost"));
}

TEST_CASE("Observation at reset holds the normalized errors and the ideal twist",
          "[dynamics][env]") {
  PoseRegulationEnv env = KinematicEnv();
  const Pose2 goal{0.0, -2.0, -1.0};
  const Eigen::VectorXd o = env.Reset(goal, 0);
  const Twist2 ideal = IdealTwist(Pose2{}, goal, env.kinematics(), IdealReferenceConfig{});
  const double w_max = MaxYawRate(RobotParams{});
  CHECK(o[0] == Approx(1.0));
  CHECK(o[1] == Approx(-1.0));
  CHECK(o[2] == Approx(ideal.vx_mps));
  CHECK(o[3] == Approx(ideal.vy_mps));
  for (std::size_t i = 0; i < kNumWheels; ++i) {  // wheels at rest: error = −V^CoM
    CHECK(o[4 + 2 * i] == Approx(-ideal.vx_mps));
    CHECK(o[5 + 2 * i] == Approx(-ideal.vy_mps));
  }
  CHECK(o[12] == Approx(ideal.omega_radps / w_max));
  CHECK(o[13] == 0.0);
}

TEST_CASE("Reaching the goal set terminates the episode", "[dynamics][env]") {
  PoseRegulationEnv env = KinematicEnv();
  env.Reset(Pose2{0.205, 0.0, 0.0}, 0);
  StepResult last;
  int steps = 0;
  do {
    last = env.Step(Uniform(0.2, 0.0));  // 0.2 m/s straight at the goal
    ++steps;
  } while (!last.terminated && !last.truncated);
  CHECK(last.terminated);
  CHECK_FALSE(last.truncated);
  CHECK(last.distance_m < 0.05);
  CHECK(steps == 16);  // inside 0.05 m of 0.205 m once past 0.155 m, at 0.01 m per step
}

TEST_CASE("stop_tolerance_scale ends the episode that far inside the tolerance",
          "[dynamics][env]") {
  for (const double scale : {1.0, 0.6, 0.2}) {
    INFO(scale);
    EnvConfig config;
    config.stop_tolerance_scale = scale;
    PoseRegulationEnv env = KinematicEnv(config);
    env.Reset(Pose2{0.205, 0.0, 0.0}, 0);
    int steps = 0;
    StepResult last;
    do {
      last = env.Step(Uniform(0.2, 0.0));  // 0.01 m per step straight at the goal
      ++steps;
    } while (!last.terminated && !last.truncated);
    CHECK(last.terminated);
    CHECK(last.distance_m < scale * 0.05);
    CHECK(last.distance_m >= scale * 0.05 - 0.0101);  // the first step inside, not later
  }
  EnvConfig config;
  for (const double bad : {0.0, -0.5, 1.5, 1e-300, 0.09}) {  // below 0.1: no sensor resolves it
    config.stop_tolerance_scale = bad;
    CHECK_THAT(ValidationError(config), Catch::StartsWith("stop_tolerance_scale"));
  }
}

TEST_CASE("Episodes are truncated at the step limit", "[dynamics][env]") {
  EnvConfig config;
  config.max_steps = 7;
  PoseRegulationEnv env = KinematicEnv(config);
  env.Reset(Pose2{3, 0, 0}, 0);
  for (int k = 1; k < 7; ++k) REQUIRE_FALSE(env.Step(Uniform(0.0, 0.0)).truncated);
  const StepResult& last = env.Step(Uniform(0.0, 0.0));
  CHECK(last.truncated);
  CHECK_FALSE(last.terminated);
  CHECK(last.truncation == Truncation::kTimeLimit);
}

TEST_CASE("An unhealthy simulator truncates with its reason and does not throw",
          "[dynamics][env][ode]") {
  OdeConfig strict;
  strict.max_speed_mps = 0.3;
  PoseRegulationEnv env(std::make_unique<OdeSimulator>(RobotParams{}, PlantOptions{}, strict),
                        RobotParams{}, EnvConfig{});
  env.Reset(Pose2{3, 0, 0}, 0);
  StepResult last;
  for (int k = 0; k < 40 && !last.truncated; ++k)
    REQUIRE_NOTHROW(last = env.Step(Uniform(1.0, 0.0)));
  CHECK(last.truncated);
  CHECK_FALSE(last.terminated);
  CHECK(last.truncation == Truncation::kUnhealthy);
  CHECK(last.truncation_reason.find("exploded") != std::string::npos);
  CHECK(std::isfinite(last.reward));
  CHECK(env.Observation().allFinite());
}

TEST_CASE("The same seed gives the same trajectory twice, another seed another one",
          "[dynamics][env][ode]") {
  PlantOptions noisy;
  noisy.pose_noise_m = 0.005;
  noisy.spin_noise_radps = 0.05;
  PoseRegulationEnv env(std::make_unique<OdeSimulator>(RobotParams{}, noisy), RobotParams{},
                        EnvConfig{});
  auto rollout = [&env](std::uint64_t seed) {
    std::vector<double> trace;
    env.Reset(Pose2{1.0, 1.0, 1.0}, seed);
    for (int k = 0; k < 60; ++k) {
      const StepResult& s = env.Step(Uniform(0.6, 0.01 * k));
      trace.push_back(s.reward);
      for (double x : env.Observation()) trace.push_back(x);
    }
    return trace;
  };
  const auto a = rollout(5);
  const auto b = rollout(5);
  const auto c = rollout(6);
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE("The environment checker passes on both simulators", "[dynamics][env][ode]") {
  for (const bool ode : {false, true}) {
    const RobotParams robot;
    std::unique_ptr<Simulator> sim =
        MakeSimulator(ode ? SimKind::kOde : SimKind::kKinematic, robot);
    PoseRegulationEnv env(std::move(sim), robot, EnvConfig{});
    for (const EnvCheck& check : CheckEnvironment(env, EnvCheckerOptions{})) {
      INFO((ode ? "ode: " : "kinematic: ") << check.name << ": " << check.detail);
      CHECK(check.passed);
    }
  }
}

TEST_CASE("EnvConfig validation names the bad key", "[dynamics][env]") {
  EnvConfig config;
  CHECK(ValidationError(config).empty());
  config.reward.yaw_rate = -1.0;
  CHECK_THAT(ValidationError(config), Catch::StartsWith("reward.yaw_rate"));
  config = EnvConfig{};
  config.ideal.slow_down_distance_m = 0.0;
  CHECK_THAT(ValidationError(config), Catch::StartsWith("ideal.slow_down_distance_m"));
  for (const double bad : {0.5, 2.5, std::nan("")}) {
    config = EnvConfig{};
    config.action_speed_gain = bad;
    CHECK_THAT(ValidationError(config), Catch::StartsWith("action_speed_gain"));
  }
}

}  // namespace
namespace {

TEST_CASE("An environment step allocates nothing on either simulator", "[dynamics][env][ode]") {
  EnvConfig config;
  config.pose_estimate = GENERATE(PoseEstimate::kMeasured, PoseEstimate::kFiltered);
  config.wheel_commands = GENERATE(WheelCommandMode::kIndependent, WheelCommandMode::kRigid,
                                   WheelCommandMode::kRigidPaced);
  for (const bool ode : {false, true}) {
    const RobotParams robot;
    std::unique_ptr<Simulator> sim =
        MakeSimulator(ode ? SimKind::kOde : SimKind::kKinematic, robot);
    PoseRegulationEnv env(std::move(sim), robot, config);
    env.Reset(Pose2{2.0, -1.0, 1.0}, 3);
    Action a;
    for (int k = 0; k < 12; ++k) a[k] = std::sin(1.3 * k);
    for (int k = 0; k < 20; ++k) env.Step(a);  // warm up the physics engine's arenas
    std::int64_t allocations = 0;
    {
      testing::AllocationCounter counter;
      for (int k = 0; k < 100; ++k) {
        a[k % 12] = -a[k % 12];
        env.Step(a);
      }
      allocations = counter.count();
    }
    INFO((ode ? "ode" : "kinematic"));
    CHECK(allocations == 0);
  }
}

}  // namespace

TEST_CASE("EncodeAction is DecodeAction's inverse, flips and steering offsets included",
          "[dynamics][env]") {
  RobotParams robot;
  robot.wheels[1].steer_offset_rad = 0.1;
  robot.wheels[2].radius_m = 0.09;
  EnvConfig config;
  config.action_speed_gain = GENERATE(1.0, 1.25);
  PoseRegulationEnv env(std::make_unique<KinematicSimulator>(robot), robot, config);
  env.Reset({1.0, 0.0, 0.0}, 0);
  const WheelCommands commands{{{0.3, 4.0}, {-2.0, -6.0}, {3.0, 9.0}, {0.0, 0.0}}};
  const WheelCommands decoded = Decode(env, Encode(env, commands));
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CHECK(decoded[i].steer_rad == Approx(commands[i].steer_rad).margin(1e-12));
    CHECK(decoded[i].spin_rate_radps == Approx(commands[i].spin_rate_radps).margin(1e-12));
  }
}

namespace {

// Goal relabeling's contract: Relabel(before, after, goal) is what the env returns when the
// same step is taken toward `goal` (the goal does not change the robot's motion, so a second
// env driven by the same actions from the same seed is in the same states).
TEST_CASE("A relabeled step equals the step taken toward that goal", "[dynamics][env][ode]") {
  const bool ode = GENERATE(false, true);
  EnvConfig config;
  config.observation = ObservationLayout::kPaperSteer;
  config.previous_action = GENERATE(false, true);
  config.steer_filter_gain = GENERATE(1.0, 0.3);  // the filter's state is in the snapshot
  config.reward.steer_change = 0.3;  // the relabeled reward carries the steering term too
  config.reward.time_lost = 0.2;     // and the time lost toward its own goal
  // The stop by the estimate, and by the estimate and the measured pose: the snapshot has both.
  const int stop = GENERATE(0, 1, 2);
  config.pose_estimate = stop == 0 ? PoseEstimate::kMeasured : PoseEstimate::kFiltered;
  config.stop_checks_measurement = stop == 2;
  PlantOptions noisy;
  noisy.pose_noise_m = 0.003;
  noisy.spin_noise_radps = 0.02;
  const RobotParams robot;
  auto make = [&] {
    return PoseRegulationEnv(MakeSimulator(ode ? SimKind::kOde : SimKind::kKinematic, robot, noisy),
                             robot, config);
  };
  PoseRegulationEnv recorded = make(), replayed = make();
  std::mt19937_64 rng(ode ? 41 : 42);
  std::vector<Action> actions(30);
  for (Action& a : actions)
    for (double& x : a) x = 2.0 * Uniform01(rng) - 1.0;
  recorded.Reset(Pose2{3.0, -2.0, 2.5}, 7);
  std::vector<EnvSnapshot> snapshots{recorded.Snapshot()};
  for (const Action& a : actions) {
    recorded.Step(a);
    snapshots.push_back(recorded.Snapshot());
  }
  // Random goals, and poses the robot reached (those terminate where they were reached).
  std::vector<Pose2> goals;
  for (int g = 0; g < 4; ++g)
    goals.push_back({4 * Uniform01(rng) - 2, 4 * Uniform01(rng) - 2, 6 * Uniform01(rng) - 3});
  goals.push_back(snapshots[12].state.pose);
  goals.push_back(snapshots[30].state.pose);
  Eigen::VectorXd obs(recorded.ObservationSize()), next(recorded.ObservationSize());
  for (const Pose2& goal : goals) {
    const Eigen::VectorXd first = replayed.Reset(goal, 7);
    bool ended = false;
    for (std::size_t t = 0; t < actions.size() && !ended; ++t) {
      const Eigen::VectorXd before = replayed.Observation();
      const StepResult& step = replayed.Step(actions[t]);
      const RelabeledStep r = recorded.Relabel(snapshots[t], snapshots[t + 1], goal, &obs, &next);
      INFO((ode ? "ode" : "kinematic") << ", goal (" << goal.x_m << ", " << goal.y_m << ", "
                                       << goal.theta_rad << "), step " << t);
      REQUIRE((obs.array() == before.array()).all());
      REQUIRE((next.array() == replayed.Observation().array()).all());
      CHECK(r.reward == step.reward);
      CHECK(r.terminated == step.terminated);
      ended = step.terminated;
    }
    CHECK(ended ==
          (goal.x_m == snapshots[12].state.pose.x_m || goal.x_m == snapshots[30].state.pose.x_m));
  }
  // A step whose estimate reached the goal while the sensor read the robot 0.2 m short ends
  // only on the estimate's word.
  EnvSnapshot short_of_it = snapshots[12];
  short_of_it.measured_pose.x_m -= 0.2;
  CHECK(recorded.Relabel(snapshots[11], short_of_it, snapshots[12].state.pose, &obs, &next)
            .terminated == !config.stop_checks_measurement);
}

}  // namespace
namespace {

// Fault injection: a simulator whose readings turn NaN mid-episode while it still calls itself
// healthy (a broken driver, a bad sensor message).
class NanAfter final : public Simulator {
 public:
  NanAfter(const RobotParams& robot, int healthy_steps)
      : inner_(robot), healthy_steps_(healthy_steps) {}
  void Reset(const Pose2& start, std::uint64_t seed) override {
    inner_.Reset(start, seed);
    steps_ = 0;
    state_ = inner_.State();
  }
  void SetPlant(const PlantOptions& options) override { inner_.SetPlant(options); }
  void Command(const WheelCommands& commands) override { inner_.Command(commands); }
  void Advance(double dt_s) override {
    inner_.Advance(dt_s);
    state_ = inner_.State();
    if (++steps_ > healthy_steps_) state_.pose.x_m = std::numeric_limits<double>::quiet_NaN();
  }
  const SimState& State() const override { return state_; }
  Pose2 TruePose() const override { return inner_.TruePose(); }
  bool Healthy() const override { return true; }
  std::string UnhealthyReason() const override { return ""; }

 private:
  KinematicSimulator inner_;
  int healthy_steps_;
  int steps_{0};
  SimState state_;
};

TEST_CASE("A simulator whose readings turn NaN mid-episode ends it unhealthy, no NaN passed on",
          "[dynamics][env]") {
  const RobotParams robot;
  EnvConfig config;
  config.pose_estimate = GENERATE(PoseEstimate::kMeasured, PoseEstimate::kFiltered);
  PoseRegulationEnv env(std::make_unique<NanAfter>(robot, 7), robot, config);
  env.Reset(Pose2{1.0, 0.5, 0.2}, 3);
  const Action a = Uniform(0.5, 0.3);
  StepResult last;
  int steps = 0;
  do {
    last = env.Step(a);
    ++steps;
    REQUIRE(std::isfinite(last.reward));
    REQUIRE(env.Observation().allFinite());
  } while (!last.truncated && !last.terminated);
  CHECK(steps == 8);
  CHECK(last.truncation == Truncation::kUnhealthy);
  CHECK_THAT(last.truncation_reason, Catch::Contains("non-finite"));
  CHECK(last.reward == 0.0);
}

}  // namespace
namespace {

// The commanded steer of wheel 0 (as the simulator is told) after each of `steps` steps of a
// policy that swings every wheel's steering between +swing and −swing at a fixed speed.
std::vector<double> SwingingSteer(PoseRegulationEnv& env, double swing, int steps) {
  env.Reset(Pose2{3.0, 0.0, 0.0}, 0);
  std::vector<double> steer;
  for (int k = 0; k < steps; ++k) {
    env.Step(Uniform(0.5, k % 2 == 0 ? swing : -swing));
    steer.push_back(env.applied_commands()[0].steer_rad);
  }
  return steer;
}

TEST_CASE("The steering filter shrinks a swing to alpha / (2 - alpha) and passes speeds",
          "[dynamics][env]") {
  EnvConfig config;
  config.previous_action = true;
  PoseRegulationEnv plain = KinematicEnv(config);
  const std::vector<double> unfiltered = SwingingSteer(plain, 0.2, 40);
  CHECK(unfiltered[38] == Approx(0.2));
  CHECK(unfiltered[39] == Approx(-0.2));
  config.steer_filter_gain = 0.25;
  PoseRegulationEnv env = KinematicEnv(config);
  const std::vector<double> filtered = SwingingSteer(env, 0.2, 40);
  CHECK(filtered[0] == Approx(0.2));  // from f = 0 the first step points as the policy says
  // The (sin, cos) average of ±0.2 rad: the swing's angle shrinks by α/(2 − α) to first order.
  const double expected = 0.25 / (2.0 - 0.25) * 0.2;
  CHECK(filtered[38] == Approx(expected).epsilon(0.02));
  CHECK(filtered[39] == Approx(-expected).epsilon(0.02));
  // The speeds pass as commanded; the observation's previous action is the filter's state.
  CHECK(env.applied_commands()[0].spin_rate_radps ==
        Approx(plain.applied_commands()[0].spin_rate_radps));
  const Eigen::VectorXd prev = env.Observation().tail(12);
  CHECK(prev[0] == 0.5);
  CHECK(std::atan2(prev[1], prev[2]) == Approx(filtered[39]));
  // A steady command is followed: after a step change the filter converges to it.
  env.Reset(Pose2{3.0, 0.0, 0.0}, 0);
  for (int k = 0; k < 5; ++k) env.Step(Uniform(0.5, 0.0));
  for (int k = 0; k < 60; ++k) env.Step(Uniform(0.5, 1.0));
  CHECK(env.applied_commands()[0].steer_rad == Approx(1.0).margin(1e-6));
  // Off (1) is exactly the unfiltered environment.
  config.steer_filter_gain = 1.0;
  PoseRegulationEnv off = KinematicEnv(config);
  CHECK(SwingingSteer(off, 0.2, 40) == unfiltered);
  config.steer_filter_gain = 0.0;
  CHECK_THAT(ValidationError(config), Catch::StartsWith("steer_filter_gain"));
  config.steer_filter_gain = 1.5;
  CHECK_FALSE(ValidationError(config).empty());
}

TEST_CASE(
    "The steering average cancels a swing that reverses every step and lags a turn by "
    "(N - 1) / 2 steps",
    "[dynamics][env]") {
  const int steps = GENERATE(2, 3, 4);
  CAPTURE(steps);
  EnvConfig config;
  config.previous_action = true;
  PoseRegulationEnv plain = KinematicEnv(config);
  const std::vector<double> unfiltered = SwingingSteer(plain, 0.2, 12);
  config.steer_average_steps = steps;
  PoseRegulationEnv env = KinematicEnv(config);
  const std::vector<double> averaged = SwingingSteer(env, 0.2, 12);
  CHECK(averaged[0] == Approx(0.2));  // one action after a reset: the policy's own
  // Binomial weights sum the alternating signs to zero at every length, renormalized ones too.
  for (std::size_t k = 1; k < averaged.size(); ++k) CHECK(averaged[k] == Approx(0.0).margin(1e-12));
  CHECK(env.applied_commands()[0].spin_rate_radps ==
        Approx(plain.applied_commands()[0].spin_rate_radps));
  const Eigen::VectorXd prev = env.Observation().tail(12);
  CHECK(prev[0] == 0.5);
  CHECK(prev[1] == Approx(0.0).margin(1e-12));  // the observed previous action is the average
  // A steady turn of 0.05 rad a step: symmetric weights point half way along their window.
  env.Reset(Pose2{3.0, 0.0, 0.0}, 0);
  for (int k = 0; k < 10; ++k) {
    env.Step(Uniform(0.5, 0.05 * k));
    const double lag = 0.5 * std::min(k, steps - 1);
    CHECK(env.applied_commands()[0].steer_rad == Approx(0.05 * (k - lag)).margin(1e-12));
  }
  // A reset forgets the last episode's actions.
  env.Reset(Pose2{3.0, 0.0, 0.0}, 0);
  env.Step(Uniform(0.5, -0.3));
  CHECK(env.applied_commands()[0].steer_rad == Approx(-0.3));
  // Off (1) is exactly the unaveraged environment.
  config.steer_average_steps = 1;
  PoseRegulationEnv off = KinematicEnv(config);
  CHECK(SwingingSteer(off, 0.2, 12) == unfiltered);
  for (const int bad : {0, kMaxSteerAverageSteps + 1}) {
    config.steer_average_steps = bad;
    CHECK_THAT(ValidationError(config), Catch::StartsWith("steer_average_steps"));
  }
}

TEST_CASE("The steering deadband holds a wheel until its command moves more than the band",
          "[dynamics][env]") {
  EnvConfig config;
  config.steer_deadband_rad = 0.05;
  PoseRegulationEnv env = KinematicEnv(config);
  env.Reset(Pose2{3.0, 0.0, 0.0}, 0);
  const auto applied_steer = [&env](double command) {
    env.Step(Uniform(0.5, command));
    return env.applied_commands()[0].steer_rad;
  };
  CHECK(applied_steer(0.03) == 0.0);  // within the band of where the wheels point at a reset
  CHECK(applied_steer(0.08) == Approx(0.08));
  CHECK(applied_steer(0.04) == Approx(0.08));  // 0.04 away from the held 0.08: held
  CHECK(applied_steer(0.12) == Approx(0.08));
  CHECK(applied_steer(0.135) == Approx(0.135));
  const RobotParams robot;  // the environment's
  CHECK(env.applied_commands()[0].spin_rate_radps ==
        Approx(0.5 * robot.limits.wheel_speed_mps / robot.wheels[0].radius_m));
  // The band is measured the short way round: −3.12 rad is 0.043 rad from 3.12 rad.
  CHECK(applied_steer(3.12) == Approx(3.12));
  CHECK(applied_steer(-3.12) == Approx(3.12));
  // A wander inside the band never reaches the wheel; a swing wider than it passes whole.
  PoseRegulationEnv plain = KinematicEnv();
  CHECK(SwingingSteer(plain, 0.2, 6) == SwingingSteer(env, 0.2, 6));
  for (const double steer : SwingingSteer(env, 0.02, 6)) CHECK(steer == 0.0);
  // Off (0) is exactly the environment without it.
  config.steer_deadband_rad = 0.0;
  PoseRegulationEnv off = KinematicEnv(config);
  CHECK(SwingingSteer(off, 0.02, 6) == SwingingSteer(plain, 0.02, 6));
  for (const double bad : {-0.01, kMaxSteerDeadband_rad + 0.01}) {
    config.steer_deadband_rad = bad;
    CHECK_THAT(ValidationError(config), Catch::StartsWith("steer_deadband_rad"));
  }
}

TEST_CASE("The cross-speed deadband holds a slow wheel through wider swings than a fast one",
          "[dynamics][env]") {
  EnvConfig config;
  config.steer_deadband_cross_speed = 0.1;  // 0.1 m/s across the held direction (v_max 1 m/s)
  PoseRegulationEnv env = KinematicEnv(config);
  env.Reset(Pose2{3.0, 0.0, 0.0}, 0);
  const auto applied_steer = [&env](double speed, double command) {
    env.Step(Uniform(speed, command));
    return env.applied_commands()[0].steer_rad;
  };
  CHECK(applied_steer(0.5, 0.15) == 0.0);           // 0.5 sin 0.15 = 0.075 m/s across: held
  CHECK(applied_steer(0.5, 0.25) == Approx(0.25));  // 0.5 sin 0.25 = 0.124 m/s: moves
  CHECK(applied_steer(1.0, 0.33) == Approx(0.25));  // 1.0 sin 0.08 = 0.080 m/s: held
  CHECK(applied_steer(1.0, 0.40) == Approx(0.40));  // 1.0 sin 0.15 = 0.149 m/s: moves
  // A wheel told to move at the band's speed or slower never steers, however far it swings.
  CHECK(applied_steer(0.1, 1.9) == Approx(0.40));
  CHECK(applied_steer(-0.08, 0.4 - 2.5) == Approx(0.40));
  const RobotParams robot;  // the environment's
  CHECK(env.applied_commands()[0].spin_rate_radps ==
        Approx(-0.08 * robot.limits.wheel_speed_mps / robot.wheels[0].radius_m));
  // Beyond 90° the whole velocity is across: a wheel faster than the band turns.
  CHECK(applied_steer(0.2, 0.4 + 2.0) == Approx(0.4 + 2.0));
  // With an angle band as well the wider band holds: 0.15 rad at full speed is within 0.2 rad.
  config.steer_deadband_rad = 0.2;
  PoseRegulationEnv both = KinematicEnv(config);
  both.Reset(Pose2{3.0, 0.0, 0.0}, 0);
  both.Step(Uniform(1.0, 0.15));
  CHECK(both.applied_commands()[0].steer_rad == 0.0);
  // A fast swing wider than either band passes whole, as without a band.
  PoseRegulationEnv plain = KinematicEnv();
  config.steer_deadband_rad = 0.0;
  PoseRegulationEnv fast = KinematicEnv(config);
  CHECK(SwingingSteer(plain, 0.3, 6) == SwingingSteer(fast, 0.3, 6));
  for (const double bad : {-0.01, kMaxSteerDeadbandCrossSpeed + 0.01}) {
    config.steer_deadband_cross_speed = bad;
    CHECK_THAT(ValidationError(config), Catch::StartsWith("steer_deadband_cross_speed"));
  }
}

TEST_CASE("Rigid wheel commands drive one twist: a rigid command passes, a tug of war rests",
          "[dynamics][env]") {
  EnvConfig config;
  config.wheel_commands = GENERATE(WheelCommandMode::kRigid, WheelCommandMode::kRigidPaced);
  PoseRegulationEnv env = KinematicEnv(config);
  const SwerveKinematics kinematics{RobotParams{}};
  env.Reset(Pose2{3.0, 1.0, 0.5}, 0);
  // The commands of one twist, once the wheels point along them, pass unchanged.
  const Twist2 V{0.4, -0.2, 0.6};
  for (int k = 0; k < 10; ++k)
    env.Step(Encode(env, kinematics.ToWheelCommandsFrom(V, env.sensed_state().wheels)));
  const WheelCommands rigid = kinematics.ToWheelCommandsFrom(V, env.sensed_state().wheels);
  env.Step(Encode(env, rigid));
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CHECK(env.applied_commands()[i].steer_rad == Approx(rigid[i].steer_rad).margin(1e-9));
    CHECK(env.applied_commands()[i].spin_rate_radps ==
          Approx(rigid[i].spin_rate_radps).margin(1e-9));
  }
  // Left wheels pushing left, right wheels right: their least-squares twist is rest, so no
  // wheel is driven and each keeps its steer.
  std::array<double, kNumWheels> steer_before{};
  for (std::size_t i = 0; i < kNumWheels; ++i)
    steer_before[i] = env.sensed_state().wheels[i].steer_rad;
  env.Step(PerWheel({{{1.0, kPi / 2}, {-1.0, kPi / 2}, {1.0, kPi / 2}, {-1.0, kPi / 2}}}));
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CHECK(env.applied_commands()[i].spin_rate_radps == Approx(0.0).margin(1e-12));
    CHECK(env.applied_commands()[i].steer_rad == steer_before[i]);
  }
  // Any command becomes one: less the cosine scaling of the wheels still turning, the applied
  // wheels agree on one twist (K3's residual vanishes).
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Action a;
    for (double& x : a) x = UniformIn(rng, -1.0, 1.0);
    const WheelStates measured = env.sensed_state().wheels;
    env.Step(a);
    WheelStates applied;
    bool aligned = true;
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      const WheelCommand& c = env.applied_commands()[i];
      const double cosine = std::cos(WrapAngle(c.steer_rad - measured[i].steer_rad));
      aligned = aligned && cosine > 0.1;
      applied[i] = {c.steer_rad, c.spin_rate_radps / std::max(cosine, 0.1)};
    }
    if (aligned) CHECK(kinematics.ToBodyTwist(applied).residual_mps < 1e-9);
  }
  WheelCommandMode mode{};
  CHECK(Parse("rigid", &mode));
  CHECK(mode == WheelCommandMode::kRigid);
  CHECK(Parse("rigid_paced", &mode));
  CHECK(mode == WheelCommandMode::kRigidPaced);
  CHECK_FALSE(Parse("rigd", &mode));
  CHECK(ToString(WheelCommandMode::kIndependent) == "independent");
}

TEST_CASE("Rigid wheels driving while they steer keep the twist's speeds, and only rigid ones may",
          "[dynamics][env]") {
  // Straight sideways from wheels pointing ahead: every wheel must steer a quarter turn, so the
  // cosine leaves it nothing on the first step; driving while steering, its whole speed.
  EnvConfig config;
  config.wheel_commands = GENERATE(WheelCommandMode::kRigid, WheelCommandMode::kRigidPaced);
  const Action sideways =
      PerWheel({{{0.6, kPi / 2}, {0.6, kPi / 2}, {0.6, kPi / 2}, {0.6, kPi / 2}}});
  const auto first_speeds = [&](bool drive_while_steering) {
    config.drive_while_steering = drive_while_steering;
    PoseRegulationEnv env = KinematicEnv(config);
    env.Reset(Pose2{3.0, 1.0, 0.5}, 0);
    env.Step(sideways);
    std::array<double, kNumWheels> v{};
    for (std::size_t i = 0; i < kNumWheels; ++i)
      v[i] = std::abs(env.applied_commands()[i].spin_rate_radps) * RobotParams{}.wheels[i].radius_m;
    return v;
  };
  const double v_max = RobotParams{}.limits.wheel_speed_mps;
  const std::array<double, kNumWheels> waiting = first_speeds(false);
  const std::array<double, kNumWheels> driving = first_speeds(true);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CHECK(waiting[i] == Approx(0.0).margin(1e-9));
    CHECK(driving[i] == Approx(0.6 * v_max).margin(1e-9));
  }
  config.wheel_commands = WheelCommandMode::kIndependent;
  config.drive_while_steering = true;
  CHECK_THAT(ValidationError(config), Catch::StartsWith("drive_while_steering"));
}

TEST_CASE(
    "The cross-speed band reads the speed a rigid wheel is asked for, not what the cosine "
    "leaves it while it steers",
    "[dynamics][env]") {
  // Straight sideways from wheels pointing ahead: the cosine gives each wheel nothing until it
  // has steered. Had the band read that nothing as a slow wheel, it would hold the steer ahead,
  // and the robot would stand still with every wheel asked for 0.6 of the speed limit.
  EnvConfig config;
  config.wheel_commands = GENERATE(WheelCommandMode::kRigid, WheelCommandMode::kRigidPaced);
  config.steer_deadband_cross_speed = 0.1;
  PoseRegulationEnv env = KinematicEnv(config);
  env.Reset(Pose2{3.0, 1.0, 0.5}, 0);
  const Pose2 start = env.simulator().TruePose();
  env.Step(Uniform(0.6, kPi / 2));
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CHECK(std::abs(env.applied_commands()[i].steer_rad) == Approx(kPi / 2).margin(1e-9));
    CHECK(env.applied_commands()[i].spin_rate_radps == Approx(0.0).margin(1e-9));
  }
  for (int k = 0; k < 19; ++k) env.Step(Uniform(0.6, kPi / 2));
  // Steered within 0.39 s at 4 rad/s, then 0.6 m/s sideways: well over 0.25 m in the second.
  const Pose2 end = env.simulator().TruePose();
  CHECK(std::hypot(end.x_m - start.x_m, end.y_m - start.y_m) > 0.25);
  // Once steered, the band reads the asked speed too: a swing of 0.15 rad at 0.6 leaves
  // 0.09 m/s across and is held; the held wheel drives at the part of the asked velocity along
  // where it points, as eq. (A1) drives a wheel still steering: 0.6 cos 0.15.
  const double held = env.applied_commands()[0].steer_rad;
  env.Step(Uniform(0.6, kPi / 2 - 0.15));
  CHECK(env.applied_commands()[0].steer_rad == held);
  CHECK(std::abs(env.applied_commands()[0].spin_rate_radps) * RobotParams{}.wheels[0].radius_m ==
        Approx(0.6 * std::cos(0.15) * RobotParams{}.limits.wheel_speed_mps).epsilon(1e-3));
}

TEST_CASE("Paced rigid commands keep the fastest ask's speed where the asks disagree in direction",
          "[dynamics][env]") {
  // Every wheel asks for speed s, the left ones 30° to the left, the right ones 30° to the
  // right: the fit is straight ahead at s cos 30° (the lateral asks cancel, and no yaw fits a
  // left-right pattern); paced, straight ahead at s. The wheels point ahead from the reset, so
  // no cosine scaling enters.
  const double speed = GENERATE(1.0, 0.5, -0.8);
  const double toe = kPi / 6;
  const Action asks = PerWheel({{{speed, toe}, {speed, -toe}, {speed, toe}, {speed, -toe}}});
  const auto forward_speeds = [&](WheelCommandMode mode) {
    EnvConfig config;
    config.wheel_commands = mode;
    PoseRegulationEnv env = KinematicEnv(config);
    env.Reset(Pose2{3.0, 1.0, 0.5}, 0);
    env.Step(asks);
    std::array<double, kNumWheels> v{};
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      const WheelCommand& c = env.applied_commands()[i];
      CHECK(std::abs(std::sin(c.steer_rad)) < 1e-9);  // straight ahead or straight back
      v[i] = std::cos(c.steer_rad) * c.spin_rate_radps * RobotParams{}.wheels[i].radius_m;
    }
    return v;
  };
  const double v_max = RobotParams{}.limits.wheel_speed_mps;
  const std::array<double, kNumWheels> fit = forward_speeds(WheelCommandMode::kRigid);
  const std::array<double, kNumWheels> paced = forward_speeds(WheelCommandMode::kRigidPaced);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CHECK(fit[i] == Approx(speed * v_max * std::cos(toe)).margin(1e-9));
    CHECK(paced[i] == Approx(speed * v_max).margin(1e-9));
  }
}

TEST_CASE("Wheels that push different ways lock the ODE robot, and rigid commands drive it",
          "[dynamics][env][ode]") {
  // A command a policy held for a whole episode (measured): four drive motors at full command,
  // the steering split between two directions, and the robot did not move.
  const Action fight = PerWheel({{{-1.0, 0.85}, {1.0, -0.65}, {-1.0, 0.77}, {-1.0, -0.72}}});
  const auto moved = [&](WheelCommandMode mode) {
    EnvConfig config;
    config.wheel_commands = mode;
    PoseRegulationEnv env(std::make_unique<OdeSimulator>(RobotParams{}), RobotParams{}, config);
    env.Reset(Pose2{-3.0, -2.0, 0.0}, 0);
    for (int k = 0; k < 20; ++k) env.Step(fight);  // the wheels turn to it
    const Pose2 locked = env.simulator().TruePose();
    for (int k = 0; k < 20; ++k) env.Step(fight);
    const Pose2 end = env.simulator().TruePose();
    return std::hypot(end.x_m - locked.x_m, end.y_m - locked.y_m);
  };
  // Over the second second: stuck to the millimetre; rigid, it drives.
  CHECK(moved(WheelCommandMode::kIndependent) < 0.001);
  CHECK(moved(WheelCommandMode::kRigid) > 0.15);
}

}  // namespace

TEST_CASE("an action that is not finite stops the robot and ends the episode as a fault",
          "[dynamics][env]") {
  PoseRegulationEnv env(std::make_unique<KinematicSimulator>(RobotParams{}), RobotParams{},
                        EnvConfig{});
  env.Reset(Pose2{1.0, 0.0, 0.0}, 0);
  env.Step(Action{0.5, 0.0, 1.0, 0.5, 0.0, 1.0, 0.5, 0.0, 1.0, 0.5, 0.0, 1.0});
  Action bad{};
  bad[4] = std::numeric_limits<double>::infinity();
  const StepResult& step = env.Step(bad);
  CHECK(step.truncated);
  CHECK_FALSE(step.terminated);
  CHECK(step.truncation == Truncation::kControllerFault);
  CHECK(ToString(step.truncation) == "controller_fault");
  CHECK(step.reward == 0.0);
  for (const WheelCommand& c : env.applied_commands()) {
    CHECK(c.spin_rate_radps == 0.0);
    CHECK(std::isfinite(c.steer_rad));
  }
  CHECK(std::isfinite(env.simulator().TruePose().x_m));
  CHECK(env.Observation().allFinite());
}

}  // namespace serl
