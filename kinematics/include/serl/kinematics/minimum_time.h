#pragma once

#include <array>
#include <string>
#include <vector>

#include "serl/kinematics/minimum_time_bound.h"
#include "serl/kinematics/pose2.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// The fastest motion of the kinematic model from rest, wheels straight, into the goal set,
// kinematics/README.md eq. (K11): over N intervals of equal length h = T/N each wheel rolls at a
// constant speed, at most the wheel speed limit, and steers at most at the steering rate; the
// body moves with the least-squares twist of its wheels (eq. K3, the kinematic simulator's
// motion), every contact point at most at the speed limit. The robot is at rest at both ends
// (the model has no acceleration limit, so stopping costs nothing).
struct MinimumTimeTrajectory {
  double time_s{0.0};  // T
  // Per interval, each wheel's rolling direction at the interval's middle in the body frame
  // (true, not the encoder's: the steering offsets do not enter; unwrapped, so that consecutive
  // entries differ by the steering done) and its signed rolling speed. The directions run
  // linearly between the middles; before the first, each wheel steers from straight within the
  // steering rate ρ, as r tanh(β / r) with r = ρ t.
  std::vector<std::array<double, kNumWheels>> directions_rad;
  std::vector<std::array<double, kNumWheels>> speeds_mps;
  // The body twist of each integration step, several per interval.
  std::vector<Twist2> step_twists;

  double interval_s() const { return time_s / static_cast<double>(directions_rad.size()); }
  double step_s() const { return time_s / static_cast<double>(step_twists.size()); }
};

struct MinimumTimeOptions {
  int intervals{8};           // N, of the finest grid (the starts run on 4)
  int refined_answers{0};     // the fastest coarse answers each refined up to N (0: all)
  int max_evaluations{1500};  // per start and per refinement
  // Each constraint's tolerance after scaling (about 1), and the relative step that ends the
  // optimizer.
  double tolerance{1e-9};
};

// A motion to start the optimizer from: the poses of some controller's trajectory at a fixed
// period (the first at the start), e.g. the analytic controller's on the kinematic simulator.
struct PosePath {
  std::vector<Pose2> poses;
  double period_s{0.0};
};

struct MinimumTimeResult {
  bool found{false};  // a trajectory that meets every constraint
  MinimumTimeTrajectory trajectory;
  // Largest violation of a constraint at the answer, each scaled to its own size (speed over
  // v_max, steering over the rate's step, the goal over its tolerance).
  double max_violation{0.0};
  int evaluations{0};   // summed over starts
  std::string failure;  // why not found
};

// Eq. (K11) from X_WS (at rest, wheels straight) to the goal set around X_WG. The optimizer is
// local: it starts from straight motions to the goal (turning either way) and from each warm
// start on a coarse grid, and refines the fastest feasible answer (kinematics/README.md).
MinimumTimeResult SolveMinimumTime(const RobotParams& robot, const Pose2& X_WS, const Pose2& X_WG,
                                   const GoalTolerance& tolerance,
                                   const MinimumTimeOptions& options = {},
                                   const std::vector<PosePath>& warm_starts = {});

// Where the trajectory ends, from X_WS (eq. K5 per step).
Pose2 EndPose(const MinimumTimeTrajectory& trajectory, const Pose2& X_WS);

}  // namespace serl
