#include "serl/kinematics/calibration.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "fit_problem.h"
#include "global_start.h"
#include "log_noise.h"
#include "serl/base/enum_names.h"
#include "serl/base/validate.h"
#include "serl/kinematics/angle.h"

namespace serl {
namespace {

using calibration::BlockKind;
using calibration::FitProblem;
using calibration::kNumParameters;
using calibration::kParametersPerWheel;
using calibration::MotionWindow;
using calibration::ParameterBounds;
using calibration::ParameterVector;
using calibration::ResidualWeights;
using calibration::WheelTrackResidual;
using calibration::WindowResidual;

constexpr EnumNames<CalibrationResidual, 5> kResidualNames{{{CalibrationResidual::kBody, "body"},
                                                            {CalibrationResidual::kWheel, "wheel"},
                                                            {CalibrationResidual::kBoth, "both"},
                                                            {CalibrationResidual::kCoast, "coast"},
                                                            {CalibrationResidual::kAuto, "auto"}}};

// θ's slots named as the robot file's keys (kinematics/calibration/window_residual.h layout).
constexpr std::string_view kSlotKeys[kParametersPerWheel] = {"x_m", "y_m", "radius_m",
                                                             "steer_offset_rad"};

// A parameter is excited when the logs remove at least half of its prior variance.
constexpr double kExcitedInformation = 0.5;
// A combination of parameters is determined when the logs halve its prior σ.
constexpr double kDeterminedVarianceRatio = 0.25;
// How much wider the priors are during the global search than in the local fit.
constexpr double kGlobalPriorWidening = 10.0;
// Floor of the residual variance (residual units²): 0.1 mm, 0.1 mrad per window, so that
// noise-free synthetic logs do not make the weights explode.
constexpr double kMinResidualVariance = 1e-4;

int Slot(int k) { return k % kParametersPerWheel; }
std::size_t WheelOf(int k) { return static_cast<std::size_t>(k / kParametersPerWheel); }

std::string ParameterName(int k) {
  return "wheels." + std::string(kWheelNames[WheelOf(k)]) + "." + std::string(kSlotKeys[Slot(k)]);
}

ParameterVector Pack(const RobotParams& robot) {
  ParameterVector theta;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const WheelGeometry& g = robot.wheels[i];
    double* w = theta.data() + kParametersPerWheel * i;
    w[calibration::kX] = g.position_m.x();
    w[calibration::kY] = g.position_m.y();
    w[calibration::kRadius] = g.radius_m;
    w[calibration::kSteerOffset] = g.steer_offset_rad;
  }
  return theta;
}

RobotParams Unpack(const RobotParams& base, const ParameterVector& theta) {
  RobotParams robot = base;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const double* w = theta.data() + kParametersPerWheel * i;
    WheelGeometry& g = robot.wheels[i];
    g.position_m = {w[calibration::kX], w[calibration::kY]};
    g.radius_m = w[calibration::kRadius];
    g.steer_offset_rad = WrapAngle(w[calibration::kSteerOffset]);
  }
  return robot;
}

bool Fitted(const CalibrationFit& fit, int k) {
  switch (Slot(k)) {
    case calibration::kX:
    case calibration::kY:
      return fit.position;
    case calibration::kRadius:
      return fit.radius;
    default:
      return fit.steer_offset;
  }
}

ParameterVector PriorSigma(const ParameterVector& start, const CalibrationOptions& options) {
  ParameterVector sigma;
  for (int k = 0; k < kNumParameters; ++k) {
    switch (Slot(k)) {
      case calibration::kX:
      case calibration::kY:
        sigma[k] = options.position_prior_m;
        break;
      case calibration::kRadius:
        sigma[k] = options.radius_prior * start[k];
        break;
      default:
        sigma[k] = options.steer_offset_prior_rad;
    }
  }
  return sigma;
}

