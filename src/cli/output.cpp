#include "output.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "options.hpp"

namespace perpgyro::cli {

namespace {

// Temporary files in progress, for the signal handler (at most --output and --plot).
std::array<std::atomic<const char*>, 4> pending{};

void track(const char* p) {
  for (auto& slot : pending) {
    const char* empty = nullptr;
    if (slot.compare_exchange_strong(empty, p)) return;
  }
}
void untrack(const char* p) {
  for (auto& slot : pending) {
    const char* expected = p;
    slot.compare_exchange_strong(expected, nullptr);
  }
}

extern "C" void remove_pending_and_exit(int sig) {
  bool removed = false;
  for (auto& slot : pending)
    if (const char* p = slot.load()) removed |= ::unlink(p) == 0;  // async-signal-safe
  // A closed pipe ends the run as it ends any filter (`| head`): by the signal, silently.
  if (sig != SIGPIPE) {
    // write(2), not iostreams: only async-signal-safe calls here
    const char* what = sig == SIGINT ? "error: interrupted (SIGINT)"
                       : sig == SIGTERM ? "error: terminated (SIGTERM)"
                                        : "error: hung up (SIGHUP)";
    const char* rest = removed ? "; the unfinished output file was removed\n" : "\n";
    if (::write(STDERR_FILENO, what, std::strlen(what)) < 0 ||
        ::write(STDERR_FILENO, rest, std::strlen(rest)) < 0) {
    }  // nothing more can be done about a failed error message
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);  // the exit status tells the parent which signal ended the run
}

std::string error_text(int err) { return std::strerror(err); }

// The absolute path at which `path` is (or would be) created: symbolic links followed, also a
// dangling one to the file it would create, and the folder canonical.
std::string creation_path(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) return fs::path(path).lexically_normal().string();
  for (int hops = 0; hops < 40; ++hops) {  // 40: the kernel's own limit on links in a path
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) break;
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) break;
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  const fs::path folder = fs::canonical(p.parent_path(), ec);
  return ec ? p.lexically_normal().string() : (folder / p.filename()).string();
}

// What an output names, for the same-file check: the file (device, inode) when it exists,
// else the path it would be created at. "-" is stdout: the file it writes to when that is a
// file, "stdout" when a terminal. Other devices (/dev/null) are never the same output:
// writing one twice loses nothing.
struct FileKey {
  bool compared = false, has_inode = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string path;
};

FileKey file_key(const std::string& path) {
  FileKey k;
  if (path.empty()) return k;  // no file
  struct stat st {};
  const bool is_stdout = path == "-";
  if (is_stdout ? ::fstat(STDOUT_FILENO, &st) == 0 : ::stat(path.c_str(), &st) == 0) {
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) {
      if (!is_stdout) return k;
      k.compared = true;
      k.path = "-";  // stdout on a terminal: the same as stdout only
      return k;
    }
    k.compared = k.has_inode = true;
    k.dev = st.st_dev;
    k.ino = st.st_ino;
    return k;
  }
  if (is_stdout) return k;  // closed: nothing written there
  k.compared = true;
  k.path = creation_path(path);
  return k;
}

}  // namespace

void install_cleanup_handlers() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE})  // ignored by the parent (nohup): kept so
    if (std::signal(sig, remove_pending_and_exit) == SIG_IGN) std::signal(sig, SIG_IGN);
}

bool same_file(const std::string& a, const std::string& b) {
  const FileKey x = file_key(a), y = file_key(b);
  if (!x.compared || !y.compared || x.has_inode != y.has_inode) return false;
  return x.has_inode ? x.dev == y.dev && x.ino == y.ino : x.path == y.path;
}

void check_distinct(const std::string& a, const char* a_option, const std::string& b,
                    const char* b_option) {
  if (!same_file(a, b)) return;
  auto option = [](const std::string& path, const char* name) {
    return std::string(name) + (path == "-" ? " (stdout)" : "");
  };
  const std::string& named = a == "-" ? b : a;
  throw UsageError(option(a, a_option) + " and " + option(b, b_option) + " name the same file" +
                   (named == "-" ? std::string() : " '" + named + "'"));
}

