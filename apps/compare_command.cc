// serl compare: learned and analytic controllers on the same goals, in robustness scenarios.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "serl/agents/checkpoint.h"
#include "serl/apps/actor_policy.h"
#include "serl/apps/analytic_policy.h"
#include "serl/apps/atomic_file.h"
#include "serl/apps/cli_options.h"
#include "serl/apps/comparison.h"
#include "serl/apps/data_paths.h"
#include "serl/apps/gnuplot.h"
#include "serl/apps/goal_file.h"
#include "serl/apps/robot_file.h"
#include "serl/apps/test_protocol.h"

namespace serl {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

constexpr char kUsage[] =
    "usage: serl compare [--controller SPEC ...] [--goals FILE]\n"
    "                    [--scenario nominal|mismatch|wheel-fault|noise ...] [--sim "
    "ode|kinematic]\n"
    "                    [--robot FILE] [--plant-robot FILE] [--out DIR] [--plot-goals N]\n"
    "SPEC is analytic (the shipped tuned gains), analytic=GAINS.yaml, or NAME=POLICY (a trained\n"
    "policy file; its environment comes from its provenance). Every controller believes the\n"
    "robot file; each scenario changes the simulated robot (default: all four). Prints the table\n"
    "and writes DIR/table.csv, DIR/ccdf.png, DIR/trajectories.png, DIR/success.png.";

// A controller to compare: its name, its environment config and its policy.
struct Contender {
  std::string name;
  TrainConfig config;
  std::optional<AnalyticController> analytic;
  std::optional<Policy> learned;
};

Contender ParseContender(const std::string& spec, const RobotParams& robot) {
  const std::size_t eq = spec.find('=');
  const std::string name = spec.substr(0, eq);
  const std::string file = eq == std::string::npos ? "" : spec.substr(eq + 1);
  Contender c;
  c.name = name;
  if (name == "analytic") {
    const AnalyticGains gains =
        LoadGainsFile(file.empty() ? DataPath("controllers/analytic.yaml") : file);
    c.analytic.emplace(robot, gains);
    return c;
  }
  if (name.empty() || file.empty())
    throw ConfigError("--controller: expected analytic, analytic=GAINS or NAME=POLICY, got '" +
                      spec + "'");
  c.learned = ParsePolicyFile(ReadFile(file), file);
  ApplyTrainConfigSection(c.learned->provenance, file + " (provenance)", "config", &c.config);
  return c;
}

std::string CcdfData(const std::vector<double>& values) {
  std::vector<double> x = values;
  std::sort(x.begin(), x.end());
  std::ostringstream out;
  for (std::size_t k = 0; k < x.size(); ++k)
    out << std::max(x[k], 1e-4) << " " << 1.0 - static_cast<double>(k + 1) / x.size() << "\n";
  return out.str();
}

std::string Figures(const std::vector<ComparisonRow>& rows, const std::vector<std::string>& names,
                    const std::vector<std::string>& scenarios, const std::vector<Pose2>& goals,
                    int plot_goals, const fs::path& out) {
  const fs::path data = out / "data";
  fs::create_directories(data);
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1200,800 font ',11' noenhanced\nset grid\n";
  // CCDFs of the first scenario's final errors, tolerance lines at 0.05.
  gp << "set output " << GnuplotQuoted((out / "ccdf.png").string()) << "\n"
     << "set multiplot layout 1,2 title 'final errors, " << scenarios[0]
     << " (CCDF; dashed: tolerance)'\nset logscale x\nset yrange [0:1]\n"
     << "set arrow 1 from 0.05, graph 0 to 0.05, graph 1 nohead dt 2 lw 2\n";
  for (int panel = 0; panel < 2; ++panel) {
    gp << "set xlabel '"
       << (panel == 0 ? "final linear distance (m)" : "final angular distance (rad)")
       << "'\nset ylabel 'P(X > x)'\nplot ";
    for (std::size_t c = 0; c < names.size(); ++c) {
      const ComparisonRow& r = rows[c * scenarios.size()];
      const std::string file =
          (data / (names[c] + (panel == 0 ? "_lin.dat" : "_ang.dat"))).string();
      WriteFileAtomically(file, CcdfData(panel == 0 ? r.final_lin_m : r.final_ang_rad));
      gp << (c ? ", " : "") << GnuplotQuoted(file) << " using 1:2 with steps lw 2 title "
         << GnuplotQuoted(names[c]);
    }
    gp << "\n";
  }
  gp << "unset multiplot\nunset logscale x\nunset arrow 1\nset yrange [*:*]\n";
  // Trajectories of the first goals, first scenario.
  const int shown = std::min<int>(plot_goals, static_cast<int>(goals.size()));
  gp << "set output " << GnuplotQuoted((out / "trajectories.png").string()) << "\n"
     << "set multiplot layout " << (shown + 2) / 3 << ",3 title 'paths to the same goals, "
     << scenarios[0]
     << " (goal: point and heading)'\nset size ratio -1\nunset xlabel\nunset ylabel\n";
  for (int g = 0; g < shown; ++g) {
    gp << "set title 'goal " << g << "'\nplot ";
    for (std::size_t c = 0; c < names.size(); ++c) {
      const std::string file = (data / (names[c] + "_path" + std::to_string(g) + ".dat")).string();
      std::ostringstream path;
      for (const Pose2& p : rows[c * scenarios.size()].trajectories[g])
        path << p.x_m << " " << p.y_m << "\n";
      WriteFileAtomically(file, path.str());
      gp << GnuplotQuoted(file) << " using 1:2 with lines lw 2 title " << GnuplotQuoted(names[c])
         << ", ";
    }
    const Pose2& goal = goals[g];
    gp << "'-' using 1:2:3:4 with vectors lw 2 lc rgb 'black' title 'goal'\n"
       << goal.x_m << " " << goal.y_m << " " << 0.3 * std::cos(goal.theta_rad) << " "
       << 0.3 * std::sin(goal.theta_rad) << "\ne\n";
  }
  gp << "unset multiplot\nset size noratio\nunset title\n";
  // Success per scenario, one bar per controller.
  const std::string bars = (data / "success.dat").string();
  std::ostringstream table;
  table << "scenario";
  for (const std::string& n : names) table << " " << n;
  table << "\n";
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    table << scenarios[s];
    for (std::size_t c = 0; c < names.size(); ++c)
      table << " " << 100.0 * rows[c * scenarios.size() + s].success_rate;
    table << "\n";
  }
  WriteFileAtomically(bars, table.str());
  gp << "set output " << GnuplotQuoted((out / "success.png").string()) << "\n"
     << "set title 'success per scenario (%)'\nset style data histograms\n"
     << "set style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
     << "set yrange [0:105]\nset key outside right\nplot ";
  for (std::size_t c = 0; c < names.size(); ++c) {
    gp << (c ? ", " : "") << GnuplotQuoted(bars) << " using " << c + 2 << (c == 0 ? ":xtic(1)" : "")
       << " title " << GnuplotQuoted(names[c]);
  }
  gp << "\n";
  return gp.str();
}

}  // namespace

