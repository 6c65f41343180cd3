// serl log and serl calibrate, and the files they read: logs, mismatch files, --fit.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "serl/cli/command.h"
#include "serl/figures/calibration_report.h"
#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"
#include "serl/io/data_paths.h"
#include "serl/io/motion_log_file.h"
#include "serl/io/plant_file.h"
#include "serl/io/robot_file.h"
#include "serl/kinematics/angle.h"
#include "serl/kinematics/calibration.h"
#include "support/temp_paths.h"

namespace serl {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) { return testing::TempPath(name).string(); }

// A small valid log: 30 rows of the robot rolling forward at 0.5 m/s.
MotionLog ForwardLog() {
  MotionLog log;
  for (int k = 0; k < 30; ++k) {
    MotionSample s;
    s.t_s = 0.05 * k;
    s.pose = {0.025 * k, 0.0, 0.0};
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      s.commanded[i] = {0.0, 5.0};
      s.measured[i] = {0.0, 5.0};
    }
    log.samples.push_back(s);
  }
  return log;
}

// The text with `line` (1 = header) having cell `column` (0-based) replaced by `value`, or the
// line dropped when `column` is negative.
std::string Edited(const std::string& text, int line, int column, const std::string& value) {
  std::istringstream in(text);
  std::string out, current;
  for (int number = 1; std::getline(in, current); ++number) {
    if (number == line) {
      if (column < 0) continue;
      std::size_t begin = 0;
      for (int c = 0; c < column; ++c) begin = current.find(',', begin) + 1;
      current.replace(begin, current.find(',', begin) - begin, value);
    }
    out += current + "\n";
  }
  return out;
}

std::string LoadError(const std::string& text) {
  const std::string path = TempPath("bad_log.csv");
  WriteFileAtomically(path, text);
  try {
    LoadMotionLog(path);
  } catch (const ConfigError& e) {
    fs::remove(path);
    return e.what();
  }
  fs::remove(path);
  return "accepted";
}

}  // namespace

TEST_CASE("calibration logs round-trip through their CSV", "[apps][calibration]") {
  const std::string path = TempPath("log.csv");
  WriteFileAtomically(path, MotionLogText(ForwardLog()));
  const MotionLog log = LoadMotionLog(path);
  REQUIRE(log.samples.size() == 30);
  CHECK(log.source == path);
  CHECK(log.samples[29].t_s == Approx(1.45));
  CHECK(log.samples[29].pose.x_m == Approx(0.725));
  CHECK(log.samples[3].measured[2].spin_rate_radps == 5.0);
  CHECK_FALSE(log.samples[3].commanded[2].coasting);
  // Coasting flags survive; a log without the flag columns (older, or exported) drives.
  MotionLog coasting = ForwardLog();
  coasting.samples[4].commanded[1].coasting = true;
  WriteFileAtomically(path, MotionLogText(coasting));
  CHECK(LoadMotionLog(path).samples[4].commanded[1].coasting);
  CHECK_FALSE(LoadMotionLog(path).samples[5].commanded[1].coasting);
  std::string without_flags;  // cells 6, 11, 16, 21: the four *_coast_cmd columns
  {
    std::istringstream in(MotionLogText(coasting));
    for (std::string line; std::getline(in, line);) {
      std::istringstream cells(line);
      int column = 0;
      std::string kept;
      for (std::string cell; std::getline(cells, cell, ','); ++column)
        if (column < 6 || (column - 6) % 5 != 0) kept += (kept.empty() ? "" : ",") + cell;
      without_flags += kept + "\n";
    }
  }
  REQUIRE(without_flags.find("coast") == std::string::npos);
  WriteFileAtomically(path, without_flags);
  const MotionLog driven = LoadMotionLog(path);
  CHECK_FALSE(driven.samples[4].commanded[1].coasting);
  CHECK(driven.samples[4].measured[1].spin_rate_radps == 5.0);
  fs::remove(path);
}

TEST_CASE("a calibration log exported with Windows line ends reads as the same log",
          "[apps][calibration]") {
  const std::string text = MotionLogText(ForwardLog());
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::string path = TempPath("crlf_log.csv");
  WriteFileAtomically(path, crlf);
  const MotionLog log = LoadMotionLog(path);
  fs::remove(path);
  REQUIRE(log.samples.size() == 30);
  CHECK(MotionLogText(log) == text);
}

