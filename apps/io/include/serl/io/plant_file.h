#pragma once

#include <string>

#include "serl/dynamics/plant_options.h"
#include "serl/base/config_visitor.h"

namespace serl {

// How the simulated robot differs from its robot file (docs/file-formats.md "Mismatch files"):
// every key optional, absent keys mean no mismatch.
//   radius_scale: {fl: 0.95}        steer_offset_rad: {fr: 0.0524}
//   drive_torque_scale: {rl: 0}     friction_scale: 1.0
//   pose_noise_m, pose_noise_rad, steer_noise_rad, spin_noise_radps: sensor noise (1σ)
void VisitPlantOptions(ConfigVisitor& v, PlantOptions* plant);

// Errors are ConfigErrors naming file, line and key.
PlantOptions LoadPlantFile(const std::string& path);
std::string PlantFileText(const PlantOptions& plant);

}  // namespace serl
