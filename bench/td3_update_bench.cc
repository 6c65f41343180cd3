// TD3 gradient updates per second at the paper's sizes (hidden 512-256, action 12, the
// training observation of 22 values), on one and on two threads, lines for scripts:
//   td3_update batch=32 delay=2 threads=1 updates_per_s=N gflops=G
//   td3_update batch=32 delay=2 speedup_2_threads=X (shared lines: evicted or kept; core
//   round trip N ns)
//
// The networks, optimizer moments and replay buffer come from a real training run (the ours
// preset on the ODE robot, seed 1, `warm-up episodes` episodes), restored from its checkpoint:
// random data would not produce what training produces (dead units, subnormal moments), and a
// benchmark on it once hid where training spent half its time.
//
// GFLOP/s counts the matrix products an update performs (2·m·k·n each): target actor and twin
// target critics forward; both critics forward and backward (weights and inputs); every
// `delay` updates the actor forward, critic 1 forward and backward, actor backward. Sampling
// from the prioritized buffer and the priority update are inside the timing.
// Usage: td3_update_bench [seconds per configuration (10)] [warm-up episodes (60)]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include "bench_args.h"
#include "bench_training.h"
#include "serl/agents/checkpoint.h"
#include "serl/agents/float_environment.h"
#include "serl/agents/replay_buffer.h"
#include "serl/agents/td3.h"
#include "serl/dynamics/pose_regulation_env.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/evaluation/test_protocol.h"
#include "serl/io/atomic_file.h"
#include "serl/io/data_paths.h"
#include "serl/io/robot_file.h"

namespace serl {
namespace {

// Multiply-adds of one sample through a network forward (backward is twice this).
double ForwardMacs(const std::vector<int>& sizes) {
  double macs = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) macs += double(sizes[l]) * sizes[l + 1];
  return macs;
}

double FlopsPerUpdate(int obs, int act, const Td3Config& c, int batch, int delay) {
  const double a = ForwardMacs(LayerSizes(obs, c.actor_hidden, act));
  const double q = ForwardMacs(LayerSizes(obs + act, c.critic_hidden, 1));
  const double targets = a + 2 * q;
  const double critics = 2 * (q + 2 * q);
  const double actor_step = a + q + 2 * q + 2 * a;
  return 2.0 * batch * (targets + critics + actor_step / delay);
}

struct Trained {
  TrainConfig config;
  int obs_dim;
  Sections checkpoint;
  std::string name;
};

// An agent and its replay buffer restored from the warm-up run, updating on `threads` threads.
class Updater {
 public:
  Updater(const Trained& trained, const Td3Config& config, int threads)
      : td3_(trained.obs_dim, kActionSize, config, 1, threads, SharedLines::kMeasure),
        replay_(trained.obs_dim, kActionSize, trained.config.replay, 2) {
    RestoreSection(trained.checkpoint, trained.name, &td3_);
    RestoreSection(trained.checkpoint, trained.name, &replay_);
  }
  bool evicts_shared_lines() const { return td3_.evicts_shared_lines(); }
  void Update() {
    replay_.Sample(td3_.config().batch_size, &sample_);
    td3_.Update(sample_);
    replay_.UpdatePriorities(sample_.indices, td3_.td_errors());
  }

