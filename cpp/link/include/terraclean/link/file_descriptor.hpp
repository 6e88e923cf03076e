#pragma once
/// Ownership of a POSIX file descriptor (socket or serial device).

#include <utility>

namespace terraclean::link {

class FileDescriptor {
 public:
  FileDescriptor() = default;
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() { close(); }
  FileDescriptor(FileDescriptor&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  FileDescriptor& operator=(FileDescriptor&& other) noexcept {
    if (this != &other) {
      close();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;

  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  void close();

 private:
  int fd_ = -1;
};

/// Waits up to `timeout_ms` [ms] until `fd` is readable (or, with
/// `for_writing`, writable). True when it is; throws LinkError naming
/// `what` on a poll error. Retries after EINTR.
bool wait_ready(int fd, int timeout_ms, bool for_writing, const char* what);

}  // namespace terraclean::link
