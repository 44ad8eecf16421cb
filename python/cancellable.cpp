// SPDX-License-Identifier: GPL-3.0-or-later
#include "cancellable.hpp"

#include <chrono>
#include <exception>
#include <future>
#include <thread>

namespace resetlab::python {

namespace py = pybind11;

void runCancellable(const std::function<void(const CancelFlag*, Progress&)>& work, const py::object& callback) {
  CancelFlag cancel{false};
  Progress progress;
  std::packaged_task<void()> task([&] { work(&cancel, progress); });
  std::future<void> done = task.get_future();
  std::thread worker(std::move(task));
  int reported = -1;
  const auto stop = [&] {
    cancel = true;
    py::gil_scoped_release unlocked;
    worker.join();
  };
  try {
    while (true) {
      bool finished = false;
      {
        py::gil_scoped_release unlocked;
        finished = done.wait_for(std::chrono::milliseconds(20)) == std::future_status::ready;
      }
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!callback.is_none() && progress.finished.load() != reported) {
        reported = progress.finished.load();
        callback(reported, progress.total.load());
      }
      if (finished) break;
    }
  } catch (...) {
    stop();
    throw;
  }
  worker.join();
  done.get();  // rethrows the work's exception
}

}  // namespace resetlab::python
