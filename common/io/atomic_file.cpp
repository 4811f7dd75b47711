// write_file_atomic: temporary file + fsync + rename(2), which POSIX guarantees to be atomic.
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"

namespace rl {

namespace {
// A test-only fault: RL_TEST_FAIL_WRITE=N makes the N-th write of this process fail as a full disk
// does (ENOSPC, after the temporary file was created), so that tests can check what a run does then.
bool injected_write_failure() {
  static const int fail_at = [] {
    const char* v = std::getenv("RL_TEST_FAIL_WRITE");
    return v ? std::atoi(v) : 0;
  }();
  static int writes = 0;
  return fail_at > 0 && ++writes == fail_at;
}
}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw IoError(std::string("cannot ") + what + " " + path.string() + ": " + reason);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("create");
  if (injected_write_failure()) {
    ::close(fd);
    errno = ENOSPC;
    fail("write");
  }
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;  // close() may change errno
      ::close(fd);
      errno = saved;
      fail("write");
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    fail("flush");
  }
  if (::close(fd) != 0) fail("close");
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename onto");
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("cannot read " + path.string() + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace rl
