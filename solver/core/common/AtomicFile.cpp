#include "common/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "common/Error.h"

namespace splat {

std::string describeWriteError(int err) {
  std::string s = std::strerror(err);
  if (err == ENOSPC || err == EDQUOT) s += ": the disk is full (free space, or write elsewhere with -o)";
  return s;
}

void writeFileAtomically(const std::string& path, std::string_view content) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError("cannot create " + tmp + ": " + describeWriteError(errno));
  auto fail = [&](const std::string& what, int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw OutputError("cannot write " + path + " (" + std::to_string(content.size()) + " bytes): " + what +
                      describeWriteError(err) + "; " + path + " is left as it was");
  };
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("", errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw OutputError("cannot write " + path + ": closing it failed: " + describeWriteError(err) + "; " +
                      path + " is left as it was");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw OutputError("cannot rename " + tmp + " to " + path + ": " + describeWriteError(err));
  }
}

}  // namespace splat
