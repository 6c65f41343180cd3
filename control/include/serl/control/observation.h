#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "serl/control/action_stage.h"
#include "serl/control/env_config.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl {

// The names of the observation's values, in its order (WriteObservation fixes it): e_lin, e_ang,
// ideal_vx, ideal_vy, <w>_dvx, <w>_dvy for each wheel, ideal_omega, omega, and with paper_steer
// <w>_sin_steer, <w>_cos_steer for each wheel (<w> = fl, fr, rl, rr), and with previous_action
// prev_<action name> for each of the action's values.
std::vector<std::string> ObservationNames(ObservationLayout layout, bool previous_action);
// The action's 12 values, per wheel in order: <w>_speed, <w>_sin, <w>_cos.
std::vector<std::string> ActionNames();
int ObservationSize(const ControllerConfig& config);

// Linear and angular distance of pose X_WR to goal X_WG (paper §II-C).
double LinearDistance(const Pose2& X_WR, const Pose2& X_WG);
double AngularDistance(const Pose2& X_WR, const Pose2& X_WG);

// What an observation is computed from: the pose estimate and the encoder readings of one
// instant, the previous step's action, the goal and the pose the approach started at.
struct ObservationInputs {
  const Pose2& pose;
  const WheelStates& wheels;
  const Action& previous_action;
  const Pose2& goal;
  const Pose2& start;
};

// The observation (paper §II-D) into *observation (ObservationSize rows); returns the ideal twist
// (eq. K6, the reference of the observation and of eq. (1)). The measured yaw rate is the
// encoders' (eq. K3): what a robot without a gyro has.
Twist2 WriteObservation(const SwerveKinematics& kinematics, const ControllerConfig& config,
                        const ObservationInputs& in, Eigen::VectorXd* observation);

// Wheel i's reference velocity for the ideal twist (WheelReference).
Eigen::Vector2d WheelReferenceVelocity(const SwerveKinematics& kinematics, WheelReference reference,
                                       const Twist2& ideal, std::size_t wheel);

}  // namespace serl