CommandOutputs::CommandOutputs(const std::string& output_path, const std::string& plot_path,
                               bool table_optional) {
  // the table goes to stdout unless optional: then "" is no table
  check_distinct(plot_path, "--plot",
                 output_path.empty() && !table_optional ? std::string("-") : output_path,
                 "--output");
  if (!plot_path.empty()) plot_format = cli::plot_format(plot_path);  // before any file is made
  if (!table_optional || !output_path.empty()) table.emplace(output_path, "--output");
  if (!plot_path.empty()) plot.emplace(plot_path, "--plot");
}

void CommandOutputs::commit(std::string_view drawing) {
  // Every byte written out before either file is renamed into place: a full disk or a closed
  // stdout then leaves neither.
  if (plot) {
    if (plot_format == PlotFormat::svg)
      plot->write(drawing);
    else
      plot->write(render(drawing, plot_format));
    plot->flush();
  }
  if (table) table->flush();
  if (plot) plot->commit();
  if (table) table->commit();
}

OutputFile::OutputFile(const std::string& path, const char* option) : path_(path) {
  if (path.empty() || path == "-") {
    file_ = stdout;
    return;
  }
  auto fail = [&](int err) {
    throw UsageError(std::string(option) + ": cannot write '" + path + "': " + error_text(err));
  };
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) fail(EISDIR);
  if (exists && !S_ISREG(st.st_mode)) {  // a device or pipe: write in place
    target_ = path;
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) fail(errno);
    return;
  }
  // Replace the file a symbolic link points to, not the link itself (a dangling one too).
  target_ = creation_path(path);
  if (exists) {
    if (char* real = ::realpath(path.c_str(), nullptr)) {
      target_ = real;
      std::free(real);
    }
  }
  // Hidden, and named as unfinished, so that a run killed outright (SIGKILL, power loss)
  // leaves nothing that looks like output.
  const std::filesystem::path t(target_);
  temp_ = (t.parent_path() / ("." + t.filename().string() + ".perpgyro-partial.XXXXXX")).string();
  const int fd = ::mkstemp(temp_.data());
  if (fd < 0) {
    const int err = errno;
    temp_.clear();
    fail(err);
  }
  track(temp_.c_str());
  // mkstemp makes the file private; give it the permissions a plain create (or the old file)
  // would have.
  mode_t mode = st.st_mode & 07777;
  if (!exists) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::fchmod(fd, mode);
  file_ = ::fdopen(fd, "w");
  if (!file_) {
    const int err = errno;
    ::close(fd);
    fail(err);
  }
}

OutputFile::~OutputFile() {
  if (file_ && file_ != stdout) std::fclose(file_);
  if (!temp_.empty() && !committed_) {
    ::unlink(temp_.c_str());
    untrack(temp_.c_str());
  }
}

void OutputFile::write(std::string_view data) {
  // Fail at the first short write (a full disk, a closed pipe) rather than sweeping on to
  // the end; the destructor then removes the temporary file.
  if (std::fwrite(data.data(), 1, data.size(), file_) != data.size() || std::ferror(file_))
    failed(errno);
}

void OutputFile::failed(int err) const {
  if (err == EPIPE) throw PipeClosed();
  throw std::runtime_error("writing " + (is_stdout() ? std::string("stdout") : "'" + path_ + "'") +
                           " failed: " + error_text(err));
}

void OutputFile::flush() {
  if (std::fflush(file_) != 0 || std::ferror(file_)) failed(errno);
}

void OutputFile::commit() {
  flush();
  if (is_stdout()) return;
  // on the disk before the rename: a crash then leaves the old file or the whole new one
  if (!temp_.empty() && ::fsync(::fileno(file_)) != 0) failed(errno);
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) failed(errno);
  if (temp_.empty()) return;
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw std::runtime_error("cannot replace '" + path_ + "': " + error_text(errno));
  committed_ = true;
  untrack(temp_.c_str());
}

}  // namespace perpgyro::cli
