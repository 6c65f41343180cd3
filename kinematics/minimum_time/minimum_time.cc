#include "serl/kinematics/minimum_time.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlopt.hpp>

#include "serl/kinematics/ideal_reference.h"
#include "transcription.h"

namespace serl {
namespace {

using minimum_time::ContactMotion;
using minimum_time::FirstSteeringRad;
using minimum_time::Log;
using minimum_time::RollingDirection;
using minimum_time::Transcription;

// A start for the optimizer: the interval displacements, the wheels' directions and speeds (from
// the displacements where empty), the duration and the total turn.
struct Start {
  std::vector<Eigen::Vector3d> xi;
  std::vector<std::array<double, kNumWheels>> beta;
  std::vector<std::array<double, kNumWheels>> speed;  // empty: each wheel's speed along ξ
  double time_s{0.0};
  double turn_rad{0.0};
};

// The constant twist that ends at the goal turning by `turn_rad`, held for `duration_s`
// (infeasible at first: the wheels start straight).
Start StraightStart(const Pose2& X_SG, double turn_rad, double duration_s, int n) {
  Start start;
  start.xi.assign(n, Log(X_SG, turn_rad) / n);
  start.time_s = std::max(duration_s, 1e-3);
  start.turn_rad = turn_rad;
  return start;
}

// The CoM along the straight line to the goal at a constant speed while the heading turns
// by `turn_rad` at a constant rate (the analytic law's shape, eq. K6), over `duration_s`.
Start LineStart(const Pose2& X_SG, double turn_rad, double duration_s, int n) {
  Start start;
  start.time_s = std::max(duration_s, 1e-3);
  start.turn_rad = turn_rad;
  auto at = [&](int k) {
    const double f = static_cast<double>(k) / n;
    return Pose2{f * X_SG.x_m, f * X_SG.y_m, f * turn_rad};
  };
  for (int k = 0; k < n; ++k) start.xi.push_back(Log(Between(at(k), at(k + 1)), turn_rad / n));
  return start;
}

// Two durations for the straight start: as long as its fastest wheel needs at the speed
// limit, and that plus the time to steer every wheel to its direction first.
std::array<double, 2> StraightDurations(const RobotParams& robot, const Pose2& X_SG,
                                        double turn_rad) {
  const Eigen::Vector3d total = Log(X_SG, turn_rad);
  double drive_s = 0.0, steer_s = 0.0;
  for (const WheelGeometry& w : robot.wheels) {
    const Eigen::Vector2d u = ContactMotion(w.position_m, total);
    drive_s = std::max(drive_s, u.norm() / robot.limits.wheel_speed_mps);
    steer_s = std::max(steer_s, std::abs(RollingDirection(u, 0.0)) / robot.limits.steer_rate_radps);
  }
  return {drive_s, drive_s + steer_s};
}

// The motion of eq. (K6)'s ideal reference (the CoM straight at the goal at full speed, turning
// at the most the wheels allow), integrated until it is in the goal set; the analytic law's
// shape without its steering.
PosePath IdealReferencePath(const RobotParams& robot, const Pose2& X_SG,
                            const GoalTolerance& tolerance) {
  constexpr double kPeriod = 0.01, kLongest = 60.0;
  // Slowing down within a tenth of the tolerance only: the reference then ends where it must.
  const IdealReferenceConfig config{tolerance.distance_m / 10.0, tolerance.angle_rad / 10.0};
  const SwerveKinematics kinematics(robot);
  PosePath path{{Pose2{}}, kPeriod};
  for (double t = 0.0; t < kLongest; t += kPeriod) {
    const Pose2& X = path.poses.back();
    if (std::hypot(X.x_m - X_SG.x_m, X.y_m - X_SG.y_m) < tolerance.distance_m &&
        std::abs(WrapAngle(X.theta_rad - X_SG.theta_rad)) < tolerance.angle_rad)
      break;
    path.poses.push_back(Integrate(X, IdealTwist(X, X_SG, kinematics, config), kPeriod));
  }
  return path;
}

// Each interval's wheel directions as the start rolls, each within a quarter turn of the last.
void FollowDirections(const RobotParams& robot, Start* start) {
  std::array<double, kNumWheels> previous{};
  start->beta.clear();
  for (const Eigen::Vector3d& xi : start->xi) {
    for (std::size_t i = 0; i < kNumWheels; ++i)
      previous[i] = RollingDirection(ContactMotion(robot.wheels[i].position_m, xi), previous[i]);
    start->beta.push_back(previous);
  }
}

// A recorded path resampled at N + 1 instants, its headings unwrapped.
Start PathStart(const PosePath& path, const Pose2& X_WS, int n) {
  std::vector<Pose2> poses;
  double unwrapped = 0.0;
  for (std::size_t k = 0; k < path.poses.size(); ++k) {
    Pose2 X = Between(X_WS, path.poses[k]);
    if (k > 0) unwrapped += WrapAngle(X.theta_rad - poses.back().theta_rad);
    X.theta_rad = unwrapped;
    poses.push_back(X);
  }
  Start start;
  start.time_s = path.period_s * static_cast<double>(poses.size() - 1);
  auto at = [&](double t) {
    const double s = std::clamp(t / path.period_s, 0.0, static_cast<double>(poses.size() - 1));
    const std::size_t k = std::min(static_cast<std::size_t>(s), poses.size() - 2);
    const double f = s - static_cast<double>(k);
    const Pose2& a = poses[k];
    const Pose2& b = poses[k + 1];
    return Pose2{a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m),
                 a.theta_rad + f * (b.theta_rad - a.theta_rad)};
  };
  Pose2 previous = at(0.0);
  for (int k = 1; k <= n; ++k) {
    const Pose2 next = at(start.time_s * k / n);
    const Pose2 step = Between(previous, next);
    start.xi.push_back(Log(step, next.theta_rad - previous.theta_rad));
    previous = next;
  }
  start.turn_rad = unwrapped;
  return start;
}

// `coarse` resampled on `n` intervals (more than it has): each fine interval holds the wheel
// speeds of the coarse interval its middle lies in, and each wheel's direction is the coarse
// one at the fine middle (interpolated between the coarse middles; before the first, steering
// from straight at the rate ρ), so that the steering stays within the finer grid's limit.
Start RefinedStart(const MinimumTimeTrajectory& coarse, int n, double steer_rate_radps) {
  const int m = static_cast<int>(coarse.directions_rad.size());
  const double H = coarse.interval_s();
  const double h = coarse.time_s / n;
  Start start;
  start.time_s = coarse.time_s;
  for (const Twist2& V : coarse.step_twists) start.turn_rad += V.omega_radps * coarse.step_s();
  for (int j = 0; j < n; ++j) {
    const double s = (j + 0.5) * h / H;  // the fine middle, in coarse intervals
    const int interval = std::min(static_cast<int>(s), m - 1);
    start.xi.emplace_back(Eigen::Vector3d::Zero());  // unused: speeds and directions are given
    start.speed.push_back(coarse.speeds_mps[interval]);
    const double from_middle = s - 0.5;
    const int k = static_cast<int>(std::floor(from_middle));
    const double f = from_middle - k;
    std::array<double, kNumWheels> beta{};
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      const double after = coarse.directions_rad[std::min(k + 1, m - 1)][i];
      // Before the first middle: from straight at t = 0 toward the first direction, within the
      // rate.
      const double reach = steer_rate_radps * s * H;
      beta[i] = k < 0 ? FirstSteeringRad(after, reach).rad
                      : coarse.directions_rad[k][i] + f * (after - coarse.directions_rad[k][i]);
    }
    start.beta.push_back(beta);
  }
  return start;
}

