#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "serl/cli/command.h"
#include "serl/io/atomic_file.h"
#include "serl/io/directory_lock.h"
#include "support/temp_paths.h"

namespace serl {
namespace {

std::string TempPath(const std::string& name) { return testing::TempPath(name).string(); }

TEST_CASE("an endless input file is refused, not read into memory", "[apps][cli]") {
  // /dev/zero never ends: every loader reads through ReadFile, which stops at kMaxInputBytes.
  CHECK_THROWS_WITH(ReadFile("/dev/zero"), Catch::Contains("/dev/zero: larger than 256 MiB"));
  CHECK(RunEval({"--policy", "/dev/zero"}) == 1);
  CHECK(RunTrain({"--preset", "ours", "--config", "/dev/zero", "--out", TempPath("zero_run")}) ==
        1);
  CHECK_FALSE(std::filesystem::exists(TempPath("zero_run")));
}

TEST_CASE("serl drive writes its trajectory as CSV", "[apps][cli]") {
  const std::string csv = TempPath("drive.csv");
  REQUIRE(RunDrive({"--sim", "kinematic", "--twist", "0.5,0,0", "--seconds", "1", "--csv", csv}) ==
          0);
  std::ifstream in(csv);
  std::string header, first, line, last;
  std::getline(in, header);
  std::getline(in, first);
  int rows = 1;
  while (std::getline(in, line)) {
    last = line;
    ++rows;
  }
  CHECK(header.rfind("t,x,y,theta,", 0) == 0);
  CHECK(rows == 21);  // t = 0 and 20 control periods
  CHECK(first.rfind("0,0,0,0,", 0) == 0);
  CHECK(last.rfind("1,0.5,0,0,", 0) == 0);  // 0.5 m/s for 1 s, straight
  std::filesystem::remove(csv);
}

TEST_CASE("serl drive rejects bad arguments with a usage error", "[apps][cli]") {
  CHECK(RunDrive({"--twist", "0.5,0"}) == 1);    // not three numbers
  CHECK(RunDrive({"--sim", "kinematic"}) == 2);  // --twist is required
  CHECK(RunDrive({"--twist", "0,0,1", "--sim", "mujoco"}) == 1);
  CHECK(RunDrive({"--twist", "0,0,1", "--robot", "/nonexistent.yaml"}) == 1);
  CHECK(RunDrive({"--twist", "0,0,1", "--bogus"}) == 2);
  CHECK(RunDrive({"--twist", "0,0,1", "stray"}) == 2);      // a positional it does not take
  CHECK(RunDrive({"--twist", "0,0,1", "--csv", ""}) == 1);  // an empty path
  CHECK(RunGoals({"--seed", "1", "--count", "3", "--out", ""}) == 1);
  CHECK(RunTrain({"--preset", "bl", "--out", ""}) == 1);
  // Numbers out of their bounds: infinite, huge, zero.
  CHECK(RunDrive({"--twist", "0,0,1", "--seconds", "inf"}) == 1);
  CHECK(RunDrive({"--twist", "0,0,1", "--seconds", "1e9"}) == 1);
  CHECK(RunGoals({"--seed", "1", "--count", "3", "--range", "inf", "--out",
                  TempPath("inf_goals.csv")}) == 1);
  CHECK_FALSE(std::filesystem::exists(TempPath("inf_goals.csv")));
  CHECK(RunCheckEnv({"--sim", "kinematic", "--episodes", "0"}) == 1);
  CHECK(RunLog({"--sim", "kinematic", "--seconds", "1e9", "--out", TempPath("huge_log.csv")}) == 1);
  CHECK(RunDrive({"--help"}) == 0);
}

TEST_CASE("Every seed option is an integer from 0 to 2^63 - 1 as a config seed is", "[apps][cli]") {
  // Boost alone reads "-1" into an unsigned option as 2^64 - 1, without a word.
  const std::filesystem::path dir = testing::FreshTempDir("seed_options");
  const std::string goals = (dir / "goals.csv").string(), run = (dir / "run").string();
  for (const char* bad : {"-1", "+3", "9223372036854775808", "18446744073709551615", "1e3"}) {
    CAPTURE(bad);
    CHECK(RunGoals({"--seed", bad, "--count", "2", "--out", goals}) != 0);
    CHECK_FALSE(std::filesystem::exists(goals));
    CHECK(RunLog({"--sim", "kinematic", "--seed", bad, "--seconds", "1", "--out", goals}) != 0);
    CHECK(RunCheckEnv({"--sim", "kinematic", "--seed", bad, "--episodes", "1"}) != 0);
    CHECK(RunTrain({"--preset", "bl", "--seed", bad, "--out", run}) != 0);
  }
  CHECK_FALSE(std::filesystem::exists(run));
  CHECK(RunGoals({"--seed", "9223372036854775807", "--count", "2", "--out", goals}) == 0);
}

TEST_CASE("A directory where a file is expected, and a missing run, are said so", "[apps][cli]") {
  const std::filesystem::path dir = testing::FreshTempDir("a_directory");
  CHECK_THROWS_WITH(ReadFile(dir.string()), Catch::Contains("is a directory"));
  CHECK(RunTrain({"--config", dir.string(), "--out", (dir / "run").string()}) == 1);
  CHECK_FALSE(std::filesystem::exists(dir / "run"));
  CHECK(RunDrive({"--twist", "0,0,1", "--robot", dir.string()}) == 1);
  // serl plot on a directory that does not exist makes no figure directory.
  CHECK(RunPlot({(dir / "missing").string()}) == 1);
  CHECK_FALSE(std::filesystem::exists(dir / "missing"));
  CHECK(RunPlot({dir.string(), "--out", (dir / "fig").string()}) == 1);  // holds no run
  CHECK_FALSE(std::filesystem::exists(dir / "fig"));
}

TEST_CASE("An output file in a missing directory or on a directory is refused before any work",
          "[apps][cli]") {
  const std::filesystem::path dir = testing::FreshTempDir("output_files");
  std::filesystem::create_directory(dir / "sub");
  WriteFileAtomically((dir / "file").string(), "x");
  const std::string on_dir = (dir / "sub").string(), no_dir = (dir / "missing" / "out").string(),
                    under_file = (dir / "file" / "out").string();
  const std::filesystem::path log_dir = testing::FreshTempDir("output_files_log");
  const std::string log = (log_dir / "log.csv").string();
  REQUIRE(RunLog({"--sim", "kinematic", "--seconds", "20", "--out", log}) == 0);
  for (const std::string& out : {on_dir, no_dir, under_file}) {
    CAPTURE(out);
    CHECK(RunGoals({"--seed", "1", "--count", "2", "--out", out}) == 1);
    CHECK(RunLog({"--sim", "kinematic", "--seconds", "1", "--out", out}) == 1);
    CHECK(RunDrive({"--sim", "kinematic", "--twist", "0,0,1", "--csv", out}) == 1);
    CHECK(RunTune({"--controller", "analytic", "--sim", "kinematic", "--out", out}) == 1);
    CHECK(RunExport({"--policy", std::string(SERL_TEST_DATA_DIR) + "/policies/ours.policy",
                     "--format", "cpp", "--out", out}) == 1);
  }
  // serl calibrate makes its output's directory (it writes a report and figures beside the
  // file), but neither over a directory nor under a file, and writes nothing then.
  CHECK(RunCalibrate({"--log", log, "--out", on_dir}) == 1);
  CHECK(RunCalibrate({"--log", log, "--out", under_file}) == 1);
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 2);
  CHECK(std::filesystem::is_empty(dir / "sub"));
}

TEST_CASE(
    "serl tune refuses a budget smaller than its grid or a negative thread count, and writes "
    "nothing then",
    "[apps][cli]") {
  const std::filesystem::path dir = testing::FreshTempDir("tune_budget");
  const std::string out = (dir / "gains.yaml").string();
  for (const char* evaluations : {"26", "0", "-3"}) {
    CAPTURE(evaluations);
    CHECK(RunTune({"--controller", "analytic", "--sim", "kinematic", "--evaluations", evaluations,
                   "--out", out}) == 1);
  }
  CHECK(RunTune({"--controller", "analytic", "--sim", "kinematic", "--threads", "-1", "--out",
                 out}) == 1);
  CHECK(std::filesystem::is_empty(dir));
}

TEST_CASE("serl check-env passes on the kinematic simulator", "[apps][cli]") {
  CHECK(RunCheckEnv({"--sim", "kinematic", "--episodes", "1"}) == 0);
  CHECK(RunCheckEnv({"--sim", "kinematic", "--wheel-reference", "both"}) == 1);
}

TEST_CASE("Atomic writes replace the whole file or nothing", "[apps][io]") {
  const std::string path = TempPath("atomic.txt");
  WriteFileAtomically(path, "first");
  WriteFileAtomically(path, "second, longer");
  CHECK(ReadFile(path) == "second, longer");
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
    CHECK(entry.path().filename().string().find("serl_test_atomic.txt.tmp") == std::string::npos);
  CHECK_THROWS_WITH(WriteFileAtomically("/nonexistent/dir/x", "a"),
                    Catch::Contains("/nonexistent/dir/x"));
  std::filesystem::remove(path);
}

TEST_CASE("Temporaries of writers that died are removed, others are left alone", "[apps][io]") {
  namespace fs = std::filesystem;
  const fs::path dir = testing::FreshTempDir("stale_temporaries");
  const pid_t dead = fork();  // a process that has exited: its pid names no running one
  REQUIRE(dead >= 0);
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const std::string dead_pid = std::to_string(dead), own_pid = std::to_string(getpid());
  const std::vector<std::string> names{"checkpoint.ckpt.tmp." + dead_pid,
                                       "best.model.tmp." + own_pid, "notes.tmp.x", "episodes.csv",
                                       "parent.tmp.1"};
  for (const std::string& name : names) std::ofstream(dir / name) << "x";
  CHECK(RemoveStaleTemporaries(dir.string()) == 1);
  CHECK_FALSE(fs::exists(dir / ("checkpoint.ckpt.tmp." + dead_pid)));
  for (std::size_t k = 1; k < names.size(); ++k)
    CHECK(fs::exists(dir / names[k]));  // the caller's own, not a pid, not a temporary, init's
  CHECK(RemoveStaleTemporaries((dir / "missing").string()) == 0);
  fs::remove_all(dir);
}

}  // namespace

TEST_CASE("a command on an output directory another process owns is refused before it writes",
          "[apps][cli]") {
  const std::filesystem::path dir = testing::FreshTempDir("cli_locked") / "eval";
  const DirectoryLock other(dir.string());
  const std::string data = SERL_TEST_DATA_DIR;
  CHECK(RunEval({"--policy", data + "/policies/ours.policy", "--goals", data + "/goals/tune20.csv",
                 "--sim", "kinematic", "--out", dir.string()}) == 1);
  CHECK_FALSE(std::filesystem::exists(dir / "summary.json"));
}

}  // namespace serl
