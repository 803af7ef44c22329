#include "forcegrid/core/progress.h"

#include <cstdio>

namespace forcegrid {

void Progress::begin(const std::string& stage) {
  stage_ = stage;
  start_ = last_draw_ = std::chrono::steady_clock::now();
  if (enabled_) draw(0.0);
}

void Progress::update(double fraction) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(fraction);
}

void Progress::end() {
  if (!enabled_) return;
  draw(1.0);
  std::fputc('\n', stderr);
}

void Progress::draw(double fraction) {
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  int percent = static_cast<int>(100.0 * (fraction < 0 ? 0 : fraction > 1 ? 1 : fraction));
  std::fprintf(stderr, "\r%-24s %3d%%  %6.1f s", stage_.c_str(), percent, elapsed);
  std::fflush(stderr);
}

}  // namespace forcegrid