// The most an answer is slowed down to meet the limits (SlowedDown); beyond it the optimizer is
// judged not to have converged.
constexpr double kSlowDownAtMost = 1e-3;
// How far inside the goal set the optimizer aims, relative to the tolerance.
constexpr double kGoalMargin = 1e-3;

struct Attempt {
  bool feasible{false};
  std::vector<double> x;
  MinimumTimeTrajectory trajectory;
  double violation{0.0};
  int evaluations{0};
};

Attempt Solve(const RobotParams& robot, const Pose2& X_SG, const GoalTolerance& tolerance,
              const MinimumTimeOptions& options, const Start& start) {
  const int n = static_cast<int>(start.xi.size());
  // The goal's heading, by whole turns nearest to where the start ends: a start from a recorded
  // path ends anywhere inside the goal set, and the goal set is centred on the goal.
  const double target_rad =
      X_SG.theta_rad + 2.0 * kPi * std::round((start.turn_rad - X_SG.theta_rad) / (2.0 * kPi));
  // The optimizer aims a hair inside the goal set (it ends about 1e-5 of a tolerance off its
  // boundary); the answer is judged against the set itself.
  const GoalTolerance aim{tolerance.distance_m * (1.0 - kGoalMargin),
                          tolerance.angle_rad * (1.0 - kGoalMargin)};
  const Transcription problem(robot, X_SG, aim, n, target_rad, start.time_s);
  const Transcription judge(robot, X_SG, tolerance, n, target_rad, start.time_s);
  Attempt attempt;
  attempt.x.assign(problem.size(), 0.0);
  attempt.x[0] = start.time_s;
  const double v_max = robot.limits.wheel_speed_mps;
  const double h = start.time_s / n;
  for (int k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      const double b = start.beta[k][i];
      attempt.x[problem.beta(k, i)] = b;
      // The start's speed, or the wheel's motion along its direction.
      const double along = start.speed.empty()
                               ? ContactMotion(robot.wheels[i].position_m, start.xi[k])
                                         .dot(Eigen::Vector2d(std::cos(b), std::sin(b))) /
                                     h
                               : start.speed[k][i];
      attempt.x[problem.speed(k, i)] = std::clamp(along, -v_max, v_max);
    }
  }
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(problem.size()));
  int evaluations = 0;
  struct Context {
    const Transcription* problem;
    int* evaluations;
  } context{&problem, &evaluations};
  opt.set_min_objective(
      [](unsigned, const double* x, double* grad, void* data) {
        auto* c = static_cast<Context*>(data);
        ++*c->evaluations;
        if (grad != nullptr) {
          std::fill(grad, grad + c->problem->size(), 0.0);
          grad[0] = 1.0;
        }
        return x[0];
      },
      &context);
  opt.add_inequality_mconstraint(
      [](unsigned, double* result, unsigned, const double* x, double* grad, void* data) {
        static_cast<Context*>(data)->problem->Constraints(result, x, grad);
      },
      &context, std::vector<double>(problem.constraints(), options.tolerance));
  // T > 0; the wheels' rolling speeds within the limit; the directions free.
  std::vector<double> lower(problem.size(), -std::numeric_limits<double>::infinity());
  std::vector<double> upper(problem.size(), std::numeric_limits<double>::infinity());
  lower[0] = 1e-6;
  for (int k = 0; k < n; ++k)
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      lower[problem.speed(k, i)] = -v_max;
      upper[problem.speed(k, i)] = v_max;
    }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_xtol_rel(options.tolerance);
  opt.set_ftol_rel(1e-7);
  opt.set_maxeval(options.max_evaluations);
  double time_s = 0.0;
  try {
    opt.optimize(attempt.x, time_s);
  } catch (const std::exception&) {
    // SLSQP stops by throwing when round-off limits it; its last point is judged below.
  }
  attempt.evaluations = evaluations;
  bool finite = true;
  for (double value : attempt.x) finite = finite && std::isfinite(value);
  attempt.violation = std::numeric_limits<double>::infinity();
  if (finite) {
    // SLSQP ends a hair outside the limits (about 1e-5 of a bound where the solution is not
    // unique, as the wheels' slip makes it); slowing the whole motion down by that much puts it
    // inside them, and keeps the path.
    const Transcription::Violation outside = judge.Violations(attempt.x);
    if (outside.limits > 0.0 && outside.limits < kSlowDownAtMost)
      judge.SlowedDown(1.0 + outside.limits, &attempt.x);
    const Transcription::Violation after = judge.Violations(attempt.x);
    attempt.violation = std::max(after.limits, after.goal);
  }
  attempt.feasible = finite && attempt.violation <= 1e-6;
  if (attempt.feasible) attempt.trajectory = judge.Trajectory(attempt.x);
  return attempt;
}

}  // namespace

