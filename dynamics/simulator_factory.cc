#include "serl/dynamics/simulator_factory.h"

#include "serl/dynamics/kinematic_simulator.h"

namespace serl {

std::unique_ptr<Simulator> MakeSimulator(SimKind kind, const RobotParams& robot_file,
                                         const PlantOptions& plant, const OdeConfig& ode) {
  if (kind == SimKind::kOde) return std::make_unique<OdeSimulator>(robot_file, plant, ode);
  return std::make_unique<KinematicSimulator>(robot_file, plant, ode.physics_dt_s);
}

}  // namespace serl
