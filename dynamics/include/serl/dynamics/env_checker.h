#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "serl/dynamics/pose_regulation_env.h"

namespace serl {

struct EnvCheck {
  std::string name;
  bool passed{false};
  std::string detail;  // what was measured, or what went wrong
};

struct EnvCheckerOptions {
  int random_episodes{3};  // random-action rollouts for the finiteness and bounds checks
  std::uint64_t seed{1};
};

// Gymnasium's check_env, for PoseRegulationEnv: dimensions, action decoding within the motor
// limits, finite and bounded observations and rewards over random rollouts, bit-identical
// trajectories for one seed, success termination, truncation at the step limit.
std::vector<EnvCheck> CheckEnvironment(PoseRegulationEnv& env, const EnvCheckerOptions& options);

}  // namespace serl