TEST_CASE("an exported log with its own column names and units reads through a column map",
          "[apps][calibration]") {
  // Another program's export: its own names, millimetres, degrees, rpm, no command columns,
  // an extra column, and the columns in another order.
  const MotionLog original = ForwardLog();
  std::string text = "stamp,yaw_deg,px_mm,py_mm,battery_v";
  for (std::string_view w : kWheelNames) {
    const std::string name(w);
    text.append(",").append(name).append("_angle_deg,").append(name).append("_rpm");
  }
  text += "\n";
  constexpr double kDegPerRad = 180.0 / kPi, kRpmPerRadps = 60.0 / (2.0 * kPi);
  char cell[160];
  for (const MotionSample& s : original.samples) {
    std::snprintf(cell, sizeof cell, "%.12g,%.12g,%.12g,%.12g,24.1", s.t_s,
                  s.pose.theta_rad * kDegPerRad, 1e3 * s.pose.x_m, 1e3 * s.pose.y_m);
    text += cell;
    for (const WheelState& w : s.measured) {
      std::snprintf(cell, sizeof cell, ",%.12g,%.12g", w.steer_rad * kDegPerRad,
                    w.spin_rate_radps * kRpmPerRadps);
      text += cell;
    }
    text += "\n";
  }
  const std::string path = TempPath("exported_log.csv");
  WriteFileAtomically(path, text);
  auto factor = [](double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return std::string(text);
  };
  std::string map =
      "time_s=stamp,x_m=px_mm*0.001,y_m=py_mm*0.001,theta_rad=yaw_deg*" + factor(1.0 / kDegPerRad);
  for (std::string_view w : kWheelNames) {
    const std::string name(w);
    map.append(",").append(name).append("_steer_rad=").append(name).append("_angle_deg*");
    map.append(factor(1.0 / kDegPerRad));
    map.append(",").append(name).append("_spin_radps=").append(name).append("_rpm*");
    map.append(factor(1.0 / kRpmPerRadps));
  }
  const MotionLog log = LoadMotionLog(path, ParseLogColumnMap(map, "--columns"));
  REQUIRE(log.samples.size() == original.samples.size());
  for (std::size_t k = 0; k < log.samples.size(); ++k) {
    CHECK(log.samples[k].t_s == Approx(original.samples[k].t_s));
    CHECK(log.samples[k].pose.x_m == Approx(original.samples[k].pose.x_m).margin(1e-9));
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      CHECK(log.samples[k].measured[i].spin_rate_radps ==
            Approx(original.samples[k].measured[i].spin_rate_radps).epsilon(1e-9));
      CHECK(log.samples[k].commanded[i].spin_rate_radps == 0.0);
    }
  }
  // serl calibrate takes the same map.
  const std::string out = TempPath("exported_calibrated.yaml");
  CHECK(RunCalibrate({"--log", path, "--columns", map, "--fit", "radius", "--out", out}) == 0);
  // A map naming a column the file lacks: the error names the file, its column and the map.
  std::string wrong = map;
  wrong.replace(wrong.find("x_m=px_mm"), 9, "x_m=pose_x");
  CHECK_THROWS_WITH(LoadMotionLog(path, ParseLogColumnMap(wrong, "--columns")),
                    Catch::Contains(path + ":1: missing column 'pose_x' (--columns maps x_m"));
  // Without a map the file's own names are missing.
  CHECK_THROWS_WITH(LoadMotionLog(path), Catch::Contains("missing column 'time_s'"));
  fs::remove(path);
  fs::remove(out);
}

