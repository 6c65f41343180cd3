// Calibration from coasting wheels (kinematics/README.md K9, coasting form) on logs of the trail
// excitation: three mismatch cases on the kinematic simulator and on ODE, and what such logs
// may not be used for.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "serl/dynamics/excitation.h"
#include "serl/dynamics/simulator_factory.h"
#include "serl/kinematics/angle.h"
#include "serl/kinematics/calibration.h"
#include "serl/kinematics/odometry_drift.h"

namespace serl {
namespace {

constexpr double kDeg = kPi / 180.0;

// A long, narrow robot on small wheels: another geometry than the default's.
RobotParams NarrowRobot() {
  RobotParams robot;
  robot.chassis.length_m = 0.9;
  robot.chassis.width_m = 0.46;
  robot.chassis.mass_kg = 35.0;
  for (WheelGeometry& g : robot.wheels) {
    g.position_m = {std::copysign(0.38, g.position_m.x()), std::copysign(0.21, g.position_m.y())};
    g.radius_m = 0.08;
  }
  return robot;
}

struct MismatchCase {
  const char* name;
  RobotParams file;  // what the robot file says, and the excitation's commands come from
  PlantOptions mismatch;
};

// Two to four parameters off, 1 mm / 1 mrad of pose noise.
MismatchCase Case(char which) {
  MismatchCase c{"", RobotParams{}, PlantOptions{}};
  c.mismatch.pose_noise_m = 0.001;
  c.mismatch.pose_noise_rad = 0.001;
  if (which == 'A') {
    c.name = "A: default robot, radii fl -4% rr +3%, fr offset +0.04 rad";
    c.mismatch.radius_scale = {0.96, 1.0, 1.0, 1.03};
    c.mismatch.steer_offset_rad = {0.0, 0.04, 0.0, 0.0};
  } else if (which == 'B') {
    c.name = "B: narrow robot, radii fr +4% rl -3%, rr offset -0.04 rad";
    c.file = NarrowRobot();
    c.mismatch.radius_scale = {1.0, 1.04, 0.97, 1.0};
    c.mismatch.steer_offset_rad = {0.0, 0.0, 0.0, -0.04};
  } else {
    c.name = "C: default robot, radii fr +2% rl -2%, offsets fl +0.03 rr -0.05 rad";
    c.mismatch.radius_scale = {1.0, 1.02, 0.98, 1.0};
    c.mismatch.steer_offset_rad = {0.03, 0.0, 0.0, -0.05};
  }
  return c;
}

MotionLog TrailLog(SimKind kind, const MismatchCase& c, double seconds) {
  const std::unique_ptr<Simulator> simulator = MakeSimulator(kind, c.file, c.mismatch);
  const SwerveKinematics kinematics(c.file);
  MotionLog log =
      RecordMotionLog(*simulator, ExcitationSchedule(Excitation::kTrail, kinematics, seconds, 1),
                      seconds, 0.05, 0.005, 1);
  log.source = "trail.csv";
  return log;
}

double TrueValue(const RobotParams& truth, const std::string& name) {
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const std::string prefix = "wheels." + std::string(kWheelNames[i]) + ".";
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string key = name.substr(prefix.size());
    const WheelGeometry& g = truth.wheels[i];
    return key == "x_m"        ? g.position_m.x()
           : key == "y_m"      ? g.position_m.y()
           : key == "radius_m" ? g.radius_m
                               : g.steer_offset_rad;
  }
  FAIL("no wheel parameter " << name);
  return 0.0;
}

// Every parameter's error: radii (relative), offsets and positions, and in reported σ.
struct Errors {
  double radius{0.0}, offset_rad{0.0}, position_m{0.0}, sigmas{0.0};
};

Errors ErrorsOf(const CalibrationReport& report, const RobotParams& truth) {
  Errors e;
  for (const CalibratedParameter& p : report.parameters) {
    const double error = p.calibrated - TrueValue(truth, p.name);
    CAPTURE(p.name, p.calibrated, error, p.stddev);
    REQUIRE(p.excited);
    e.sigmas = std::max(e.sigmas, std::abs(error) / p.stddev);
    if (p.name.ends_with("radius_m"))
      e.radius = std::max(e.radius, std::abs(error) / TrueValue(truth, p.name));
    else if (p.name.ends_with("steer_offset_rad"))
      e.offset_rad = std::max(e.offset_rad, std::abs(WrapAngle(error)));
    else
      e.position_m = std::max(e.position_m, std::abs(error));
  }
  return e;
}

}  // namespace

TEST_CASE("on the kinematic simulator the coasting wheels' tracks give every parameter exactly",
          "[calibration]") {
  for (char which : {'A', 'B', 'C'}) {
    MismatchCase c = Case(which);
    c.mismatch.pose_noise_m = c.mismatch.pose_noise_rad = 0.0;  // what the model alone gives
    CAPTURE(c.name);
    const CalibrationReport report =
        Calibrate(c.file, {TrailLog(SimKind::kKinematic, c, 120.0)}, CalibrationOptions{});
    CHECK(report.residual == CalibrationResidual::kCoast);  // auto, on a log of coasting wheels
    CHECK(report.determined_combinations == 16);
    CHECK(report.explains_logs);
    const Errors e = ErrorsOf(report, TrueRobot(c.file, c.mismatch));
    std::printf(
        "kinematic %s: worst radius %.4f%%, offset %.4f deg, position %.2f mm, %.2f sigma\n",
        c.name, 100 * e.radius, e.offset_rad / kDeg, 1e3 * e.position_m, e.sigmas);
    CHECK(e.radius < 1e-5);
    CHECK(e.offset_rad < 0.01 * kDeg);
    CHECK(e.position_m < 1e-4);
    CHECK(e.sigmas < 3.0);
  }
}

