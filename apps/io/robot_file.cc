#include "serl/io/robot_file.h"

#include "serl/base/config_visitor.h"
#include "serl/io/yaml_config.h"

namespace serl {
namespace {

// The one list of a robot file's keys (docs/file-formats.md "Robot files").
void VisitRobot(ConfigVisitor& v, RobotParams* robot) {
  v.Field("name", &robot->name);
  v.Section("chassis", [&] {
    v.Field("length_m", &robot->chassis.length_m);
    v.Field("width_m", &robot->chassis.width_m);
    v.Field("height_m", &robot->chassis.height_m);
    v.Field("mass_kg", &robot->chassis.mass_kg);
  });
  v.Section("wheel_body", [&] {
    v.Field("mass_kg", &robot->wheel_body.mass_kg);
    v.Field("width_m", &robot->wheel_body.width_m);
  });
  v.Section("wheels", [&] {
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      WheelGeometry& g = robot->wheels[i];
      v.Section(kWheelNames[i], [&] {
        v.Field("x_m", &g.position_m.x());
        v.Field("y_m", &g.position_m.y());
        v.Field("radius_m", &g.radius_m);
        v.Field("steer_offset_rad", &g.steer_offset_rad);
      });
    }
  });
  v.Section("limits", [&] {
    v.Field("wheel_speed_mps", &robot->limits.wheel_speed_mps);
    v.Field("steer_rate_radps", &robot->limits.steer_rate_radps);
    v.Field("drive_torque_nm", &robot->limits.drive_torque_nm);
    v.Field("steer_torque_nm", &robot->limits.steer_torque_nm);
  });
}

RobotParams Parse(YamlReader reader) {
  RobotParams robot;
  ReadValidated(std::move(reader), YamlReader::Presence::kRequired, VisitRobot, &robot);
  return robot;
}

}  // namespace

RobotParams LoadRobotFile(const std::string& path) { return Parse(YamlReader::FromFile(path)); }

RobotParams ParseRobotFile(const std::string& text, const std::string& name) {
  return Parse(YamlReader::FromString(text, name));
}

std::string RobotFileText(const RobotParams& robot) {
  return "# serl robot file: SI units, radians; body frame x forward, y left "
         "(docs/file-formats.md).\n" +
         ConfigText(VisitRobot, robot);
}

}  // namespace serl
