#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace serl {

// Why `path` may not be written: it exists and is not a regular file (a device, FIFO, socket or
// directory) or is a symbolic link, which a rename would replace; empty when it may.
std::string OutputFileProblem(const std::string& path);

// Writes `contents` to `path` so that a reader (or a crash) sees either the old file or the whole
// new one: write to "path.tmp.<pid>", flush to disk, rename over `path`. Throws
// std::runtime_error naming the file on failure, and before writing anything when
// OutputFileProblem(path) says it may not be replaced.
void WriteFileAtomically(const std::string& path, std::string_view contents);

// One output file of a command: its path and whole contents.
struct OutputFile {
  std::string path;
  std::string contents;
};
// A command's outputs together or not at all: every file's temporary is written and flushed
// first (a full disk then leaves none of them), then each is renamed over its path.
void WriteFilesAtomically(const std::vector<OutputFile>& files);

// Removes from `directory` the "*.tmp.<pid>" files that WriteFileAtomically left when their
// process was killed mid-write (no process with that pid runs); returns how many.
int RemoveStaleTemporaries(const std::string& directory);

// Every file serl reads is far smaller than this (a checkpoint with a full replay buffer is
// ~12 MB); a larger one (or /dev/zero) is refused before it fills the memory.
inline constexpr std::size_t kMaxInputBytes = std::size_t{256} << 20;

// The whole file; throws std::runtime_error naming it if it cannot be read or is larger than
// kMaxInputBytes.
std::string ReadFile(const std::string& path);

}  // namespace serl
