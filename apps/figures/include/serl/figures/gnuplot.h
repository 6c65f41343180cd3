#pragma once

#include <string>

namespace serl {

// A file name or title as a gnuplot string literal.
std::string GnuplotQuoted(const std::string& text);

// Writes `script` to script_path and renders it with gnuplot (Debian package gnuplot-nox),
// gnuplot's messages going to log_path. Throws ConfigError naming the script when gnuplot is
// missing or fails.
void RenderWithGnuplot(const std::string& script_path, const std::string& script,
                       const std::string& log_path);

}  // namespace serl
