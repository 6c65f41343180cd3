#pragma once

#include <cstdint>
#include <fstream>
#include <string>

#include "serl/io/train_config.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// An append-only CSV log that survives a kill: every row is flushed; a resumed run truncates the
// file back to the size it had at the last checkpoint, so rows written after it (maybe half a
// row) disappear before the run writes them again.
class CsvLog {
 public:
  CsvLog(std::string path, const std::string& header, bool resume, std::uint64_t resume_size);
  // Throws unless `path` exists and holds at least `resume_size` bytes, or, with
  // `first_checkpoint` (the run's first, which comes before any log), is absent and was
  // recorded as its header alone: the check a resume makes for every log before any is cut
  // back.
  static void CheckResumable(const std::string& path, const std::string& header,
                             std::uint64_t resume_size, bool first_checkpoint);
  void Append(const std::string& row);
  std::uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::uint64_t size_{0};
};

// "<commit>" of the source tree this binary was built from (recorded at build time), with
// "-dirty" when it had local changes,
// or "unknown" outside a git checkout.
std::string SourceRevision();

// Seconds as "1h02m", "6m12s", "42s".
std::string FormatDuration(double seconds);

// The run's config and robot as recorded in its directory (for --resume).
TrainConfig LoadRunConfig(const std::string& run_dir);
RobotParams LoadRunRobot(const std::string& run_dir);

}  // namespace serl
