#pragma once

// The stages' declarations, for control/stage_list.cc: each is defined in its own file here.
#include "serl/control/action_stage.h"

namespace serl {

extern const StageDeclaration kSteerAverageStage;
extern const StageDeclaration kSteerFilterStage;
extern const StageDeclaration kResidualBaseStage;
extern const StageDeclaration kDecodeStage;
extern const StageDeclaration kRigidTwistStage;
extern const StageDeclaration kSteerDeadbandStage;
extern const StageDeclaration kSteerThenDriveStage;

// The components <w>_sin, <w>_cos of wheel w's triple: what the steering stages smooth.
inline constexpr std::size_t kSteerComponents[] = {1, 2};

}  // namespace serl
