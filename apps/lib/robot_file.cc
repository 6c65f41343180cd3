#include "serl/apps/robot_file.h"

#include <iomanip>
#include <sstream>

#include "serl/apps/yaml_reader.h"

namespace serl {
namespace {

using Presence = YamlReader::Presence;

RobotParams Parse(YamlReader& yaml) {
  RobotParams robot;
  yaml.Read("name", &robot.name, Presence::kRequired);
  {
    YamlReader chassis = yaml.Map("chassis");
    chassis.Read("length_m", &robot.chassis.length_m, Presence::kRequired);
    chassis.Read("width_m", &robot.chassis.width_m, Presence::kRequired);
    chassis.Read("height_m", &robot.chassis.height_m, Presence::kRequired);
    chassis.Read("mass_kg", &robot.chassis.mass_kg, Presence::kRequired);
    chassis.Finish();
  }
  {
    YamlReader body = yaml.Map("wheel_body");
    body.Read("mass_kg", &robot.wheel_body.mass_kg, Presence::kRequired);
    body.Read("width_m", &robot.wheel_body.width_m, Presence::kRequired);
    body.Finish();
  }
  {
    YamlReader wheels = yaml.Map("wheels");
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      YamlReader wheel = wheels.Map(kWheelNames[i]);
      WheelGeometry& g = robot.wheels[i];
      wheel.Read("x_m", &g.position_m.x(), Presence::kRequired);
      wheel.Read("y_m", &g.position_m.y(), Presence::kRequired);
      wheel.Read("radius_m", &g.radius_m, Presence::kRequired);
      wheel.Read("steer_offset_rad", &g.steer_offset_rad, Presence::kRequired);
      wheel.Finish();
    }
    wheels.Finish();
  }
  {
    YamlReader limits = yaml.Map("limits");
    limits.Read("wheel_speed_mps", &robot.limits.wheel_speed_mps, Presence::kRequired);
    limits.Read("steer_rate_radps", &robot.limits.steer_rate_radps, Presence::kRequired);
    limits.Read("drive_torque_nm", &robot.limits.drive_torque_nm, Presence::kRequired);
    limits.Read("steer_torque_nm", &robot.limits.steer_torque_nm, Presence::kRequired);
    limits.Finish();
  }
  yaml.Finish();
  std::string error;
  if (!robot.Validate(&error)) {
    const std::size_t colon = error.find(':');
    yaml.Fail(error.substr(0, colon), error.substr(colon + 2));
  }
  return robot;
}

}  // namespace

RobotParams LoadRobotFile(const std::string& path) {
  YamlReader yaml = YamlReader::FromFile(path);
  return Parse(yaml);
}

RobotParams ParseRobotFile(const std::string& text, const std::string& name) {
  YamlReader yaml = YamlReader::FromString(text, name);
  return Parse(yaml);
}

std::string RobotFileText(const RobotParams& robot) {
  std::ostringstream out;
  out << std::setprecision(17);
  out << "# serl robot file: SI units, radians; body frame x forward, y left (README.md).\n"
      << "name: " << robot.name << "\n"
      << "chassis:\n"
      << "  length_m: " << robot.chassis.length_m << "\n"
      << "  width_m: " << robot.chassis.width_m << "\n"
      << "  height_m: " << robot.chassis.height_m << "\n"
      << "  mass_kg: " << robot.chassis.mass_kg << "\n"
      << "wheel_body:\n"
      << "  mass_kg: " << robot.wheel_body.mass_kg << "\n"
      << "  width_m: " << robot.wheel_body.width_m << "\n"
      << "wheels:  # front-left, front-right, rear-left, rear-right\n";
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const WheelGeometry& g = robot.wheels[i];
    out << "  " << kWheelNames[i] << ":\n"
        << "    x_m: " << g.position_m.x() << "\n"
        << "    y_m: " << g.position_m.y() << "\n"
        << "    radius_m: " << g.radius_m << "\n"
        << "    steer_offset_rad: " << g.steer_offset_rad << "\n";
  }
  out << "limits:\n"
      << "  wheel_speed_mps: " << robot.limits.wheel_speed_mps << "\n"
      << "  steer_rate_radps: " << robot.limits.steer_rate_radps << "\n"
      << "  drive_torque_nm: " << robot.limits.drive_torque_nm << "\n"
      << "  steer_torque_nm: " << robot.limits.steer_torque_nm << "\n";
  return out.str();
}

}  // namespace serl
