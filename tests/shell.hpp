// Runs a shell command for the CLI-level tests and captures its exit status and output.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace shizuku::testing {

struct Result {
  int status = -1;     ///< exit status, -1 if the command did not exit normally
  std::string output;  ///< stdout and stderr together
};

/// `text` as one shell word, so a path with a space (a clone in "~/my work") stays one: in
/// single quotes, a quote inside it as '\''.
inline std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline Result shell(const std::string& command) {
  Result r;
  std::FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.output += buf;
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace shizuku::testing
