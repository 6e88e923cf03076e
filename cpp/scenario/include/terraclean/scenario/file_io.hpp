#pragma once
/// Whole-file reads and atomic writes, so that a failed write never leaves a
/// half-written file behind.

#include <stdexcept>
#include <string>
#include <string_view>

namespace terraclean::scenario {

/// A file that cannot be read or written; the message names the path and the
/// system's reason. Python sees it as OSError.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads the whole file. Throws FileError naming the path and the
/// system's reason if it cannot be read.
std::string read_file(const std::string& path);

/// Writes `bytes` to `path` through a temporary file in the same folder and a
/// rename, so readers see either the old file or the whole new one. Throws
/// FileError naming the path and the reason; on failure, `path` is
/// unchanged and no temporary file is left.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace terraclean::scenario