int RunCompare(const CommandArgs& args) {
  return RunGuarded("compare", [&] {
    std::vector<std::string> specs, scenario_names;
    std::string goals_path, sim, robot_path, plant_robot_path, out;
    int plot_goals = 6;
    po::options_description options("options");
    options.add_options()("controller", po::value(&specs),
                          "analytic[=GAINS] or NAME=POLICY; repeat (default: analytic and the "
                          "shipped data/policies/ours.policy)")(
        "goals", po::value(&goals_path)->default_value(DataPath("goals/test200.csv")), "goal file")(
        "scenario", po::value(&scenario_names), "nominal, mismatch, wheel-fault, noise; repeat")(
        "sim", po::value(&sim)->default_value("ode"), "simulator: ode or kinematic")(
        "robot", po::value(&robot_path)->default_value(DataPath("robots/default.yaml")),
        "robot file every controller believes")(
        "plant-robot", po::value(&plant_robot_path),
        "robot file of the simulated robot, which the scenario then alters (default: --robot)")(
        "out", po::value(&out)->default_value("compare"), "output directory")(
        "plot-goals", po::value(&plot_goals)->default_value(6), "goals on the trajectory page");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    if (specs.empty()) specs = {"analytic", "ours=" + DataPath("policies/ours.policy")};
    if (scenario_names.empty()) scenario_names = {"nominal", "mismatch", "wheel-fault", "noise"};
    std::vector<Scenario> scenarios;
    for (const std::string& name : scenario_names) {
      Scenario s;
      if (!Parse(name, &s))
        throw ConfigError("--scenario: expected nominal, mismatch, wheel-fault or noise, got '" +
                          name + "'");
      scenarios.push_back(s);
    }
    if (plot_goals < 1) throw ConfigError("--plot-goals: expected a positive number");
    const RobotParams robot = LoadRobotFile(robot_path);
    const std::vector<Pose2> goals = LoadGoalFile(goals_path);
    std::vector<Contender> contenders;
    std::vector<std::string> names;
    for (const std::string& spec : specs) {
      contenders.push_back(ParseContender(spec, robot));
      if (std::find(names.begin(), names.end(), contenders.back().name) != names.end())
        throw ConfigError("--controller: the name '" + contenders.back().name +
                          "' is given twice (NAME=FILE names a policy)");
      names.push_back(contenders.back().name);
    }
    const SimKind sim_kind = ParseSimKind(sim);

    std::vector<ComparisonRow> rows;
    for (Contender& c : contenders) {
      for (Scenario s : scenarios) {
        const auto start = std::chrono::steady_clock::now();
        TrainConfig config = c.config;
        config.plant = {plant_robot_path, ScenarioPlant(s)};
        PoseRegulationEnv env = MakeEnvironment(config, robot, sim_kind);
        std::optional<ActorPolicy> actor;
        PolicyFn policy;
        if (c.learned) {
          CheckActorFits(c.learned->actor, env, c.name);
          actor.emplace(c.learned->actor);
          policy = actor->AsFunction();
        } else {
          policy = AnalyticPolicy(*c.analytic);
        }
        rows.push_back(MeasureController(env, goals, policy, config.Classifier()));
        rows.back().controller = c.name;
        rows.back().scenario = std::string(ToString(s));
        std::printf(
            "%-14s %-12s %5.1f%%  (%.1f s)\n", c.name.c_str(), rows.back().scenario.c_str(),
            100.0 * rows.back().success_rate,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    }
    fs::create_directories(out);
    const std::string text = ComparisonTableText(rows);
    std::printf("\n%s on %s, %s simulator\n%s", out.c_str(), goals_path.c_str(), sim.c_str(),
                text.c_str());
    WriteFileAtomically((fs::path(out) / "table.csv").string(), ComparisonTableCsv(rows));
    WriteFileAtomically((fs::path(out) / "table.txt").string(), text);
    RenderWithGnuplot((fs::path(out) / "figures.gp").string(),
                      Figures(rows, names, scenario_names, goals, plot_goals, out),
                      (fs::path(out) / "gnuplot.log").string());
    std::printf("figures: %s/ccdf.png, trajectories.png, success.png\n", out.c_str());
    return 0;
  });
}

}  // namespace serl
