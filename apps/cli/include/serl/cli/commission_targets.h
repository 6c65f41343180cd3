#pragma once

// The deploy targets of `serl commission` as the calibrated kinematic model sees them
// (docs/commissioning.md "The stages"): whether a first run is followed by a second, and which
// of two candidates ships.

namespace serl {

// A candidate's figures on the comparison's goals in the calibrated kinematic model.
struct InModelFigures {
  double success_rate{0.0};
  double reversals_per_episode{0.0};
  double time_ratio{0.0};  // median steps to the goal over the tuned analytic law's
};

// A run whose best model reaches less than this on the goal set in the model trains on, half
// its first episodes at a time, up to --most-episodes: CAPS slows learning, and on one robot
// of four an 80-episode run never passed its first level (87% in the model, 82% on ODE).
inline constexpr double kModelSuccessTarget = 0.99;
// A shipped candidate's reversals and time in the model were 2-4 fewer and 0-0.02x less than on
// ODE for the default robot (docs/commissioning.md), so the model asks a margin below the
// targets of <= 20 reversals and <= 1.15x the tuned law's median time.
inline constexpr double kModelReversalTarget = 16.0;
inline constexpr double kModelTimeRatioTarget = 1.12;

// How far from the reversal and the time target: the larger of the two ratios (1: at them).
double ShortfallInModel(const InModelFigures& figures);

// Below the success target, or beyond the reversal or the time target. A first run that misses
// one is followed by a second run, the next seed's: seeds swing, and the model ranks two
// candidates as ODE does (docs/commissioning.md "A wider stop, now that the sensor confirms
// it"). Until the stop widened only a run at more than 1.5 times a target had one; with the
// 0.8 stop a run of the 80 kg robot came in under that in the model and shipped with 34.6
// reversals on ODE, where its second run met every target.
bool MissesTargetsInModel(const InModelFigures& figures);

// The more successful in the model, then the nearer the reversal and time targets.
bool BetterInModel(const InModelFigures& a, const InModelFigures& b);

}  // namespace serl
