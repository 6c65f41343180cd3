#include "serl/training/model_tests.h"

#include <cstdio>
#include <sstream>

#include "serl/agents/checkpoint.h"
#include "serl/agents/lane_pool.h"
#include "serl/evaluation/actor_policy.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/io/atomic_file.h"
#include "serl/io/csv_table.h"

namespace serl {

namespace fs = std::filesystem;

std::vector<SavedModel> ReadSavedModels(const fs::path& run_dir) {
  const CsvTable t = CsvTable::Read((run_dir / "models.csv").string());
  std::vector<SavedModel> models;
  for (std::size_t k = 0; k < t.rows(); ++k)
    models.push_back(
        {t.Text(k, "episode"), t.Text(k, "level"), t.Text(k, "reason"), t.Text(k, "file")});
  return models;
}

std::vector<TestReport> TestSavedModels(const std::vector<SavedModel>& models,
                                        const fs::path& run_dir, const TrainConfig& config,
                                        const RobotParams& robot, SimKind sim,
                                        const std::vector<Pose2>& goals, int threads) {
  std::vector<TestReport> reports(models.size());
  ParallelFor(static_cast<int>(models.size()), threads, [&](int m) {
    PoseRegulationEnv env = MakeEnvironment(config, robot, sim);
    const std::string path = (run_dir / models[m].file).string();
    ActorPolicy policy(ParsePolicyFile(ReadFile(path), path).actor);
    reports[m] = RunTestProtocol(env, goals, policy.AsFunction(), config.Classifier(), false);
  });
  return reports;
}

std::size_t BestReport(const std::vector<TestReport>& reports, BestModelRule rule) {
  const auto better = [rule](const TestReport& a, const TestReport& b) {
    if (a.success_rate != b.success_rate || rule == BestModelRule::kEarliest)
      return a.success_rate > b.success_rate;
    if (a.median_steps_success != b.median_steps_success)
      return a.median_steps_success < b.median_steps_success;
    return a.steering_reversals_per_episode < b.steering_reversals_per_episode;
  };
  std::size_t best = 0;
  for (std::size_t m = 0; m < reports.size(); ++m)
    if (better(reports[m], reports[best])) best = m;
  return best;
}

std::string TestsTableCsv(const std::vector<SavedModel>& models,
                          const std::vector<TestReport>& reports) {
  std::ostringstream table;
  table << "model,episode,level,reason,success_rate,success_at_0.1,success_at_0.2,"
           "median_final_lin,median_final_ang,p95_final_lin,p95_final_ang,effort,"
           "steering_reversals,median_steps_to_goal\n";
  for (std::size_t m = 0; m < models.size(); ++m) {
    const TestReport& r = reports[m];
    table << models[m].file << "," << models[m].episode << "," << models[m].level << ","
          << models[m].reason << "," << r.success_rate << "," << r.success_at_0_1 << ","
          << r.success_at_0_2 << "," << r.median_final_lin << "," << r.median_final_ang << ","
          << r.p95_final_lin << "," << r.p95_final_ang << "," << r.mean_effort << ","
          << r.steering_reversals_per_episode << "," << r.median_steps_success << "\n";
  }
  return table.str();
}

std::string TestsTableText(const std::vector<SavedModel>& models,
                           const std::vector<TestReport>& reports, std::size_t best,
                           double control_dt_s) {
  std::string text;
  for (std::size_t m = 0; m < models.size(); ++m) {
    char line[240];
    std::snprintf(
        line, sizeof line, "  %-34s %5.1f%%  (0.1: %5.1f%%, 0.2: %5.1f%%)  %6.3f s  %5.1f rev%s\n",
        models[m].file.c_str(), 100 * reports[m].success_rate, 100 * reports[m].success_at_0_1,
        100 * reports[m].success_at_0_2, reports[m].median_steps_success * control_dt_s,
        reports[m].steering_reversals_per_episode, m == best ? "  <- best.model" : "");
    text += line;
  }
  return text;
}

}  // namespace serl
