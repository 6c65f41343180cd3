// One process per output directory: a second owner is refused, naming the first; the lock of a
// process that died is taken over.
#include "serl/io/directory_lock.h"

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <optional>

#include "serl/io/config_error.h"
#include "support/temp_paths.h"

namespace serl {

TEST_CASE("a directory has one owner at a time, and a dead owner's lock is taken over", "[io]") {
  const std::filesystem::path dir = testing::FreshTempDir("directory_lock") / "run";
  std::optional<DirectoryLock> first(std::in_place, dir.string());
  CHECK(std::filesystem::is_directory(dir));
  CHECK_THROWS_WITH(DirectoryLock(dir.string()),
                    Catch::Contains("in use by process " + std::to_string(::getpid())));
  first.reset();
  CHECK_NOTHROW(DirectoryLock(dir.string()));

  // A child takes the lock and dies without a word (as a SIGKILL leaves it).
  const pid_t child = ::fork();
  if (child == 0) {
    const DirectoryLock held(dir.string());
    ::_exit(0);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK_NOTHROW(DirectoryLock(dir.string()));
}

}  // namespace serl
