#pragma once

#include <string>

namespace serl {

// The data/ folder: $SERL_DATA_DIR when set, else the source tree's data/ this binary was built
// from (so `build/serl` works from any working directory of a clone).
std::string DataDir();
// DataDir() + "/" + relative.
std::string DataPath(const std::string& relative);

}  // namespace serl
