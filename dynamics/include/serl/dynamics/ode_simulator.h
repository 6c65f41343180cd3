#pragma once

#include <array>
#include <memory>
#include <string>

#include "serl/dynamics/plant_options.h"
#include "serl/dynamics/sensor_noise.h"
#include "serl/dynamics/simulator.h"

namespace serl {

// Physics of the ODE robot (docs/ode.md has the measurements behind each default).
struct OdeConfig {
  double physics_dt_s{0.005};
  double gravity_mps2{9.81};
  double friction{1.0};  // Coulomb μ between wheel and ground (dContactApprox1)
  // Soft contact as a spring-damper; ODE's ERP/CFM are derived from these for the step.
  double contact_stiffness_npm{1e5};
  double contact_damping_nspm{2.5e3};
  // hinge2's suspension along the steering axis, the same way.
  double suspension_stiffness_npm{2e5};
  double suspension_damping_nspm{4e3};
  // Steering has no position servo in ODE: velocity = kp · angle error, clamped to the rate
  // limit. kp · dt ≤ 1 does not overshoot (kp · dt = 2.5 oscillates, docs/ode.md).
  double steer_gain_per_s{100.0};
  // A chassis faster than this, or tilted beyond this, is an exploded or toppled simulation.
  double max_speed_mps{20.0};
  double max_tilt_rad{1.0};

  bool Validate(std::string* error) const;
};

// ODE 0.16 robot: ground plane, box chassis, four wheels on hinge2 joints (axis 1 steering,
// axis 2 spin), both motorized, wheels collided as spheres with cylinder inertia. Reset rebuilds
// the whole world (≈7 µs), so every episode starts from the same state bit for bit.
class OdeSimulator final : public Simulator {
 public:
  OdeSimulator(const RobotParams& robot_file, const PlantOptions& options = {},
               const OdeConfig& config = {});
  ~OdeSimulator() override;
  OdeSimulator(const OdeSimulator&) = delete;
  OdeSimulator& operator=(const OdeSimulator&) = delete;

  void Reset(const Pose2& start, std::uint64_t seed) override;
  void SetPlant(const PlantOptions& options) override;
  void Command(const WheelCommands& commands) override;
  void Advance(double dt_s) override;
  const SimState& State() const override { return measured_; }
  Pose2 TruePose() const override { return truth_.pose; }
  bool Healthy() const override { return unhealthy_reason_.empty(); }
  std::string UnhealthyReason() const override { return unhealthy_reason_; }

 private:
  // Defined in ode_simulator.cc, the only file that sees ODE. Context lives as long as the
  // simulator (ODE initialization, this simulator's own threading implementation); World is
  // rebuilt at every reset.
  struct Context;
  struct World;

  void PhysicsStep();
  void ReadTruth();
  void CheckHealth();
  // After an ODE fault, its world and threading state may be half-way through a step and
  // assert again when destroyed: they are left allocated, and a fresh context is made.
  void AbandonFaultedWorld();

  RobotParams robot_file_;
  RobotParams true_robot_;
  PlantOptions options_;
  OdeConfig config_;
  std::unique_ptr<Context> context_;
  std::unique_ptr<World> world_;
  WheelCommands commands_{};
  SimState truth_;
  SimState measured_;
  SensorNoise noise_;
  std::string unhealthy_reason_;
  bool faulted_{false};  // ODE raised an error inside the current world
};

}  // namespace serl
