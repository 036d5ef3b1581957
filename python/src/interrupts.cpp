// fieldstar Python module: Ctrl-C for runs without the GIL.
#include "interrupts.hpp"

#include <pythread.h>

namespace fieldstar::python {

namespace {
unsigned long mainThreadId = 0;
}

std::atomic<int> RunInProgress::count_{0};
std::atomic<int> Interrupts::cancelled_{0};

void recordMainThread() {
  mainThreadId = py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
}

Interrupts::Interrupts()
    : mainThread_(PyThread_get_thread_ident() == mainThreadId), next_(std::chrono::steady_clock::now() + kCheckInterval) {}

bool Interrupts::requested() {
  if (raised_) return true;
  if (!mainThread_) return false;
  // Only the clock decides when to look, never what the run does: a run that is not interrupted
  // gives the same result whatever the interval.
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return false;
  next_ = now + kCheckInterval;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() == 0) return false;
  error_ = std::make_unique<py::error_already_set>();
  raised_ = true;
  cancelled_.fetch_add(1);
  return true;
}

Termination Interrupts::termination() {
  Termination t;
  t.cancel = [this] { return requested(); };
  return t;
}

void Interrupts::raiseIfRequested() {
  if (!raised_) return;
  raised_ = false;
  py::error_already_set error = *error_;
  error_.reset();
  throw error;
}

}  // namespace fieldstar::python