// Bounds of the local fit: radii and positions within their ranges; offsets are angles and
// stay free. The global search needs a finite box: offsets over one turn.
ParameterBounds FitBounds(const ParameterVector& start, const CalibrationOptions& options,
                          bool for_global_search) {
  ParameterBounds b;
  for (int k = 0; k < kNumParameters; ++k) {
    if (Slot(k) == calibration::kSteerOffset) {
      const double inf = std::numeric_limits<double>::infinity();
      b.lower[k] = for_global_search ? -kPi : -inf;
      b.upper[k] = for_global_search ? kPi : inf;
    } else {
      const double range = Slot(k) == calibration::kRadius ? options.radius_range * start[k]
                                                           : options.position_range_m;
      b.lower[k] = start[k] - range;
      b.upper[k] = start[k] + range;
    }
  }
  return b;
}

std::string Sources(const std::vector<MotionLog>& logs) {
  std::string names;
  for (const MotionLog& log : logs) names += (names.empty() ? "" : ", ") + log.source;
  return names;
}

// Σ‖r‖² and the number of informative residuals of each kind (BlockKind) that `weights` uses.
struct ResidualSums {
  std::array<double, 3> sum{}, count{};

  double Count() const { return count[0] + count[1] + count[2]; }
};

ResidualSums SumSquares(const std::vector<MotionWindow>& windows, const CalibrationOptions& options,
                        const ResidualWeights& weights, const ParameterVector& theta) {
  ResidualSums sums;
  const double lateral_scale_m = calibration::LateralScale(options);
  calibration::ForEachBlock(
      windows, weights, [&](BlockKind kind, const MotionWindow& w, std::size_t wheel, double) {
        double r[3];
        if (kind == BlockKind::kBody)
          WindowResidual(w, options.position_scale_m, options.angle_scale_rad)(theta.data(), r);
        else
          WheelTrackResidual(w, wheel, options.position_scale_m, lateral_scale_m)(theta.data(), r);
        const int n = calibration::InformativeResiduals(kind);
        const auto k = static_cast<std::size_t>(kind);
        double squared = 0.0;  // the block's ‖r‖² first, then the kind's sum
        for (int j = 0; j < n; ++j) squared += r[j] * r[j];
        sums.sum[k] += squared;
        sums.count[k] += n;
      });
  return sums;
}

// Each kind's σ̂² = Σ‖r‖² / (m − n_share), its share of the free parameters in proportion to
// its residuals (no robust loss: outliers make it larger, the covariance more cautious); the
// weights are their inverses.
ResidualWeights NoiseWeights(const std::vector<MotionWindow>& windows,
                             const CalibrationOptions& options, const ParameterVector& theta,
                             std::size_t free_count) {
  const ResidualSums sums = SumSquares(windows, options, calibration::UnitWeights(options), theta);
  const double total = sums.Count();
  auto weight = [&](double sum, double count) {
    if (count == 0.0) return 0.0;
    const double dof = std::max(1.0, count - static_cast<double>(free_count) * count / total);
    return 1.0 / std::max(kMinResidualVariance, sum / dof);
  };
  auto of = [&](BlockKind kind) {
    const auto k = static_cast<std::size_t>(kind);
    return weight(sums.sum[k], sums.count[k]);
  };
  return {of(BlockKind::kBody), of(BlockKind::kWheel), of(BlockKind::kCoast)};
}

// Each coasting track's error (m) with the start and the calibrated parameters.
std::vector<CoastingTrackError> CoastingErrors(const std::vector<MotionWindow>& windows,
                                               const CalibrationOptions& options,
                                               const ParameterVector& before,
                                               const ParameterVector& after) {
  const double lateral_scale_m = calibration::LateralScale(options);
  std::vector<CoastingTrackError> errors;
  calibration::ForEachBlock(
      windows, {0.0, 0.0, 1.0}, [&](BlockKind, const MotionWindow& w, std::size_t wheel, double) {
        const WheelTrackResidual residual(w, wheel, options.position_scale_m, lateral_scale_m);
        double rb[2], ra[2];
        residual(before.data(), rb);
        residual(after.data(), ra);
        const double radius_m = calibration::UnpackWheels(after.data())[wheel].radius_m;
        errors.push_back({w.log->source, w.CentreTime(), wheel, rb[0] * options.position_scale_m,
                          ra[0] * options.position_scale_m, residual.rolled_rad() * radius_m});
      });
  return errors;
}

