// What a library caller (the Python module, python/) hands a run besides the
// options: a progress hook and a cancel flag. The command line never sets
// one (Options::control is null), so `mesher` behaves exactly as without.
//
//   mg::app::RunControl ctl;
//   ctl.hook = [](const mg::app::ProgressEvent& e) { ... };  // may throw
//   o.control = &ctl;
//
// The hook runs inside Progress (app/progress.h), one call at a time, at
// most every `interval` seconds per stage and once when a stage ends. An
// exception from it is kept in `error` and cancels the run: the stages stop
// at their next check (the surface and plane fronts at their next progress
// call, the volume front within 256 steps through VolumeOptions::cancel,
// the others when they end) and the pipeline throws Cancelled.
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>

namespace mg::app {

struct ProgressEvent {
  const std::string& stage;  // "surface", "volume front", ...
  const std::string& unit;   // "triangles", "tets", ...
  long long count;           // elements made so far in this stage
  double seconds;            // since the stage began
  bool finished;             // the stage's last call
};

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

struct RunControl {
  std::function<void(const ProgressEvent&)> hook;
  double interval = 0.05;  // seconds between two calls of a running stage
  std::atomic<bool> cancel{false};
  std::exception_ptr error;  // the hook's first exception

  // Calls the hook; an exception from it is recorded and sets cancel.
  void notify(const ProgressEvent& e) noexcept;
  bool cancelled() const { return cancel.load(std::memory_order_relaxed); }
  void throw_if_cancelled() const {
    if (cancelled()) throw Cancelled();
  }
};

}  // namespace mg::app
