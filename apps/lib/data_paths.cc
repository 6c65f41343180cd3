#include "serl/apps/data_paths.h"

#include <cstdlib>

namespace serl {

std::string DataDir() {
  if (const char* dir = std::getenv("SERL_DATA_DIR"); dir != nullptr && *dir != '\0') return dir;
  return SERL_SOURCE_DATA_DIR;
}

std::string DataPath(const std::string& relative) { return DataDir() + "/" + relative; }

}  // namespace serl
