#pragma once

#include <memory>

#include "serl/dynamics/ode_simulator.h"
#include "serl/dynamics/plant_options.h"
#include "serl/dynamics/simulator.h"

namespace serl {

enum class SimKind { kOde, kKinematic };

// The simulator of `kind` for a robot file; the kinematic one steps at ode.physics_dt_s too.
std::unique_ptr<Simulator> MakeSimulator(SimKind kind, const RobotParams& robot_file,
                                         const PlantOptions& plant = {}, const OdeConfig& ode = {});

}  // namespace serl