TEST_CASE("bad column maps are refused naming the option and the entry", "[apps][calibration]") {
  CHECK_THROWS_WITH(ParseLogColumnMap("x_m", "--columns"),
                    Catch::Contains("--columns: expected serl_column=their_column[*factor]"));
  CHECK_THROWS_WITH(ParseLogColumnMap("x_m=", "--columns"), Catch::Contains("got 'x_m='"));
  CHECK_THROWS_WITH(ParseLogColumnMap("pose=px", "--columns"),
                    Catch::Contains("'pose' is not a calibration log column"));
  CHECK_THROWS_WITH(ParseLogColumnMap("x_m=a,x_m=b", "--columns"),
                    Catch::Contains("x_m is mapped twice"));
  for (const char* factor : {"0", "abc", "inf", "1e999", ""}) {
    CAPTURE(factor);
    CHECK_THROWS_WITH(ParseLogColumnMap(std::string("x_m=px*") + factor, "--columns"),
                      Catch::Contains("x_m: expected a finite non-zero factor"));
  }
  CHECK(ParseLogColumnMap("", "--columns").sources.empty());
  CHECK_THROWS_WITH(ParseLogColumnMap("fr_coast_cmd=drive_off*2", "--columns"),
                    Catch::Contains("fr_coast_cmd is a 0/1 flag and takes no factor"));
  const LogColumnMap map = ParseLogColumnMap("x_m=px*0.001,time_s=t", "--columns");
  CHECK(map.sources.at("x_m").column == "px");
  CHECK(map.sources.at("x_m").factor == 0.001);
  CHECK(map.sources.at("time_s").factor == 1.0);
}

TEST_CASE("bad calibration logs are rejected naming file, line and column", "[apps][calibration]") {
  const std::string good = MotionLogText(ForwardLog());
  // Missing column: drop rr_spin_radps (the last) from the header and every row.
  std::string missing;
  {
    std::istringstream in(good);
    std::string line;
    while (std::getline(in, line)) missing += line.substr(0, line.rfind(',')) + "\n";
  }
  CHECK_THAT(LoadError(missing), Catch::Contains("bad_log.csv:1: missing column 'rr_spin_radps'"));
  CHECK_THAT(LoadError(Edited(good, 5, 1, "nan")),
             Catch::Contains("bad_log.csv:5: x_m: expected a finite number") &&
                 Catch::Contains("got 'nan'"));
  // Finite but absurd: 1e300 m would make the fit's cost inf; a spin of 1e6 rad/s is no motor.
  CHECK_THAT(LoadError(Edited(good, 4, 2, "1e300")),
             Catch::Contains("bad_log.csv:4: y_m: expected a finite number of magnitude at most "
                             "100000 m, got '1e300'"));
  CHECK_THAT(LoadError(Edited(good, 6, 8, "-1e6")),
             Catch::Contains("bad_log.csv:6: fl_spin_radps") && Catch::Contains("10000 rad/s"));
  CHECK_THAT(LoadError(Edited(good, 8, 0, "1e12")), Catch::Contains("bad_log.csv:8: time_s"));
  // A coasting flag is 0 or 1, nothing that could be half a motor.
  for (const char* flag : {"2", "0.5", "true", ""}) {
    CAPTURE(flag);
    CHECK_THAT(LoadError(Edited(good, 5, 6, flag)),
               Catch::Contains("bad_log.csv:5: fl_coast_cmd: expected 0 or 1, got '" +
                               std::string(flag) + "'"));
  }
  CHECK_THAT(LoadError(Edited(good, 3, 1, "abc")),
             Catch::Contains("bad_log.csv:3: x_m: expected a number, got 'abc'"));
  CHECK_THAT(LoadError(Edited(good, 7, 0, "0.1")),
             Catch::Contains("bad_log.csv:7: time_s 0.1 does not increase"));
  // A pose glitch (a sensor outlier, a wrong column): 50 m in one 50 ms row, 2 rad at once.
  CHECK_THAT(LoadError(Edited(good, 9, 1, "50")),
             Catch::Contains("bad_log.csv:9: the pose jumps") && Catch::Contains("50 m/s"));
  CHECK_THAT(LoadError(Edited(good, 9, 3, "2")),
             Catch::Contains("bad_log.csv:9: the pose jumps") && Catch::Contains("20 rad/s"));
  // A heading logged wrapped turns the short way round: 2π is no turn at all.
  CHECK(LoadError(Edited(good, 9, 3, "6.283185307179586")) == "accepted");
  std::string short_log = good;
  for (int k = 0; k < 25; ++k) short_log = Edited(short_log, 2, -1, "");
  CHECK_THAT(LoadError(short_log),
             Catch::Contains("bad_log.csv: 5 rows") && Catch::Contains("at least 20"));
}

