// The progress display on stderr (issue 7, "What a person sees"): one per
// stage that can take more than a second, showing the stage, the elements
// made so far, the rate and the elapsed time.
//
//   mg::app::Progress p("front", opts, "triangles");
//   for (...) p.update(n);          // as often as you like
//   p.done(n);                      // final count; records the stage time
//
// On a terminal the line is redrawn in place ("\r", about 10 times a
// second); otherwise one line per stage is printed when it ends, and for
// long stages also one at most every 5 s (1 s with --verbose) while it
// runs; with --quiet
// nothing. The environment variable MESHER_PROGRESS=tty|lines|off forces a
// mode (for tests and for logs of terminals). A library caller's
// RunControl (Options::control) gets the same counts through its hook,
// whatever the mode, and done() throws Cancelled once it cancelled the run.
#pragma once

#include <chrono>
#include <string>

#include "app/options.h"
#include "app/run_control.h"

namespace mg::app {

struct StageTimes;

enum class ProgressMode { Off, Tty, Lines };

// The mode for stderr under these options: Off with --quiet, else the
// MESHER_PROGRESS override, else Tty when stderr is a terminal.
ProgressMode progress_mode(const Options& o);

class Progress {
 public:
  // `times` (optional) receives (stage, seconds) at done().
  Progress(std::string stage, const Options& o, std::string unit = "elements", StageTimes* times = nullptr);
  Progress(std::string stage, ProgressMode mode, std::string unit = "elements", StageTimes* times = nullptr);
  // A stage left without done() (an exception, a failure) prints its line
  // ending in "failed": the display names the stage that failed.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Cheap: a counter test on most calls; the clock is read every
  // `stride_` calls, the stride adapting so that reads are about 1-20 ms
  // apart whether update() comes every nanosecond or every second.
  void update(long long n) {
    count_ = n;
    if ((mode_ != ProgressMode::Off || control_) && ++calls_ >= stride_) tick();
  }
  // Throws Cancelled if the run was cancelled (after the hook's last call).
  void done(long long n);
  // Throws Cancelled if the run was cancelled: for the stages' own progress
  // callbacks, where unwinding is safe (one thread).
  void check_cancel() const {
    if (control_) control_->throw_if_cancelled();
  }
  // Ends the stage's line with "failed" now: call it before printing an
  // error while the Progress is alive (on a terminal the line is open).
  void fail();
  double elapsed() const;
  long long count() const { return count_; }

 private:
  void tick();
  std::string line(double seconds) const;
  void print(bool final_line, const char* tail);
  void notify(bool finished);

  std::string stage_, unit_;
  ProgressMode mode_;
  StageTimes* times_;
  RunControl* control_ = nullptr;
  double line_interval_ = 5.0;  // seconds between lines of a running stage in a log
  std::chrono::steady_clock::time_point start_, last_print_, last_check_, last_hook_;
  long long count_ = 0;
  unsigned calls_ = 0, stride_ = 1;
  bool finished_ = false, drawn_ = false;
};

}  // namespace mg::app
