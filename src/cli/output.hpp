// Output files that appear only when complete: a regular file is written to a hidden temporary
// file beside it (.<name>.perpgyro-partial.XXXXXX) and renamed over it on commit(), so a failed
// or killed run leaves the old file untouched.
#pragma once

#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "render.hpp"

namespace perpgyro::cli {

/// A write to a pipe whose reader has gone, with SIGPIPE ignored: the run ends quietly, exit 1
/// (with SIGPIPE at its default the signal ends it, as any filter).
class PipeClosed : public std::runtime_error {
 public:
  PipeClosed() : std::runtime_error("the reader of the output pipe has gone") {}
};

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
  /// Hands everything written to the system; throws as commit() does.
  void flush();
  /// Flushes and, for a regular file, renames the temporary file into place. Throws
  /// std::runtime_error when any write failed (disk full, closed pipe).
  void commit();
  bool is_stdout() const { return file_ == stdout; }

 private:
  [[noreturn]] void failed(int err) const;  // throws PipeClosed or the one-line error

  std::string path_;    // what the user named
  std::string target_;  // where the data ends up (symbolic links resolved)
  std::string temp_;    // empty when writing in place
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

/// Whether the outputs `a` and `b` are one file: the same device and inode when both exist,
/// else the same path they would be created at (absolute, the folder canonical, symbolic links
/// followed, dangling ones too). "-" is stdout (the file it is redirected to, if any); "" names
/// no file; devices such as /dev/null are never the same output.
bool same_file(const std::string& a, const std::string& b);

/// Throws UsageError "<a_option> and <b_option> name the same file 'a'" when same_file(a, b)
/// ("<option> (stdout)" for an option whose path is "-").
void check_distinct(const std::string& a, const char* a_option, const std::string& b,
                    const char* b_option);

/// A command's two outputs, --output (the table) and --plot (the drawing), checked to be two
/// files and opened before anything is computed, so that either is bad input at once.
/// `table_optional`: no table without --output (otherwise "" is stdout); no drawing without
/// --plot.
struct CommandOutputs {
  CommandOutputs(const std::string& output_path, const std::string& plot_path,
                 bool table_optional = false);
  /// Writes `drawing` (SVG) to the plot, rendered to the plot's format, and commits it, then
  /// commits the table.
  void commit(std::string_view drawing);

  std::optional<OutputFile> table, plot;
  PlotFormat plot_format = PlotFormat::svg;  ///< from the plot's extension (render.hpp)
};

/// Removes any uncommitted temporary file when the process gets SIGINT, SIGTERM, SIGHUP or
/// SIGPIPE, then ends by the signal (SIGPIPE silently).
void install_cleanup_handlers();

}  // namespace perpgyro::cli
