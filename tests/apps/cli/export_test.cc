#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "serl/agents/checkpoint.h"
#include "serl/cli/command.h"
#include "serl/control/deployed_actor.h"
#include "serl/dynamics/pose_regulation_env.h"
#include "serl/io/atomic_file.h"
#include "serl/io/csv_table.h"
#include "serl/io/policy_provenance.h"
#include "serl/io/robot_file.h"
#include "support/temp_paths.h"

namespace serl {
namespace {

namespace fs = std::filesystem;

const std::string kShippedPolicy = std::string(SERL_TEST_DATA_DIR) + "/policies/ours.policy";

// `rows` observations uniform in the observation's clip range ±5, with the policy's header.
Eigen::MatrixXf RandomObservations(int size, int rows, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> uniform(-5.0f, 5.0f);
  Eigen::MatrixXf x(size, rows);
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < size; ++j) x(j, r) = uniform(rng);
  return x;
}

std::string ObservationCsv(const std::vector<std::string>& names, const Eigen::MatrixXf& x) {
  std::ostringstream csv;
  csv << std::setprecision(17);  // each float's exact value, read back as double or float
  csv << CsvRow(names) << "\n";
  for (Eigen::Index r = 0; r < x.cols(); ++r)
    for (Eigen::Index j = 0; j < x.rows(); ++j)
      csv << static_cast<double>(x(j, r)) << (j + 1 < x.rows() ? "," : "\n");
  return csv.str();
}

// Rows of numbers (no header) from a CSV.
std::vector<std::vector<double>> Rows(const std::string& path, bool has_header) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  if (has_header) std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

// max |Δ| between serl's actor, as its controller evaluates it (DeployedActor), on `x` and the
// first x.cols() rows of `rows`.
double MaxDifference(const Mlp<float>& actor, const Eigen::MatrixXf& x,
                     const std::vector<std::vector<double>>& rows) {
  const DeployedActor deployed(actor);
  const Eigen::MatrixXd x_double = x.cast<double>();
  Eigen::MatrixXd y(deployed.outputs(), x.cols());
  for (Eigen::Index r = 0; r < x.cols(); ++r) deployed.Act(&x_double(0, r), &y(0, r));
  REQUIRE(rows.size() >= static_cast<std::size_t>(y.cols()));
  double worst = 0.0;
  for (Eigen::Index r = 0; r < y.cols(); ++r) {
    REQUIRE(rows[r].size() == static_cast<std::size_t>(y.rows()));
    for (Eigen::Index j = 0; j < y.rows(); ++j)
      worst = std::max(worst, std::abs(rows[r][j] - y(j, r)));
  }
  return worst;
}

// A small policy file with a linear output reading the paper's 14 observations.
std::string LinearPaperPolicy(const fs::path& dir) {
  // 13 hidden: 14 x 13 weights pad their block to 192 values, so each layer is read where the
  // Mlp keeps it.
  Mlp<float> actor({14, 13, kActionSize}, OutputActivation::kLinear);
  Rng rng(3);
  actor.InitPyTorchDefault(rng);
  const std::string path = (dir / "linear.policy").string();
  WriteFileAtomically(path, PolicyFileBytes(actor, "config:\n  env:\n    observation: paper\n"));
  return path;
}

TEST_CASE("serl act writes serl's actions for every observation row", "[apps][export]") {
  const fs::path dir = testing::FreshTempDir("act");
  const Policy policy = ParsePolicyFile(ReadFile(kShippedPolicy), kShippedPolicy);
  const Eigen::MatrixXf x = RandomObservations(policy.actor.inputs(), 1000, 1);
  const std::string obs = (dir / "obs.csv").string(), out = (dir / "actions.csv").string();
  WriteFileAtomically(
      obs, ObservationCsv(
               ObservationNames(ObservationLayout::kPaperSteer, /*previous_action=*/false), x));
  REQUIRE(RunAct({"--policy", kShippedPolicy, "--observations", obs, "--out", out}) == 0);
  const CsvTable actions = CsvTable::Read(out);
  CHECK(actions.header() == ActionNames());
  CHECK(actions.header().front() == "fl_speed");
  CHECK(MaxDifference(policy.actor, x, Rows(out, true)) == 0.0);  // 17 digits: the bits
}

TEST_CASE("serl act names the file, line and column of what it cannot read", "[apps][export]") {
  const fs::path dir = testing::FreshTempDir("act_errors");
  const std::vector<std::string> names =
      ObservationNames(ObservationLayout::kPaperSteer, /*previous_action=*/false);
  const std::string good = ObservationCsv(names, RandomObservations(22, 2, 2));
  const std::string header = good.substr(0, good.find('\n') + 1);
  auto error_of = [&](const std::string& text) {
    const std::string obs = (dir / "obs.csv").string(), out = (dir / "out.csv").string();
    WriteFileAtomically(obs, text);
    fs::remove(out);
    const int code = RunAct({"--policy", kShippedPolicy, "--observations", obs, "--out", out});
    CHECK(fs::exists(out) == (code == 0));  // nothing written unless all rows were read
    return code;
  };
  // A row of 22 cells: its first cell, then 21 zeros (appended: GCC 12 bug 105329 warns on
  // "literal" + string temporaries).
  auto row = [](const char* first) {
    std::string r = first;
    for (int k = 1; k < 22; ++k) r += ",0";
    return r;
  };
  CHECK(error_of(good) == 0);
  CHECK(error_of("e_lin,e_ang\n0,0\n") == 1);        // another header
  CHECK(error_of(header + "0,0,0\n") == 1);          // wrong width
  CHECK(error_of(header + row("nan") + "\n") == 1);  // NaN
  CHECK(error_of(header + row("x") + "\n") == 1);    // not a number
  CHECK(error_of(header + row("5.5") + "\n") == 1);  // beyond the observation clip (±5)
  // The messages themselves, through the table the command reads with.
  WriteFileAtomically((dir / "nan.csv").string(), header + row("0") + "\n" + row("nan"));
  const CsvTable t = CsvTable::Read((dir / "nan.csv").string());
  CHECK_THROWS_WITH(t.FiniteNumber(1, "e_lin"),
                    Catch::Contains("nan.csv:3: e_lin: expected a finite number, got 'nan'"));
  WriteFileAtomically((dir / "big.csv").string(), header + row("-1e39"));
  CHECK_THROWS_WITH(
      CsvTable::Read((dir / "big.csv").string()).NumberWithin(0, "e_lin", 5.0, "the clip"),
      Catch::Contains("big.csv:2: e_lin: expected a number within ±5 (the clip), got '-1e39'"));
  CHECK(RunAct({"--policy", kShippedPolicy}) == 1);  // neither --print-header nor files
}

TEST_CASE("serl export refuses a policy the environment cannot run, and unknown formats",
          "[apps][export]") {
  const fs::path dir = testing::FreshTempDir("export_errors");
  Mlp<float> actor({22, 8, 10}, OutputActivation::kTanh);
  const std::string odd = (dir / "odd.policy").string();
  WriteFileAtomically(odd, PolicyFileBytes(actor, "config:\n  env:\n    observation: paper\n"));
  const std::string out = (dir / "odd.onnx").string();
  CHECK(RunExport({"--policy", odd, "--format", "onnx", "--out", out}) == 1);
  CHECK_FALSE(fs::exists(out));
  CHECK(RunExport({"--policy", kShippedPolicy, "--format", "tflite", "--out", out}) == 1);
  CHECK(RunExport({"--policy", kShippedPolicy, "--out", out}) == 2);  // --format is required
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("serl export --env changes a policy's environment after training, and nothing else",
          "[apps][export]") {
  const fs::path dir = testing::FreshTempDir("export_env");
  Mlp<float> actor({14, 8, kActionSize}, OutputActivation::kTanh);
  std::mt19937_64 rng(3);
  actor.InitPyTorchDefault(rng);
  const std::string trained = (dir / "trained.policy").string();
  WriteFileAtomically(trained, PolicyFileBytes(actor,
                                               "serl_policy:\n  seed: 7\n  episode: 75\nconfig:\n"
                                               "  env:\n    observation: paper\n"));
  const auto env_file = [&](const std::string& name, const std::string& text) {
    return testing::WriteTestFile(dir, name, text);
  };
  const std::string deadband = env_file("deadband.yaml", "env:\n  steer_deadband_rad: 0.1\n");
  const std::string average = env_file("average.yaml", "env:\n  steer_average_steps: 2\n");
  const std::string once = (dir / "once.policy").string();
  const std::string twice = (dir / "twice.policy").string();
  REQUIRE(RunExport(
              {"--policy", trained, "--format", "policy", "--env", deadband, "--out", once}) == 0);
  REQUIRE(RunExport({"--policy", once, "--format", "policy", "--env", average, "--out", twice}) ==
          0);
  const Policy result = ParsePolicyFile(ReadFile(twice), twice);
  CHECK(result.actor.parameters() == actor.parameters());
  const TrainConfig config = PolicyTrainConfig(result, twice);
  CHECK(config.env.steer_deadband_rad == 0.1);
  CHECK(config.env.steer_average_steps == 2);
  CHECK(config.env.observation == ObservationLayout::kPaper);
  const ProvenanceFacts facts = PolicyProvenanceFacts(result.provenance);
  REQUIRE(facts.size() == 3);
  CHECK(facts[0] == std::make_pair(std::string("seed"), std::string("7")));
  CHECK(facts[2].first == "env_after_training");
  CHECK(facts[2].second ==
        "\"env.steer_deadband_rad: 0.10000000000000001; "
        "env.steer_average_steps: 2\"");

  // What is not the policy's surroundings, or would score it differently, or no longer fits
  // its actor is refused, and nothing is written.
  const std::string refused = (dir / "refused.policy").string();
  for (const std::string& bad :
       {env_file("training.yaml", "td3:\n  actor_lr: 0.1\n"),
        env_file("tolerance.yaml", "env:\n  success_angle_rad: 0.1\n"),
        env_file("wider.yaml", "env:\n  observation: paper_steer\n"),
        env_file("nonsense.yaml", "env:\n  steer_deadband_rad: -1\n"),
        env_file("rate.yaml", "env:\n  control_dt_s: 1\n"),
        env_file("rigid.yaml", "env:\n  wheel_commands: rigid\n"),
        env_file("reference.yaml", "env:\n  ideal:\n    slow_down_distance_m: 1\n"),
        env_file("reward.yaml", "env:\n  reward:\n    linear: 2\n"),
        env_file("stop.yaml", "env:\n  stop_tolerance_scale: 1e-300\n"),
        (dir / "absent.yaml").string()}) {
    CAPTURE(bad);
    CHECK(RunExport({"--policy", trained, "--format", "policy", "--env", bad, "--out", refused}) ==
          1);
    CHECK_FALSE(fs::exists(refused));
  }
}

TEST_CASE("an exported header holds exactly the stages of its policy's chain", "[apps][export]") {
  const fs::path dir = testing::FreshTempDir("export_rigid");
  Mlp<float> actor({14, 8, kActionSize}, OutputActivation::kTanh);
  const auto header_of = [&](const std::string& name, const std::string& env) {
    const std::string policy = (dir / (name + ".policy")).string();
    WriteFileAtomically(policy,
                        PolicyFileBytes(actor, "config:\n  env:\n    observation: paper\n" + env));
    const std::string out = (dir / (name + ".h")).string();
    REQUIRE(RunExport({"--policy", policy, "--format", "cpp", "--out", out}) == 0);
    return ReadFile(out);
  };
  const std::string rigid = header_of("rigid", "    wheel_commands: rigid\n");
  const std::string paced = header_of("paced", "    wheel_commands: rigid_paced\n");
  const std::string independent = header_of("independent", "");
  const std::string banded =
      header_of("banded", "    steer_deadband_rad: 0.2\n    steer_deadband_cross_speed: 0.1\n");
  const std::string residual =
      header_of("residual", "  residual:\n    enabled: true\n    scale: 0.25\n");
  CHECK_THAT(rigid, Catch::Contains("// rigid_twist") && !Catch::Contains("fastest_ask"));
  CHECK_THAT(paced, Catch::Contains("// rigid_twist") && Catch::Contains("fastest_ask"));
  CHECK_THAT(independent, !Catch::Contains("// rigid_twist") &&
                              !Catch::Contains("// steer_deadband") &&
                              !Catch::Contains("// residual_base") && Catch::Contains("// decode"));
  CHECK_THAT(banded, Catch::Contains("// steer_deadband") &&
                         Catch::Contains("move <= 0.20000000000000001") &&
                         Catch::Contains("cross <= 0.10000000000000001"));
  CHECK_THAT(residual, Catch::Contains("// residual_base") && Catch::Contains("0.25 * action[j]"));
}

TEST_CASE("the exported C++ header compiles with -Werror and acts and decodes as serl does",
          "[apps][export]") {
  const fs::path dir = testing::FreshTempDir("export_cpp");
  const std::string header = (dir / "policy.h").string();
  REQUIRE(RunExport({"--policy", kShippedPolicy, "--format", "cpp", "--out", header}) == 0);
  const std::string driver = (dir / "driver").string();
  const std::string compile =
      std::string(SERL_CXX_COMPILER) + " -std=c++17 -O1 -Wall -Wextra -Werror -include " + header +
      " " + SERL_TEST_SOURCE_DIR + "/apps/cli/policy_header_actions.cc -o " + driver;
  REQUIRE(std::system(compile.c_str()) == 0);
  const Policy policy = ParsePolicyFile(ReadFile(kShippedPolicy), kShippedPolicy);
  const Eigen::MatrixXf x = RandomObservations(policy.actor.inputs(), 1000, 4);
  const std::string obs = (dir / "obs.csv").string(), out = (dir / "actions.csv").string();
  WriteFileAtomically(
      obs, ObservationCsv(
               ObservationNames(ObservationLayout::kPaperSteer, /*previous_action=*/false), x));
  REQUIRE(std::system((driver + " < " + obs + " > " + out).c_str()) == 0);
  const std::vector<std::vector<double>> rows = Rows(out, false);
  REQUIRE(rows.size() == 1000);
  CHECK(MaxDifference(policy.actor, x, rows) == 0.0);  // the same loop, no contraction
}

#ifdef SERL_ONNXRUNTIME_NODE_MODULES
// Runs an ONNX file in ONNX Runtime through Node on `x`; returns its action rows.
std::vector<std::vector<double>> RunInOnnxRuntime(const std::string& model,
                                                  const std::vector<std::string>& names,
                                                  const Eigen::MatrixXf& x, const fs::path& dir) {
  const std::string obs = (dir / "obs.csv").string(), out = (dir / "ort.csv").string();
  WriteFileAtomically(obs, ObservationCsv(names, x));
  const std::string command = std::string("NODE_PATH=") + SERL_ONNXRUNTIME_NODE_MODULES + " " +
                              SERL_NODE_EXECUTABLE + " " + SERL_TEST_SOURCE_DIR +
                              "/apps/cli/onnx_runtime_actions.js " + model + " " + obs + " " + out;
  REQUIRE(std::system(command.c_str()) == 0);
  return Rows(out, false);
}

TEST_CASE("the exported ONNX model runs in ONNX Runtime as serl's actor does",
          "[apps][export][onnxruntime]") {
  const fs::path dir = testing::FreshTempDir("export_onnx");
  const std::string model = (dir / "ours.onnx").string();
  REQUIRE(RunExport({"--policy", kShippedPolicy, "--format", "onnx", "--out", model}) == 0);
  const Policy policy = ParsePolicyFile(ReadFile(kShippedPolicy), kShippedPolicy);
  const Eigen::MatrixXf x = RandomObservations(policy.actor.inputs(), 1000, 5);
  CHECK(MaxDifference(
            policy.actor, x,
            RunInOnnxRuntime(
                model, ObservationNames(ObservationLayout::kPaperSteer, /*previous_action=*/false),
                x, dir)) <= 1e-5);
  // A linear output and the paper's 14 observations: Gemm alone ends the graph.
  const std::string linear = LinearPaperPolicy(dir);
  const std::string linear_model = (dir / "linear.onnx").string();
  REQUIRE(RunExport({"--policy", linear, "--format", "onnx", "--out", linear_model, "--robot",
                     std::string(SERL_TEST_DATA_DIR) + "/robots/default.yaml"}) == 0);
  const Policy small = ParsePolicyFile(ReadFile(linear), linear);
  const Eigen::MatrixXf x14 = RandomObservations(14, 100, 6);
  CHECK(MaxDifference(
            small.actor, x14,
            RunInOnnxRuntime(linear_model,
                             ObservationNames(ObservationLayout::kPaper, /*previous_action=*/false),
                             x14, dir)) <= 1e-5);
  // The metadata carries the layouts, the robot file and the provenance.
  const std::string bytes = ReadFile(model);
  for (const char* text :
       {"serl.observation", "e_lin,e_ang,ideal_vx", "serl.action", "fl_speed,fl_sin,fl_cos",
        "serl.robot", "serl.provenance", "serl_policy:"})
    CHECK(bytes.find(text) != std::string::npos);
}
#endif

}  // namespace

TEST_CASE("no command replaces an output that is not a regular file", "[apps][export]") {
  namespace fs = std::filesystem;
  const fs::path dir = testing::FreshTempDir("export_special");
  const std::string policy = std::string(SERL_TEST_DATA_DIR) + "/policies/ours.policy";
  const std::string fifo = (dir / "fifo").string(), link = (dir / "link").string();
  const std::string device = (dir / "null").string(), target = (dir / "target.h").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  WriteFileAtomically(target, "kept\n");
  fs::create_symlink(target, link);
  std::vector<std::string> outputs = {fifo, link, dir.string()};
  if (::mknod(device.c_str(), S_IFCHR | 0600, makedev(1, 3)) == 0) outputs.push_back(device);
  for (const std::string& out : outputs) {
    CAPTURE(out);
    CHECK(RunExport({"--policy", policy, "--format", "cpp", "--out", out}) == 1);
  }
  CHECK(fs::is_fifo(fifo));
  CHECK(fs::is_symlink(link));
  CHECK(ReadFile(target) == "kept\n");
  if (fs::exists(device)) CHECK(fs::is_character_file(device));
  CHECK_THAT(OutputFileProblem(link), Catch::Contains("symbolic link"));
  CHECK_THROWS_WITH(WriteFileAtomically(fifo, "x"), Catch::Contains("is a FIFO"));
  CHECK(OutputFileProblem((dir / "absent.h").string()).empty());
  fs::remove_all(dir);
}

TEST_CASE("provenance text cannot break the exported header's code", "[apps][export]") {
  namespace fs = std::filesystem;
  const fs::path dir = testing::FreshTempDir("export_provenance");
  Mlp<float> actor({14, 8, kActionSize}, OutputActivation::kTanh);
  const std::string policy = (dir / "odd.policy").string();
  WriteFileAtomically(policy, PolicyFileBytes(actor,
                                              "serl_policy:\n  note: a line ending in \\\n"
                                              "  other: a trigraph ?\?/ and ?\?\?= here\n"
                                              "config:\n  env:\n    observation: paper\n"));
  const std::string header = (dir / "odd.h").string();
  REQUIRE(RunExport({"--policy", policy, "--format", "cpp", "--out", header}) == 0);
  const std::string text = ReadFile(header);
  CHECK(text.find("??") == std::string::npos);
  CHECK(text.find("\\\n") == std::string::npos);
  // With trigraphs read, as a C++14 compiler would: still warning-free code.
  const std::string compile =
      std::string(SERL_CXX_COMPILER) +
      " -std=c++17 -trigraphs -Wall -Wextra -Werror -fsyntax-only -include " + header + " " +
      SERL_TEST_SOURCE_DIR + "/apps/cli/policy_header_controller.cc";
  CHECK(std::system(compile.c_str()) == 0);
  fs::remove_all(dir);
}

}  // namespace serl
