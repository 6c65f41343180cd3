#include "serl/io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace serl {
namespace {

[[noreturn]] void Throw(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

std::string OutputFileProblem(const std::string& path) {
  struct stat status;
  if (::lstat(path.c_str(), &status) != 0) return "";  // absent: it will be made
  if (S_ISLNK(status.st_mode))
    return "is a symbolic link; serl replaces only regular files (remove it or write elsewhere)";
  if (S_ISREG(status.st_mode)) return "";
  const char* kind = S_ISDIR(status.st_mode)                              ? "a directory"
                     : S_ISFIFO(status.st_mode)                           ? "a FIFO"
                     : S_ISSOCK(status.st_mode)                           ? "a socket"
                     : S_ISCHR(status.st_mode) || S_ISBLK(status.st_mode) ? "a device"
                                                                          : "not a regular file";
  return std::string("is ") + kind +
         ", where a file is to be written; serl replaces only "
         "regular files";
}

void WriteFileAtomically(const std::string& path, std::string_view contents) {
  WriteFilesAtomically({{path, std::string(contents)}});
}

void WriteFilesAtomically(const std::vector<OutputFile>& files) {
  for (const OutputFile& file : files)
    if (const std::string problem = OutputFileProblem(file.path); !problem.empty())
      throw std::runtime_error(file.path + ": " + problem);
  const std::string suffix = ".tmp." + std::to_string(::getpid());
  std::vector<std::string> temps;
  const auto discard = [&] {
    for (const std::string& temp : temps) ::unlink(temp.c_str());
  };
  for (const OutputFile& file : files) {
    const std::string temp = file.path + suffix;
    const int fd =
        ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) {
      const int saved = errno;
      discard();
      errno = saved;
      Throw(file.path, "cannot create its temporary " + temp);
    }
    temps.push_back(temp);
    std::size_t written = 0;
    while (written < file.contents.size()) {
      const ssize_t n = ::write(fd, file.contents.data() + written, file.contents.size() - written);
      if (n < 0) {
        if (errno == EINTR) continue;
        const int saved = errno;
        ::close(fd);
        discard();
        errno = saved;
        Throw(temp, "cannot write");
      }
      written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
      const int saved = errno;
      discard();
      errno = saved;
      Throw(temp, "cannot flush");
    }
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    if (std::rename(temps[k].c_str(), files[k].path.c_str()) != 0) {
      const int saved = errno;
      for (std::size_t rest = k; rest < temps.size(); ++rest) ::unlink(temps[rest].c_str());
      errno = saved;
      Throw(files[k].path, "cannot rename " + temps[k] + " over it");
    }
  }
}

int RemoveStaleTemporaries(const std::string& directory) {
  int removed = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    const std::size_t tag = name.rfind(".tmp.");
    if (tag == std::string::npos || !entry.is_regular_file(error)) continue;
    const std::string pid_text = name.substr(tag + 5);
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos ||
        pid_text.size() > 9)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    // Its writer is gone (killed mid-write): no rename will ever come.
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH &&
        std::filesystem::remove(entry.path(), error))
      ++removed;
  }
  return removed;
}

std::string ReadFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw std::runtime_error(path + ": is a directory, where a file was expected");
  std::ifstream in(path, std::ios::binary);
  if (!in) Throw(path, "cannot open");
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputBytes)
      throw std::runtime_error(path + ": larger than " + std::to_string(kMaxInputBytes >> 20) +
                               " MiB, more than any file serl reads (is it the right file?)");
  }
  if (in.bad()) Throw(path, "cannot read");
  return text;
}

}  // namespace serl
