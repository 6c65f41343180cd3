#pragma once

#include <string>
#include <string_view>

namespace serl {

// Writes `contents` to `path` so that a reader (or a crash) sees either the old file or the whole
// new one: write to "path.tmp.<pid>", flush to disk, rename over `path`. Throws
// std::runtime_error naming the file on failure.
void WriteFileAtomically(const std::string& path, std::string_view contents);

// The whole file; throws std::runtime_error naming it if it cannot be read.
std::string ReadFile(const std::string& path);

}  // namespace serl
