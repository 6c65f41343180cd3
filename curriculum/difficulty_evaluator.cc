#include "serl/curriculum/difficulty_evaluator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "serl/base/enum_names.h"
#include "serl/base/validate.h"

namespace serl {

bool EvaluatorConfig::Validate(std::string* error) const {
  return CheckInRange(error, "window", window, 1, 1e6) &&
         CheckInRange(error, "eta", eta, 0.0, 1.0) &&
         CheckInRange(error, "evaluation_goals", evaluation_goals, 1, 1e6) &&
         CheckInRange(error, "pass_fraction", pass_fraction, 0.0, 1.0);
}

int EvaluatorConfig::RequiredSuccesses() const {
  // ≥ T·N successes; the small slack keeps 0.85 · 40 = 34 from rounding up to 35.
  return static_cast<int>(std::ceil(pass_fraction * evaluation_goals - 1e-9));
}

namespace {

constexpr EnumNames<EvaluationOutcome, 3> kOutcomeNames{
    {{EvaluationOutcome::kPassed, "S"},
     {EvaluationOutcome::kFailed, "F"},
     {EvaluationOutcome::kAborted, "SF-aborted"}}};

}  // namespace

std::string_view ToString(EvaluationOutcome outcome) { return NameOf(kOutcomeNames, outcome); }

DifficultyEvaluator::DifficultyEvaluator(const EvaluatorConfig& config)
    : config_(config), window_(config.window) {}

void DifficultyEvaluator::RecordTraining(EpisodeLabel label) { window_.push_back(label); }

bool DifficultyEvaluator::CriteriaMet() const {
  if (!window_.full()) return false;
  const auto count = [this](EpisodeLabel l) {
    return std::count(window_.begin(), window_.end(), l);
  };
  return count(EpisodeLabel::kSeriousFailure) == 0 &&
         static_cast<double>(count(EpisodeLabel::kFailure)) / window_.size() < config_.eta;
}

void DifficultyEvaluator::BeginEvaluation() {
  in_evaluation_ = true;
  aborted_ = false;
  successes_ = 0;
  episodes_ = 0;
}

bool DifficultyEvaluator::RecordEvaluation(EpisodeLabel label) {
  if (!in_evaluation_) throw std::logic_error("RecordEvaluation outside an evaluation");
  ++episodes_;
  if (label == EpisodeLabel::kSuccess) ++successes_;
  if (label == EpisodeLabel::kSeriousFailure) aborted_ = true;
  // Over at the first SF or after N goals; a pass needs all N to run, since any of them could
  // still be a serious failure.
  return !aborted_ && episodes_ < config_.evaluation_goals;
}

EvaluationOutcome DifficultyEvaluator::FinishEvaluation() {
  in_evaluation_ = false;
  if (aborted_) {
    if (config_.clear_window_after_failure) window_.clear();
    return EvaluationOutcome::kAborted;
  }
  if (successes_ >= config_.RequiredSuccesses()) {
    ++level_;
    window_.clear();
    return EvaluationOutcome::kPassed;
  }
  if (config_.clear_window_after_failure) window_.clear();
  return EvaluationOutcome::kFailed;
}

std::string DifficultyEvaluator::WindowText() const {
  std::string text;
  for (EpisodeLabel l : window_) text += l == EpisodeLabel::kSeriousFailure ? "X" : ToString(l);
  return text;
}

void DifficultyEvaluator::Restore(int level, const std::vector<EpisodeLabel>& window) {
  level_ = level;
  window_.clear();
  for (EpisodeLabel l : window) window_.push_back(l);
}

}  // namespace serl
