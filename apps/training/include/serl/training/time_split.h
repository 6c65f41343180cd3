#pragma once

#include <array>
#include <chrono>
#include <string>

#include "serl/agents/td3.h"

namespace serl {

// Where a training run's wall time goes (bench/train_bench prints it). Each Lap charges the
// time since the previous Lap (or Start) to one part, so the parts add up to the whole.
class TimeSplit final : public UpdatePhases {
 public:
  enum Part {
    kEnvironment,   // resets and steps of the simulated robot
    kActing,        // the actor and the exploration noise
    kReplay,        // storing transitions, sampling batches, updating priorities
    kCritic,        // TD3 targets, critic losses and their gradients
    kActor,         // the actor loss and its gradient
    kOptimizer,     // Adam steps and Polyak averaging
    kLogging,       // episodes.csv, progress, model files and checkpoints
    kEvaluations,   // the Difficulty Manager's evaluation episodes
    kTestProtocol,  // the test protocol on every saved model, after training
    kPartCount
  };

  void Start() { last_ = Clock::now(); }
  void Lap(Part part) {
    const Clock::time_point now = Clock::now();
    seconds_[part] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  void Lap(Phase phase) override;

  double seconds(Part part) const { return seconds_[part]; }
  double total_seconds() const;
  // One line, e.g. "environment=18.2% acting=1.9% ...", in the order of Part.
  std::string Percentages() const;
  static const char* Name(Part part);

 private:
  using Clock = std::chrono::steady_clock;
  std::array<double, kPartCount> seconds_{};
  Clock::time_point last_{Clock::now()};
};

}  // namespace serl
