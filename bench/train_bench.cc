// The real training loop (serl train) of a preset on the ODE robot, seed 1, for a fixed number
// of episodes, once per thread count, one line each for scripts, then where the time went:
//   train sim=ode preset=ours threads=T episodes=E steps=N seconds=S steps_per_s=R
//   split threads=T environment=..% acting=..% replay=..% critic=..% actor=..% optimizer=..%
//         logging=..% evaluations=..% test_protocol=..%
// Usage: train_bench [episodes (100)] [preset (ours)] [threads... (1 2)]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_training.h"
#include "serl/agents/float_environment.h"
#include "serl/training/time_split.h"

int main(int argc, char** argv) {
  using namespace serl;
  FlushSubnormalsOnThisThread();
  const int episodes = argc > 1 ? std::atoi(argv[1]) : 100;
  const std::string preset = argc > 2 ? argv[2] : "ours";
  std::vector<int> thread_counts;
  for (int a = 3; a < argc; ++a) thread_counts.push_back(std::atoi(argv[a]));
  if (thread_counts.empty()) thread_counts = {1, 2};
  for (const int threads : thread_counts) {
    TimeSplit split;
    const BenchRun run = TrainForBench(preset, episodes, threads, &split);
    const double seconds = split.total_seconds();
    std::printf(
        "train sim=ode preset=%s threads=%d episodes=%d steps=%lld seconds=%.1f "
        "steps_per_s=%.0f\n",
        preset.c_str(), threads, episodes, run.steps, seconds, run.steps / seconds);
    std::printf("split threads=%d %s\n", threads, split.Percentages().c_str());
    std::fflush(stdout);
    std::filesystem::remove_all(run.dir.parent_path());
  }
  return 0;
}