 private:
  Td3<float> td3_;
  ReplayBuffer<float> replay_;
  TransitionBatch<float> sample_;
};

// Nanoseconds for a cache line to go from one core to the other and back (median of 20 000
// round trips between the caller and a second thread). On the shared 2-core VM this changes
// from minute to minute as the hypervisor places the two virtual CPUs (97–400 ns seen): near
// 100 ns the cores share a cache, near 400 they do not, and the two-thread speedup follows.
double CoreRoundTripNs() {
  std::atomic<int> ball{0};
  constexpr int kTrips = 20000;
  std::thread other([&] {
    for (int k = 1; k <= kTrips; ++k) {
      while (ball.load(std::memory_order_acquire) != 2 * k - 1) {
      }
      ball.store(2 * k, std::memory_order_release);
    }
  });
  std::vector<double> ns;
  ns.reserve(kTrips);
  for (int k = 1; k <= kTrips; ++k) {
    const auto start = std::chrono::steady_clock::now();
    ball.store(2 * k - 1, std::memory_order_release);
    while (ball.load(std::memory_order_acquire) != 2 * k) {
    }
    ns.push_back(
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count());
  }
  other.join();
  std::nth_element(ns.begin(), ns.begin() + kTrips / 2, ns.end());
  return ns[kTrips / 2];
}

double Median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

// One and two threads timed in alternating slices (five each), so that both see the same
// machine: it is shared, and its speed drifts by ±30% over a minute.
void Run(const Trained& trained, int batch, int delay, double seconds) {
  Td3Config config = trained.config.td3;
  config.batch_size = batch;
  config.policy_delay = delay;
  Updater one(trained, config, 1), two(trained, config, 2);
  Updater* updaters[2] = {&one, &two};
  using Clock = std::chrono::steady_clock;
  std::vector<double> rates[2];
  for (Updater* u : updaters)
    for (int k = 0; k < 2 * delay; ++k) u->Update();  // warm up: workspaces, caches
  for (int slice = 0; slice < 10; ++slice) {
    Updater& u = *updaters[slice % 2];
    const auto start = Clock::now();
    int updates = 0;
    double elapsed = 0.0;
    // Whole actor periods, so that delay 125 is measured with its share of actor updates.
    do {
      for (int k = 0; k < delay; ++k) u.Update();
      updates += delay;
      elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    } while (elapsed < seconds / 10);
    rates[slice % 2].push_back(updates / elapsed);
  }
  const double flops = FlopsPerUpdate(trained.obs_dim, kActionSize, config, batch, delay);
  for (int t = 0; t < 2; ++t) {
    const double per_s = Median(rates[t]);
    std::printf(
        "td3_update batch=%d delay=%d threads=%d updates_per_s=%.0f gflops=%.1f"
        " (median of 5; range %.0f-%.0f)\n",
        batch, delay, t + 1, per_s, per_s * flops * 1e-9,
        *std::min_element(rates[t].begin(), rates[t].end()),
        *std::max_element(rates[t].begin(), rates[t].end()));
  }
  std::printf(
      "td3_update batch=%d delay=%d speedup_2_threads=%.2f (shared lines: %s; core round trip "
      "%.0f ns)\n",
      batch, delay, Median(rates[1]) / Median(rates[0]),
      two.evicts_shared_lines() ? "evicted" : "kept", CoreRoundTripNs());
  std::fflush(stdout);
}

}  // namespace
}  // namespace serl

int main(int argc, char** argv) {
  using namespace serl;
  const BenchArgs args(argc, argv,
                       "usage: td3_update_bench [seconds per configuration (10)] [warm-up "
                       "episodes (60)]");
  const double seconds = args.Number(1, "seconds per configuration", 10.0, 0.1, 3600.0);
  const int warmup_episodes = args.Integer(2, "warm-up episodes", 60, 1, 100000);
  FlushSubnormalsOnThisThread();
  Eigen::setNbThreads(1);
  const BenchRun run = TrainForBench("ours", warmup_episodes, 1, nullptr);
  Trained trained;
  trained.config = run.config;
  trained.name = (run.dir / "checkpoint.ckpt").string();
  trained.checkpoint = UnpackSections(ReadFile(trained.name), "CKPT", trained.name);
  trained.obs_dim =
      MakeEnvironment(run.config, LoadRobotFile(ResolveDataPath(run.config.robot)), SimKind::kOde)
          .ObservationSize();
  std::printf("state: ours on ODE, seed 1, after %d episodes (%lld steps)\n", warmup_episodes,
              run.steps);
  for (const auto& [batch, delay] :
       {std::pair{32, 2}, std::pair{32, 125}, std::pair{256, 2}, std::pair{256, 125}})
    serl::Run(trained, batch, delay, seconds);
  std::filesystem::remove_all(run.dir.parent_path());
  return 0;
}
