#include "bench_training.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "serl/io/csv_table.h"
#include "serl/io/data_paths.h"
#include "serl/io/robot_file.h"
#include "serl/training/trainer.h"

namespace serl {

BenchRun TrainForBench(const std::string& preset, int episodes, int threads, TimeSplit* split) {
  std::string pattern = (std::filesystem::temp_directory_path() / "serl-bench-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  BenchRun run;
  run.dir = std::filesystem::path(pattern) / "run";
  run.config = LoadPreset(preset);
  run.config.sim = "ode";
  run.config.seed = 1;
  run.config.episodes = episodes;
  run.config.training.threads = threads;
  const RobotParams robot = LoadRobotFile(ResolveDataPath(run.config.robot));
  std::ostringstream quiet;
  TrainOptions options{run.dir.string(), false, "bench", split, /*test_models=*/false};
  Train(run.config, robot, options, quiet);
  const CsvTable episodes_csv = CsvTable::Read((run.dir / "episodes.csv").string());
  run.steps = static_cast<long long>(episodes_csv.Number(episodes_csv.rows() - 1, "env_steps"));
  return run;
}

}  // namespace serl