TEST_CASE("mismatch files override key by key and reject bad keys and values",
          "[apps][calibration]") {
  const std::string path = TempPath("mismatch.yaml");
  WriteFileAtomically(path, "radius_scale: {fl: 0.95}\nsteer_offset_rad:\n  fr: 0.05\n");
  const PlantOptions plant = LoadPlantFile(path);
  CHECK(plant.radius_scale[0] == 0.95);
  CHECK(plant.radius_scale[1] == 1.0);
  CHECK(plant.steer_offset_rad[1] == 0.05);
  CHECK(plant.drive_torque_scale[3] == 1.0);
  WriteFileAtomically(path, "radius_scale: {fl: 0.95, fx: 1}\n");
  CHECK_THROWS_WITH(LoadPlantFile(path),
                    Catch::Contains("mismatch.yaml:1") && Catch::Contains("fx"));
  WriteFileAtomically(path, "friction_scale: 1\nradius_scale:\n  rr: 5\n");
  CHECK_THROWS_WITH(LoadPlantFile(path),
                    Catch::Contains("mismatch.yaml:3") && Catch::Contains("radius_scale.rr"));
  WriteFileAtomically(path, PlantFileText(plant));
  CHECK(LoadPlantFile(path).radius_scale[0] == 0.95);
  fs::remove(path);
}

TEST_CASE("the fit list names a subset of radius, position, steer_offset", "[apps][calibration]") {
  const CalibrationFit fit = ParseCalibrationFit("radius,steer_offset");
  CHECK(fit.radius);
  CHECK_FALSE(fit.position);
  CHECK(fit.steer_offset);
  CHECK_THROWS_WITH(ParseCalibrationFit("radius,wheelbase"), Catch::Contains("'wheelbase'"));
  CHECK_THROWS_WITH(ParseCalibrationFit(""), Catch::Contains("names no parameter"));
}

TEST_CASE(
    "serl log then serl calibrate recover a mismatched kinematic robot, and the "
    "calibrated file drives",
    "[apps][calibration]") {
  const fs::path dir = TempPath("calibrate");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string mismatch = (dir / "mismatch.yaml").string();
  WriteFileAtomically(mismatch, "radius_scale: {fl: 0.95}\nsteer_offset_rad: {fr: 0.0524}\n");
  const std::string log = (dir / "log.csv").string();
  REQUIRE(RunLog({"--sim", "kinematic", "--mismatch", mismatch, "--excitation", "random",
                  "--seconds", "120", "--seed", "3", "--out", log}) == 0);
  const std::string out = (dir / "cal" / "calibrated.yaml").string();
  REQUIRE(RunCalibrate({"--log", log, "--out", out, "--fit", "radius,steer_offset"}) == 0);
  const RobotParams calibrated = LoadRobotFile(out);
  CHECK(calibrated.name == "default_calibrated");
  CHECK(calibrated.wheels[0].radius_m == Approx(0.095).margin(0.001));
  CHECK(calibrated.wheels[1].steer_offset_rad == Approx(0.0524).margin(0.009));
  CHECK(calibrated.wheels[2].radius_m == Approx(0.1).margin(0.001));
  for (const char* file :
       {"calibrated.report.txt", "calibrated.residuals.csv", "calibrated.residuals.png"})
    CHECK(fs::file_size(dir / "cal" / file) > 100);
  CHECK_THAT(ReadFile((dir / "cal" / "calibrated.report.txt").string()),
             Catch::Contains("wheels.fl.radius_m") && Catch::Contains("body motion (K7) RMS") &&
                 Catch::Contains("Ceres Solver Report"));
  // The calibrated robot file is a robot file: serl drive takes it.
  CHECK(RunDrive({"--sim", "kinematic", "--twist", "0.3,0,0", "--seconds", "1", "--robot", out}) ==
        0);
  fs::remove_all(dir);
}

