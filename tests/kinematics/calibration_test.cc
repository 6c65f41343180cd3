// Calibration (kinematics/README.md eqs. K7, K9) on synthetic logs from the kinematic simulator
// and ODE, whose true robot differs from the start robot file by known amounts.
#include "serl/kinematics/calibration.h"

#include <ceres/jet.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>

#include "serl/dynamics/excitation.h"
#include "serl/dynamics/kinematic_simulator.h"
#include "serl/dynamics/simulator_factory.h"
#include "serl/kinematics/angle.h"
#include "serl/kinematics/forward_kinematics.h"
#include "serl/kinematics/odometry_drift.h"
#include "support/gradient_check.h"

namespace serl {
namespace {

constexpr double kDeg = kPi / 180.0;

// The robot the log is recorded on: radii ±5%, positions ±2 cm, steering offsets ±3° off the
// nominal robot file.
RobotParams PerturbedRobot() {
  RobotParams truth;
  const double radius_scale[] = {1.05, 0.95, 1.03, 0.96};
  const double dx_cm[] = {2.0, -1.5, -2.0, 1.0};
  const double dy_cm[] = {-1.0, 2.0, 1.5, -2.0};
  const double offset_deg[] = {3.0, -3.0, 2.0, -1.5};
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    WheelGeometry& g = truth.wheels[i];
    g.radius_m *= radius_scale[i];
    g.position_m += Eigen::Vector2d(dx_cm[i], dy_cm[i]) / 100.0;
    g.steer_offset_rad = offset_deg[i] * kDeg;
  }
  return truth;
}

PlantOptions MeasurementNoise() {
  PlantOptions noise;
  noise.pose_noise_m = 0.002;
  noise.pose_noise_rad = 0.002;
  noise.steer_noise_rad = 0.002;
  noise.spin_noise_radps = 0.02;
  return noise;
}

MotionLog SyntheticLog(const RobotParams& truth, const RobotParams& believed, Excitation excitation,
                       double seconds, const PlantOptions& plant, std::uint64_t seed) {
  KinematicSimulator simulator(truth, plant);
  const SwerveKinematics kinematics(believed);
  MotionLog log =
      RecordMotionLog(simulator, ExcitationSchedule(excitation, kinematics, seconds, seed), seconds,
                      0.05, 0.005, seed);
  log.source = "synthetic.csv";
  return log;
}

const CalibratedParameter& Find(const CalibrationReport& report, const std::string& name) {
  for (const CalibratedParameter& p : report.parameters)
    if (p.name == name) return p;
  FAIL("no parameter " << name);
  return report.parameters.front();
}

// The kinematic simulator moves the body by the least-squares twist of its wheels (K3), so where
// the wheels disagree (the random excitation, or a robot other than the one commanded) each
// wheel slips by construction: (K7) is that plant's exact model, (K9) is not.
CalibrationOptions BodyResidual() {
  CalibrationOptions options;
  options.residual = CalibrationResidual::kBody;
  return options;
}

}  // namespace

double Error(const CalibrationReport& report, const RobotParams& truth, std::size_t wheel,
             const std::string& key) {
  const WheelGeometry& t = truth.wheels[wheel];
  const double true_value = key == "x_m"        ? t.position_m.x()
                            : key == "y_m"      ? t.position_m.y()
                            : key == "radius_m" ? t.radius_m
                                                : t.steer_offset_rad;
  const CalibratedParameter& p =
      Find(report, "wheels." + std::string(kWheelNames[wheel]) + "." + key);
  return p.calibrated - true_value;
}

const CalibratedParameter& Parameter(const CalibrationReport& report, std::size_t wheel,
                                     const std::string& key) {
  return Find(report, "wheels." + std::string(kWheelNames[wheel]) + "." + key);
}

