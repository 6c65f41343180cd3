#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "serl/agents/random.h"
#include "serl/agents/replay_buffer.h"
#include "serl/dynamics/pose_regulation_env.h"
#include "serl/io/train_config.h"

namespace serl {

// Goal relabeling (HER, Andrychowicz et al. 2017) for the pose-regulation env: records what
// each step of an episode left the robot in (EnvSnapshot), and at the episode's end stores the
// steps again toward poses the robot reached later in it, the observations, eq. (1)'s reward
// and the termination computed by the env itself (PoseRegulationEnv::Relabel). Relabeled
// transitions are one-step and enter the buffer at its largest priority, as new ones do.
// Allocates nothing after construction.
class GoalRelabeler {
 public:
  GoalRelabeler(const RelabelConfig& config, const PoseRegulationEnv& env, std::uint64_t seed);

  // The env was just reset.
  void StartEpisode();
  // The env just took `action` (the agent's, as the replay stores it).
  void RecordStep(const Action& action, const StepResult& step);
  // After the episode's last step: its relabeled transitions, into `replay`.
  void AddRelabeled(ReplayBuffer<float>* replay);

  // The goal draws' stream, for checkpoints (taken at episode ends, when nothing is pending).
  Rng& rng() { return rng_; }

 private:
  void AddToward(int step, const Pose2& goal, ReplayBuffer<float>* replay);

  RelabelConfig config_;
  const PoseRegulationEnv& env_;
  Rng rng_;
  std::vector<EnvSnapshot> snapshots_;  // before step 0, after each step
  std::vector<Action> actions_;
  int steps_{0};  // recorded steps of this episode (an unhealthy last step is left out)
  Eigen::VectorXd observation_, next_observation_;
};

}  // namespace serl
