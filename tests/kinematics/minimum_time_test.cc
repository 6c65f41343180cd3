// The minimum time to a goal (kinematics/README.md eq. K11): the transcription's gradients, the
// cases with a closed form, and that the optimum is one: above eq. (K10)'s bound, feasible, and
// reached by driving it open loop on the kinematic simulator.
#include "serl/kinematics/minimum_time.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "minimum_time/transcription.h"
#include "serl/dynamics/kinematic_simulator.h"
#include "support/gradient_check.h"

namespace serl {
namespace {

constexpr GoalTolerance kTolerance{0.05, 0.05};

// The rows of `constraint` at x, and the numerical Jacobian of each against its analytic one.
template <typename Constraint>
double WorstGradientError(const minimum_time::Transcription& problem, int rows, Eigen::VectorXd x,
                          const Constraint& constraint) {
  std::vector<double> grad(static_cast<std::size_t>(rows * problem.size()));
  std::vector<double> values(static_cast<std::size_t>(rows));
  constraint(values.data(), x.data(), grad.data());
  double worst = 0.0;
  for (int r = 0; r < rows; ++r) {
    const Eigen::VectorXd analytic =
        Eigen::Map<const Eigen::VectorXd>(grad.data() + r * problem.size(), problem.size());
    const Eigen::VectorXd numeric = testing::NumericalGradient(x, [&] {
      constraint(values.data(), x.data(), nullptr);
      return values[static_cast<std::size_t>(r)];
    });
    if (analytic.norm() + numeric.norm() > 1e-8)
      worst = std::max(worst, testing::RelativeError(analytic, numeric));
  }
  return worst;
}

// Drives the trajectory open loop on the kinematic simulator: each wheel's steering target runs
// through its directions at the intervals' middles (before the first, the transcription's first
// steering from straight, r tanh(β_0 / r)), its spin is the interval's rolling speed. Returns the
// first time the true pose is in the goal set (or a large value).
double FeedForwardArrival(const RobotParams& robot, const MinimumTimeTrajectory& trajectory,
                          const Pose2& goal) {
  constexpr double kPeriod = 0.005;
  KinematicSimulator sim(robot, {}, kPeriod);
  sim.Reset(Pose2{}, 0);
  const double h = trajectory.interval_s();
  const int intervals = static_cast<int>(trajectory.directions_rad.size());
  for (int step = 0; step * kPeriod < trajectory.time_s + 0.5; ++step) {
    const double t = step * kPeriod;
    const int k = std::min(static_cast<int>(t / h), intervals - 1);
    WheelCommands commands;
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      // Directions at the middles: linear between them, from 0 at t = 0.
      const double s = t / h - 0.5;
      const int a = static_cast<int>(std::floor(s));
      const double f = s - a;
      auto direction = [&](int j) {
        return j < 0 ? 0.0 : trajectory.directions_rad[std::min(j, intervals - 1)][i];
      };
      const double before = a < 0 ? 0.0 : direction(a);
      // Before the first middle the transcription's first steering, within the rate.
      const double reach = robot.limits.steer_rate_radps * std::max(t, 1e-9);
      const double target = a < 0 ? minimum_time::FirstSteeringRad(direction(0), reach).rad
                                  : before + f * (direction(a + 1) - before);
      commands[i] = {WrapAngle(target), trajectory.speeds_mps[k][i] / robot.wheels[i].radius_m};
    }
    sim.Command(commands);
    sim.Advance(kPeriod);
    const Pose2 X = sim.TruePose();
    if (std::hypot(X.x_m - goal.x_m, X.y_m - goal.y_m) < kTolerance.distance_m &&
        std::abs(WrapAngle(X.theta_rad - goal.theta_rad)) < kTolerance.angle_rad)
      return t + kPeriod;
  }
  return 1e9;
}

}  // namespace

