#include "serl/evaluation/test_protocol.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "serl/agents/lane_pool.h"
#include "serl/evaluation/control_smoothness.h"
#include "serl/evaluation/statistics.h"

namespace serl {
TestReport RunTestProtocol(PoseRegulationEnv& env, const std::vector<Pose2>& goals,
                           const PolicyFn& policy, const ClassifierConfig& classifier,
                           bool record_trajectories) {
  TestReport report;
  std::vector<double> lin, ang, steps;
  int successes = 0, loose1 = 0, loose2 = 0;
  SmoothnessMeter smoothness(env.kinematics().robot());
  const StepObserver measure = [&](const PoseRegulationEnv& e) {
    smoothness.Step(e.applied_commands());
  };
  for (std::size_t k = 0; k < goals.size(); ++k) {
    std::vector<Pose2> trajectory;
    smoothness.StartEpisode();
    const EpisodeResult r = RunEpisode(env, goals[k], k, policy, classifier,
                                       record_trajectories ? &trajectory : nullptr, measure);
    report.episodes.push_back(r);
    if (record_trajectories) report.trajectories.push_back(std::move(trajectory));
    lin.push_back(r.distances.final_linear_m);
    ang.push_back(r.distances.final_angular_rad);
    const double worst = std::max(r.distances.final_linear_m, r.distances.final_angular_rad);
    if (r.label == EpisodeLabel::kSuccess) {
      ++successes;
      steps.push_back(r.steps);
    }
    loose1 += worst < 0.1;
    loose2 += worst < 0.2;
  }
  const double n = static_cast<double>(goals.size());
  report.success_rate = successes / n;
  report.success_at_0_1 = loose1 / n;
  report.success_at_0_2 = loose2 / n;
  report.median_final_lin = Quantile(lin, 0.5);
  report.median_final_ang = Quantile(ang, 0.5);
  report.p95_final_lin = Quantile(lin, 0.95);
  report.p95_final_ang = Quantile(ang, 0.95);
  report.median_steps_success = Quantile(steps, 0.5);
  report.mean_effort = smoothness.mean_effort();
  report.steering_reversals_per_episode = smoothness.reversals_per_episode();
  return report;
}

std::vector<EpisodeResult> RunEpisodesAcross(std::span<PoseRegulationEnv> envs,
                                             const std::vector<Pose2>& goals,
                                             const PolicyFn& policy,
                                             const ClassifierConfig& classifier) {
  if (envs.empty()) throw std::invalid_argument("RunEpisodesAcross: needs an environment");
  std::vector<EpisodeResult> episodes(goals.size());
  std::mutex mutex;
  std::vector<PoseRegulationEnv*> idle;
  for (PoseRegulationEnv& env : envs) idle.push_back(&env);
  // At most envs.size() episodes run at once, so an idle environment is always there.
  ParallelFor(static_cast<int>(goals.size()), static_cast<int>(envs.size()), [&](int k) {
    PoseRegulationEnv* env;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      env = idle.back();
      idle.pop_back();
    }
    episodes[k] = RunEpisode(*env, goals[k], k, policy, classifier);
    const std::lock_guard<std::mutex> lock(mutex);
    idle.push_back(env);
  });
  return episodes;
}

std::string TestEpisodesCsv(const TestReport& report, const ClassifierConfig& classifier) {
  std::ostringstream out;
  out << std::setprecision(9)
      << "goal,goal_x,goal_y,goal_theta,initial_lin,initial_ang,final_lin,final_ang,norm_lin,"
         "norm_ang,label,success,steps,return,truncation\n";
  for (std::size_t k = 0; k < report.episodes.size(); ++k) {
    const EpisodeResult& r = report.episodes[k];
    const NormalizedDistances normalized = NormalizedFinalDistances(r.distances, classifier);
    out << k << "," << r.goal.x_m << "," << r.goal.y_m << "," << r.goal.theta_rad << ","
        << r.distances.initial_linear_m << "," << r.distances.initial_angular_rad << ","
        << r.distances.final_linear_m << "," << r.distances.final_angular_rad << ","
        << normalized.linear << "," << normalized.angular << "," << ToString(r.label) << ","
        << (r.label == EpisodeLabel::kSuccess ? 1 : 0) << "," << r.steps << "," << r.episode_return
        << "," << ToString(r.truncation) << "\n";
  }
  return out.str();
}

std::string TrajectoriesCsv(const TestReport& report) {
  std::ostringstream out;
  out << std::setprecision(7) << "goal,step,x,y,theta\n";
  for (std::size_t k = 0; k < report.trajectories.size(); ++k) {
    for (std::size_t s = 0; s < report.trajectories[k].size(); ++s) {
      const Pose2& p = report.trajectories[k][s];
      out << k << "," << s << "," << p.x_m << "," << p.y_m << "," << p.theta_rad << "\n";
    }
  }
  return out.str();
}

std::string CcdfCsv(const TestReport& report, const ClassifierConfig& classifier) {
  std::vector<double> lin, ang;
  for (const EpisodeResult& r : report.episodes) {
    lin.push_back(r.distances.final_linear_m / classifier.success_distance_m);
    ang.push_back(r.distances.final_angular_rad / classifier.success_angle_rad);
  }
  const Ccdf l = EmpiricalCcdf(std::move(lin)), a = EmpiricalCcdf(std::move(ang));
  std::ostringstream out;
  out << std::setprecision(9) << "lin_over_tol,ccdf_lin,ang_over_tol,ccdf_ang\n";
  for (std::size_t k = 0; k < l.value.size(); ++k)
    out << l.value[k] << "," << l.exceedance[k] << "," << a.value[k] << "," << a.exceedance[k]
        << "\n";
  return out.str();
}

namespace {

// JSON has no NaN or infinity: a statistic that is not finite (a diverged or unhealthy
// simulator's distances) is written as null, so that the file always parses.
std::string JsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  std::ostringstream out;
  out << std::setprecision(9) << value;
  return out.str();
}

}  // namespace

std::string SummaryJson(const TestReport& report, const std::string& extra_fields) {
  std::ostringstream out;
  out << "{\n"
      << "  \"goals\": " << report.episodes.size() << ",\n"
      << "  \"success_rate\": " << JsonNumber(report.success_rate) << ",\n"
      << "  \"success_rate_at_0.1\": " << JsonNumber(report.success_at_0_1) << ",\n"
      << "  \"success_rate_at_0.2\": " << JsonNumber(report.success_at_0_2) << ",\n"
      << "  \"median_final_lin\": " << JsonNumber(report.median_final_lin) << ",\n"
      << "  \"median_final_ang\": " << JsonNumber(report.median_final_ang) << ",\n"
      << "  \"p95_final_lin\": " << JsonNumber(report.p95_final_lin) << ",\n"
      << "  \"p95_final_ang\": " << JsonNumber(report.p95_final_ang) << ",\n"
      << "  \"median_steps_to_goal\": " << JsonNumber(report.median_steps_success) << ",\n"
      << "  \"mean_effort\": " << JsonNumber(report.mean_effort) << ",\n"
      << "  \"steering_reversals_per_episode\": "
      << JsonNumber(report.steering_reversals_per_episode);
  if (!extra_fields.empty()) out << ",\n" << extra_fields;
  out << "\n}\n";
  return out.str();
}

}  // namespace serl