TEST_CASE("the Jet derivatives of the forward kinematics match finite differences",
          "[calibration]") {
  // Ceres differentiates (K3) through this template; check it against central differences of
  // the double instantiation, for each twist component, at a non-nominal robot.
  using Jet = ceres::Jet<double, 16>;
  const RobotParams robot = PerturbedRobot();
  const WheelStates states{{{0.3, 4.0}, {-0.5, 6.0}, {2.0, -3.0}, {1.2, 5.0}}};
  Eigen::VectorXd theta(16);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const WheelParamsT<double> w = WheelParamsOf(robot)[i];
    theta.segment<4>(4 * i) << w.x_m, w.y_m, w.radius_m, w.steer_offset_rad;
  }
  auto unpack = [](const auto* t) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(t)>>;
    WheelParamSet<T> set;
    for (std::size_t i = 0; i < kNumWheels; ++i)
      set[i] = {t[4 * i], t[4 * i + 1], t[4 * i + 2], t[4 * i + 3]};
    return set;
  };
  Jet jets[16];
  for (int k = 0; k < 16; ++k) jets[k] = Jet(theta[k], k);
  const Twist2T<Jet> twist = LeastSquaresTwist(unpack(jets), states);
  const Jet* components[3] = {&twist.vx_mps, &twist.vy_mps, &twist.omega_radps};
  for (int c = 0; c < 3; ++c) {
    CAPTURE(c);
    const Eigen::VectorXd autodiff = components[c]->v;
    const Eigen::VectorXd numeric = testing::NumericalGradient(theta, [&] {
      const Twist2 t = LeastSquaresTwist(unpack(theta.data()), states);
      return c == 0 ? t.vx_mps : c == 1 ? t.vy_mps : t.omega_radps;
    });
    CHECK(testing::RelativeError(autodiff, numeric) < 1e-7);
  }
}

TEST_CASE("calibration recovers perturbed radii, positions and offsets from a noisy log",
          "[calibration]") {
  const RobotParams nominal;
  const RobotParams truth = PerturbedRobot();
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    CAPTURE(seed);
    const MotionLog log =
        SyntheticLog(truth, nominal, Excitation::kRandom, 240.0, MeasurementNoise(), seed);
    const CalibrationReport report = Calibrate(nominal, {log}, BodyResidual());
    CHECK(report.warnings.empty());
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      CAPTURE(kWheelNames[i]);
      const double r_error = Error(report, truth, i, "radius_m");
      const double x_error = Error(report, truth, i, "x_m");
      const double y_error = Error(report, truth, i, "y_m");
      const double d_error = Error(report, truth, i, "steer_offset_rad");
      CHECK(std::abs(r_error) < 0.01 * truth.wheels[i].radius_m);
      CHECK(std::abs(x_error) < 0.005);
      CHECK(std::abs(y_error) < 0.005);
      CHECK(std::abs(d_error) < 0.5 * kDeg);
      // The reported 1σ covers the true error (3σ).
      CHECK(std::abs(r_error) < 3 * Parameter(report, i, "radius_m").stddev);
      CHECK(std::abs(x_error) < 3 * Parameter(report, i, "x_m").stddev);
      CHECK(std::abs(y_error) < 3 * Parameter(report, i, "y_m").stddev);
      CHECK(std::abs(d_error) < 3 * Parameter(report, i, "steer_offset_rad").stddev);
    }
    CHECK(report.after.position_m < 0.5 * report.before.position_m);
    CHECK(report.after.heading_rad < 0.5 * report.before.heading_rad);
  }
}

TEST_CASE("consistent wheels leave some combinations of (K7) unexcited, yet it explains the motion",
          "[calibration]") {
  const RobotParams nominal;
  const MotionLog log =
      SyntheticLog(PerturbedRobot(), nominal, Excitation::kSweep, 120.0, MeasurementNoise(), 3);
  const CalibrationReport report = Calibrate(nominal, {log}, BodyResidual());
  REQUIRE(report.warnings.size() == 1);
  CHECK_THAT(report.warnings[0], Catch::Contains("not excited by synthetic.csv"));
  int excited = 0;
  for (const CalibratedParameter& p : report.parameters) excited += p.excited ? 1 : 0;
  CHECK(excited < 16);
  CHECK(report.after.position_m < 0.5 * report.before.position_m);
  CHECK(report.after.heading_rad < 0.5 * report.before.heading_rad);
}