double CoastingRms(const std::vector<CoastingTrackError>& errors, bool after) {
  if (errors.empty()) return 0.0;
  double sum = 0.0;
  for (const CoastingTrackError& e : errors) sum += std::pow(after ? e.after_m : e.before_m, 2);
  return std::sqrt(sum / static_cast<double>(errors.size()));
}

// The posterior of a weighted problem over `free`: 1σ of each parameter, the share of its prior
// variance the logs removed, and how many prior-normalized directions they determine.
struct Posterior {
  bool computed{false};
  std::vector<double> stddev = std::vector<double>(kNumParameters, 0.0);
  std::vector<double> information = std::vector<double>(kNumParameters, 0.0);
  int determined_combinations{0};
};

Posterior PosteriorOf(FitProblem& problem, const std::vector<int>& free,
                      const ParameterVector& prior_sigma) {
  Posterior posterior;
  Eigen::MatrixXd covariance;
  if (!problem.Covariance(&covariance)) {
    for (int k : free) posterior.stddev[k] = std::numeric_limits<double>::quiet_NaN();
    return posterior;
  }
  posterior.computed = true;
  // In prior units: eigenvalues near 1 are combinations the logs say nothing about.
  Eigen::MatrixXd normalized = covariance;
  for (std::size_t a = 0; a < free.size(); ++a) {
    posterior.stddev[free[a]] = std::sqrt(covariance(a, a));
    for (std::size_t b = 0; b < free.size(); ++b)
      normalized(a, b) /= prior_sigma[free[a]] * prior_sigma[free[b]];
    posterior.information[free[a]] = 1.0 - normalized(a, a);
  }
  const Eigen::VectorXd ratios =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(normalized).eigenvalues();
  posterior.determined_combinations =
      static_cast<int>((ratios.array() < kDeterminedVarianceRatio).count());
  return posterior;
}

std::vector<WindowError> WindowErrors(const std::vector<MotionWindow>& windows,
                                      const CalibrationOptions& options,
                                      const ParameterVector& before, const ParameterVector& after) {
  std::vector<WindowError> errors;
  for (const MotionWindow& w : windows) {
    if (!w.AllDriven()) continue;  // (K3) of all four wheels does not hold there
    const WindowResidual residual(w, options.position_scale_m, options.angle_scale_rad);
    double rb[3], ra[3];
    residual(before.data(), rb);
    residual(after.data(), ra);
    errors.push_back({w.log->source, w.CentreTime(),
                      std::hypot(rb[0], rb[1]) * options.position_scale_m,
                      std::abs(rb[2]) * options.angle_scale_rad,
                      std::hypot(ra[0], ra[1]) * options.position_scale_m,
                      std::abs(ra[2]) * options.angle_scale_rad});
  }
  return errors;
}

ResidualRms Rms(const std::vector<WindowError>& errors, bool after) {
  double position = 0.0, heading = 0.0;
  for (const WindowError& e : errors) {
    position += std::pow(after ? e.after_m : e.before_m, 2);
    heading += std::pow(after ? e.after_rad : e.before_rad, 2);
  }
  const double n = static_cast<double>(errors.size());
  return {std::sqrt(position / n), std::sqrt(heading / n)};
}

}  // namespace

std::string_view ToString(CalibrationResidual residual) { return NameOf(kResidualNames, residual); }
bool Parse(std::string_view name, CalibrationResidual* residual) {
  return ValueOf(kResidualNames, name, residual);
}

