#include "serl/figures/gnuplot.h"

#include <cstdlib>

#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"

namespace serl {

std::string GnuplotQuoted(const std::string& text) { return "'" + text + "'"; }

void RenderWithGnuplot(const std::string& script_path, const std::string& script,
                       const std::string& log_path) {
  WriteFileAtomically(script_path, script);
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    throw ConfigError("gnuplot not found: install the Debian package gnuplot-nox (" + script_path +
                      " is written)");
  }
  const std::string command =
      "gnuplot " + GnuplotQuoted(script_path) + " 2>" + GnuplotQuoted(log_path);
  if (std::system(command.c_str()) != 0)
    throw ConfigError("gnuplot failed on " + script_path + " (see " + log_path + ")");
}

}  // namespace serl
