#pragma once

#include <string>

namespace serl {

// The data/ folder: $SERL_DATA_DIR when set, else the source tree's data/ this binary was built
// from (so `build/serl` works from any working directory of a clone).
std::string DataDir();
// DataDir() + "/" + relative.
std::string DataPath(const std::string& relative);
// A path as configs write it: absolute, or relative to the working directory if it exists
// there, else under data/ ("robots/default.yaml").
std::string ResolveDataPath(const std::string& path);

}  // namespace serl
