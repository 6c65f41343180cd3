#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "serl/dynamics/plant_options.h"
#include "serl/kinematics/pose2.h"
#include "serl/kinematics/wheel.h"

namespace serl {

// What the robot's sensors report (after any sensor noise of PlantOptions).
struct SimState {
  Pose2 pose;          // X_WR: CoM pose in the world
  Twist2 twist;        // body twist, from the chassis velocity
  WheelStates wheels;  // encoder readings
};

// A robot in a world. The robot starts at rest; commands hold until replaced.
class Simulator {
 public:
  virtual ~Simulator() = default;

  // Puts the robot at rest at `start`, wheels straight. `seed` drives the sensor noise.
  virtual void Reset(const Pose2& start, std::uint64_t seed) = 0;
  // How the simulated robot differs from its robot file from the next Reset on (domain
  // randomization draws one per training episode); between episodes only.
  virtual void SetPlant(const PlantOptions& options) = 0;
  // Targets for the motors: steering angles and spin rates, limited by the robot's motors.
  virtual void Command(const WheelCommands& commands) = 0;
  // Advances simulated time by dt_s (a multiple of the physics step, e.g. one control period).
  virtual void Advance(double dt_s) = 0;
  // The sensor readings at the current time.
  virtual const SimState& State() const = 0;
  // The pose without sensor noise, for scoring.
  virtual Pose2 TruePose() const = 0;
  // False once the state is non-finite or physically exploded; then UnhealthyReason() says why.
  virtual bool Healthy() const = 0;
  virtual std::string UnhealthyReason() const = 0;
};

// Whole physics steps in dt (rounded, so 0.05 / 0.005 gives 10, not 9), at least one.
inline int PhysicsStepsIn(double dt_s, double physics_dt_s) {
  return std::max(1, static_cast<int>(std::lround(dt_s / physics_dt_s)));
}

}  // namespace serl
