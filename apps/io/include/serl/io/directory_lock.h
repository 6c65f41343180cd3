#pragma once

#include <string>

namespace serl {

// This process's ownership of an output directory (a run, a sweep, a comparison, a calibration):
// an advisory lock (flock) on DIR/.serl.lock holding the owner's pid. The kernel releases it
// when the process ends, however it ends, so the lock of a killed process is taken over by the
// next command. Makes DIR (and its parents). A second command on the same DIR gets a ConfigError
// naming the holder's pid before it writes anything.
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::string& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_;
};

}  // namespace serl