TEST_CASE("on the ODE robot, which slips, coasting wheels find radii to 1% and offsets to 0.5 deg",
          "[calibration]") {
  for (char which : {'A', 'B', 'C'}) {
    const MismatchCase c = Case(which);
    CAPTURE(c.name);
    const MotionLog log = TrailLog(SimKind::kOde, c, 120.0);
    const CalibrationReport report = Calibrate(c.file, {log}, CalibrationOptions{});
    CHECK(report.residual == CalibrationResidual::kCoast);
    CHECK(report.explains_logs);
    const Errors e = ErrorsOf(report, TrueRobot(c.file, c.mismatch));
    std::printf("ODE %s: worst radius %.3f%%, offset %.3f deg, position %.2f mm, %.2f sigma\n",
                c.name, 100 * e.radius, e.offset_rad / kDeg, 1e3 * e.position_m, e.sigmas);
    CHECK(e.radius < 0.01);
    CHECK(e.offset_rad < 0.5 * kDeg);
    CHECK(e.sigmas < 3.0);
    // Windows that do not line up with the trail's segments: a wheel that coasts in part of a
    // window only (its driven part may slip) is left out of that window.
    CalibrationOptions unaligned;
    unaligned.window_s = 0.7;
    const Errors u = ErrorsOf(Calibrate(c.file, {log}, unaligned), TrueRobot(c.file, c.mismatch));
    CHECK(u.radius < 0.01);
    CHECK(u.offset_rad < 0.5 * kDeg);
    CHECK(u.sigmas < 3.0);
    // Every wheel's drive slips or slides in this log: the driven wheels' tracks (both) are
    // biased towards the start file, which is why auto fits the coasting ones alone.
    CalibrationOptions both;
    both.residual = CalibrationResidual::kBoth;
    CHECK(ErrorsOf(Calibrate(c.file, {log}, both), TrueRobot(c.file, c.mismatch)).offset_rad >
          e.offset_rad);
  }
}

TEST_CASE("the coasting fit's quality is judged on its own residual against the pose noise",
          "[calibration]") {
  const MismatchCase c = Case('A');  // 1 mm of pose noise
  const MotionLog log = TrailLog(SimKind::kKinematic, c, 120.0);
  const CalibrationReport full = Calibrate(c.file, {log}, CalibrationOptions{});
  CHECK(full.explains_logs);
  CHECK(full.coasting_after_m < 1.5 * std::sqrt(2.0) * full.pose_noise.position_m);
  CHECK(full.coasting_before_m > 5.0 * full.coasting_after_m);
  // Positions alone cannot explain two wrong radii and a turned encoder: the coasting tracks
  // stay off, and it says so.
  CalibrationOptions positions;
  positions.fit = {false, true, false};
  const CalibrationReport partial = Calibrate(c.file, {log}, positions);
  CHECK_FALSE(partial.explains_logs);
  REQUIRE_FALSE(partial.warnings.empty());
  CHECK_THAT(partial.warnings.back(),
             Catch::Contains("coasting wheels' tracks") && Catch::Contains("trail.csv"));
}

TEST_CASE("coasting logs: coast needs them, body and odometry refuse what they cannot model",
          "[calibration]") {
  const MismatchCase c = Case('A');
  const std::unique_ptr<Simulator> simulator = MakeSimulator(SimKind::kKinematic, c.file);
  const SwerveKinematics kinematics(c.file);
  MotionLog sweep =
      RecordMotionLog(*simulator, ExcitationSchedule(Excitation::kSweep, kinematics, 30.0, 1), 30.0,
                      0.05, 0.005, 1);
  sweep.source = "sweep.csv";
  CalibrationOptions coast;
  coast.residual = CalibrationResidual::kCoast;
  CHECK_THROWS_WITH(Calibrate(c.file, {sweep}, coast),
                    Catch::Contains("sweep.csv") && Catch::Contains("no wheel coasts"));
  CHECK(Calibrate(c.file, {sweep}, CalibrationOptions{}).residual == CalibrationResidual::kBoth);

  MotionLog trail = TrailLog(SimKind::kKinematic, c, 30.0);
  CHECK_THROWS_WITH(DriftOf(c.file, trail),
                    Catch::Contains("trail.csv") && Catch::Contains("coasts at t ="));
  // A log in which some wheel coasts throughout: nothing for (K7) or the report.
  for (MotionSample& s : trail.samples) s.commanded[2].coasting = true;
  CHECK_THROWS_WITH(Calibrate(c.file, {trail}, CalibrationOptions{}),
                    Catch::Contains("trail.csv") && Catch::Contains("coasts in every window"));
}

}  // namespace serl
