#include "serl/io/robot_file.h"

#include <catch2/catch.hpp>

#include "serl/io/config_error.h"

namespace serl {
namespace {

const std::string kDefaultFile = std::string(SERL_TEST_DATA_DIR) + "/robots/default.yaml";

bool SameRobot(const RobotParams& a, const RobotParams& b) {
  return RobotFileText(a) == RobotFileText(b);
}

// The error message of loading `text` as robot file "bad.yaml".
std::string ErrorOf(const std::string& text) {
  try {
    ParseRobotFile(text, "bad.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string DefaultText() { return RobotFileText(RobotParams{}); }

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

TEST_CASE("data/robots/default.yaml holds the defaults in code", "[apps][config]") {
  CHECK(SameRobot(LoadRobotFile(kDefaultFile), RobotParams{}));
}

TEST_CASE("A robot file round-trips exactly", "[apps][config]") {
  RobotParams robot;
  robot.name = "calibrated";
  robot.wheels[2].radius_m = 0.0987654321012345;
  robot.wheels[1].steer_offset_rad = -0.0523598775598;
  robot.wheels[3].position_m = {-0.301234567, -0.2499999};
  const RobotParams again = ParseRobotFile(RobotFileText(robot), "mem");
  CHECK(again.wheels[2].radius_m == robot.wheels[2].radius_m);
  CHECK(again.wheels[1].steer_offset_rad == robot.wheels[1].steer_offset_rad);
  CHECK(again.wheels[3].position_m == robot.wheels[3].position_m);
  CHECK(again.name == "calibrated");
}

TEST_CASE("Bad robot files name the file, the line and the key", "[apps][config]") {
  SECTION("missing key") {
    const std::string e = ErrorOf(Replace(DefaultText(), "  steer_rate_radps: 4\n", ""));
    CHECK_THAT(e, Catch::Contains("bad.yaml:") && Catch::Contains("limits.steer_rate_radps") &&
                      Catch::Contains("required key is missing"));
  }
  SECTION("unknown key") {
    const std::string e =
        ErrorOf(Replace(DefaultText(), "  mass_kg: 40\n", "  mass_kg: 40\n  colour: red\n"));
    CHECK_THAT(e, Catch::Contains("bad.yaml:8:") && Catch::Contains("chassis.colour") &&
                      Catch::Contains("unknown key"));
  }
  SECTION("value of the wrong type") {
    const std::string e = ErrorOf(
        Replace(DefaultText(), "    radius_m: 0.10000000000000001\n", "    radius_m: ten\n"));
    CHECK_THAT(e, Catch::Contains("bad.yaml:15:") && Catch::Contains("wheels.fl.radius_m") &&
                      Catch::Contains("expected a number"));
  }
  SECTION("value out of range") {
    const std::string e =
        ErrorOf(Replace(DefaultText(), "  wheel_speed_mps: 1\n", "  wheel_speed_mps: -2\n"));
    CHECK_THAT(e, Catch::Contains("limits.wheel_speed_mps") && Catch::Contains("positive") &&
                      Catch::Contains("-2"));
    CHECK(e.rfind("bad.yaml:", 0) == 0);
  }
  SECTION("physically absurd values") {
    const std::pair<std::string, std::string> cases[] = {
        {Replace(DefaultText(), "    radius_m: 0.10000000000000001\n", "    radius_m: 1e-9\n"),
         "wheels.fl.radius_m"},
        {Replace(DefaultText(), "  mass_kg: 40\n", "  mass_kg: 1e308\n"), "chassis.mass_kg"},
        {Replace(DefaultText(), "  mass_kg: 40\n", "  mass_kg: 1e-300\n"), "chassis.mass_kg"},
        {Replace(DefaultText(), "  length_m: 0.80000000000000004\n", "  length_m: 1e-9\n"),
         "chassis.length_m"},
        {Replace(DefaultText(), "  wheel_speed_mps: 1\n", "  wheel_speed_mps: 1e308\n"),
         "limits.wheel_speed_mps"},
        {Replace(DefaultText(), "    x_m: 0.29999999999999999\n", "    x_m: 500\n"),
         "wheels.fl.x_m"}};
    for (const auto& [text, key] : cases) {
      const std::string e = ErrorOf(text);
      INFO(e);
      CHECK_THAT(
          e, Catch::StartsWith("bad.yaml:") && Catch::Contains(key) && Catch::Contains("expected"));
    }
  }
  SECTION("a wheel missing") {
    std::string text = DefaultText();
    const std::size_t rr = text.find("  rr:");
    text.erase(rr, text.find("limits:") - rr);
    CHECK_THAT(ErrorOf(text), Catch::Contains("wheels.rr") && Catch::Contains("missing"));
  }
  SECTION("not YAML") {
    CHECK_THAT(ErrorOf("chassis: [1, 2\n"),
               Catch::Contains("bad.yaml:") && Catch::Contains("not valid YAML"));
  }
  SECTION("no such file") {
    CHECK_THROWS_WITH(LoadRobotFile("/nonexistent/robot.yaml"),
                      Catch::Contains("/nonexistent/robot.yaml") && Catch::Contains("cannot open"));
  }
}

}  // namespace
}  // namespace serl
