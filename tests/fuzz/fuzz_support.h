#pragma once

// What every fuzz harness shares: an input is either accepted or refused with one of serl's
// own errors (ConfigError for text files, CheckpointError for binary ones), which name the file
// and the problem. Any other exception, a crash, a sanitizer report or a hang is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "serl/agents/binary_format.h"
#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"

namespace serl::fuzz {

inline std::string_view Bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `load`; refusals with a serl error pass, anything else aborts with what was thrown.
template <typename F>
int Expect(F&& load) {
  try {
    load();
  } catch (const ConfigError&) {
  } catch (const CheckpointError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: not a serl error: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: a non-standard exception\n");
    std::abort();
  }
  return 0;
}

// A directory of this process's own, removed when it exits.
struct ScratchDirectory {
  ScratchDirectory()
      : path(std::filesystem::temp_directory_path() /
             ("serl_fuzz_" + std::to_string(static_cast<long>(getpid())))) {
    std::filesystem::create_directories(path);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  std::filesystem::path path;
};

// For the loaders that read a path: the input as a file of this process's own.
inline std::string AsFile(std::string_view bytes, const std::string& name) {
  static const ScratchDirectory dir;
  const std::string path = (dir.path / name).string();
  WriteFileAtomically(path, std::string(bytes));
  return path;
}

}  // namespace serl::fuzz
