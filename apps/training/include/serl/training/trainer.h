#pragma once

#include <iosfwd>
#include <string>

#include "serl/io/train_config.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

class TimeSplit;

struct TrainOptions {
  std::string run_dir;
  bool resume{false};
  std::string command_line;  // recorded in run.yaml
  // For benchmarks: where the time goes (none by default), and whether the test protocol runs
  // after training (without it, Train returns 0).
  TimeSplit* time_split{nullptr};
  bool test_models{true};
  // A trained agent to start from (a run directory's checkpoint, or a policy file's actor);
  // empty: from scratch. Not for a resumed run, whose checkpoint already holds where it is.
  std::string init_from{};
  // Where the run pauses (0: it does not): after this many episodes it saves its checkpoint and
  // returns without the test protocol, to be resumed later as if it had never paused. Its
  // config keeps the run's own episodes.
  int pause_after_episodes{0};
};

// A training run in `run_dir` (docs/commands.md "Training runs" lists its files): trains
// config.episodes episodes, saving models, evaluations and checkpoints, then runs the test protocol
// on every saved model and keeps the best as best.model. With resume, continues from the last
// checkpoint with the run's own config.yaml and robot.yaml, exactly as if never interrupted.
// Progress goes to `progress`. Returns the best model's test success rate.
double Train(const TrainConfig& config, const RobotParams& robot, const TrainOptions& options,
             std::ostream& progress);

}  // namespace serl
