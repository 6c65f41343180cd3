#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace serl {

// Moving averages over `window` episodes of a run's episodes.csv: training success (%) and
// return, per episode, with the environment steps taken by its end (what a robot pays).
struct MovingAverages {
  std::vector<double> episode, env_steps, success, ret;
};
MovingAverages TrainingCurve(const std::filesystem::path& run, int window);

// The gnuplot commands of Fig. 4a, every evaluation of the runs (a row each, named): passed,
// failed, aborted by a serious failure; its data file goes into `data`.
std::string EvaluationsFigure(
    const std::vector<std::pair<std::string, std::filesystem::path>>& runs,
    const std::filesystem::path& data, const std::string& png);

// The figures of `dirs` (training run directories; several compare agents) as PNG in `out`
// (docs/commands.md "plot", docs/sweeps.md): learning_curve.png (success and return, moving average
// over `window` episodes), fig4a_evaluations.png, fig4b_test_success.png (every saved model),
// fig5_ccdf.png (the best models) and trajectories.png (the first run's best model on 16 test
// goals).
void RenderRunFigures(const std::vector<std::filesystem::path>& dirs, const std::string& out,
                      int window);

}  // namespace serl
