#include "forcegrid/core/progress.h"

#include <algorithm>
#include <cstdio>

namespace forcegrid {
namespace {

using Clock = std::chrono::steady_clock;
//! A log shows a stage only once it has run this long, then at most once per log_interval.
constexpr std::chrono::seconds log_after{3}, log_interval{10};

}  // namespace

void Progress::begin(const std::string& stage) {
  stage_ = stage;
  start_ = last_draw_ = Clock::now();
  if (display_ == Display::terminal) draw(0.0);
}

void Progress::update(double fraction) {
  if (display_ == Display::none) return;
  const auto now = Clock::now();
  if (display_ == Display::terminal) {
    if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  } else if (now - start_ < log_after || (now - last_draw_ < log_interval && last_draw_ != start_)) {
    return;
  }
  last_draw_ = now;
  draw(fraction);
}

void Progress::end() {
  if (display_ == Display::terminal) {
    draw(1.0);
    std::fputc('\n', stderr);
    line_open_ = false;
  } else if (display_ == Display::log && Clock::now() - start_ >= log_after) {
    draw(1.0);
  }
}

void Progress::note(const std::string& line) const {
  if (display_ == Display::none) return;
  std::fprintf(stderr, "%s%s\n", line_open_ ? "\n" : "", line.c_str());
}

void Progress::warn(const std::string& what) {
  if (std::find(warnings_.begin(), warnings_.end(), what) != warnings_.end()) return;
  warnings_.push_back(what);
  if (!print_warnings_) return;
  std::fprintf(stderr, "%sforcegrid: warning: %s\n", line_open_ ? "\n" : "", what.c_str());
  std::fflush(stderr);
}

void Progress::draw(double fraction) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const int percent = static_cast<int>(100.0 * std::clamp(fraction, 0.0, 1.0));
  if (display_ == Display::terminal) {
    std::fprintf(stderr, "\r%-24s %3d%%  %6.1f s", stage_.c_str(), percent, elapsed);
    line_open_ = true;
  } else {
    std::fprintf(stderr, "forcegrid: %s %d%% after %.0f s\n", stage_.c_str(), percent, elapsed);
  }
  std::fflush(stderr);
}

}  // namespace forcegrid
