#pragma once
// Long C++ work called from Python that Ctrl-C can stop. The work runs on a
// thread of its own; the calling thread releases the GIL and, every
// kSignalPollPeriod, takes it to run Python's signal handlers
// (PyErr_CheckSignals). When a handler raises (SIGINT's default handler
// raises KeyboardInterrupt), the stop token is set (the rollout loop polls it
// once per control period), the work is waited for and the handler's
// exception is raised: whatever the work made is dropped, and the work must
// publish nothing once the token is set. An exception thrown by the work is
// rethrown in the caller. Call with the GIL held.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include <pybind11/pybind11.h>

namespace cartpole::python {

// How long Ctrl-C waits at most before the stop token is set.
inline constexpr std::chrono::milliseconds kSignalPollPeriod{20};

template <class T>
T run_interruptibly(const std::function<T(const std::atomic<bool>* stop)>& work) {
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::optional<T> result;
  std::exception_ptr failure;
  std::thread worker([&] {
    {
      // One Python thread state for the whole work, so that each call into
      // Python (a controller's update) only takes the GIL: a fresh thread
      // state per call costs ~40x a Python controller's call.
      pybind11::gil_scoped_acquire thread_state;
      pybind11::gil_scoped_release without_gil;
      try {
        result.emplace(work(&stop));
      } catch (...) {
        failure = std::current_exception();
      }
    }
    const std::lock_guard<std::mutex> lock(mutex);
    done = true;
    finished.notify_one();
  });
  for (;;) {
    {
      pybind11::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(mutex);
      if (finished.wait_for(lock, kSignalPollPeriod, [&] { return done; })) break;
    }
    if (PyErr_CheckSignals() != 0) {
      stop = true;
      {
        pybind11::gil_scoped_release release;
        worker.join();
      }
      throw pybind11::error_already_set();
    }
  }
  {
    pybind11::gil_scoped_release release;
    worker.join();
  }
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

}  // namespace cartpole::python
