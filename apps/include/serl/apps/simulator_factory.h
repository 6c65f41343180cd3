#pragma once

#include <memory>
#include <string>

#include "serl/dynamics/ode_simulator.h"
#include "serl/dynamics/plant_options.h"
#include "serl/dynamics/simulator.h"

namespace serl {

enum class SimKind { kOde, kKinematic };

// "ode" or "kinematic"; throws ConfigError otherwise.
SimKind ParseSimKind(const std::string& name);

std::unique_ptr<Simulator> MakeSimulator(SimKind kind, const RobotParams& robot_file,
                                         const PlantOptions& plant = {}, const OdeConfig& ode = {});

}  // namespace serl
