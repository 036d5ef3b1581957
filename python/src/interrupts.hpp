// fieldstar Python module: long C++ work without the GIL that Ctrl-C still stops.
//
// Python runs its signal handlers only on the main thread and only with the GIL. While a plan runs
// without the GIL, the planners' cancel callback (Termination::cancel, called between slices of
// kSliceBudget units of work) takes the GIL back at most every kCheckInterval and calls
// PyErr_CheckSignals: when a handler raised (KeyboardInterrupt for Ctrl-C), the plan stops with
// Status::Cancelled and the exception is raised once the GIL is back. Off the main thread nothing
// is checked (Python delivers signals to the main thread only).
#pragma once

#include "fieldstar/planner.hpp"

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <type_traits>

namespace fieldstar::python {

namespace py = pybind11;

class Interrupts {
 public:
  /// How often a run on the main thread looks at Python's signals [ms of the run's time].
  static constexpr std::chrono::milliseconds kCheckInterval{20};
  /// Units of work (expansions, APF steps) between two calls of the cancel callback at most: a
  /// few ms of A*, about 60 ms of Theta* on an open map (the planners check once per slice).
  static constexpr std::int64_t kSliceBudget = 8192;

  /// Made with the GIL held, on the thread that will run the work.
  Interrupts();
  Interrupts(const Interrupts&) = delete;
  Interrupts& operator=(const Interrupts&) = delete;

  /// True once a signal handler raised. Called without the GIL.
  bool requested();
  /// A termination whose cancel callback is requested() (this object must outlive the run).
  Termination termination();
  /// With the GIL: raises the handler's exception, if one was raised.
  void raiseIfRequested();
  /// Runs stopped by a signal handler's exception so far (fieldstar._cancelled_runs(), for tests).
  static int cancelledRuns() { return cancelled_.load(); }

 private:
  bool mainThread_;
  bool raised_ = false;
  std::chrono::steady_clock::time_point next_;
  std::unique_ptr<py::error_already_set> error_;
  static std::atomic<int> cancelled_;
};

/// Counts the runs in progress without the GIL (fieldstar._runs_in_progress()): a Python thread
/// that sees a nonzero count ran while a plan ran, which is how the tests see the GIL released.
class RunInProgress {
 public:
  RunInProgress() { count_.fetch_add(1); }
  ~RunInProgress() { count_.fetch_sub(1); }
  RunInProgress(const RunInProgress&) = delete;
  RunInProgress& operator=(const RunInProgress&) = delete;
  static int count() { return count_.load(); }

 private:
  static std::atomic<int> count_;
};

/// Records Python's main thread (threading.main_thread(); called at import).
void recordMainThread();

/// Runs `work` without the GIL, counted by RunInProgress; afterwards raises the signal handler's
/// exception if `interrupts` saw one.
template <class F>
auto withoutGil(Interrupts& interrupts, F&& work) {
  auto run = [&]() {
    py::gil_scoped_release release;
    RunInProgress counted;
    return work();
  };
  if constexpr (std::is_void_v<decltype(work())>) {
    run();
    interrupts.raiseIfRequested();
  } else {
    auto result = run();
    interrupts.raiseIfRequested();
    return result;
  }
}

}  // namespace fieldstar::python
