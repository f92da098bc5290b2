// nashgrid.reproduce: `nashgrid reproduce` (report/reproduction.h) from Python. The run goes
// on a worker thread with the GIL released; the calling thread polls Python's signals, so
// Ctrl-C stops the reproduction cleanly (core/interrupt.h) and raises KeyboardInterrupt.
#include <condition_variable>
#include <csignal>
#include <exception>
#include <iostream>
#include <mutex>
#include <optional>
#include <ostream>
#include <thread>

#include "bindings.h"
#include "nashgrid/core/interrupt.h"
#include "nashgrid/report/reproduction.h"

namespace nashgrid::python {
namespace {

py::dict reproduce(const std::string& out, bool quick, int jobs, int seeds, std::uint64_t seed,
                   bool progress) {
  ReproductionOptions o;
  o.out_dir = out;
  o.quick = quick;
  o.jobs = jobs;
  o.seeds = seeds;
  o.seed = seed;
  o.progress = progress;
  o.command_line = "nashgrid.reproduce(\"" + out + "\", quick=" + (quick ? "True" : "False") +
                   ", jobs=" + std::to_string(jobs) + ", seed=" + std::to_string(seed) +
                   (seeds > 0 ? ", seeds=" + std::to_string(seeds) : "") + ")";
  ReproductionSummary summary;
  std::exception_ptr error;
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::optional<py::error_already_set> interrupted;
  {
    py::gil_scoped_release release;
    clear_interrupt();
    std::thread worker([&] {
      try {
        std::ostream null_stream(nullptr);
        summary = reproduce_paper(o, progress ? std::cerr : null_stream);
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard lock(m);
      done = true;
      cv.notify_all();
    });
    for (;;) {
      {
        std::unique_lock lock(m);
        if (cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; })) break;
      }
      py::gil_scoped_acquire acquire;
      if (!interrupted && PyErr_CheckSignals() != 0) {
        interrupted.emplace();  // takes the KeyboardInterrupt Python just set
        request_interrupt(SIGINT);
      }
    }
    worker.join();
    clear_interrupt();
  }
  if (interrupted) throw *interrupted;
  if (error) std::rethrow_exception(error);
  py::dict d;
  d["report"] = summary.report.string();
  d["seconds"] = summary.seconds;
  d["compared"] = summary.compared;
  d["differences"] = summary.differences;
  return d;
}

}  // namespace

void bind_reproduce(py::module_& m) {
  m.def("reproduce", &reproduce, py::arg("out"), py::arg("quick"), py::arg("jobs"), py::arg("seeds"),
        py::arg("seed"), py::arg("progress"),
        "The paper recomputed into out/report.html, out/numbers.json, out/data and out/figures "
        "(nashgrid reproduce); returns report, seconds, compared, differences.");
}

}  // namespace nashgrid::python
