// Output files that appear only when complete: a regular file is written to a temporary file
// beside it and renamed over it on commit(), so a failed run leaves the old file untouched.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace perpgyro::cli {

class OutputFile {
 public:
  /// Opens `path` ("" or "-": stdout) before any computing, so an unwritable path is bad
  /// input. Throws UsageError naming `option`. Devices and pipes (/dev/null) are written
  /// directly: they cannot be replaced.
  OutputFile(const std::string& path, const char* option);
  ~OutputFile();  // removes the temporary file unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(std::string_view data);
  /// Flushes and, for a regular file, renames the temporary file into place. Throws
  /// std::runtime_error when any write failed (disk full, closed pipe).
  void commit();
  bool is_stdout() const { return file_ == stdout; }

 private:
  std::string path_;    // what the user named
  std::string target_;  // where the data ends up (symbolic links resolved)
  std::string temp_;    // empty when writing in place
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

/// Removes any uncommitted temporary file when the process gets SIGINT, SIGTERM or SIGHUP.
void install_cleanup_handlers();

}  // namespace perpgyro::cli
