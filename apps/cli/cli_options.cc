#include "serl/cli/cli_options.h"

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "serl/base/validate.h"
#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"

namespace serl {

namespace po = boost::program_options;

namespace {

// Boost reads "-1" into an unsigned option as 2^64 − 1 (a seed then recorded as
// 18446744073709551615): an unsigned option's text must be digits, and in [0, 2^63) like a
// config's seed.
void RequireUnsignedText(const po::parsed_options& parsed, const std::string& name) {
  for (const po::option& option : parsed.options) {
    if (option.string_key != name) continue;
    for (const std::string& text : option.value) {
      const bool digits = !text.empty() && text.size() <= 19 &&
                          text.find_first_not_of("0123456789") == std::string::npos;
      if (!digits || (text.size() == 19 && text > "9223372036854775807")) {
        throw ConfigError("--" + name + ": expected an integer in [0, 2^63), got '" +
                          text.substr(0, 40) + "'");
      }
    }
  }
}

}  // namespace

bool ParseCommandLine(const CommandArgs& args, const po::options_description& options,
                      const std::string& usage, po::variables_map* values,
                      const po::positional_options_description* positional) {
  po::options_description all;
  all.add_options()("help,h", "show this help");
  all.add(options);
  po::command_line_parser parser(args);
  parser.options(all);
  // Without positional arguments of its own, a command refuses a stray one (Boost would
  // otherwise drop it without a word).
  const po::positional_options_description none;
  parser.positional(positional != nullptr ? *positional : none);
  const po::parsed_options parsed = parser.run();
  po::store(parsed, *values);
  if (values->count("help") != 0) {
    std::cout << usage << "\n\n" << all << "\n";
    return false;
  }
  // An empty text is never a valid file, directory or name: `--out ''` would write into the
  // current directory.
  for (const auto& [name, value] : *values) {
    const boost::any& held = value.value();
    bool empty = false;
    if (const auto* text = boost::any_cast<std::string>(&held)) empty = text->empty();
    if (const auto* texts = boost::any_cast<std::vector<std::string>>(&held)) {
      for (const std::string& t : *texts) empty = empty || t.empty();
    }
    if (empty) throw ConfigError("--" + name + ": an empty value");
    if (boost::any_cast<std::uint64_t>(&held) != nullptr) RequireUnsignedText(parsed, name);
  }
  po::notify(*values);
  return true;
}

void RequireOptionInRange(const std::string& option, double value, double lo, double hi) {
  std::string error;
  if (!CheckInRange(&error, "--" + option, value, lo, hi)) throw ConfigError(error);
}

void RequireOutputFile(const std::string& option, const std::string& path,
                       OutputParent parent_rule) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (const std::string problem = OutputFileProblem(path); !problem.empty())
    throw ConfigError("--" + option + ": " + path + ": " + problem);
  const fs::path parent = fs::path(path).parent_path();
  if (parent_rule == OutputParent::kCreated) {
    // Its nearest existing ancestor must be a directory for the command to make the rest.
    fs::path ancestor = parent;
    while (!ancestor.empty() && !fs::exists(ancestor, error)) ancestor = ancestor.parent_path();
    if (ancestor.empty() || fs::is_directory(ancestor, error)) return;
    throw ConfigError("--" + option + ": " + path + ": " + ancestor.string() +
                      " is not a directory");
  }
  if (!parent.empty() && !fs::is_directory(parent, error))
    throw ConfigError("--" + option + ": " + path + ": no directory " + parent.string());
}

Twist2 ParseTwist(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  Twist2 twist;
  char comma1 = 0, comma2 = 0;
  in >> twist.vx_mps >> comma1 >> twist.vy_mps >> comma2 >> twist.omega_radps;
  if (!in || comma1 != ',' || comma2 != ',' || in.peek() != std::char_traits<char>::eof()) {
    throw ConfigError(option + ": expected VX,VY,W (m/s, m/s, rad/s), got '" + text + "'");
  }
  return twist;
}

}  // namespace serl
