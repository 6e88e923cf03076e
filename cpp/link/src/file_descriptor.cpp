// File descriptor ownership and poll(2) waiting.

#include "terraclean/link/file_descriptor.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>

#include "terraclean/link/link.hpp"

namespace terraclean::link {

void FileDescriptor::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

bool wait_ready(int fd, int timeout_ms, bool for_writing, const char* what) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    pollfd entry{};
    entry.fd = fd;
    entry.events = for_writing ? POLLOUT : POLLIN;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    const int result = ::poll(&entry, 1, left < 0 ? 0 : static_cast<int>(left));
    if (result > 0) {
      return true;  // readable, writable, or an error the next call reports
    }
    if (result == 0) {
      return false;
    }
    if (errno != EINTR) {
      throw LinkError(std::string(what) + ": poll failed: " + std::strerror(errno));
    }
  }
}

}  // namespace terraclean::link
