// A command's outputs appear together or not at all, even when the disk fills up between them.
#include "serl/io/atomic_file.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "support/temp_paths.h"

namespace serl {

TEST_CASE("files written together appear together, or none does when the disk is full", "[io]") {
  namespace fs = std::filesystem;
  const fs::path dir = testing::FreshTempDir("atomic_files");
  const std::string first = (dir / "summary.json").string(), second = (dir / "goals.csv").string();
  WriteFilesAtomically({{first, "{}\n"}, {second, "goal\n"}});
  CHECK(ReadFile(first) == "{}\n");
  CHECK(ReadFile(second) == "goal\n");

  // In a child whose files may not grow past 4 KiB (as a full disk): the second file fails.
  fs::remove(first);
  fs::remove(second);
  const pid_t child = ::fork();
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      WriteFilesAtomically({{first, "{}\n"}, {second, std::string(1 << 16, 'x')}});
    } catch (const std::runtime_error&) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);
  CHECK_FALSE(fs::exists(first));
  CHECK_FALSE(fs::exists(second));
  CHECK(fs::is_empty(dir));  // no temporary left behind either
  fs::remove_all(dir);
}

}  // namespace serl
