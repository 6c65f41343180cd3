#pragma once

// The stages' declarations, for control/stage_list.cc: each is defined in its own file here.
#include <cstdio>
#include <string>

#include "serl/control/action_stage.h"

namespace serl {

extern const StageDeclaration kSteerAverageStage;
extern const StageDeclaration kSteerFilterStage;
extern const StageDeclaration kResidualBaseStage;
extern const StageDeclaration kDecodeStage;
extern const StageDeclaration kRigidTwistStage;
extern const StageDeclaration kSteerDeadbandStage;

// The components <w>_sin, <w>_cos of wheel w's triple: what the steering stages smooth.
inline constexpr std::size_t kSteerComponents[] = {1, 2};

// A double as a C++ literal that reads back to the same bits (17 significant digits).
inline std::string CppDouble(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace serl
