// serl goals: make a test goal set.
#include <cstdio>

#include "serl/cli/cli_options.h"
#include "serl/io/atomic_file.h"
#include "serl/io/goal_file.h"

namespace serl {
namespace {

namespace po = boost::program_options;

constexpr char kUsage[] =
    "usage: serl goals --seed N --count N --out FILE [--range M]\n"
    "Writes COUNT goals, x and y uniform in [-M/2, M/2] (default M = 6 m, the paper's test\n"
    "range) and heading uniform in [-pi, pi), as CSV with the header x,y,theta.";

}  // namespace

int RunGoals(const CommandArgs& args) {
  return RunGuarded("goals", [&] {
    std::uint64_t seed = 0;
    int count = 0;
    double range = 6.0;
    std::string out;
    po::options_description options("options");
    options.add_options()("seed", po::value(&seed)->required(), "seed of the goal set")(
        "count", po::value(&count)->required(), "number of goals")(
        "range", po::value(&range)->default_value(6.0), "side of the square of goal positions (m)")(
        "out", po::value(&out)->required(), "goal file to write");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    RequireOutputFile("out", out);
    RequireOptionInRange("count", count, 1, 1e6);
    RequireOptionInRange("range", range, 1e-3, 1000.0);
    WriteFileAtomically(out, GoalFileText(MakeTestGoals(seed, count, range)));
    std::printf("%d goals in %s\n", count, out.c_str());
    return 0;
  });
}

}  // namespace serl