MinimumTimeResult SolveMinimumTime(const RobotParams& robot, const Pose2& X_WS, const Pose2& X_WG,
                                   const GoalTolerance& tolerance,
                                   const MinimumTimeOptions& options,
                                   const std::vector<PosePath>& warm_starts) {
  MinimumTimeResult result;
  if (!(tolerance.distance_m > 0.0 && tolerance.angle_rad > 0.0) || options.intervals < 2 ||
      options.refined_answers < 0) {
    result.failure =
        "the goal tolerance must be positive, the intervals at least 2 and the refined answers not "
        "negative";
    return result;
  }
  const Pose2 X_SG = Between(X_WS, X_WG);
  if (std::hypot(X_SG.x_m, X_SG.y_m) < tolerance.distance_m &&
      std::abs(X_SG.theta_rad) < tolerance.angle_rad) {
    // Already in the goal set: no time, the wheels at rest and straight.
    result.found = true;
    result.trajectory.directions_rad.assign(options.intervals, {});
    result.trajectory.speeds_mps.assign(options.intervals, {});
    result.trajectory.step_twists.assign(options.intervals, Twist2{});
    return result;
  }
  // Every start on a coarse grid of 4 intervals, then the best answer refined on grids of twice
  // as many until the full one. Started on a fine grid, SLSQP stops in local optima a coarse one
  // does not have: for a short move with a large turn, the steering done in a single interval
  // (T growing with N, ρ T/N the whole turn) rather than spread over several.
  const int coarse = std::min(4, options.intervals);
  // The short way round; where the heading is more than a quarter turn off, the long way too (a
  // wheel's chord is the same either way, and which path is faster depends on the goal).
  const double other_way = X_SG.theta_rad - std::copysign(2.0 * kPi, X_SG.theta_rad);
  std::vector<Start> starts;
  for (const double turn : {X_SG.theta_rad, other_way}) {
    if (turn == other_way && std::abs(X_SG.theta_rad) <= kPi / 2.0) continue;
    const std::array<double, 2> durations = StraightDurations(robot, X_SG, turn);
    for (const double duration_s : durations)
      starts.push_back(LineStart(X_SG, turn, duration_s, coarse));
    starts.push_back(StraightStart(X_SG, turn, durations[1], coarse));
  }
  const PosePath ideal = IdealReferencePath(robot, X_SG, tolerance);  // in the start's frame
  if (ideal.poses.size() >= 2) starts.push_back(PathStart(ideal, Pose2{}, coarse));
  for (const PosePath& path : warm_starts)
    if (path.poses.size() >= 2 && path.period_s > 0.0)
      starts.push_back(PathStart(path, X_WS, coarse));
  double least_violation = std::numeric_limits<double>::infinity();
  const auto solve = [&](Start start) {
    if (start.beta.empty()) FollowDirections(robot, &start);
    Attempt attempt = Solve(robot, X_SG, tolerance, options, start);
    result.evaluations += attempt.evaluations;
    least_violation = std::min(least_violation, attempt.violation);
    return attempt;
  };
  std::vector<Attempt> coarse_answers;
  for (const Start& start : starts) {
    Attempt attempt = solve(start);
    if (attempt.feasible) coarse_answers.push_back(std::move(attempt));
  }
  std::sort(coarse_answers.begin(), coarse_answers.end(), [](const Attempt& a, const Attempt& b) {
    return a.trajectory.time_s < b.trajectory.time_s;
  });
  // Every coarse answer (or the fastest options.refined_answers) is refined on grids of twice as
  // many intervals up to the full one; a finer grid's answer replaces its coarser one (it is the
  // better model) where feasible. The fastest refined answer is T*. Refining the fastest coarse
  // answer alone stopped up to 0.8 s above another's on far goals: the coarse grid ranks starts
  // by how well 4 intervals fit them, not by where they lead.
  if (options.refined_answers > 0 &&
      coarse_answers.size() > static_cast<std::size_t>(options.refined_answers))
    coarse_answers.resize(static_cast<std::size_t>(options.refined_answers));
  for (Attempt& answer : coarse_answers) {
    for (int n = coarse; n < options.intervals;) {
      n = std::min(2 * n, options.intervals);
      Attempt finer = solve(RefinedStart(answer.trajectory, n, robot.limits.steer_rate_radps));
      if (!finer.feasible) break;
      answer = std::move(finer);
    }
    if (!result.found || answer.trajectory.time_s < result.trajectory.time_s) {
      result.found = true;
      result.trajectory = answer.trajectory;
      result.max_violation = answer.violation;
    }
  }
  if (!result.found) {
    char reason[160];
    std::snprintf(reason, sizeof reason,
                  "no start converged to a feasible trajectory (least violation %.3g of a bound)",
                  least_violation);
    result.failure = reason;
  }
  return result;
}

Pose2 EndPose(const MinimumTimeTrajectory& trajectory, const Pose2& X_WS) {
  Pose2 X = X_WS;
  for (const Twist2& V : trajectory.step_twists) X = Integrate(X, V, trajectory.step_s());
  return X;
}

}  // namespace serl
