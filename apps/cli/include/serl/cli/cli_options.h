#pragma once

#include <boost/program_options.hpp>
#include <string>

#include "serl/cli/command.h"
#include "serl/kinematics/pose2.h"

namespace serl {

// Parses `args` against `options` (and `positional`, when given); prints `usage` + options and
// returns false for --help. Throws boost::program_options::error on unknown or malformed
// options.
bool ParseCommandLine(
    const CommandArgs& args, const boost::program_options::options_description& options,
    const std::string& usage, boost::program_options::variables_map* values,
    const boost::program_options::positional_options_description* positional = nullptr);

// Throws ConfigError "--option: expected a number in [lo, hi], got v" unless v is finite and
// in [lo, hi]: every numeric option has bounds (an infinite --seconds ran 0 steps, a huge
// one ran out of memory).
void RequireOptionInRange(const std::string& option, double value, double lo, double hi);

// Throws ConfigError "--option: ..." unless `path` can be written as a file: not a directory,
// in a directory that exists (or, kCreated, that the command makes). Checked before a command
// works, so that a bad --out is said at once, not after the calibration or the log it was to
// hold.
enum class OutputParent { kMustExist, kCreated };
void RequireOutputFile(const std::string& option, const std::string& path,
                       OutputParent parent = OutputParent::kMustExist);

// "VX,VY,W" → Twist2; throws ConfigError naming the option.
Twist2 ParseTwist(const std::string& text, const std::string& option);

// Runs a command body, turning its exceptions into a message on stderr and an exit code:
// usage errors 2, bad input (ConfigError, runtime_error) 1.
template <typename Body>
int RunGuarded(const std::string& command, Body&& body);

}  // namespace serl

#include "serl/cli/cli_options_inl.h"
