#include "serl/io/directory_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "serl/io/config_error.h"

namespace serl {

DirectoryLock::DirectoryLock(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw ConfigError(dir + ": cannot make the directory: " + error.message());
  const std::string path = (std::filesystem::path(dir) / ".serl.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw ConfigError(path + ": cannot open the lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char holder[32] = {};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    throw ConfigError(dir + ": in use by process " +
                      (n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "?") +
                      " (it holds " + path + "); wait for it to end or choose another directory");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    ::close(fd_);
    throw ConfigError(path + ": cannot write the lock: " + std::strerror(errno));
  }
}

DirectoryLock::~DirectoryLock() { ::close(fd_); }  // closing releases the lock

}  // namespace serl