bool CalibrationOptions::Validate(std::string* error) const {
  // A window compares odometry with the pose sensor; beyond a minute odometry's own drift is
  // what it would measure.
  return CheckInRange(error, "window_s", window_s, 1e-3, 60.0) &&
         CheckPositive(error, "position_scale_m", position_scale_m) &&
         CheckPositive(error, "angle_scale_rad", angle_scale_rad) &&
         CheckPositive(error, "huber_threshold", huber_threshold) &&
         CheckNonNegative(error, "lateral_slip_m", lateral_slip_m) &&
         CheckPositive(error, "radius_prior", radius_prior) &&
         CheckPositive(error, "position_prior_m", position_prior_m) &&
         CheckPositive(error, "steer_offset_prior_rad", steer_offset_prior_rad) &&
         CheckInRange(error, "radius_range", radius_range, 1e-6, 0.9) &&
         CheckPositive(error, "position_range_m", position_range_m) &&
         CheckInRange(error, "max_iterations", max_iterations, 1, 1e6) &&
         CheckInRange(error, "global_evaluations", global_evaluations, 1, 1e9);
}

namespace {

// The parameters `options.fit` chooses, after checking that the logs hold enough windows for
// them.
std::vector<int> ChosenParameters(const CalibrationOptions& options,
                                  const std::vector<MotionWindow>& windows,
                                  const std::string& sources) {
  std::vector<int> fitted;
  for (int k = 0; k < kNumParameters; ++k)
    if (Fitted(options.fit, k)) fitted.push_back(k);
  if (fitted.empty()) throw std::invalid_argument("calibration: no parameter chosen to fit");
  const ResidualWeights kinds = calibration::UnitWeights(options);
  std::size_t residuals = 0;
  calibration::ForEachBlock(windows, kinds,
                            [&](BlockKind kind, const MotionWindow&, std::size_t, double) {
                              residuals += calibration::InformativeResiduals(kind);
                            });
  if (residuals < 2 * fitted.size()) {
    const double per_window =
        windows.empty() ? 0.0 : static_cast<double>(residuals) / windows.size();
    const auto least =
        static_cast<std::size_t>(std::ceil(2.0 * fitted.size() / std::max(per_window, 1.0)));
    char message[300];
    std::snprintf(message, sizeof message,
                  "%s: %zu windows of %.2f s give %zu residuals of --residual %s, too few for %zu "
                  "parameters (at least %zu windows, i.e. %.1f s of logged motion)",
                  sources.c_str(), windows.size(), options.window_s, residuals,
                  std::string(ToString(options.residual)).c_str(), fitted.size(), least,
                  options.window_s * static_cast<double>(least));
    throw std::invalid_argument(message);
  }
  return fitted;
}

// A log in which the robot stands still says nothing about its wheels: refused, naming it.
void RequireMotion(const std::vector<MotionWindow>& windows, const std::string& sources) {
  constexpr double kLeast = 0.01;  // m and rad over all windows together
  double moved_m = 0.0, turned_rad = 0.0;
  for (const MotionWindow& w : windows) {
    moved_m += std::hypot(w.measured_delta.x_m, w.measured_delta.y_m);
    turned_rad += std::abs(w.measured_delta.theta_rad);
  }
  if (moved_m < kLeast && turned_rad < kLeast) {
    char message[200];
    std::snprintf(message, sizeof message,
                  ": the robot never moves (%.3g m and %.3g rad over all windows); nothing to "
                  "calibrate from",
                  moved_m, turned_rad);
    throw std::invalid_argument(sources + message);
  }
}

// The report's per-window errors, the fit-quality check and (K7) compare the motion of windows
// in which all four wheels drive: a log of coasting wheels alone is refused, naming it.
void RequireDrivenWindows(const std::vector<MotionWindow>& windows, const std::string& sources) {
  if (std::any_of(windows.begin(), windows.end(),
                  [](const MotionWindow& w) { return w.AllDriven(); }))
    return;
  throw std::invalid_argument(sources +
                              ": a wheel coasts in every window; the fit's report and (K7) need "
                              "windows in which all four wheels drive (log some driving too, e.g. "
                              "serl log --excitation sweep)");
}

// kAuto made concrete: the coasting tracks where the logs have them (on a robot that slips, the
// driven wheels' residuals are biased towards the start file: a wheel pointing against the
// others slides and the body follows them), else both (K7) and (K9). kCoast needs them.
CalibrationResidual ResolvedResidual(CalibrationResidual asked,
                                     const std::vector<MotionWindow>& windows,
                                     const std::string& sources) {
  const bool coasting = std::any_of(windows.begin(), windows.end(), [](const MotionWindow& w) {
    return std::find(w.coasting.begin(), w.coasting.end(), true) != w.coasting.end();
  });
  if (asked == CalibrationResidual::kAuto)
    return coasting ? CalibrationResidual::kCoast : CalibrationResidual::kBoth;
  if (asked == CalibrationResidual::kCoast && !coasting)
    throw std::invalid_argument(sources +
                                ": no wheel coasts in the logs; --residual coast needs wheels "
                                "logged while coasting (serl log --excitation trail)");
  return asked;
}

// One calibration's problem and estimate, carried through its steps (Fit, PruneUnexcited).
// The Ceres problems point into θ and the prior centre, so a calibration does not move.
struct Calibration {
  Calibration(const std::vector<MotionWindow>& windows, const CalibrationOptions& options,
              const ParameterVector& start)
      : windows(windows),
        options(options),
        start(start),
        theta(start),
        prior_centre(start),
        prior_sigma(PriorSigma(start, options)),
        bounds(FitBounds(start, options, false)) {}
  Calibration(const Calibration&) = delete;
  Calibration& operator=(const Calibration&) = delete;