TEST_CASE(
    "serl calibrate --validate reports first what calibration bought, --strict refuses an "
    "unexplained fit",
    "[apps][calibration]") {
  const fs::path dir = testing::FreshTempDir("calibrate_validate");
  const std::string mismatch = (dir / "mismatch.yaml").string();
  WriteFileAtomically(mismatch,
                      "radius_scale: {fl: 0.95, rr: 1.04}\nsteer_offset_rad: {fr: 0.0524}\n"
                      "pose_noise_m: 0.002\npose_noise_rad: 0.002\n");
  const std::string log = (dir / "log.csv").string();
  const std::string held_out = (dir / "held_out.csv").string();
  REQUIRE(RunLog({"--sim", "kinematic", "--mismatch", mismatch, "--excitation", "random",
                  "--seconds", "120", "--seed", "3", "--out", log}) == 0);
  REQUIRE(RunLog({"--sim", "kinematic", "--mismatch", mismatch, "--seconds", "60", "--seed", "4",
                  "--out", held_out}) == 0);
  const std::string out = (dir / "calibrated.yaml").string();
  REQUIRE(RunCalibrate({"--log", log, "--residual", "body", "--validate", held_out, "--strict",
                        "--out", out}) == 0);
  const std::string report = ReadFile((dir / "calibrated.report.txt").string());
  CHECK(
      report.starts_with("what calibration bought: odometry (K3, K5) open-loop over " + held_out));
  CHECK_THAT(report, Catch::Contains("the model explains the logs"));
  CHECK(fs::file_size(dir / "calibrated.validation.png") > 1000);
  const MotionLog validation = LoadMotionLog(held_out);
  const OdometryDrift before = DriftOf(LoadRobotFile(DataPath("robots/default.yaml")), validation);
  const OdometryDrift after = DriftOf(LoadRobotFile(out), validation);
  CHECK(after.final_m < before.final_m / 3.0);
  CHECK(after.rms_m < before.rms_m / 3.0);

  // Positions alone cannot explain two wrong radii and a turned encoder: a warning, and with
  // --strict an error and no file.
  const std::string positions = (dir / "positions.yaml").string();
  REQUIRE(RunCalibrate(
              {"--log", log, "--residual", "body", "--fit", "position", "--out", positions}) == 0);
  CHECK_THAT(ReadFile((dir / "positions.report.txt").string()),
             Catch::Contains("warning: the model does not explain " + log));
  fs::remove(positions);
  CHECK(RunCalibrate({"--log", log, "--residual", "body", "--fit", "position", "--strict", "--out",
                      positions}) == 1);
  CHECK_FALSE(fs::exists(positions));
  CHECK(RunCalibrate({"--log", log, "--residual", "wheels", "--out", positions}) == 1);
  CHECK(RunCalibrate(
            {"--log", log, "--validate", (dir / "missing.csv").string(), "--out", positions}) == 1);
  CHECK_FALSE(fs::exists(positions));
  fs::remove_all(dir);
}

TEST_CASE("serl log --excitation trail calibrates an ODE robot that slips from its coasting wheels",
          "[apps][calibration]") {
  const fs::path dir = testing::FreshTempDir("calibrate_trail");
  const std::string mismatch = (dir / "mismatch.yaml").string();
  WriteFileAtomically(mismatch,
                      "radius_scale: {rl: 0.97}\nsteer_offset_rad: {fl: -0.04, rr: 0.03}\n"
                      "pose_noise_m: 0.001\npose_noise_rad: 0.001\n");
  const std::string log = (dir / "trail.csv").string();
  REQUIRE(RunLog({"--mismatch", mismatch, "--excitation", "trail", "--out", log}) == 0);
  CHECK_THAT(ReadFile(log), Catch::Contains("fl_coast_cmd"));
  const std::string out = (dir / "calibrated.yaml").string();
  REQUIRE(RunCalibrate({"--log", log, "--strict", "--out", out}) == 0);  // auto: coast
  const std::string report = ReadFile((dir / "calibrated.report.txt").string());
  CHECK_THAT(report, Catch::Contains("residual coast") &&
                         Catch::Contains("coasting wheel tracks") &&
                         Catch::Contains("the model explains the logs"));
  CHECK_THAT(
      ReadFile((dir / "calibrated.coasting.csv").string()),
      Catch::StartsWith("source,t_s,t_plot_s,wheel,before_m,after_m\n") && Catch::Contains(",rr,"));
  CHECK(fs::file_size(dir / "calibrated.coasting.png") > 1000);
  const RobotParams calibrated = LoadRobotFile(out);
  CHECK(calibrated.wheels[0].steer_offset_rad == Approx(-0.04).margin(0.0087));
  CHECK(calibrated.wheels[3].steer_offset_rad == Approx(0.03).margin(0.0087));
  CHECK(calibrated.wheels[2].radius_m == Approx(0.097).epsilon(0.01));

  // A held-out drive with the calibrated file's commands on the same robot: odometry from the
  // calibrated file follows it, the nominal file's does not.
  const std::string held_out = (dir / "held_out.csv").string();
  REQUIRE(RunLog({"--robot", out, "--plant-robot", DataPath("robots/default.yaml"), "--mismatch",
                  mismatch, "--seconds", "60", "--seed", "2", "--out", held_out}) == 0);
  const MotionLog validation = LoadMotionLog(held_out);
  const OdometryDrift before = DriftOf(LoadRobotFile(DataPath("robots/default.yaml")), validation);
  const OdometryDrift after = DriftOf(calibrated, validation);
  CHECK(after.final_m < before.final_m / 3.0);
  CHECK(after.rms_m < before.rms_m / 3.0);

  // Odometry cannot model a coasting wheel: a trail log is no validation log, and nothing is
  // written.
  const std::string refused = (dir / "refused.yaml").string();
  CHECK(RunCalibrate({"--log", log, "--validate", log, "--out", refused}) == 1);
  CHECK_FALSE(fs::exists(refused));
  // Nor can (K7) be asked to fit coasting wheels' logs alone, or coast a log without them.
  CHECK(RunCalibrate({"--log", held_out, "--residual", "coast", "--out", refused}) == 1);
  CHECK_FALSE(fs::exists(refused));
  fs::remove_all(dir);
}

