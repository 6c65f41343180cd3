#include "serl/evaluation/episode_runner.h"

namespace serl {

EpisodeResult EndOfEpisode(const PoseRegulationEnv& env, double episode_return,
                           Truncation truncation, const ClassifierConfig& classifier) {
  EpisodeResult result;
  result.goal = env.goal();
  const Pose2 X_WR = env.simulator().TruePose();
  result.distances = {env.initial_distance_m(), env.initial_angle_rad(),
                      LinearDistance(X_WR, env.goal()), AngularDistance(X_WR, env.goal())};
  result.label = Classify(result.distances, classifier);
  result.episode_return = episode_return;
  result.steps = env.steps();
  result.truncation = truncation;
  return result;
}

EpisodeResult RunEpisode(PoseRegulationEnv& env, const Pose2& goal, std::uint64_t seed,
                         const PolicyFn& policy, const ClassifierConfig& classifier,
                         std::vector<Pose2>* trajectory, const StepObserver& after_step) {
  env.Reset(goal, seed);
  if (trajectory != nullptr) trajectory->push_back(env.simulator().TruePose());
  Action action{};
  double episode_return = 0.0;
  for (;;) {
    policy(env, &action);
    const StepResult& step = env.Step(action);
    episode_return += step.reward;
    if (trajectory != nullptr) trajectory->push_back(env.simulator().TruePose());
    if (after_step) after_step(env);
    if (step.terminated || step.truncated)
      return EndOfEpisode(env, episode_return, step.truncation, classifier);
  }
}

}  // namespace serl
