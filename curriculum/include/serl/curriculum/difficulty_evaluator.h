#pragma once

#include <boost/circular_buffer.hpp>
#include <string>
#include <vector>

#include "serl/curriculum/episode_classifier.h"

namespace serl {

struct EvaluatorConfig {
  int window{10};              // W (Table I)
  double eta{0.1};             // η (Table I): evaluate only when |W^F| / |W| < η
  int evaluation_goals{40};    // N; 20 goals are noisy (docs/design.md "Evaluations"), so 40
  double pass_fraction{0.85};  // T (Table I): pass when successes ≥ T · N
  // After a failed evaluation, wait for a fresh window (true) or evaluate again as soon as the
  // criteria hold, which the paper's condensed sequences of evaluations suggest (false).
  bool clear_window_after_failure{false};

  bool Validate(std::string* error) const;
  int RequiredSuccesses() const;
};

enum class EvaluationOutcome { kPassed, kFailed, kAborted };
std::string_view ToString(EvaluationOutcome outcome);  // "S", "F", "SF-aborted"

// The Evaluator of paper §III-A: a FIFO window of the last W training labels that triggers an
// evaluation when it is full, holds no SF and its failure ratio is under η; during an
// evaluation it counts the results of N goals, aborts at the first SF, and passes at T·N
// successes. A pass empties the window and raises the level.
class DifficultyEvaluator {
 public:
  explicit DifficultyEvaluator(const EvaluatorConfig& config);

  void RecordTraining(EpisodeLabel label);
  // The evaluation criteria of §III-A on the current window.
  bool CriteriaMet() const;

  // One evaluation: Begin, then Record each goal's label while it returns true (false: the
  // evaluation is over, either aborted by an SF or decided), then Finish.
  void BeginEvaluation();
  bool RecordEvaluation(EpisodeLabel label);
  EvaluationOutcome FinishEvaluation();
  int evaluation_successes() const { return successes_; }
  int evaluation_episodes() const { return episodes_; }

  int level() const { return level_; }
  const boost::circular_buffer<EpisodeLabel>& window() const { return window_; }
  const EvaluatorConfig& config() const { return config_; }
  // The window as letters, oldest first ("SSFS..."), for progress lines.
  std::string WindowText() const;

  // For checkpoints.
  void Restore(int level, const std::vector<EpisodeLabel>& window);

 private:
  EvaluatorConfig config_;
  boost::circular_buffer<EpisodeLabel> window_;
  int level_{0};
  bool in_evaluation_{false};
  bool aborted_{false};
  int successes_{0};
  int episodes_{0};
};

}  // namespace serl