TEST_CASE("The minimum-time constraints' gradients match finite differences", "[kinematics]") {
  const RobotParams robot;
  const Pose2 goal{1.2, -0.7, 2.0};
  const minimum_time::Transcription problem(robot, goal, kTolerance, 6, goal.theta_rad, 2.5);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  Eigen::VectorXd x(problem.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) x[k] = u(rng);
  x[0] = 2.5;
  CHECK(WorstGradientError(
            problem, problem.constraints(), x,
            [&](double* c, const double* v, double* g) { problem.Constraints(c, v, g); }) < 1e-6);
  // First directions beyond what the wheels reach at the full rate by the first step's middle
  // (ρ T / (6 N) = 0.28 rad here): r tanh(β_0 / r) where it saturates, and its dependence on T.
  for (std::size_t i = 0; i < kNumWheels; ++i)
    x[problem.beta(0, i)] = (i % 2 == 0 ? 1.0 : -1.0) * (0.4 + 0.1 * static_cast<double>(i));
  CHECK(WorstGradientError(
            problem, problem.constraints(), x,
            [&](double* c, const double* v, double* g) { problem.Constraints(c, v, g); }) < 1e-6);
}

TEST_CASE("Straight ahead the wheels need not steer: the minimum time is (d − ε_lin) / v_max",
          "[kinematics]") {
  const RobotParams robot;
  const Pose2 goal{2.0, 0.0, 0.0};
  const MinimumTimeResult result = SolveMinimumTime(robot, Pose2{}, goal, kTolerance);
  REQUIRE(result.found);
  CHECK(result.trajectory.time_s ==
        Approx((2.0 - kTolerance.distance_m) / robot.limits.wheel_speed_mps).epsilon(1e-4));
  // Eq. (K10) also lets each wheel save the ε_ang turn, which no rigid motion gives all four at
  // once here: the bound is below.
  CHECK(MinimumTimeBoundS(robot, Pose2{}, goal, kTolerance) < result.trajectory.time_s);
}

TEST_CASE("Sideways the wheels must steer a quarter turn first, so the optimum exceeds the bound",
          "[kinematics]") {
  const RobotParams robot;
  const Pose2 goal{0.0, 1.5, 0.0};
  const MinimumTimeResult result = SolveMinimumTime(robot, Pose2{}, goal, kTolerance);
  REQUIRE(result.found);
  const double bound = MinimumTimeBoundS(robot, Pose2{}, goal, kTolerance);
  // Rolling ahead while steering saves part of the 0.39 s a quarter turn takes, not all of it.
  CHECK(result.trajectory.time_s > bound + 0.05);
  CHECK(result.trajectory.time_s < bound + kPi / 2.0 / robot.limits.steer_rate_radps);
}

TEST_CASE("The minimum time is feasible, above the bound, and driven open loop it arrives on time",
          "[kinematics]") {
  const RobotParams robot;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> position(-2.5, 2.5), heading(-kPi, kPi);
  for (int trial = 0; trial < 6; ++trial) {
    const Pose2 goal{position(rng), position(rng), heading(rng)};
    CAPTURE(goal.x_m, goal.y_m, goal.theta_rad);
    const MinimumTimeResult result = SolveMinimumTime(robot, Pose2{}, goal, kTolerance);
    REQUIRE(result.found);
    const MinimumTimeTrajectory& trajectory = result.trajectory;
    CHECK(trajectory.time_s >= MinimumTimeBoundS(robot, Pose2{}, goal, kTolerance) - 1e-9);
    const Pose2 end = EndPose(trajectory, Pose2{});
    CHECK(std::hypot(end.x_m - goal.x_m, end.y_m - goal.y_m) <= kTolerance.distance_m + 1e-6);
    CHECK(std::abs(WrapAngle(end.theta_rad - goal.theta_rad)) <= kTolerance.angle_rad + 1e-6);
    const double h = trajectory.interval_s();
    for (const Twist2& V : trajectory.step_twists)
      for (const WheelGeometry& w : robot.wheels)
        CHECK(std::hypot(V.vx_mps - V.omega_radps * w.position_m.y(),
                         V.vy_mps + V.omega_radps * w.position_m.x()) <=
              robot.limits.wheel_speed_mps * (1 + 1e-6));
    for (std::size_t k = 0; k < trajectory.directions_rad.size(); ++k)
      for (std::size_t i = 0; i < kNumWheels; ++i) {
        CHECK(std::abs(trajectory.speeds_mps[k][i]) <= robot.limits.wheel_speed_mps * (1 + 1e-6));
        const double before = k == 0 ? 0.0 : trajectory.directions_rad[k - 1][i];
        const double allowed = robot.limits.steer_rate_radps * h * (k == 0 ? 0.5 : 1.0);
        CHECK(std::abs(trajectory.directions_rad[k][i] - before) <= allowed * (1 + 1e-6));
      }
    // Within two 50 ms control periods of the optimum.
    CHECK(FeedForwardArrival(robot, trajectory, goal) <= trajectory.time_s + 0.1);
  }
}

