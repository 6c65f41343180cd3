#pragma once

#include <array>

#include "serl/kinematics/robot_params.h"
#include "serl/kinematics/wheel.h"

namespace serl {

// The fastest the robot's velocity can change when every drive motor pushes at its torque
// limit, m/s²: a = Σ_i s_i τ / r_i / (M + 4 m_w + Σ_i m_w / 2), with M the chassis's mass, m_w
// each wheel body's, s_i the drive torque scale of wheel i (0: a dead motor). A wheel body is
// a solid disc, so spinning it up at a / r_i costs the force of m_w / 2 more at its contact
// point. (The default robot: 400 N over 52 kg, 7.7 m/s², full speed in 0.13 s.)
double DriveAccelerationMps2(const RobotParams& robot,
                             const std::array<double, kNumWheels>& drive_torque_scale);

}  // namespace serl
