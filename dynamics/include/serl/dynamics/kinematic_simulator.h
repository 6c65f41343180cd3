#pragma once

#include "serl/dynamics/plant_options.h"
#include "serl/dynamics/sensor_noise.h"
#include "serl/dynamics/simulator.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl {

// The kinematic model integrated exactly: each physics step the steering moves toward its target
// at the rate limit, the spin rate follows its command at once (within the speed limit), and
// the body moves with the least-squares twist (K3) of the true wheels, integrated by (K5).
// Mismatch applies (radius scale, steering offset); a dead drive motor (torque scale 0) rolls
// freely, so that wheel constrains only the sideways motion. Friction has no kinematic meaning
// and is ignored; the motors' torque counts only with PlantOptions::torque_limited_acceleration,
// which holds every contact point's change of velocity to the drive's acceleration.
class KinematicSimulator final : public Simulator {
 public:
  KinematicSimulator(const RobotParams& robot_file, const PlantOptions& options = {},
                     double physics_dt_s = 0.005);

  void Reset(const Pose2& start, std::uint64_t seed) override;
  void SetPlant(const PlantOptions& options) override;
  void Command(const WheelCommands& commands) override;
  void Advance(double dt_s) override;
  const SimState& State() const override { return measured_; }
  Pose2 TruePose() const override { return truth_.pose; }
  bool Healthy() const override;
  std::string UnhealthyReason() const override;

 private:
  void PhysicsStep();
  // The change from the current twist to `target`, scaled by one factor so that no contact
  // point's velocity changes by more than the acceleration limit allows in a physics step.
  Eigen::Vector3d AccelerationLimited(const Eigen::Vector3d& target) const;
  // False for a dead drive motor (PlantOptions) and for a wheel commanded to coast.
  bool Driven(std::size_t wheel) const;

  RobotParams robot_file_;
  RobotParams true_robot_;
  PlantOptions options_;
  double physics_dt_s_;
  // Eq. (K1) of the wheels' positions, which mismatch does not move: a twist's contact velocities.
  SwerveKinematics contact_points_;
  double acceleration_mps2_;  // the contact points' limit with torque_limited_acceleration
  WheelCommands commands_{};
  SimState truth_;
  SimState measured_;
  SensorNoise noise_;
};

}  // namespace serl
