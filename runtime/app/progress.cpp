#include "app/progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "app/summary.h"

namespace mg::app {
namespace {

constexpr double kTtyInterval = 0.1;   // seconds between redraws on a terminal

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

ProgressMode progress_mode(const Options& o) {
  if (o.quiet) return ProgressMode::Off;
  if (const char* e = std::getenv("MESHER_PROGRESS")) {
    if (!std::strcmp(e, "tty")) return ProgressMode::Tty;
    if (!std::strcmp(e, "lines")) return ProgressMode::Lines;
    if (!std::strcmp(e, "off")) return ProgressMode::Off;
  }
  return isatty(STDERR_FILENO) ? ProgressMode::Tty : ProgressMode::Lines;
}

Progress::Progress(std::string stage, const Options& o, std::string unit, StageTimes* times)
    : Progress(std::move(stage), progress_mode(o), std::move(unit), times) {
  if (o.verbose) line_interval_ = 1.0;
  control_ = o.control;
}

Progress::Progress(std::string stage, ProgressMode mode, std::string unit, StageTimes* times)
    : stage_(std::move(stage)), unit_(std::move(unit)), mode_(mode), times_(times) {
  start_ = last_print_ = last_check_ = last_hook_ = std::chrono::steady_clock::now();
}

Progress::~Progress() { fail(); }

void Progress::fail() {
  if (finished_) return;
  finished_ = true;
  if (mode_ != ProgressMode::Off) print(true, "  failed");
}

double Progress::elapsed() const { return seconds(std::chrono::steady_clock::now() - start_); }

std::string Progress::line(double s) const {
  char buf[256];
  // The rate only when there is enough time and count to make it meaningful.
  if (s >= 0.01 && count_ >= 100)
    std::snprintf(buf, sizeof buf, "%-14s %10lld %s  %9.0f/s  %7.2f s", stage_.c_str(), count_, unit_.c_str(),
                  double(count_) / s, s);
  else
    std::snprintf(buf, sizeof buf, "%-14s %10lld %s  %11s  %7.2f s", stage_.c_str(), count_, unit_.c_str(), "",
                  s);
  return buf;
}

void Progress::print(bool final_line, const char* tail) {
  const auto now = std::chrono::steady_clock::now();
  last_print_ = now;
  const std::string text = line(seconds(now - start_)) + tail;
  if (mode_ == ProgressMode::Tty) {
    // \r and clear to the end of the line (ESC [K): redraw in place.
    std::fprintf(stderr, "\r%s\x1b[K%s", text.c_str(), final_line ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::tick() {
  calls_ = 0;
  const auto now = std::chrono::steady_clock::now();
  const double gap = seconds(now - last_check_);
  last_check_ = now;
  if (gap < 1e-3 && stride_ < (1u << 16)) stride_ *= 2;
  else if (gap > 2e-2 && stride_ > 1) stride_ /= 2;
  if (control_ && seconds(now - last_hook_) >= control_->interval) {
    last_hook_ = now;
    notify(false);
  }
  if (mode_ == ProgressMode::Off) return;
  const double since = seconds(now - last_print_);
  if (mode_ == ProgressMode::Tty && since >= kTtyInterval) print(false, "");
  else if (mode_ == ProgressMode::Lines && since >= line_interval_) print(false, " ...");
}

void Progress::done(long long n) {
  if (finished_) return;
  count_ = n;
  finished_ = true;
  if (times_) times_->add(stage_, elapsed());
  if (mode_ != ProgressMode::Off) print(true, "");
  if (control_) {
    notify(true);
    control_->throw_if_cancelled();
  }
}

void Progress::notify(bool finished) {
  control_->notify(ProgressEvent{stage_, unit_, count_, elapsed(), finished});
}

}  // namespace mg::app
