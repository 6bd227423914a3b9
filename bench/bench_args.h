// graspscope: bench/bench_args.h — the positional arguments every benchmark program takes:
// --help prints them, and a wrong one is refused with the usage text (exit 1) before any work.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <initializer_list>
#include <string>

namespace graspscope::bench {

/// One positional argument of a benchmark.
struct BenchArg {
  enum class Kind { Path, Count, Text };
  const char* name;  ///< e.g. "FRAME_DIR"
  Kind kind;
  const char* help;  ///< what it is and its default
};

namespace detail {

inline void printUsage(std::FILE* to, const char* program, const char* what,
                       std::initializer_list<BenchArg> args) {
  std::fprintf(to, "usage: %s", std::filesystem::path(program).filename().c_str());
  for (const BenchArg& a : args)
    std::fprintf(to, " [%s]", a.name);
  std::fprintf(to, "\n%s\n", what);
  for (const BenchArg& a : args)
    std::fprintf(to, "  %-14s %s\n", a.name, a.help);
  std::fprintf(to, "Figures go to docs/benchmarks.md; run on a quiet machine and quote medians.\n");
}

}  // namespace detail

/// Checks argv against `args` (all optional, in order): exits 0 after printing the usage for
/// -h/--help, and 1 with the usage for too many arguments, a Path that does not exist or a Count
/// that is not a positive integer. An exception that escapes main later (a folder that is no
/// frame) ends the program with its message and exit 1, not an abort.
inline void checkBenchArgs(int argc, char** argv, const char* what,
                           std::initializer_list<BenchArg> args) {
  std::set_terminate([] {
    try {
      if (const std::exception_ptr e = std::current_exception()) std::rethrow_exception(e);
      std::fprintf(stderr, "benchmark: error: terminated\n");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "benchmark: error: %s\n", e.what());
    } catch (...) {
      std::fprintf(stderr, "benchmark: error: unknown exception\n");
    }
    std::_Exit(1);
  });
  const auto fail = [&](const std::string& problem) {
    std::fprintf(stderr, "%s: error: %s\n", argv[0], problem.c_str());
    detail::printUsage(stderr, argv[0], what, args);
    std::exit(1);
  };
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help")) {
      detail::printUsage(stdout, argv[0], what, args);
      std::exit(0);
    }
  if (static_cast<std::size_t>(argc - 1) > args.size())
    fail("takes at most " + std::to_string(args.size()) + " arguments, got " +
         std::to_string(argc - 1));
  int i = 1;
  for (const BenchArg& a : args) {
    if (i >= argc) break;
    const std::string v = argv[i++];
    if (a.kind == BenchArg::Kind::Path && !std::filesystem::exists(v))
      fail(std::string(a.name) + " " + v + " does not exist");
    if (a.kind == BenchArg::Kind::Count) {
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 1)
        fail(std::string(a.name) + " must be a positive integer, not '" + v + "'");
    }
  }
}

}  // namespace graspscope::bench
