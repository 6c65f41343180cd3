#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace serl::testing {

// A path under the temp directory, serl_test_<name>: each test names its own, since ctest
// runs tests in parallel.
inline std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("serl_test_" + name);
}

// TempPath(name) as a new, empty directory.
inline std::filesystem::path FreshTempDir(const std::string& name) {
  const std::filesystem::path dir = TempPath(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes `text` to dir/name (a test's input file) and returns its path.
inline std::string WriteTestFile(const std::filesystem::path& dir, const std::string& name,
                                 const std::string& text) {
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace serl::testing
