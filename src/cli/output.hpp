// Output files that appear only when complete: a regular file is written to a temporary file
// beside it and renamed over it on commit(), so a failed run leaves the old file untouched.
#pragma once

#include <cstdio>
#include <optional>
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

/// Whether the paths `a` and `b` name one file: the same device and inode when both exist,
/// else the same absolute path once normalized (symbolic links in its existing part resolved).
/// An empty path names no file.
bool same_file(const std::string& a, const std::string& b);

/// Throws UsageError "<a_option> and <b_option> name the same file 'a'" when same_file(a, b).
void check_distinct(const std::string& a, const char* a_option, const std::string& b,
                    const char* b_option);

/// A command's two outputs, --output (the table) and --plot (the drawing), checked to be two
/// files and opened before anything is computed, so that either is bad input at once.
/// `table_optional`: no table without --output (otherwise "" is stdout); no drawing without
/// --plot.
struct CommandOutputs {
  CommandOutputs(const std::string& output_path, const std::string& plot_path,
                 bool table_optional = false);
  /// Writes `drawing` to the plot and commits it, then commits the table.
  void commit(std::string_view drawing);

  std::optional<OutputFile> table, plot;
};

/// Removes any uncommitted temporary file when the process gets SIGINT, SIGTERM or SIGHUP.
void install_cleanup_handlers();

}  // namespace perpgyro::cli
