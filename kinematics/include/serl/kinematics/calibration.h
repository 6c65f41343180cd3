#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "serl/kinematics/motion_log.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// Which wheel parameters a calibration fits; the others keep the start robot file's values.
struct CalibrationFit {
  bool radius{true};        // r_i
  bool position{true};      // x_i, y_i
  bool steer_offset{true};  // δ_i
};

// What the fit compares with the pose log (kinematics/README.md): the body's motion predicted by
// forward kinematics from all four wheels (K7), each wheel's own track (K9), or both; or only
// the tracks of wheels while they coast (K9's coasting form: on a robot that slips, the one
// residual that a wrong robot file does not bias). kAuto: kCoast where the logs hold coasting
// wheels (the trail excitation), else kBoth.
enum class CalibrationResidual { kBody, kWheel, kBoth, kCoast, kAuto };

// kinematics/README.md eqs. (K7), (K9). Residuals are scaled so that position_scale_m of position
// and angle_scale_rad of heading weigh the same; the Huber threshold is in those units.
struct CalibrationOptions {
  CalibrationFit fit;
  CalibrationResidual residual{CalibrationResidual::kAuto};
  double window_s{1.0};           // measured and predicted motion compared over windows this long
  double position_scale_m{0.01};  // 1 cm ...
  double angle_scale_rad{0.01};   // ... weighs as much as 0.01 rad
  double huber_threshold{3.0};    // windows off by more than 3 units count linearly (slip, bumps)
  // (K9): a wheel's sideways slip over one window (1σ), added in quadrature to position_scale_m
  // across its rolling direction.
  double lateral_slip_m{0.01};
  // Priors (1σ) on how far the true robot is from the start file. A symmetric 4WS4WD robot
  // driven with consistent wheels shows only 9 of the 16 wheel parameters' combinations in its
  // motion (kinematics/README.md, K7); the priors hold the other combinations at the start values,
  // and a parameter that the logs do not remove half of the prior variance of is not excited and
  // keeps its start value.
  double radius_prior{0.05};            // fraction of r_i
  double position_prior_m{0.02};        // x_i, y_i
  double steer_offset_prior_rad{0.05};  // δ_i, about 3°
  // Bounds of the fit and of the global search. Steering offsets are angles: unbounded for
  // Ceres, searched over [−π, π).
  double radius_range{0.3};       // r_i within ±30% of the start
  double position_range_m{0.15};  // x_i, y_i within ±15 cm of the start
  int max_iterations{200};
  // --global: NLopt's controlled random search (CRS2 with local mutation, bounded,
  // derivative-free) over the ranges picks the start that Ceres then refines.
  bool global{false};
  int global_evaluations{30000};
  std::uint64_t seed{1};

  bool Validate(std::string* error) const;
};

std::string_view ToString(CalibrationResidual residual);
// False if `name` is not one of the ToString values ("body", "wheel", "both").
bool Parse(std::string_view name, CalibrationResidual* residual);

// One fitted quantity, named as in the robot file ("wheels.fl.radius_m").
struct CalibratedParameter {
  std::string name;
  double start{0.0};
  double calibrated{0.0};
  double stddev{0.0};  // 1σ from ceres::Covariance; the prior's if not excited; 0 if not fitted
  double information{0.0};  // share of its prior variance the logs remove: 1 − (σ/σ_prior)²
  bool fitted{false};       // asked for by CalibrationFit
  bool excited{false};      // information ≥ 0.5; else it keeps its start value
};

// Root mean square over windows of the position error (m) and the heading error (rad).
struct ResidualRms {
  double position_m{0.0};
  double heading_rad{0.0};
};

// One window's error before (start parameters) and after the fit, for the residual plot.
struct WindowError {
  std::string source;
  double t_s{0.0};  // window centre
  double before_m{0.0}, before_rad{0.0};
  double after_m{0.0}, after_rad{0.0};
};

// One coasting wheel's track over one window (K9, coasting form): its error along the wheel.
struct CoastingTrackError {
  std::string source;
  double t_s{0.0};  // window centre
  std::size_t wheel{0};
  double before_m{0.0}, after_m{0.0};
  double length_m{0.0};  // how far the wheel rolled in the window (the calibrated radius)
};

struct CalibrationReport {
  CalibrationResidual residual{CalibrationResidual::kBoth};  // the one used (kAuto resolved)
  std::size_t window_count{0};
  RobotParams calibrated;
  std::vector<CalibratedParameter> parameters;  // the 16 wheel parameters, robot-file order
  ResidualRms before, after;
  // Fit quality: the pose sensor's noise estimated from the logs, what it alone leaves in the
  // window residual, and whether `after` stays within kUnexplainedFactor of that (else a
  // warning: slip, a bad column or a wrong robot file; `serl calibrate --strict` then refuses).
  ResidualRms pose_noise, explained;
  bool explains_logs{true};
  std::string solver_summary;  // Ceres' one-line report
  std::string global_summary;  // NLopt's outcome; empty without global
  // Directions of the fitted parameters (prior-normalized) whose σ the logs halve, of all.
  int determined_combinations{0};
  int fitted_combinations{0};
  std::vector<std::string> warnings;
  std::vector<WindowError> windows;  // (K7), windows in which all four wheels drive
  // Every (window, wheel) in which the wheel coasts throughout, and the RMS of their errors
  // before and after; with kCoast the fit quality is judged on it, against the larger of what
  // the pose noise explains (√2 σ: two noisy ends) and what a real tyre's compliance leaves
  // (kComplianceFraction of the tracks' RMS length).
  std::vector<CoastingTrackError> coasting_tracks;
  double coasting_before_m{0.0}, coasting_after_m{0.0}, coasting_explained_m{0.0};
  double coasting_compliance_m{0.0};
};

// The share of a coasting wheel's travel that a model with the right parameters may still miss
// it by: a tyre that gives under the load (its rolling radius shifting with load and speed) and
// scrubs a little. 0.2% of the track, 2 mm per metre: a radius wrong by 0.2% (0.2 mm on a 0.1 m
// wheel) or a fitted wheel read from the wrong column leaves far more; measured on ODE robots
// calibrated to 0.01%, what remains is 0.02-0.07% of the track (docs/calibration.md).
inline constexpr double kComplianceFraction = 2e-3;

// A fit whose residual exceeds what the logs' noise explains by more than this does not explain
// the logs.
inline constexpr double kUnexplainedFactor = 3.0;

// Fits the wheel parameters of `start` to `logs` (eq. K7). Throws std::invalid_argument naming
// the logs when they hold too little motion for the parameters asked for.
CalibrationReport Calibrate(const RobotParams& start, const std::vector<MotionLog>& logs,
                            const CalibrationOptions& options);

}  // namespace serl