TEST_CASE("each wheel's track (K9) determines all 16 parameters where (K7) sees 9 of them",
          "[calibration]") {
  // Commands computed from the true robot: the wheels agree, nothing slips, and the motion is
  // the gentle sweep a real robot can drive. The fit starts from the nominal file.
  const RobotParams nominal;
  const RobotParams truth = PerturbedRobot();
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    CAPTURE(seed);
    const MotionLog log =
        SyntheticLog(truth, truth, Excitation::kSweep, 120.0, MeasurementNoise(), seed);
    CalibrationOptions options;
    options.residual = CalibrationResidual::kWheel;
    const CalibrationReport wheel = Calibrate(nominal, {log}, options);
    CHECK(wheel.warnings.empty());
    CHECK(wheel.determined_combinations == 16);
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      CAPTURE(kWheelNames[i]);
      for (const char* key : {"x_m", "y_m", "radius_m", "steer_offset_rad"}) {
        CAPTURE(key);
        const double error = Error(wheel, truth, i, key);
        const double tolerance = std::string_view(key) == "radius_m"           ? 0.002 * 0.1
                                 : std::string_view(key) == "steer_offset_rad" ? 0.1 * kDeg
                                                                               : 0.001;
        CHECK(std::abs(error) < tolerance);
        CHECK(std::abs(error) < 3 * Parameter(wheel, i, key).stddev);
      }
    }
    const CalibrationReport body = Calibrate(nominal, {log}, BodyResidual());
    CHECK(body.determined_combinations < 16);
  }
}

// The log a robot that dropped rows would have written: each dropped row's period joins the
// next row's, whose encoder means then cover both (time-weighted; steering by circular mean),
// as count-difference encoders report them.
MotionLog DropRows(const MotionLog& log, double fraction, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution drop(fraction);
  MotionLog out{log.source, {log.samples.front()}};
  std::array<double, kNumWheels> sum_cos{}, sum_sin{}, sum_spin{};
  double period_s = 0.0;
  for (std::size_t k = 1; k < log.samples.size(); ++k) {
    const MotionSample& s = log.samples[k];
    const double dt = s.t_s - log.samples[k - 1].t_s;
    period_s += dt;
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      sum_cos[i] += dt * std::cos(s.measured[i].steer_rad);
      sum_sin[i] += dt * std::sin(s.measured[i].steer_rad);
      sum_spin[i] += dt * s.measured[i].spin_rate_radps;
    }
    if (k + 1 < log.samples.size() && drop(rng)) continue;
    MotionSample kept = s;
    for (std::size_t i = 0; i < kNumWheels; ++i)
      kept.measured[i] = {std::atan2(sum_sin[i], sum_cos[i]), sum_spin[i] / period_s};
    out.samples.push_back(kept);
    sum_cos = {};
    sum_sin = {};
    sum_spin = {};
    period_s = 0.0;
  }
  return out;
}

TEST_CASE("a log with irregular time steps and dropped rows calibrates as well as a regular one",
          "[calibration]") {
  const RobotParams nominal;
  const RobotParams truth = PerturbedRobot();
  const MotionLog regular =
      SyntheticLog(truth, truth, Excitation::kSweep, 120.0, MeasurementNoise(), 4);
  const MotionLog dropped = DropRows(regular, 0.2, 9);
  REQUIRE(dropped.samples.size() < 0.85 * regular.samples.size());
  CalibrationOptions options;
  options.residual = CalibrationResidual::kWheel;
  const CalibrationReport report = Calibrate(nominal, {dropped}, options);
  CHECK(report.explains_logs);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CAPTURE(kWheelNames[i]);
    CHECK(std::abs(Error(report, truth, i, "radius_m")) < 0.002 * truth.wheels[i].radius_m);
    CHECK(std::abs(Error(report, truth, i, "steer_offset_rad")) < 0.15 * kDeg);
    for (const char* key : {"x_m", "y_m"}) {
      CAPTURE(key);
      CHECK(std::abs(Error(report, truth, i, key)) < 0.002);
      CHECK(std::abs(Error(report, truth, i, key)) < 3 * Parameter(report, i, key).stddev);
    }
  }
}

TEST_CASE("the fit's quality is judged against the pose noise the log itself shows",
          "[calibration]") {
  const RobotParams nominal;
  const RobotParams truth = PerturbedRobot();
  const MotionLog log =
      SyntheticLog(truth, nominal, Excitation::kRandom, 120.0, MeasurementNoise(), 2);
  const CalibrationReport report = Calibrate(nominal, {log}, BodyResidual());
  // MeasurementNoise(): 2 mm and 2 mrad per reading.
  CHECK(report.pose_noise.position_m == Approx(0.002).epsilon(0.15));
  CHECK(report.pose_noise.heading_rad == Approx(0.002).epsilon(0.15));
  CHECK(report.explains_logs);
  CHECK(report.after.position_m < kUnexplainedFactor * report.explained.position_m);
  // Steering offsets alone cannot explain wrong radii and positions.
  CalibrationOptions offsets_only = BodyResidual();
  offsets_only.fit = {.radius = false, .position = false, .steer_offset = true};
  const CalibrationReport poor = Calibrate(nominal, {log}, offsets_only);
  CHECK_FALSE(poor.explains_logs);
  REQUIRE_FALSE(poor.warnings.empty());
  CHECK_THAT(poor.warnings.back(), Catch::Contains("the model does not explain synthetic.csv"));
}

