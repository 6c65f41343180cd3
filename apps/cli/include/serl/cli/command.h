#pragma once

#include <string>
#include <vector>

namespace serl {

// One `serl` subcommand: its arguments after the command name; returns the process exit code.
// Usage errors print the command's --help and return 2; bad input files return 1.
using CommandArgs = std::vector<std::string>;

int RunDrive(const CommandArgs& args);
int RunCheckEnv(const CommandArgs& args);
int RunTrain(const CommandArgs& args);
int RunEval(const CommandArgs& args);
int RunGoals(const CommandArgs& args);
int RunPlot(const CommandArgs& args);
int RunLog(const CommandArgs& args);
int RunCalibrate(const CommandArgs& args);
int RunTune(const CommandArgs& args);
int RunCompare(const CommandArgs& args);
int RunCommission(const CommandArgs& args);
int RunSweep(const CommandArgs& args);
int RunExport(const CommandArgs& args);
int RunAct(const CommandArgs& args);

}  // namespace serl
