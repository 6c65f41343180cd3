#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "serl/evaluation/test_protocol.h"
#include "serl/io/sim_kind.h"
#include "serl/io/train_config.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// A model a training run saved: a row of its models.csv.
struct SavedModel {
  std::string episode, level, reason, file;  // file relative to the run directory
};
std::vector<SavedModel> ReadSavedModels(const std::filesystem::path& run_dir);

// The test protocol on every saved model, in the run's environment, `threads` models at a time.
std::vector<TestReport> TestSavedModels(const std::vector<SavedModel>& models,
                                        const std::filesystem::path& run_dir,
                                        const TrainConfig& config, const RobotParams& robot,
                                        SimKind sim, const std::vector<Pose2>& goals, int threads);

// The index of the best report by `rule` (TrainingLoopConfig::best_model).
std::size_t BestReport(const std::vector<TestReport>& reports, BestModelRule rule);
// tests.csv: a row per model with its success (also at the looser tolerances), final distances,
// effort and steering reversals.
std::string TestsTableCsv(const std::vector<SavedModel>& models,
                          const std::vector<TestReport>& reports);
// The same for the console, a line per model (success, median time to the goal, steering
// reversals per episode), model `best` (BestReport's) marked.
std::string TestsTableText(const std::vector<SavedModel>& models,
                           const std::vector<TestReport>& reports, std::size_t best,
                           double control_dt_s);

}  // namespace serl
