// serl act: a policy's actions for rows of observations (batch inference).
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "serl/cli/cli_options.h"
#include "serl/control/deployed_actor.h"
#include "serl/io/atomic_file.h"
#include "serl/io/csv_table.h"
#include "serl/io/data_paths.h"
#include "serl/io/policy_export.h"
#include "serl/io/robot_file.h"
#include "serl/io/train_config.h"

namespace serl {
namespace {

namespace po = boost::program_options;

constexpr char kUsage[] =
    "usage: serl act --policy FILE --observations OBS.csv --out ACTIONS.csv\n"
    "       serl act --policy FILE --print-header\n"
    "Runs the policy's actor on every row of OBS.csv (a header naming the observation values\n"
    "in the policy's order, as --print-header prints it) and writes one row of 12 action\n"
    "values per observation row (header fl_speed,fl_sin,fl_cos,...).";

}  // namespace

int RunAct(const CommandArgs& args) {
  return RunGuarded("act", [&] {
    std::string policy_path, observations_path, out;
    bool print_header = false;
    po::options_description options("options");
    options.add_options()("policy", po::value(&policy_path)->required(), "policy file")(
        "observations", po::value(&observations_path), "CSV of observations")(
        "out", po::value(&out), "CSV of actions")("print-header", po::bool_switch(&print_header),
                                                  "print the observation header");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    if (!out.empty()) RequireOutputFile("out", out);
    const Policy policy = ParsePolicyFile(ReadFile(policy_path), policy_path);
    const PolicyExport p = DescribePolicy(
        policy, policy_path, PolicyTrainConfig(policy, policy_path), RobotParams{}, "");
    if (print_header) {
      std::cout << CsvRow(p.observation_names) << "\n";
      return 0;
    }
    if (observations_path.empty() || out.empty())
      throw ConfigError("give --observations and --out, or --print-header");
    const CsvTable table = CsvTable::Read(observations_path);
    if (table.header() != p.observation_names) {
      throw ConfigError(observations_path + ":1: expected the header '" +
                        CsvRow(p.observation_names) + "' (serl act --policy " + policy_path +
                        " --print-header)");
    }
    // The controller clips every observation to ±clip: the actor never saw a value beyond.
    const double clip = PolicyTrainConfig(policy, policy_path).env.observation_clip;
    const std::string why = "env.observation_clip of the policy's config";
    Eigen::MatrixXd batch(p.actor.inputs(), static_cast<Eigen::Index>(table.rows()));
    for (std::size_t r = 0; r < table.rows(); ++r)
      for (int j = 0; j < p.actor.inputs(); ++j)
        batch(j, static_cast<Eigen::Index>(r)) =
            table.NumberWithin(r, p.observation_names[j], clip, why);
    const DeployedActor actor(p.actor);  // as the controller evaluates it
    Eigen::MatrixXd actions(actor.outputs(), batch.cols());
    for (Eigen::Index r = 0; r < batch.cols(); ++r) actor.Act(&batch(0, r), &actions(0, r));
    std::ostringstream text;
    text << std::setprecision(17) << CsvRow(p.action_names) << "\n";
    for (Eigen::Index r = 0; r < actions.cols(); ++r)
      for (int j = 0; j < actor.outputs(); ++j)
        text << actions(j, r) << (j + 1 < actor.outputs() ? "," : "\n");
    WriteFileAtomically(out, text.str());
    std::printf("%zu actions: %s\n", table.rows(), out.c_str());
    return 0;
  });
}

}  // namespace serl
