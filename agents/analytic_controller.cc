#include "serl/agents/analytic_controller.h"

#include <algorithm>
#include <cmath>

#include "serl/base/enum_names.h"
#include "serl/base/validate.h"
#include "serl/kinematics/ideal_reference.h"
#include "serl/kinematics/steer_then_drive.h"

namespace serl {
namespace {

constexpr EnumNames<AnalyticLaw, 2> kLawNames{
    {{AnalyticLaw::kProportional, "proportional"}, {AnalyticLaw::kScrew, "screw"}}};

}  // namespace

std::string_view ToString(AnalyticLaw law) { return NameOf(kLawNames, law); }
bool Parse(std::string_view name, AnalyticLaw* law) { return ValueOf(kLawNames, name, law); }

bool AnalyticGains::Validate(std::string* error) const {
  return CheckInRange(error, "position_gain_per_s", position_gain_per_s, 1e-3, 100.0) &&
         CheckInRange(error, "heading_gain_per_s", heading_gain_per_s, 1e-3, 100.0);
}

AnalyticController::AnalyticController(const RobotParams& robot, const AnalyticGains& gains)
    : kinematics_(robot), gains_(gains), max_yaw_rate_radps_(MaxYawRate(robot)) {}

Twist2 AnalyticController::Twist(const Pose2& X_WR, const Pose2& X_WG) const {
  const Pose2 e = Between(X_WR, X_WG);
  if (gains_.law == AnalyticLaw::kScrew) {  // eq. (A2)
    return kinematics_.Desaturate({gains_.position_gain_per_s * e.x_m,
                                   gains_.position_gain_per_s * e.y_m,
                                   gains_.heading_gain_per_s * e.theta_rad});
  }
  double vx = gains_.position_gain_per_s * e.x_m;
  double vy = gains_.position_gain_per_s * e.y_m;
  const double speed = std::hypot(vx, vy);
  const double v_max = kinematics_.robot().limits.wheel_speed_mps;
  if (speed > v_max) {  // saturate the speed, keep the direction to the goal
    vx *= v_max / speed;
    vy *= v_max / speed;
  }
  const double omega = std::clamp(gains_.heading_gain_per_s * e.theta_rad, -max_yaw_rate_radps_,
                                  max_yaw_rate_radps_);
  return kinematics_.Desaturate({vx, vy, omega});
}

WheelCommands AnalyticController::Command(const Pose2& X_WR, const Pose2& X_WG,
                                          const WheelStates& measured) const {
  const WheelCommands commands = kinematics_.ToWheelCommandsFrom(Twist(X_WR, X_WG), measured);
  return gains_.law == AnalyticLaw::kScrew ? LimitDrag(kinematics_, commands, measured)
                                           : CompensateMisalignment(commands, measured);
}

}  // namespace serl
