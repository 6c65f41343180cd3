#include "serl/io/run_files.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "serl/io/build_revision.h"
#include "serl/io/robot_file.h"

namespace serl {

CsvLog::CsvLog(std::string path, const std::string& header, bool resume, std::uint64_t resume_size)
    : path_(std::move(path)) {
  namespace fs = std::filesystem;
  if (resume && (fs::exists(path_) || resume_size != header.size() + 1)) {
    CheckResumable(path_, header, resume_size, false);
    fs::resize_file(path_, resume_size);
    out_.open(path_, std::ios::app);
    size_ = resume_size;
  } else {
    out_.open(path_, std::ios::trunc);
    out_ << header << "\n";
    size_ = header.size() + 1;
  }
  if (!out_) throw std::runtime_error(path_ + ": cannot open for writing");
  out_.flush();
}

void CsvLog::CheckResumable(const std::string& path, const std::string& header,
                            std::uint64_t resume_size, bool first_checkpoint) {
  namespace fs = std::filesystem;
  const bool exists = fs::exists(path);
  // Killed between its first checkpoint and its first log: the log was never written.
  if (!exists && first_checkpoint && resume_size == header.size() + 1) return;
  if (!exists || fs::file_size(path) < resume_size)
    throw std::runtime_error(path + ": " + (exists ? "shorter than" : "missing, unlike") +
                             " at the last checkpoint (" + std::to_string(resume_size) +
                             " bytes); the run cannot be resumed exactly");
}

void CsvLog::Append(const std::string& row) {
  out_ << row << "\n";
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": write failed");
  size_ += row.size() + 1;
}

std::string SourceRevision() { return SERL_BUILD_REVISION; }

std::string FormatDuration(double seconds) {
  char text[32];
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lds", s);
  }
  return text;
}

TrainConfig LoadRunConfig(const std::string& run_dir) {
  namespace fs = std::filesystem;
  TrainConfig config;
  ApplyTrainConfigFile((fs::path(run_dir) / "config.yaml").string(), &config);
  return config;
}

RobotParams LoadRunRobot(const std::string& run_dir) {
  return LoadRobotFile((std::filesystem::path(run_dir) / "robot.yaml").string());
}

}  // namespace serl
