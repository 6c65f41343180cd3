#pragma once

#include <array>
#include <string>
#include <vector>

#include "serl/kinematics/minimum_time_bound.h"
#include "serl/kinematics/pose2.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// The fastest motion of the kinematic model from rest, wheels straight, into the goal set,
// kinematics/README.md eq. (K11): N intervals of equal length h = T/N, each holding one body
// twist; every wheel rolls along its direction (no slip, eq. K1) at most at the wheel speed
// limit, and each wheel's direction changes by at most the steering rate times h between
// intervals. The robot is at rest at both ends (the model has no acceleration limit, so stopping
// costs nothing).
struct MinimumTimeTrajectory {
  double time_s{0.0};  // T
  std::vector<Twist2> twists;
  // Per interval, each wheel's rolling direction in the body frame (true, not the encoder's: the
  // steering offsets do not enter) and its signed rolling speed along it.
  std::vector<std::array<double, kNumWheels>> directions_rad;
  std::vector<std::array<double, kNumWheels>> speeds_mps;

  double interval_s() const { return time_s / static_cast<double>(twists.size()); }
};

struct MinimumTimeOptions {
  int intervals{16};          // N
  int max_evaluations{1500};  // per start
  // Relative tolerance on T between iterations, and on each constraint after scaling.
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
// local: it starts from the straight twist to the goal (turning either way) and from each
// warm start, and keeps the fastest feasible answer.
MinimumTimeResult SolveMinimumTime(const RobotParams& robot, const Pose2& X_WS, const Pose2& X_WG,
                                   const GoalTolerance& tolerance,
                                   const MinimumTimeOptions& options = {},
                                   const std::vector<PosePath>& warm_starts = {});

// Where the trajectory ends, from X_WS (eq. K5 per interval).
Pose2 EndPose(const MinimumTimeTrajectory& trajectory, const Pose2& X_WS);

}  // namespace serl
