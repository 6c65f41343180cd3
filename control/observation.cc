#include "serl/control/observation.h"

#include <cmath>

#include "serl/kinematics/angle.h"
#include "serl/kinematics/ideal_reference.h"
#include "serl/kinematics/normalized_distance.h"

namespace serl {
namespace {

constexpr int kPaperObservationSize = 14;
constexpr int kSteerObservationSize = 2 * static_cast<int>(kNumWheels);

}  // namespace

double LinearDistance(const Pose2& X_WR, const Pose2& X_WG) {
  return std::hypot(X_WG.x_m - X_WR.x_m, X_WG.y_m - X_WR.y_m);
}

double AngularDistance(const Pose2& X_WR, const Pose2& X_WG) {
  return std::abs(WrapAngle(X_WG.theta_rad - X_WR.theta_rad));
}

std::vector<std::string> ObservationNames(ObservationLayout layout, bool previous_action) {
  std::vector<std::string> names = {"e_lin", "e_ang", "ideal_vx", "ideal_vy"};
  for (std::string_view w : kWheelNames) {
    names.push_back(std::string(w) + "_dvx");
    names.push_back(std::string(w) + "_dvy");
  }
  names.push_back("ideal_omega");
  names.push_back("omega");
  if (layout == ObservationLayout::kPaperSteer) {
    for (std::string_view w : kWheelNames) {
      names.push_back(std::string(w) + "_sin_steer");
      names.push_back(std::string(w) + "_cos_steer");
    }
  }
  if (previous_action)
    for (const std::string& a : ActionNames()) names.push_back("prev_" + a);
  return names;
}

std::vector<std::string> ActionNames() {
  std::vector<std::string> names;
  for (std::string_view w : kWheelNames)
    for (const char* part : {"_speed", "_sin", "_cos"}) names.push_back(std::string(w) + part);
  return names;
}

int ObservationSize(const ControllerConfig& config) {
  const int layout = config.observation == ObservationLayout::kPaper
                         ? kPaperObservationSize
                         : kPaperObservationSize + kSteerObservationSize;
  return layout + (config.previous_action ? kActionSize : 0);
}

Eigen::Vector2d WheelReferenceVelocity(const SwerveKinematics& kinematics, WheelReference reference,
                                       const Twist2& ideal, std::size_t wheel) {
  return reference == WheelReference::kCom ? Eigen::Vector2d(ideal.vx_mps, ideal.vy_mps)
                                           : kinematics.ContactVelocity(ideal, wheel);
}

Twist2 WriteObservation(const SwerveKinematics& kinematics, const ControllerConfig& config,
                        const ObservationInputs& in, Eigen::VectorXd* observation) {
  // The single place that fixes the observation's index order (paper §II-D):
  //   0 e_l   linear error / max(initial, ε_lin)
  //   1 e_a   signed heading error / max(initial, ε_ang)
  //   2,3     ideal V_x^CoM, V_y^CoM (body frame) / v_max
  //   4+2i,5+2i  wheel i's contact velocity minus its reference (WheelReference), x and y, / v_max
  //   12      ideal yaw rate ω^i / ω_max
  //   13      the encoders' yaw rate ω (K3) / ω_max
  //   14+2i,15+2i (paper_steer only) sin β_i, cos β_i of the encoder angle
  //   then, with previous_action, the previous step's action (clipped to [−1, 1])
  const Twist2 ideal = IdealTwist(in.pose, in.goal, kinematics, config.ideal);
  const double v_max = kinematics.robot().limits.wheel_speed_mps;
  const double max_yaw_rate = MaxYawRate(kinematics.robot());
  const Pose2 X_RG = Between(in.pose, in.goal);
  Eigen::VectorXd& o = *observation;
  o[0] = NormalizedDistance(LinearDistance(in.pose, in.goal), LinearDistance(in.start, in.goal),
                            config.success_distance_m);
  o[1] = NormalizedDistance(X_RG.theta_rad, AngularDistance(in.start, in.goal),
                            config.success_angle_rad);
  o[2] = ideal.vx_mps / v_max;
  o[3] = ideal.vy_mps / v_max;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const Eigen::Vector2d error =
        kinematics.ContactVelocity(in.wheels[i], i) -
        WheelReferenceVelocity(kinematics, config.wheel_reference, ideal, i);
    o[4 + 2 * i] = error.x() / v_max;
    o[5 + 2 * i] = error.y() / v_max;
  }
  o[12] = ideal.omega_radps / max_yaw_rate;
  o[13] = kinematics.ToBodyTwist(in.wheels).twist.omega_radps / max_yaw_rate;
  if (config.observation == ObservationLayout::kPaperSteer) {
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      o[kPaperObservationSize + 2 * i] = std::sin(in.wheels[i].steer_rad);
      o[kPaperObservationSize + 2 * i + 1] = std::cos(in.wheels[i].steer_rad);
    }
  }
  if (config.previous_action) {
    const int first = static_cast<int>(o.size()) - kActionSize;
    for (int j = 0; j < kActionSize; ++j) o[first + j] = in.previous_action[j];
  }
  o = o.cwiseMax(-config.observation_clip).cwiseMin(config.observation_clip);
  return ideal;
}

}  // namespace serl
