#pragma once
// Progress reporting for long stages: one updating line on a terminal, nothing otherwise.
#include <chrono>
#include <string>

namespace forcegrid {

//! Passed explicitly to long-running stages. A default-constructed Progress is silent.
class Progress {
 public:
  Progress() = default;
  //! enabled: print to stderr (the caller decides: a terminal and no --quiet).
  explicit Progress(bool enabled) : enabled_(enabled) {}

  //! Starts a stage; the line shows the stage name, percent done and elapsed seconds.
  void begin(const std::string& stage);
  //! fraction in [0, 1]; redraws at most every 0.1 s.
  void update(double fraction);
  void end();

 private:
  bool enabled_ = false;
  std::string stage_;
  std::chrono::steady_clock::time_point start_{}, last_draw_{};
  void draw(double fraction);
};

}  // namespace forcegrid
