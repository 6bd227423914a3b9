// graspscope: tests/support/cli_runner.cpp
#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>

#include "tests/support/test_paths.h"

namespace graspscope::test {

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s)
    q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

CliResult runCli(const std::vector<std::string>& args) {
  return runCli(args, {});
}

CliResult runCli(const std::vector<std::string>& args, const std::vector<std::string>& prefix) {
  std::string cmd;
  for (const auto& p : prefix)
    cmd += quote(p) + " ";
  cmd += quote(cliBinary().string());
  for (const auto& a : args)
    cmd += " " + quote(a);
  return runProgram("", {}, cmd);
}

CliResult runProgram(const std::string& program, const std::vector<std::string>& args,
                     const std::string& command) {
  std::string cmd = command.empty() ? quote(program) : command;
  for (const auto& a : args)
    cmd += " " + quote(a);
  cmd += " 2>&1";
  CliResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0)
    r.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

bool says(const CliResult& r, const std::string& text) {
  return r.output.find(text) != std::string::npos;
}

void expectUserError(const CliResult& r, const std::string& text) {
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_FALSE(says(r, "internal error")) << r.output;
  EXPECT_TRUE(says(r, text)) << "expected '" << text << "' in: " << r.output;
}

}  // namespace graspscope::test
