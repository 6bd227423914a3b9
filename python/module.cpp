// graspscope: python/module.cpp — the compiled module graspscope._graspscope: error mapping,
// logging, and the topic bindings. graspscope/__init__.py wraps it for Python callers.
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/parallel.h"
#include "python/bindings.h"

namespace py = pybind11;
using namespace graspscope;

PYBIND11_MODULE(_graspscope, m) {
  m.doc() = "graspscope's C++ core (see the graspscope package for the documented functions)";
  // graspscope.Error is what the CLI prints after "graspscope: error: ", as a RuntimeError.
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      // As the CLI reports it: a folder that cannot be created or written is the user's to fix.
      const std::string where = e.path1().empty() ? "" : e.path1().string() + ": ";
      PyErr_SetString(error.ptr(), (where + e.code().message()).c_str());
    }
    // Anything else goes on to pybind11's translators (RuntimeError, MemoryError, ...).
  });

  // Python callers get warnings only; set_log_level("info") shows what the CLI prints.
  Log::setLevel(LogLevel::Quiet);
  m.def(
      "set_log_level",
      [](const std::string& level) {
        if (level == "quiet")
          Log::setLevel(LogLevel::Quiet);
        else if (level == "info")
          Log::setLevel(LogLevel::Info);
        else if (level == "debug")
          Log::setLevel(LogLevel::Debug);
        else
          throw Error("log level must be quiet, info or debug, not '" + level + "'");
      },
      py::arg("level"),
      "quiet (warnings only, the default), info (what the CLI prints) or debug (stage timings).");

  m.attr("__version__") = GRASPSCOPE_VERSION;
  m.def(
      "_set_thread_limit", [](unsigned n) { return setThreadLimit(n); }, py::arg("threads"),
      "Caps graspscope's threads (0: the CPUs of the affinity mask); returns the previous cap.");
  m.def("_available_cpus", &availableCpus, "The CPUs this process may run on.");

  python::bindFrames(m);
  python::bindRender(m);
  python::bindGrasps(m);
  python::bindEval(m);
  python::bindGsnet(m);
}
