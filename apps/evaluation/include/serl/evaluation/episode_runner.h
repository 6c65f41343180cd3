#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "serl/curriculum/episode_classifier.h"
#include "serl/dynamics/pose_regulation_env.h"

namespace serl {

// A controller as the environment sees it: it reads the environment (a learned policy its
// observation; an analytic one the measured state and the goal) and writes the action.
using PolicyFn = std::function<void(const PoseRegulationEnv& env, Action* action)>;

struct EpisodeResult {
  Pose2 goal;
  EpisodeDistances distances;
  EpisodeLabel label{EpisodeLabel::kFailure};
  double episode_return{0.0};
  int steps{0};
  Truncation truncation{Truncation::kNone};
};

// Called after every step of an episode, with the environment after the step.
using StepObserver = std::function<void(const PoseRegulationEnv& env)>;

// One episode of `policy` toward `goal`; when `trajectory` is given, the true pose after reset
// and after every step is appended to it; `after_step`, when given, sees every step.
EpisodeResult RunEpisode(PoseRegulationEnv& env, const Pose2& goal, std::uint64_t seed,
                         const PolicyFn& policy, const ClassifierConfig& classifier,
                         std::vector<Pose2>* trajectory = nullptr,
                         const StepObserver& after_step = nullptr);

// Finishes an EpisodeResult from the environment's state at the end of an episode.
EpisodeResult EndOfEpisode(const PoseRegulationEnv& env, double episode_return,
                           Truncation truncation, const ClassifierConfig& classifier);

}  // namespace serl
