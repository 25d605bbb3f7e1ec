#include "app/run_control.h"

namespace mg::app {

void RunControl::notify(const ProgressEvent& e) noexcept {
  if (!hook || cancelled()) return;
  try {
    hook(e);
  } catch (...) {
    // The first one wins: later stages only see the flag.
    if (!error) error = std::current_exception();
    cancel.store(true, std::memory_order_relaxed);
  }
}

}  // namespace mg::app
