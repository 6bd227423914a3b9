// graspscope: tests/support/cli_runner.h
#pragma once

#include <string>
#include <vector>

namespace graspscope::test {

/// What a CLI run printed and how it ended.
struct CliResult {
  int exitCode = -1;
  std::string output;  ///< stdout and stderr together
};

/// True when the run printed `text` (on stdout or stderr).
bool says(const CliResult& r, const std::string& text);

/// Checks that a run failed as a user error: exit 1, `text` in its output, no "internal error".
void expectUserError(const CliResult& r, const std::string& text);

/// Runs build/bin/graspscope with `args` (each shell-quoted) and captures its output.
CliResult runCli(const std::vector<std::string>& args);
/// Runs another program (a bench binary) with `args`, or, when `command` is given, that shell
/// command line (then `program` is ignored).
CliResult runProgram(const std::string& program, const std::vector<std::string>& args,
                     const std::string& command = "");
/// The same, run through a command prefix ({"xvfb-run", "-a"}, {"env", "-u", "DISPLAY"}, ...).
CliResult runCli(const std::vector<std::string>& args, const std::vector<std::string>& prefix);

}  // namespace graspscope::test
