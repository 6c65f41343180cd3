#include <cstdio>
#include <vector>

#include "stages/stages.h"

namespace serl {

std::string CppDouble(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

const std::vector<const StageDeclaration*>& StageList() {
  // The chain's order: a new stage is its file in control/stages/ and one line here.
  static const std::vector<const StageDeclaration*> list = {
      &kSteerAverageStage, &kSteerFilterStage,   &kResidualBaseStage,   &kDecodeStage,
      &kRigidTwistStage,   &kSteerDeadbandStage, &kSteerThenDriveStage,
  };
  return list;
}

std::vector<std::unique_ptr<ActionStage>> MakeStages(const StageSetup& setup) {
  std::vector<std::unique_ptr<ActionStage>> stages;
  for (const StageDeclaration* declaration : StageList())
    if (std::unique_ptr<ActionStage> stage = declaration->make(setup))
      stages.push_back(std::move(stage));
  return stages;
}

}  // namespace serl
