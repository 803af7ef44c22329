#pragma once
// What a run tells its user while it runs, on stderr: the progress of long stages, a note before a
// large job (its expected size), and warnings — results that are valid but need the user's eye
// (a load left out of the combination, a field with no membrane force to follow). Warnings are also
// kept, so that the job can write them into report.json.
#include <chrono>
#include <string>
#include <vector>

namespace forcegrid {

//! Passed explicitly to long-running stages. A default-constructed Progress prints nothing and
//! keeps the warnings.
class Progress {
 public:
  //! How progress is shown: not at all; one updating line (a terminal); or a plain line every few
  //! seconds for stages that run longer than a few seconds (a log file, a pipe).
  enum class Display { none, terminal, log };

  Progress() = default;
  //! print_warnings: warnings also go to stderr as "forcegrid: warning: ...", as they arise.
  Progress(Display display, bool print_warnings) : display_(display), print_warnings_(print_warnings) {}

  //! Starts a stage; the line shows the stage name, percent done and elapsed seconds.
  void begin(const std::string& stage);
  //! fraction in [0, 1]; redraws at most every 0.1 s (terminal) or 10 s (log).
  void update(double fraction);
  void end();

  //! One line of information before a long stage (its expected size), shown unless display is none.
  void note(const std::string& line) const;

  //! Records a warning (each text once) and prints it when asked to.
  void warn(const std::string& what);
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  Display display_ = Display::none;
  bool print_warnings_ = false;
  bool line_open_ = false;  //!< a terminal line is being redrawn
  std::string stage_;
  std::chrono::steady_clock::time_point start_{}, last_draw_{};
  std::vector<std::string> warnings_;
  void draw(double fraction);
};

}  // namespace forcegrid