TEST_CASE("odometry from the true robot file follows a noise-free log, a wrong file drifts",
          "[calibration]") {
  const RobotParams truth = PerturbedRobot();
  const MotionLog log = SyntheticLog(truth, truth, Excitation::kSweep, 30.0, PlantOptions{}, 1);
  const OdometryDrift exact = DriftOf(truth, log);
  REQUIRE(exact.path.size() == log.samples.size());
  CHECK(exact.final_m < 1e-6);
  CHECK(exact.rms_rad < 1e-6);
  const OdometryDrift wrong = DriftOf(RobotParams{}, log);
  CHECK(wrong.final_m > 0.05);
  CHECK(wrong.rms_m > 1e3 * exact.rms_m);
}

TEST_CASE("a log without turning does not excite the wheel positions", "[calibration]") {
  const RobotParams nominal;
  MotionLog log =
      SyntheticLog(PerturbedRobot(), nominal, Excitation::kSweep, 16.0, MeasurementNoise(), 3);
  // The sweep's first 16 s are translations only.
  CalibrationOptions options;
  options.fit = {.radius = false, .position = true, .steer_offset = false};
  const CalibrationReport report = Calibrate(nominal, {log}, options);
  // Then, positions alone not explaining the perturbed radii and offsets, the fit-quality one.
  REQUIRE(report.warnings.size() == 2);
  CHECK_THAT(report.warnings[1], Catch::Contains("the model does not explain"));
  for (std::string_view w : kWheelNames) {
    CHECK_THAT(report.warnings[0], Catch::Contains("wheels." + std::string(w) + ".x_m"));
    CHECK_THAT(report.warnings[0], Catch::Contains("wheels." + std::string(w) + ".y_m"));
  }
  CHECK_THAT(report.warnings[0], Catch::Contains("synthetic.csv"));
  for (const CalibratedParameter& p : report.parameters) {
    CHECK_FALSE(p.excited);
    if (p.name.ends_with("radius_m") || p.name.ends_with("steer_offset_rad")) {
      CHECK_FALSE(p.fitted);
      CHECK(p.calibrated == p.start);
    }
  }
}

TEST_CASE("the global search finds the robot from a start where the local fit alone does not",
          "[calibration]") {
  const RobotParams truth = PerturbedRobot();
  // A robot file written as if the front-left and rear-right modules were mounted the other
  // way round: their encoder zeros are half a turn off. From there Ceres alone ends in a local
  // minimum.
  RobotParams start;
  start.wheels[0].steer_offset_rad = kPi;
  start.wheels[3].steer_offset_rad = kPi;
  const MotionLog log =
      SyntheticLog(truth, RobotParams{}, Excitation::kRandom, 240.0, MeasurementNoise(), 5);
  CalibrationOptions options = BodyResidual();
  const CalibrationReport local = Calibrate(start, {log}, options);
  options.global = true;
  const CalibrationReport global = Calibrate(start, {log}, options);
  double worst_local = 0.0;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CAPTURE(kWheelNames[i]);
    worst_local =
        std::max(worst_local, std::abs(WrapAngle(Error(local, truth, i, "steer_offset_rad"))));
    CHECK(std::abs(WrapAngle(Error(global, truth, i, "steer_offset_rad"))) < 0.5 * kDeg);
    CHECK(std::abs(Error(global, truth, i, "radius_m")) < 0.01 * truth.wheels[i].radius_m);
    CHECK(std::abs(Error(global, truth, i, "x_m")) < 0.005);
    CHECK(std::abs(Error(global, truth, i, "y_m")) < 0.005);
  }
  CHECK(worst_local > 0.1);
  CHECK(global.after.position_m < 0.5 * local.after.position_m);
  CHECK_THAT(global.global_summary, Catch::Contains("NLopt GN_CRS2_LM over 16 parameters"));
}

