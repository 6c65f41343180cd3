#include "serl/io/plant_file.h"

#include "serl/io/yaml_config.h"

namespace serl {
namespace {

void PerWheel(ConfigVisitor& v, std::string_view key, std::array<double, kNumWheels>* values) {
  v.Section(key, [&] {
    for (std::size_t i = 0; i < kNumWheels; ++i) v.Field(kWheelNames[i], &(*values)[i]);
  });
}

}  // namespace

void VisitPlantOptions(ConfigVisitor& v, PlantOptions* plant) {
  PerWheel(v, "radius_scale", &plant->radius_scale);
  PerWheel(v, "steer_offset_rad", &plant->steer_offset_rad);
  PerWheel(v, "drive_torque_scale", &plant->drive_torque_scale);
  v.Field("friction_scale", &plant->friction_scale);
  v.Field("torque_limited_acceleration", &plant->torque_limited_acceleration);
  v.Field("pose_noise_m", &plant->pose_noise_m);
  v.Field("pose_noise_rad", &plant->pose_noise_rad);
  v.Field("steer_noise_rad", &plant->steer_noise_rad);
  v.Field("spin_noise_radps", &plant->spin_noise_radps);
}

PlantOptions LoadPlantFile(const std::string& path) {
  PlantOptions plant;
  ReadValidated(YamlReader::FromFile(path), YamlReader::Presence::kOptional, VisitPlantOptions,
                &plant);
  return plant;
}

std::string PlantFileText(const PlantOptions& plant) {
  return "# serl mismatch file: how the simulated robot differs from its robot file.\n" +
         ConfigText(VisitPlantOptions, plant);
}

}  // namespace serl