  std::unique_ptr<FitProblem> Problem(const std::vector<int>& free,
                                      const ResidualWeights& weights) {
    return std::make_unique<FitProblem>(windows, options, free, bounds, &prior_centre, prior_sigma,
                                        weights, &theta);
  }

  const std::vector<MotionWindow>& windows;
  const CalibrationOptions& options;
  const ParameterVector start;
  ParameterVector theta;
  // The priors hold the start file's values, or with --global where the search landed (a
  // start far from the file, which the file's priors would pull back).
  ParameterVector prior_centre;
  const ParameterVector prior_sigma;
  const ParameterBounds bounds;
  ResidualWeights data_weights;
  ceres::Solver::Summary summary;
  Posterior posterior;
};

// Fits `fitted`: optionally a global start, then a fit with unit weights, then again with the
// data weighted by the inverse residual variance so that the priors and the covariance see
// the logs' real noise level; the posterior of that weighted fit.
void Fit(Calibration& c, const std::vector<int>& fitted, CalibrationReport* report) {
  if (c.options.global) {
    // The search looks far from the file, so its priors are ten times wider: they no longer
    // hold the observable combinations back, but keep the unobservable ones (which the data
    // do not care about) from wandering over the whole box.
    ParameterVector wide_sigma = c.prior_sigma;
    for (double& sigma : wide_sigma) sigma *= kGlobalPriorWidening;
    FitProblem search(c.windows, c.options, fitted, c.bounds, &c.start, wide_sigma,
                      calibration::UnitWeights(c.options), &c.theta);
    report->global_summary =
        calibration::SearchGlobalStart(search, fitted, FitBounds(c.start, c.options, true),
                                       c.options.global_evaluations, c.options.seed, &c.theta);
    c.prior_centre = c.theta;
  }
  c.Problem(fitted, calibration::UnitWeights(c.options))->Solve(c.options.max_iterations);
  c.data_weights = NoiseWeights(c.windows, c.options, c.theta, fitted.size());
  std::unique_ptr<FitProblem> weighted = c.Problem(fitted, c.data_weights);
  c.summary = weighted->Solve(c.options.max_iterations);
  c.posterior = PosteriorOf(*weighted, fitted, c.prior_sigma);
  if (!c.posterior.computed)
    report->warnings.push_back("ceres::Covariance failed: no standard deviations");
  report->fitted_combinations = static_cast<int>(fitted.size());
  report->determined_combinations = c.posterior.determined_combinations;
}

// What the logs do not excite keeps its start value (it would only absorb noise and model
// error); the rest is fitted again without it. Returns the excited parameters.
std::vector<int> PruneUnexcited(Calibration& c, const std::vector<int>& fitted,
                                const std::vector<double>& information, const std::string& sources,
                                CalibrationReport* report) {
  std::vector<int> excited;
  std::string weak;
  for (int k : fitted) {
    if (information[k] >= kExcitedInformation) {
      excited.push_back(k);
    } else {
      weak += (weak.empty() ? "" : ", ") + ParameterName(k);
      c.theta[k] = c.prior_centre[k];
    }
  }
  if (weak.empty()) return excited;
  report->warnings.push_back(
      "not excited by " + sources + ": " + weak +
      " (the logs remove less than half of their prior variance): kept at their start values. "
      "Body motion with consistent wheels shows 9 of the 16 combinations (kinematics/README.md "
      "K7); each wheel's track (--residual wheel or both, K9) shows all where the robot turns");
  if (!excited.empty()) {
    std::unique_ptr<FitProblem> weighted = c.Problem(excited, c.data_weights);
    c.summary = weighted->Solve(c.options.max_iterations);
    c.posterior = PosteriorOf(*weighted, excited, c.prior_sigma);
  }
  return excited;
}

// The report's parameters (start → calibrated ± 1σ: the posterior's for the excited, the
// prior's for the others), the calibrated robot and the residuals before and after.
void ReportResult(const Calibration& c, const RobotParams& start_robot,
                  const std::vector<int>& fitted, const std::vector<int>& excited,
                  const std::vector<double>& information, CalibrationReport* report) {
  std::vector<double> stddev(kNumParameters, 0.0);
  for (int k : fitted) {
    const bool is_excited = std::find(excited.begin(), excited.end(), k) != excited.end();
    stddev[k] = is_excited ? c.posterior.stddev[k] : c.prior_sigma[k];
  }
  report->calibrated = Unpack(start_robot, c.theta);
  const ParameterVector wrapped = Pack(report->calibrated);
  for (int k = 0; k < kNumParameters; ++k) {
    const bool is_fitted = Fitted(c.options.fit, k);
    report->parameters.push_back({ParameterName(k), c.start[k], wrapped[k], stddev[k],
                                  information[k], is_fitted,
                                  is_fitted && information[k] >= kExcitedInformation});
  }
  report->windows = WindowErrors(c.windows, c.options, c.start, c.theta);
  report->before = Rms(report->windows, false);
  report->after = Rms(report->windows, true);
  report->coasting_tracks = CoastingErrors(c.windows, c.options, c.start, c.theta);
  report->coasting_before_m = CoastingRms(report->coasting_tracks, false);
  report->coasting_after_m = CoastingRms(report->coasting_tracks, true);
  report->solver_summary = c.summary.BriefReport();
}

// Fit quality: the residual left after the fit against what the logs' own pose noise explains,
// at least 0.1 mm and 0.1 mrad per window (as kMinResidualVariance: a noise-free log still
// leaves the integration's discretization).
void JudgeFit(const std::vector<MotionLog>& logs, const std::string& sources,
              CalibrationReport* report) {
  constexpr double kExplainedFloor_m = 1e-4, kExplainedFloor_rad = 1e-4;
  report->pose_noise = calibration::PoseNoise(logs);
  const ResidualRms noise = calibration::NoiseExplainedResidual(report->pose_noise);
  report->explained = {std::max(noise.position_m, kExplainedFloor_m),
                       std::max(noise.heading_rad, kExplainedFloor_rad)};
  char remains[300];  // what the fit left and what the logs' noise explains of it
  if (report->residual == CalibrationResidual::kCoast) {
    // What was fitted is the coasting tracks: one component, two noisy ends.
    report->coasting_explained_m =
        std::max(std::sqrt(2.0) * report->pose_noise.position_m, kExplainedFloor_m);
    double length_sum = 0.0;
    for (const CoastingTrackError& e : report->coasting_tracks)
      length_sum += e.length_m * e.length_m;
    report->coasting_compliance_m =
        kComplianceFraction *
        std::sqrt(length_sum / std::max<std::size_t>(1, report->coasting_tracks.size()));
    const double allowed_m =
        std::max(kUnexplainedFactor * report->coasting_explained_m, report->coasting_compliance_m);
    report->explains_logs = report->coasting_after_m <= allowed_m;
    std::snprintf(remains, sizeof remains,
                  "the coasting wheels' tracks are %.2f mm off per window, beyond %.1fx what the "
                  "logs' pose noise (%.2f mm per reading) explains and beyond a tyre's compliance "
                  "(%.2f mm, %.1f%% of the tracks); a coasting wheel slips",
                  1e3 * report->coasting_after_m, kUnexplainedFactor,
                  1e3 * report->pose_noise.position_m, 1e3 * report->coasting_compliance_m,
                  100.0 * kComplianceFraction);
  } else {
    const double position_ratio = report->after.position_m / report->explained.position_m;
    const double heading_ratio = report->after.heading_rad / report->explained.heading_rad;
    report->explains_logs =
        position_ratio <= kUnexplainedFactor && heading_ratio <= kUnexplainedFactor;
    std::snprintf(remains, sizeof remains,
                  "%.2f mm and %.2f mrad per window remain, %.1fx and %.1fx what the logs' pose "
                  "noise (%.2f mm, %.2f mrad per reading) explains; the wheels slip",
                  1e3 * report->after.position_m, 1e3 * report->after.heading_rad, position_ratio,
                  heading_ratio, 1e3 * report->pose_noise.position_m,
                  1e3 * report->pose_noise.heading_rad);
  }
  if (report->explains_logs) return;
  report->warnings.push_back("the model does not explain " + sources + ": after the fit " +
                             remains +
                             ", a column is wrong, or the robot file is not this robot's");
}

}  // namespace

