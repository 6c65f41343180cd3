// A run's logs resume exactly: cut back to the checkpoint's sizes, or written anew when the run
// stopped between its first checkpoint and its first row.
#include "serl/io/run_files.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "serl/io/atomic_file.h"
#include "support/temp_paths.h"

namespace serl {

TEST_CASE("a log may be absent on resume only if the first checkpoint recorded it unwritten",
          "[io]") {
  namespace fs = std::filesystem;
  const fs::path dir = testing::FreshTempDir("csv_log_resume");
  const std::string path = (dir / "episodes.csv").string(), header = "episode,goal";
  const std::uint64_t header_size = header.size() + 1;
  CHECK_NOTHROW(CsvLog::CheckResumable(path, header, header_size, true));
  CHECK_THROWS_WITH(CsvLog::CheckResumable(path, header, header_size, false),
                    Catch::Contains("missing, unlike at the last checkpoint"));
  CHECK_THROWS(CsvLog::CheckResumable(path, header, header_size + 10, true));
  {
    CsvLog log(path, header, /*resume=*/true, header_size);  // written anew, header first
    log.Append("1,a");
  }
  CHECK(ReadFile(path) == "episode,goal\n1,a\n");
  CHECK_THROWS_WITH(CsvLog::CheckResumable(path, header, 100, false),
                    Catch::Contains("shorter than at the last checkpoint"));
  fs::remove_all(dir);
}

}  // namespace serl
