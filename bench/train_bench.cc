// The real training loop (serl train) of a preset on the ODE robot, seed 1, for a fixed number
// of episodes, once per thread count, one line each for scripts, then where the time went:
//   train sim=ode preset=ours threads=T episodes=E steps=N seconds=S steps_per_s=R
//   split threads=T environment=..% acting=..% replay=..% critic=..% actor=..% optimizer=..%
//         logging=..% evaluations=..% test_protocol=..%
// Usage: train_bench [episodes (100)] [preset (ours)] [threads... (1 2)]
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_args.h"
#include "bench_training.h"
#include "serl/agents/float_environment.h"
#include "serl/training/time_split.h"

int main(int argc, char** argv) {
  using namespace serl;
  const BenchArgs args(argc, argv,
                       "usage: train_bench [episodes (100)] [preset (ours)] [threads... (1 2)]");
  const int episodes = args.Integer(1, "episodes", 100, 1, 1000000);
  const std::string preset = args.Word(2, "ours");
  std::vector<int> thread_counts;
  for (int a = 3; a <= args.count(); ++a)
    thread_counts.push_back(args.Integer(a, "threads", 1, 1, 64));
  if (thread_counts.empty()) thread_counts = {1, 2};
  FlushSubnormalsOnThisThread();
  for (const int threads : thread_counts) {
    TimeSplit split;
    BenchRun run;
    try {
      run = TrainForBench(preset, episodes, threads, &split);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "train_bench: %s\n", e.what());
      return 1;
    }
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