TEST_CASE("serl calibrate warns about parameters a log does not excite, and refuses bad input",
          "[apps][calibration]") {
  const fs::path dir = TempPath("calibrate_weak");
  fs::remove_all(dir);
  fs::create_directories(dir);
  // 20 s of the sweep: translations only, no turning.
  const std::string log = (dir / "straight.csv").string();
  REQUIRE(RunLog({"--sim", "kinematic", "--seconds", "20", "--out", log}) == 0);
  const std::string out = (dir / "calibrated.yaml").string();
  REQUIRE(RunCalibrate({"--log", log, "--out", out, "--fit", "position"}) == 0);
  CHECK_THAT(ReadFile((dir / "calibrated.report.txt").string()),
             Catch::Contains("warning: not excited by " + log) && Catch::Contains("wheels.rr.y_m"));
  CHECK(RunCalibrate({"--log", (dir / "missing.csv").string(), "--out", out}) == 1);
  // A robot that never moves: refused, and no calibrated file written.
  MotionLog still = ForwardLog();
  for (int k = 30; k < 400; ++k) {
    MotionSample s = still.samples.back();
    s.t_s = 0.05 * k;
    still.samples.push_back(s);
  }
  for (MotionSample& s : still.samples) {
    s.pose = {1.0, 2.0, 0.5};
    for (std::size_t i = 0; i < kNumWheels; ++i) s.measured[i].spin_rate_radps = 0.0;
  }
  const std::string still_log = (dir / "still.csv").string();
  WriteFileAtomically(still_log, MotionLogText(still));
  const std::string still_out = (dir / "still_calibrated.yaml").string();
  CHECK(RunCalibrate({"--log", still_log, "--out", still_out}) == 1);
  CHECK_FALSE(fs::exists(still_out));
  CHECK(RunCalibrate({"--log", log, "--out", out, "--fit", "mass"}) == 1);
  CHECK(RunCalibrate({"--out", out}) == 2);
  CHECK(RunLog({"--excitation", "chirp", "--out", log}) == 1);
  CHECK(RunLog({"--seconds", "-1", "--out", log}) == 1);
  fs::remove_all(dir);
}

TEST_CASE("a calibration window the logs cannot hold is refused naming the limit",
          "[apps][calibration]") {
  const fs::path dir = testing::FreshTempDir("calibrate_window");
  const std::string log = (dir / "log.csv").string();
  REQUIRE(RunLog({"--sim", "kinematic", "--excitation", "random", "--seconds", "20", "--seed", "1",
                  "--out", log}) == 0);
  const std::string out = (dir / "calibrated.yaml").string();
  for (const char* window : {"1e308", "61", "-1"})
    CHECK(RunCalibrate({"--log", log, "--window", window, "--out", out}) == 1);
  CHECK(RunCalibrate({"--log", log, "--window", "40", "--out", out}) == 1);  // longer than 20 s
  CHECK_FALSE(fs::exists(out));
  CalibrationOptions options;
  options.window_s = 40.0;
  CHECK_THROWS_WITH(Calibrate(RobotParams{}, {LoadMotionLog(log)}, options),
                    Catch::Contains("no window of 40 s fits in the logs (the longest lasts"));
  options.window_s = 1e308;
  CHECK_THROWS_WITH(Calibrate(RobotParams{}, {LoadMotionLog(log)}, options),
                    Catch::Contains("window_s: expected a number in [0.001, 60]"));
  fs::remove_all(dir);
}

