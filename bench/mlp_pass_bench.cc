// One forward pass of the paper's actor (22-512-256-12, tanh) through the TD3 lanes, on one
// thread and split by samples over two, with the weights in the caches or first evicted by a
// 64 MB sweep (as in training, where the six networks, their gradients and Adam's moments,
// ~10 MB, pass through the caches between two uses of a network). One line per case:
//   mlp_pass batch=32 weights=cached threads=1 us=N
//   mlp_pass batch=32 weights=evicted speedup_2_threads=X
// Usage: mlp_pass_bench [repetitions (2000)]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench_args.h"
#include "serl/agents/float_environment.h"
#include "serl/agents/lane_pool.h"
#include "serl/agents/mlp.h"

namespace serl {
namespace {

using Clock = std::chrono::steady_clock;

// Reads one float per cache line of a buffer larger than the last-level cache.
float Evict(const std::vector<float>& junk) {
  float sum = 0.0f;
  for (std::size_t k = 0; k < junk.size(); k += 16) sum += junk[k];
  return sum;
}

// Microseconds per pass: the whole batch on the caller (threads 1) or each lane's samples.
double TimePass(Mlp<float>& net, const Eigen::MatrixXf& x, int threads, bool evict,
                int repetitions) {
  LanePool lanes(threads);
  std::vector<float> junk(evict ? (64u << 20) / sizeof(float) : 0, 1.0f);
  volatile float sink = 0.0f;
  double seconds = 0.0;
  for (int r = 0; r < repetitions; ++r) {
    if (evict) sink = sink + Evict(junk);
    net.SetInput(x);
    lanes.Run([](int) {});  // the worker slept through the sweep: wake it outside the timing
    const auto start = Clock::now();
    if (threads == 1) {
      net.ForwardSamples(net.LaneSamples(Mlp<float>::kAllSamples));
    } else {
      lanes.Run([&](int lane) { net.ForwardSamples(net.LaneSamples(lane)); });
    }
    seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }
  return seconds / repetitions * 1e6;
}

}  // namespace
}  // namespace serl

int main(int argc, char** argv) {
  using namespace serl;
  const BenchArgs args(argc, argv, "usage: mlp_pass_bench [repetitions (2000)]");
  const int repetitions = args.Integer(1, "repetitions", 2000, 10, 100000000);
  FlushSubnormalsOnThisThread();
  Rng rng(1);
  Mlp<float> actor({22, 512, 256, 12}, OutputActivation::kTanh);
  actor.InitPyTorchDefault(rng);
  for (int batch : {32, 256}) {
    Eigen::MatrixXf x(22, batch);
    for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = float(2 * Uniform01(rng) - 1);
    for (bool evict : {false, true}) {
      const char* weights = evict ? "evicted" : "cached";
      const int reps = evict ? repetitions / 10 : repetitions;  // the sweep dominates the time
      double us[2];
      for (int threads = 1; threads <= 2; ++threads) {
        us[threads - 1] = TimePass(actor, x, threads, evict, reps);
        std::printf("mlp_pass batch=%d weights=%s threads=%d us=%.1f\n", batch, weights, threads,
                    us[threads - 1]);
      }
      std::printf("mlp_pass batch=%d weights=%s speedup_2_threads=%.2f\n", batch, weights,
                  us[0] / us[1]);
      std::fflush(stdout);
    }
  }
  return 0;
}
