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
  // write(2), not iostreams: only async-signal-safe calls here
  const char* what = sig == SIGINT ? "error: interrupted (SIGINT)"
                     : sig == SIGTERM ? "error: terminated (SIGTERM)"
                                      : "error: hung up (SIGHUP)";
  const char* rest = removed ? "; the unfinished output file was removed\n" : "\n";
  if (::write(STDERR_FILENO, what, std::strlen(what)) < 0 ||
      ::write(STDERR_FILENO, rest, std::strlen(rest)) < 0) {
  }  // nothing more can be done about a failed error message
  std::signal(sig, SIG_DFL);
  std::raise(sig);  // the exit status tells the parent which signal ended the run
}

std::string error_text(int err) { return std::strerror(err); }

// The absolute path with "." and ".." resolved, and symbolic links as far as the path exists.
std::filesystem::path normalized(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  if (ec) return fs::path(path).lexically_normal();
  const fs::path resolved = fs::weakly_canonical(absolute, ec);
  return ec ? absolute.lexically_normal() : resolved;
}

}  // namespace

void install_cleanup_handlers() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP})  // a signal ignored by the parent (nohup) stays so
    if (std::signal(sig, remove_pending_and_exit) == SIG_IGN) std::signal(sig, SIG_IGN);
}

bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  if (a.empty() || b.empty()) return false;
  std::error_code ec_a, ec_b;
  if (fs::exists(a, ec_a) && fs::exists(b, ec_b)) {
    std::error_code ec;
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  return normalized(a) == normalized(b);
}

void check_distinct(const std::string& a, const char* a_option, const std::string& b,
                    const char* b_option) {
  if (same_file(a, b))
    throw UsageError(std::string(a_option) + " and " + b_option + " name the same file '" + a +
                     "'");
}

CommandOutputs::CommandOutputs(const std::string& output_path, const std::string& plot_path,
                               bool table_optional) {
  check_distinct(plot_path, "--plot", output_path, "--output");
  if (!table_optional || !output_path.empty()) table.emplace(output_path, "--output");
  if (!plot_path.empty()) plot.emplace(plot_path, "--plot");
}

void CommandOutputs::commit(std::string_view drawing) {
  if (plot) {
    plot->write(drawing);
    plot->commit();
  }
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
  target_ = path;
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) fail(EISDIR);
  if (exists && !S_ISREG(st.st_mode)) {  // a device or pipe: write in place
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) fail(errno);
    return;
  }
  // Replace the file a symbolic link points to, not the link itself.
  if (exists) {
    if (char* real = ::realpath(path.c_str(), nullptr)) {
      target_ = real;
      std::free(real);
    }
  }
  temp_ = target_ + ".tmp.XXXXXX";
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
  if (std::fwrite(data.data(), 1, data.size(), file_) != data.size() || std::ferror(file_)) {
    const int err = errno;
    throw std::runtime_error("writing " +
                             (is_stdout() ? std::string("stdout") : "'" + path_ + "'") +
                             " failed: " + error_text(err));
  }
}

void OutputFile::commit() {
  const std::string where = is_stdout() ? std::string("stdout") : "'" + path_ + "'";
  if (std::fflush(file_) != 0 || std::ferror(file_))
    throw std::runtime_error("writing " + where + " failed: " + error_text(errno));
  if (is_stdout()) return;
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) throw std::runtime_error("writing " + where + " failed: " + error_text(errno));
  if (temp_.empty()) return;
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw std::runtime_error("cannot replace " + where + ": " + error_text(errno));
  committed_ = true;
  untrack(temp_.c_str());
}

}  // namespace perpgyro::cli