TEST_CASE("The minimum time depends only on the goal seen from the start", "[kinematics]") {
  const RobotParams robot;
  const Pose2 start{-1.5, 0.7, 2.5};
  const Pose2 goal{0.4, -0.6, -2.9};
  const MinimumTimeResult moved = SolveMinimumTime(robot, start, goal, kTolerance);
  const MinimumTimeResult origin =
      SolveMinimumTime(robot, Pose2{}, Between(start, goal), kTolerance);
  REQUIRE(moved.found);
  REQUIRE(origin.found);
  CHECK(moved.trajectory.time_s == Approx(origin.trajectory.time_s).epsilon(1e-9));
  const Pose2 end = EndPose(moved.trajectory, start);
  CHECK(std::hypot(end.x_m - goal.x_m, end.y_m - goal.y_m) <= kTolerance.distance_m + 1e-9);
}

TEST_CASE("From inside the goal set the minimum time is zero", "[kinematics]") {
  const MinimumTimeResult result =
      SolveMinimumTime(RobotParams{}, Pose2{1.0, 2.0, 0.3}, Pose2{1.02, 2.01, 0.32}, kTolerance);
  REQUIRE(result.found);
  CHECK(result.trajectory.time_s == 0.0);
  CHECK(EndPose(result.trajectory, Pose2{1.0, 2.0, 0.3}).x_m == 1.0);
}

TEST_CASE("Refining every coarse answer finds a T* no slower than refining the fastest one",
          "[kinematics]") {
  // Far goals with large turns for a robot that steers slowly: 4 intervals rank the starts by how
  // well they fit them, so the fastest coarse answer need not lead to the fastest refined one
  // (here by 0.14 and 0.06 s).
  RobotParams robot;
  robot.limits.wheel_speed_mps = 0.5;
  robot.limits.steer_rate_radps = 2.0;
  MinimumTimeOptions one;
  one.refined_answers = 1;
  int lower = 0;
  for (const Pose2& goal : {Pose2{-5.735598689939958, -2.3759847672779451, 0.16254228196268214},
                            Pose2{-2.7506134759628531, 3.5528507604931279, -3.0657872937715744},
                            Pose2{0.31, -3.64, 2.16}}) {
    const MinimumTimeResult every = SolveMinimumTime(robot, Pose2{}, goal, kTolerance);
    const MinimumTimeResult single = SolveMinimumTime(robot, Pose2{}, goal, kTolerance, one);
    REQUIRE(every.found);
    REQUIRE(single.found);
    CAPTURE(goal.x_m, every.trajectory.time_s, single.trajectory.time_s);
    CHECK(every.trajectory.time_s <= single.trajectory.time_s);
    lower += every.trajectory.time_s < single.trajectory.time_s - 1e-3;
  }
  CHECK(lower >= 2);
  one.refined_answers = -1;
  CHECK_FALSE(SolveMinimumTime(robot, Pose2{}, Pose2{1.0, 0.0, 0.0}, kTolerance, one).found);
}

TEST_CASE("The minimum time refuses a goal set of zero size", "[kinematics]") {
  const MinimumTimeResult result =
      SolveMinimumTime(RobotParams{}, Pose2{}, Pose2{1.0, 0.0, 0.0}, {0.0, 0.05});
  CHECK_FALSE(result.found);
  CHECK(result.failure.find("tolerance") != std::string::npos);
}

}  // namespace serl
