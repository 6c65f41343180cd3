// TD3 gradient updates per second at the paper's sizes (obs 14, action 12, hidden 512-256), on
// one thread, one line per configuration for scripts:
//   td3_update batch=32 delay=2 threads=1 updates_per_s=N gflops=G
// GFLOP/s counts the matrix products an update performs (2·m·k·n each): target actor and twin
// target critics forward; both critics forward and backward (weights and inputs); every
// `delay` updates the actor forward, critic 1 forward and backward, actor backward. Sampling
// from a full prioritized buffer and the priority update are inside the timing.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "serl/agents/replay_buffer.h"
#include "serl/agents/td3.h"

namespace serl {
namespace {

// Multiply-adds of one sample through a network forward (backward is twice this).
double ForwardMacs(const std::vector<int>& sizes) {
  double macs = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) macs += double(sizes[l]) * sizes[l + 1];
  return macs;
}

double FlopsPerUpdate(int obs, int act, const Td3Config& c, int batch, int delay) {
  std::vector<int> actor{obs}, critic{obs + act};
  actor.insert(actor.end(), c.actor_hidden.begin(), c.actor_hidden.end());
  actor.push_back(act);
  critic.insert(critic.end(), c.critic_hidden.begin(), c.critic_hidden.end());
  critic.push_back(1);
  const double a = ForwardMacs(actor), q = ForwardMacs(critic);
  const double targets = a + 2 * q;
  const double critics = 2 * (q + 2 * q);
  const double actor_step = a + q + 2 * q + 2 * a;
  return 2.0 * batch * (targets + critics + actor_step / delay);
}

void Run(int batch, int delay, double seconds) {
  constexpr int kObs = 14, kAct = 12;
  Td3Config config;
  config.batch_size = batch;
  config.policy_delay = delay;
  Td3<float> td3(kObs, kAct, config, 1);
  ReplayBuffer<float> replay(kObs, kAct, ReplayConfig{}, 2);
  Rng rng(3);
  Eigen::VectorXf obs(kObs), act(kAct), next(kObs);
  for (std::int64_t k = 0; k < replay.capacity(); ++k) {
    for (float& x : obs) x = float(2 * Uniform01(rng) - 1);
    for (float& x : act) x = float(2 * Uniform01(rng) - 1);
    for (float& x : next) x = float(2 * Uniform01(rng) - 1);
    replay.Add(obs, act, float(-Uniform01(rng)), next, k % 50 == 0, false);
  }
  TransitionBatch<float> sample;
  auto update = [&] {
    replay.Sample(batch, &sample);
    td3.Update(sample);
    replay.UpdatePriorities(sample.indices, td3.td_errors());
  };
  for (int k = 0; k < 2 * delay; ++k) update();  // warm up: workspaces, caches
  // The median of five timed runs: the machine is shared, single runs vary by ±15%.
  using Clock = std::chrono::steady_clock;
  std::vector<double> rates;
  for (int run = 0; run < 5; ++run) {
    const auto start = Clock::now();
    int updates = 0;
    double elapsed = 0.0;
    // Whole actor periods, so that delay 125 is measured with its share of actor updates.
    do {
      for (int k = 0; k < delay; ++k) update();
      updates += delay;
      elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    } while (elapsed < seconds / 5);
    rates.push_back(updates / elapsed);
  }
  std::sort(rates.begin(), rates.end());
  const double per_s = rates[2];
  std::printf(
      "td3_update batch=%d delay=%d threads=1 updates_per_s=%.0f gflops=%.1f"
      " (median of 5; range %.0f-%.0f)\n",
      batch, delay, per_s, per_s * FlopsPerUpdate(kObs, kAct, config, batch, delay) * 1e-9,
      rates.front(), rates.back());
}

}  // namespace
}  // namespace serl

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 5.0;
  Eigen::setNbThreads(1);
  for (const auto& [batch, delay] :
       {std::pair{32, 2}, std::pair{32, 125}, std::pair{256, 2}, std::pair{256, 125}})
    serl::Run(batch, delay, seconds);
  return 0;
}
