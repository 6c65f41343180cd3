// The per-update cost of the Fig. 3 baselines at serl's sizes (observation 22, action 12) on
// one thread, one line per measurement for scripts:
//   ppo_update rollout=2048 epochs=10 minibatch=64 seconds_per_update=S samples_per_s=N
//   ppo_explore steps_per_s=N              (Explore + Record, normalizer included)
//   ssrl_episode_update updates=5 batch=256 seconds=S
// Each figure is the median of five timed repetitions (the machine is shared).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

#include "serl/agents/float_environment.h"
#include "serl/agents/ppo.h"
#include "serl/agents/ssrl.h"
#include "serl/dynamics/pose_regulation_env.h"

namespace serl {
namespace {

using Clock = std::chrono::steady_clock;
// The paper_steer observation and the environment's action (speed, sin β, cos β per wheel).
constexpr int kObs = 22, kAct = kActionSize;

double Median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

// Median over five repetitions of the seconds `work` takes.
double MedianSeconds(const std::function<void()>& work) {
  std::vector<double> times;
  for (int k = 0; k < 5; ++k) {
    const auto start = Clock::now();
    work();
    times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  return Median(times);
}

void BenchPpo() {
  PpoConfig config;
  Ppo<float> ppo(kObs, kAct, config, 1);
  Rng rng(2);
  Eigen::VectorXd obs(kObs), offset = Eigen::VectorXd::Zero(kAct), a(kAct);
  auto fill = [&] {
    while (!ppo.RolloutFull()) {
      for (double& x : obs) x = 2 * Uniform01(rng) - 1;
      ppo.Explore(obs, offset, rng, a);
      ppo.Record(-Uniform01(rng), false, ppo.rollout_size() % 400 == 399, obs);
    }
  };
  fill();
  ppo.Update();  // warm up
  std::vector<double> explore, update;
  for (int k = 0; k < 5; ++k) {
    const auto start = Clock::now();
    fill();
    const auto filled = Clock::now();
    ppo.Update();
    explore.push_back(std::chrono::duration<double>(filled - start).count());
    update.push_back(std::chrono::duration<double>(Clock::now() - filled).count());
  }
  const double explore_s = Median(explore), update_s = Median(update);
  std::printf("ppo_explore steps_per_s=%.0f\n", config.rollout_steps / explore_s);
  std::printf(
      "ppo_update rollout=%d epochs=%d minibatch=%d seconds_per_update=%.4f samples_per_s=%.0f\n",
      config.rollout_steps, config.epochs, config.minibatch_size, update_s,
      double(config.rollout_steps) * config.epochs / update_s);
}

void BenchSsrl() {
  SsrlConfig config;
  Ssrl<float> ssrl(kObs, kAct, config, 3);
  Eigen::MatrixXf s = Eigen::MatrixXf::Random(kObs, 300), a = Eigen::MatrixXf::Random(kAct, 300);
  double r = 0.0;
  ssrl.EndEpisode(s, a, r);
  const double seconds = MedianSeconds([&] { ssrl.EndEpisode(s, a, r -= 1.0); });
  std::printf("ssrl_episode_update updates=%d batch=%d seconds=%.5f\n", config.updates_per_episode,
              config.batch_size, seconds);
}

}  // namespace
}  // namespace serl

int main() {
  serl::FlushSubnormalsOnThisThread();
  serl::BenchPpo();
  serl::BenchSsrl();
  return 0;
}
