// Fault injection for the kill tests, preloaded (LD_PRELOAD) into a real `serl` process: with
// SERL_KILL_ON_WRITE="NAME:N:FRACTION", the N-th write(2) to a file whose path contains NAME
// writes FRACTION of its bytes and then kills the process with SIGKILL, as a power cut or
// the OOM killer would, at a moment a timed kill would rarely hit (inside a checkpoint's
// bytes, between an evaluation and its row). Without the variable, writes pass through.
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

ssize_t RealWrite(int fd, const void* buffer, size_t count) {
  return syscall(SYS_write, fd, buffer, count);
}

std::atomic<int> matching_writes{0};

bool PathContains(int fd, const char* name) {
  char link[64], path[4096];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n < 0) return false;
  path[n] = '\0';
  return std::strstr(path, name) != nullptr;
}

}  // namespace

extern "C" ssize_t write(int fd, const void* buffer, size_t count) {
  const char* spec = std::getenv("SERL_KILL_ON_WRITE");
  if (spec == nullptr || fd <= 2) return RealWrite(fd, buffer, count);
  char name[256];
  int nth = 0;
  double fraction = 0.0;
  if (std::sscanf(spec, "%255[^:]:%d:%lf", name, &nth, &fraction) != 3 || !PathContains(fd, name))
    return RealWrite(fd, buffer, count);
  if (matching_writes.fetch_add(1) + 1 != nth) return RealWrite(fd, buffer, count);
  RealWrite(fd, buffer, static_cast<size_t>(fraction * static_cast<double>(count)));
  kill(getpid(), SIGKILL);
  pause();
  return -1;
}