TEST_CASE("on the ODE robot with a smaller wheel and a turned encoder the fit moves to the truth",
          "[calibration]") {
  const RobotParams nominal;
  PlantOptions mismatch;
  mismatch.radius_scale[0] = 0.95;            // fl: 9.5 cm instead of 10
  mismatch.steer_offset_rad[1] = 3.0 * kDeg;  // fr: encoder 3° off
  const std::unique_ptr<Simulator> ode = MakeSimulator(SimKind::kOde, nominal, mismatch);
  const SwerveKinematics kinematics(nominal);
  MotionLog log = RecordMotionLog(
      *ode, ExcitationSchedule(Excitation::kSweep, kinematics, 120.0, 1), 120.0, 0.05, 0.005, 1);
  log.source = "ode.csv";
  const CalibrationReport report = Calibrate(nominal, {log}, CalibrationOptions{});
  const double fl_radius = Parameter(report, 0, "radius_m").calibrated;
  const double fr_offset = Parameter(report, 1, "steer_offset_rad").calibrated;
  std::printf(
      "ODE mismatch: fl radius %.5f (truth 0.095), fr offset %.2f deg (truth 3), rms %.4f m "
      "%.4f rad -> %.4f m %.4f rad\n",
      fl_radius, fr_offset / kDeg, report.before.position_m, report.before.heading_rad,
      report.after.position_m, report.after.heading_rad);
  // At least half way from the file's value to the truth.
  CHECK(std::abs(fl_radius - 0.095) < 0.5 * 0.005);
  CHECK(std::abs(fr_offset - 3.0 * kDeg) < 0.5 * 3.0 * kDeg);
  CHECK(report.after.position_m < 0.5 * report.before.position_m);
  CHECK(report.after.heading_rad < 0.5 * report.before.heading_rad);
}

TEST_CASE("on the ODE robot driven with consistent wheels the wheel tracks find every parameter",
          "[calibration]") {
  // Commands from the true robot (another wheel geometry than the default, two radii and two
  // offsets off): nothing slips, and (K9) goes from the nominal file to the truth.
  RobotParams nominal;
  for (WheelGeometry& g : nominal.wheels) {
    g.position_m = {0.36 * (g.position_m.x() > 0 ? 1 : -1), 0.22 * (g.position_m.y() > 0 ? 1 : -1)};
    g.radius_m = 0.09;
  }
  RobotParams truth = nominal;
  truth.wheels[0].radius_m = 0.09 * 1.03;
  truth.wheels[3].radius_m = 0.09 * 0.97;
  truth.wheels[1].steer_offset_rad = 2.0 * kDeg;
  truth.wheels[2].steer_offset_rad = -2.5 * kDeg;
  PlantOptions noise;
  noise.pose_noise_m = 0.001;
  noise.pose_noise_rad = 0.001;
  const std::unique_ptr<Simulator> ode = MakeSimulator(SimKind::kOde, truth, noise);
  const SwerveKinematics kinematics(truth);
  MotionLog log = RecordMotionLog(
      *ode, ExcitationSchedule(Excitation::kSweep, kinematics, 120.0, 1), 120.0, 0.05, 0.005, 1);
  log.source = "ode.csv";
  CalibrationOptions options;
  options.residual = CalibrationResidual::kWheel;
  const CalibrationReport report = Calibrate(nominal, {log}, options);
  CHECK(report.determined_combinations == 16);
  CHECK(report.explains_logs);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CAPTURE(kWheelNames[i]);
    CHECK(std::abs(Error(report, truth, i, "radius_m")) < 0.001 * truth.wheels[i].radius_m);
    CHECK(std::abs(Error(report, truth, i, "steer_offset_rad")) < 0.1 * kDeg);
    CHECK(std::abs(Error(report, truth, i, "x_m")) < 0.002);
    CHECK(std::abs(Error(report, truth, i, "y_m")) < 0.002);
  }
}

TEST_CASE("calibration refuses logs too short for the parameters, and bad options",
          "[calibration]") {
  const RobotParams nominal;
  // Both residuals: 11 per 1 s window, so 2 s give 22 for 16 parameters.
  const MotionLog log = SyntheticLog(nominal, nominal, Excitation::kSweep, 2.0, PlantOptions{}, 1);
  try {
    Calibrate(nominal, {log}, CalibrationOptions{});
    FAIL("a 2 s log for 16 parameters was accepted");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Contains("synthetic.csv") && Catch::Contains("too few"));
  }
  CalibrationOptions nothing;
  nothing.fit = {false, false, false};
  CHECK_THROWS_WITH(Calibrate(nominal, {log}, nothing), Catch::Contains("no parameter"));
  CalibrationOptions bad;
  bad.window_s = -1.0;
  CHECK_THROWS_WITH(Calibrate(nominal, {log}, bad), Catch::Contains("window_s"));
}

}  // namespace serl
