#include "sweep_loop.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

namespace perpgyro::cli {

namespace {

// "42 s", "3 min 05 s", "2 h 07 min"
std::string duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char out[32];
  if (s < 60)
    std::snprintf(out, sizeof out, "%ld s", s);
  else if (s < 3600)
    std::snprintf(out, sizeof out, "%ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(out, sizeof out, "%ld h %02ld min", s / 3600, s / 60 % 60);
  return out;
}

}  // namespace

Progress::Progress(bool enabled, std::size_t total, const char* unit)
    : enabled_(enabled && ::isatty(STDERR_FILENO)), unit_(unit), total_(total),
      start_(Clock::now()) {}

void Progress::advance(std::size_t n) {
  done_ += n;
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100))
    return;
  last_ = now;
  const int width = 40, filled = static_cast<int>(width * done_ / total_);
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double rate = static_cast<double>(done_) / seconds;  // points per second
  const double left = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0;
  // \033[K: clear what a longer line before left
  std::fprintf(stderr, "\r[%s%s] %3d%% of %zu %s, %.3g %s/s, ETA %s\033[K",
               std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
               static_cast<int>(100 * done_ / total_), total_, unit_, rate, unit_,
               duration_text(left).c_str());
  shown_ = true;
}

void Progress::clear() {
  if (shown_) std::fputs("\r\033[K", stderr);
  shown_ = false;
}

void Report::add(double gyricity, const RootsView* views, Progress* progress) {
  std::string bad;
  bool flagged = false;
  for (std::size_t f = 0; f < families_.size(); ++f) {
    if (usable(views[f].status)) {
      flagged |= views[f].status != Status::ok;
      continue;
    }
    if (!bad.empty()) bad += ", ";
    if (families_.size() > 1) bad += families_[f].name + " ";
    bad += to_string(views[f].status);
  }
  if (bad.empty()) {
    flagged_ += flagged;
    return;
  }
  if (++failed_ > max_lines) return;
  if (progress) progress->clear();
  std::cerr << "error: " << place_ << "Omega = " << shortest(gyricity) << " rad/s: " << bad
            << " (written, with that status, to " << words_.rows << ")\n";
}

int Report::finish(std::size_t points, bool quiet) const {
  if (failed_ > max_lines)
    std::cerr << "error: ... and " << failed_ - max_lines << " more such points\n";
  if (failed_ > 0)
    std::cerr << "error: " << words_.run << " incomplete: " << failed_ << " of " << points << " "
              << words_.points << " have no usable values\n";
  if (flagged_ > 0 && !quiet)
    std::cerr << "note: " << flagged_ << " " << words_.points
              << " carry a multiple or ill_conditioned status; their values are usable\n";
  return failed_ > 0 ? exit_incomplete : exit_ok;
}

int worker_threads(int threads_option) {
#if defined(_OPENMP)
  return threads_option > 0 ? threads_option : omp_get_max_threads();
#else
  (void)threads_option;
  return 1;
#endif
}

}  // namespace perpgyro::cli