// The fit-quality check on both sides (docs/calibration.md "Fit quality"): made-up ODE robots
// with radii and steering offsets off calibrate under --strict to their truth, while a log read
// from the wrong column and a robot file whose offsets are not fitted are refused.
TEST_CASE("the fit-quality check passes a robot's compliance and refuses a wrong model",
          "[apps][calibration]") {
  const fs::path dir = testing::FreshTempDir("calibrate_quality");
  const std::string mismatch = (dir / "mismatch.yaml").string();
  WriteFileAtomically(
      mismatch, "radius_scale: {fl: 0.96, rr: 1.03}\nsteer_offset_rad: {fr: 0.05, rl: -0.04}\n");
  RobotParams light = LoadRobotFile(DataPath("robots/default.yaml"));
  light.name = "light";
  light.chassis.mass_kg = 22.0;
  for (WheelGeometry& w : light.wheels) w.radius_m = 0.11;
  RobotParams heavy = LoadRobotFile(DataPath("robots/default.yaml"));
  heavy.name = "heavy";
  heavy.chassis.mass_kg = 80.0;
  for (WheelGeometry& w : heavy.wheels) {
    w.radius_m = 0.08;
    w.position_m.y() *= 1.3;
  }
  for (const RobotParams& robot : {light, heavy}) {
    INFO(robot.name);
    const std::string file = (dir / (robot.name + ".yaml")).string();
    WriteFileAtomically(file, RobotFileText(robot));
    const std::string log = (dir / (robot.name + ".csv")).string();
    REQUIRE(RunLog({"--robot", file, "--mismatch", mismatch, "--excitation", "trail", "--out",
                    log}) == 0);
    const std::string out = (dir / (robot.name + "_cal.yaml")).string();
    REQUIRE(RunCalibrate({"--log", log, "--robot", file, "--strict", "--out", out}) == 0);
    const RobotParams calibrated = LoadRobotFile(out);
    const double r = robot.wheels[0].radius_m;
    CHECK(calibrated.wheels[0].radius_m == Approx(0.96 * r).epsilon(1e-3));
    CHECK(calibrated.wheels[3].radius_m == Approx(1.03 * r).epsilon(1e-3));
    CHECK(calibrated.wheels[1].steer_offset_rad == Approx(0.05).margin(1e-3));
    CHECK(calibrated.wheels[2].steer_offset_rad == Approx(-0.04).margin(1e-3));
    // The offsets left out of the fit: the tracks stay centimetres off.
    const std::string refused = (dir / (robot.name + "_refused.yaml")).string();
    CHECK(RunCalibrate({"--log", log, "--robot", file, "--fit", "radius", "--strict", "--out",
                        refused}) == 1);
    CHECK_FALSE(fs::exists(refused));
  }
  // fl's spin read from rl's column.
  const std::string log = (dir / "light.csv").string(), swapped = (dir / "swapped.csv").string();
  std::string text = ReadFile(log);
  const std::size_t header_end = text.find('\n');
  std::string header = text.substr(0, header_end);
  const std::size_t fl = header.find("fl_spin_radps"), rl = header.find("rl_spin_radps");
  header.replace(rl, 13, "fl_spin_radps").replace(fl, 13, "rl_spin_radps");
  WriteFileAtomically(swapped, header + text.substr(header_end));
  const std::string refused = (dir / "swapped_cal.yaml").string();
  CHECK(RunCalibrate({"--log", swapped, "--robot", (dir / "light.yaml").string(), "--strict",
                      "--out", refused}) == 1);
  CHECK_FALSE(fs::exists(refused));
  fs::remove_all(dir);
}

}  // namespace serl
