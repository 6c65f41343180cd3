#include "serl/io/data_paths.h"

#include <cstdlib>
#include <filesystem>

namespace serl {

std::string DataDir() {
  if (const char* dir = std::getenv("SERL_DATA_DIR"); dir != nullptr && *dir != '\0') return dir;
  return SERL_SOURCE_DATA_DIR;
}

std::string DataPath(const std::string& relative) { return DataDir() + "/" + relative; }

std::string ResolveDataPath(const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() || std::filesystem::exists(p) ? path : DataPath(path);
}

}  // namespace serl