CalibrationReport Calibrate(const RobotParams& start, const std::vector<MotionLog>& logs,
                            const CalibrationOptions& options) {
  std::string error;
  if (!options.Validate(&error)) throw std::invalid_argument("calibration options: " + error);
  const std::string sources = Sources(logs);
  const std::vector<MotionWindow> windows = calibration::CutWindows(logs, options.window_s);
  if (windows.empty()) {
    double longest_s = 0.0;
    for (const MotionLog& log : logs)
      if (!log.samples.empty())
        longest_s = std::max(longest_s, log.samples.back().t_s - log.samples.front().t_s);
    char message[200];
    std::snprintf(message, sizeof message,
                  ": no window of %.3g s fits in the logs (the longest lasts %.3g s); shorten "
                  "the window or log longer",
                  options.window_s, longest_s);
    throw std::invalid_argument(sources + message);
  }
  RequireMotion(windows, sources);
  RequireDrivenWindows(windows, sources);
  CalibrationOptions resolved = options;
  resolved.residual = ResolvedResidual(options.residual, windows, sources);
  const std::vector<int> fitted = ChosenParameters(resolved, windows, sources);
  CalibrationReport report;
  report.residual = resolved.residual;
  report.window_count = windows.size();
  Calibration c(windows, resolved, Pack(start));
  Fit(c, fitted, &report);
  // A cost that is not finite (a log of absurd values that still parsed) makes Ceres report
  // convergence on nothing; no calibrated file may come of it.
  const bool finite_theta =
      std::all_of(c.theta.begin(), c.theta.end(), [](double x) { return std::isfinite(x); });
  if (!std::isfinite(c.summary.final_cost) || !finite_theta)
    throw std::invalid_argument(sources +
                                ": the fit's cost is not finite (a value in the log is "
                                "absurd?); nothing calibrated");
  const std::vector<double> information = c.posterior.information;
  const std::vector<int> excited = PruneUnexcited(c, fitted, information, sources, &report);
  ReportResult(c, start, fitted, excited, information, &report);
  JudgeFit(logs, sources, &report);
  return report;
}

}  // namespace serl
