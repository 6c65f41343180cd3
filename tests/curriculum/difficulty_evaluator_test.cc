#include "serl/curriculum/difficulty_evaluator.h"

#include <catch2/catch.hpp>

namespace serl {
namespace {

constexpr EpisodeLabel S = EpisodeLabel::kSuccess;
constexpr EpisodeLabel F = EpisodeLabel::kFailure;
constexpr EpisodeLabel X = EpisodeLabel::kSeriousFailure;

void Feed(DifficultyEvaluator& e, std::initializer_list<EpisodeLabel> labels) {
  for (EpisodeLabel l : labels) e.RecordTraining(l);
}

TEST_CASE("Evaluation needs a full window without SF and with |F|/W under eta", "[curriculum]") {
  EvaluatorConfig config;  // W = 10, η = 0.1
  DifficultyEvaluator e(config);
  Feed(e, {S, S, S, S, S, S, S, S, S});
  CHECK_FALSE(e.CriteriaMet());  // 9 of 10: not full
  Feed(e, {S});
  CHECK(e.CriteriaMet());
  Feed(e, {F});  // one F in ten: 0.1 is not < 0.1
  CHECK_FALSE(e.CriteriaMet());
  Feed(e, {S, S, S, S, S, S, S, S, S});  // the F is now the oldest label
  CHECK(e.window().size() == 10);
  CHECK_FALSE(e.CriteriaMet());
  Feed(e, {S});  // and leaves the FIFO window
  CHECK(e.CriteriaMet());
  Feed(e, {X});
  CHECK_FALSE(e.CriteriaMet());
  config.eta = 0.25;
  DifficultyEvaluator tolerant(config);
  Feed(tolerant, {S, F, S, S, F, S, S, S, S, S});  // 0.2 < 0.25
  CHECK(tolerant.CriteriaMet());
  Feed(tolerant, {X});
  CHECK_FALSE(tolerant.CriteriaMet());
}

TEST_CASE("An evaluation passes at T*N successes, raises the level and empties the window",
          "[curriculum]") {
  EvaluatorConfig config;
  config.evaluation_goals = 20;
  config.pass_fraction = 0.85;  // 17 of 20
  CHECK(config.RequiredSuccesses() == 17);
  DifficultyEvaluator e(config);
  Feed(e, {S, S, S, S, S, S, S, S, S, S});
  e.BeginEvaluation();
  int recorded = 0;
  for (int k = 0; k < 20; ++k) {
    ++recorded;
    if (!e.RecordEvaluation(k < 3 ? F : S)) break;
  }
  CHECK(recorded == 20);
  CHECK(e.evaluation_successes() == 17);
  CHECK(e.FinishEvaluation() == EvaluationOutcome::kPassed);
  CHECK(e.level() == 1);
  CHECK(e.window().empty());
  CHECK_FALSE(e.CriteriaMet());
}

TEST_CASE("An evaluation below T fails and keeps the level", "[curriculum]") {
  EvaluatorConfig config;
  config.evaluation_goals = 20;
  DifficultyEvaluator e(config);
  Feed(e, {S, S, S, S, S, S, S, S, S, S});
  e.BeginEvaluation();
  for (int k = 0; k < 20; ++k) e.RecordEvaluation(k < 4 ? F : S);  // 16 of 20
  CHECK(e.FinishEvaluation() == EvaluationOutcome::kFailed);
  CHECK(e.level() == 0);
  CHECK(e.CriteriaMet());  // the paper's reading: evaluate again while the criteria hold
  config.clear_window_after_failure = true;
  DifficultyEvaluator patient(config);
  Feed(patient, {S, S, S, S, S, S, S, S, S, S});
  patient.BeginEvaluation();
  patient.RecordEvaluation(F);
  for (int k = 1; k < 20; ++k) patient.RecordEvaluation(k < 4 ? F : S);
  CHECK(patient.FinishEvaluation() == EvaluationOutcome::kFailed);
  CHECK(patient.window().empty());
}

TEST_CASE("A serious failure aborts the evaluation at once", "[curriculum]") {
  DifficultyEvaluator e(EvaluatorConfig{});
  Feed(e, {S, S, S, S, S, S, S, S, S, S});
  e.BeginEvaluation();
  CHECK(e.RecordEvaluation(S));
  CHECK(e.RecordEvaluation(S));
  CHECK_FALSE(e.RecordEvaluation(X));
  CHECK(e.evaluation_episodes() == 3);
  CHECK(e.FinishEvaluation() == EvaluationOutcome::kAborted);
  CHECK(e.level() == 0);
  CHECK(ToString(EvaluationOutcome::kAborted) == "SF-aborted");
}

}  // namespace
}  // namespace serl
